#!/usr/bin/env python3
"""The hostile-input cases of invertible-elasticity: one entry per case.

Usage: cases.py --list        one line per case: NAME PROCESSORS
       cases.py --show NAME   the case as Python data

Every case is a dict (made by case() below) with:

  name      the test's name (ctest: hostile/<name>)
  args      the command line after the executable; the parameter file of
            the case is 'case.prm' in the working folder
  prm       the text of case.prm (None: no case.prm)
  files     {path: content} created before the run: str or bytes is a
            file, DIR is a folder, FIFO a named pipe
  pre_runs  [(args, status[, ranks])]: runs of the program (serial unless
            ranks is given) made before the snapshot, e.g. an earlier run
            that published results/
  after_pre {path: content} created (overwritten) after the pre-runs, e.g.
            a user's marker in results/ or a damaged checkpoint header
  ops       [(op, path, ...)] applied after the pre-runs, before after_pre:
            ('copy', dst, src), ('move', src, dst), ('remove', path),
            ('flip', path, offset) (one bit of a byte; offset < 0 from the
            end), ('keep_lines', path, n), ('header_edit', path, key,
            value or None) (a checkpoint header with that key's line
            replaced or dropped and a valid checksum)
  stdin     str/bytes fed to standard input, DIR (a directory as stdin) or
            None (/dev/null)
  stdout_to a path standard output is redirected to (e.g. /dev/full);
            stdout is then not checked
  env       extra environment
  fsize     RLIMIT_FSIZE in bytes (SIGXFSZ ignored: a full disk)
  ranks     1, or 2 to run under mpiexec -n 2
  status    the expected exit status (an int, or a tuple of allowed ones)
  error     a regex the single error line (status != 0) must match; for
            status 0, a regex that stdout + stderr must match (e.g. a
            warning), or None
  stdout_forbid  a regex standard output must not match (default: a nan or
            inf as a word)
  stdout_require a regex standard output must match
  absent    paths that must not exist after the run (e.g. PWNED)
  present   paths that must exist after the run
  forbid_in_files {path: regex}: if the file exists it must not match
  replaced  top-level names that a successful run may replace (an earlier
            results/ is replaced by a new one)
  special   None, 'lock' (a second run into the folder of a running one),
            'stale_lock' (a run after one killed by SIGKILL)
  timeout   seconds (a hang is a failure)
  needs     a note when the case needs something the program does not
            have yet (a new entry)
  doc       one line: what the case attacks

Exit statuses (the specification): 0 ok, 1 bad input, 2 bad command line,
3 a bug (no case expects it), 4 non-convergence, 5 I/O failure naming the
file, 6 a finished run that fails a requirement of the file
(Output/Require no inverted elements).
"""
import re
import sys

DIR = ("dir",)
FIFO = ("fifo",)
NEW_ENTRY = "new entry Output/Require no inverted elements"

CASES = []


def case(name, args=("case.prm",), prm=None, status=1, error=None, **kw):
    c = dict(name=name, args=list(args), prm=prm, status=status, error=error,
             files={}, pre_runs=[], after_pre={}, ops=[], stdin=None, stdout_to=None,
             env={}, fsize=None, ranks=1, stdout_forbid=r"(?i)(?<![a-z_])[-+]?(nan|inf)(?![a-z_])",
             stdout_require=None, absent=[], present=[], forbid_in_files={},
             replaced=[], special=None, timeout=10, needs=None, doc="")
    for key in kw:
        assert key in c, "unknown case key %s" % key
    c.update(kw)
    for pattern in [c["error"], c["stdout_forbid"], c["stdout_require"]] + list(c["forbid_in_files"].values()):
        if pattern:
            re.compile(pattern)
    assert not any(x["name"] == name for x in CASES), name
    CASES.append(c)
    return c


def mpi(name, **kw):
    """A case on 2 MPI ranks."""
    return case(name, ranks=2, **kw)


# ----------------------------------------------------------------------
# Parameter file builders.
def P(dim=2, geometry="", output="", rest="", subdivisions=None):
    """A tiny parameter file: Dimension, Geometry (1 subdivision per
    direction unless given), the rest, Output (no timer table)."""
    if subdivisions is None and "Subdivisions" not in geometry:
        subdivisions = ", ".join(["1"] * dim)
    g = ("  set Subdivisions = %s\n" % subdivisions) if subdivisions else ""
    return ("set Dimension = %d\nsubsection Geometry\n%s%send\n%s"
            "subsection Output\n  set Timer summary = false\n%send\n"
            % (dim, g, geometry, rest, output))


def sec(name, body):
    return "subsection %s\n%send\n" % (name, body)


def s(entry, value):
    return "  set %s = %s\n" % (entry, value)


def material(*entries):
    return sec("Material", "".join(s(k, v) for k, v in entries))


def fixed_left(extra=""):
    """Dirichlet 1 on boundary 0 (x = 0) plus EXTRA inside Boundary
    conditions."""
    return sec("Boundary conditions",
               "  subsection Dirichlet 1\n    set Boundary ids = 0\n  end\n"
               + extra)


def static_steps(end="1", dt="0.5"):
    return sec("Loading", s("End time", end) + s("Time step", dt))


def dynamic(end="0.2", dt="0.1", scheme="backward euler", extra=""):
    return sec("Time integration", s("Scheme", scheme) + s("End time", end)
               + s("Time step", dt) + extra)


# A small dynamic run of many cheap steps (a clamped square under gravity,
# no field output): about 0.5 ms per step; STEPS = 6000 takes ~3 s.
def long_run(steps=6000):
    return P(2, subdivisions="2, 2",
             rest=material(("Young's modulus", "1000"), ("Density", "1"))
             + fixed_left()
             + sec("Loading", s("Gravity", "0, -1"))
             + dynamic(end=str(steps), dt="1")
             + sec("Linear solver", s("Type", "direct")),
             output=s("Write fields", "false"))


# A run with checkpoints (2D scattered square, backward Euler, 4 steps).
CHECKPOINTED = P(2, subdivisions="2, 2",
                 rest=material(("Extension", "c2"),
                               ("Tangent projection", "blocks"),
                               ("Young's modulus", "1000"), ("Density", "1"))
                 + sec("Initial state", s("Type", "scattered"))
                 + dynamic(end="0.2", dt="0.05")
                 + sec("Linear solver", s("Type", "direct")),
                 output=s("Checkpoint interval", "1"))


# ----------------------------------------------------------------------
# Meshes, inline.
def gmsh(nodes, elements):
    """A Gmsh 2.2 ASCII file; NODES: [(x, y, z)], ELEMENTS: [(type,
    physical, [node numbers])]."""
    out = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes",
           str(len(nodes))]
    out += ["%d %s %s %s" % ((i + 1,) + tuple(n)) for i, n in enumerate(nodes)]
    out += ["$EndNodes", "$Elements", str(len(elements))]
    for i, (t, phys, ns) in enumerate(elements):
        out.append("%d %d 2 %d %d %s" % (i + 1, t, phys, phys,
                                         " ".join(map(str, ns))))
    out += ["$EndElements"]
    return "\n".join(out) + "\n"


SQUARE_NODES = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
SQUARE = gmsh(SQUARE_NODES, [(3, 1, [1, 2, 3, 4])])
CUBE_NODES = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
              (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE = gmsh(CUBE_NODES, [(5, 1, [1, 2, 3, 4, 5, 6, 7, 8])])


def mesh_prm(name, dim=2, mode_rest=""):
    return P(dim, geometry=s("Mesh source", "file") + s("Mesh file", name),
             subdivisions="", rest=mode_rest)


# ======================================================================
# Command line: exit status 2, one line.
case("cli_no_arguments", args=[], status=2, error=r"(?i)usage|argument|command line",
     doc="no argument at all")
case("cli_unknown_option", args=["--frobnicate", "case.prm"], prm=P(), status=2,
     error=r"--frobnicate", doc="an unknown option")
case("cli_mesh_info_without_file", args=["--mesh-info"], status=2,
     error=r"--mesh-info", doc="--mesh-info and no file")
case("cli_material_point_without_file", args=["--material-point"], status=2,
     error=r"--material-point", doc="--material-point and no file")
case("cli_restart_without_file", args=["--restart", "results"], status=2,
     error=r"--restart", doc="--restart FOLDER and no parameter file")
case("cli_too_many_arguments", args=["case.prm", "case.prm"], prm=P(), status=2,
     error=r"(?i)argument|command line", doc="two parameter files")
case("cli_print_parameters_extra", args=["--print-parameters", "x.prm"],
     status=2, error=r"--print-parameters|x\.prm",
     doc="--print-parameters takes no argument")
case("cli_missing_parameter_file", args=["nothere.prm"], status=1,
     error=r"nothere\.prm", doc="a parameter file that does not exist")
case("cli_print_parameters_ok", args=["--print-parameters"], status=0,
     stdout_require=r"subsection Material", stdout_forbid=None,
     doc="control: --print-parameters works")
case("cli_print_parameters_lists_new_entry", args=["--print-parameters"],
     status=0, stdout_require=r"Require no inverted elements",
     stdout_forbid=None,
     doc="--print-parameters documents Output/Require no inverted elements")
case("cli_stdout_full", args=["--print-parameters"], stdout_to="/dev/full",
     status=5, error=r"(?i)stdout|standard output",
     doc="standard output on a full device: an I/O failure (5), not a bug (own attack)")

# ======================================================================
# Parameter files.
case("prm_self_include", prm="set Dimension = 2\ninclude case.prm\n",
     error=r"(?i)include.*case\.prm|case\.prm.*include",
     doc="a file that includes itself (segfaulted with an earlier binary)")
case("prm_include_cycle", prm="set Dimension = 2\ninclude b.prm\n",
     files={"b.prm": "include case.prm\n"}, error=r"(?i)include",
     doc="two files that include each other")
case("prm_include_missing", prm="set Dimension = 2\ninclude nothere.prm\n",
     error=r"(?i)include.*nothere\.prm|nothere\.prm.*include",
     doc="an include of a missing file")
case("prm_include_then_override_ok",
     prm="include base.prm\nsubsection Material\n  set Young's modulus = 2e6\nend\n",
     files={"base.prm": P()}, status=0, present=["results/statistics.csv"],
     doc="decision: a base file included, then an entry overridden, is not "
         "'set twice in one file' (exit 0)")
case("prm_directory", args=["adir"], files={"adir": DIR}, error=r"adir",
     doc="a directory as parameter file (ran with defaults, exit 0, with an earlier binary)")
case("prm_dev_zero", args=["/dev/zero"], error=r"/dev/zero",
     doc="/dev/zero as parameter file (hangs)")
case("prm_fifo", args=["pipe.prm"], files={"pipe.prm": FIFO}, error=r"pipe\.prm",
     doc="a named pipe with no writer: refused, not a hang")
case("prm_dev_null", args=["/dev/null"], error=r"/dev/null",
     doc="decision: a parameter file must be a regular file, so /dev/null is refused")
case("prm_empty_file_defaults", prm="", status=0,
     present=["results/statistics.csv"],
     doc="decision: an empty regular file means all defaults (exit 0)")
case("prm_binary", prm=None, files={"case.prm": bytes((i * 97 + 13) % 256 for i in range(600))},
     error=r"case\.prm", doc="a binary file: one printable line")
case("prm_nul_byte", prm=None, files={"case.prm": b"set Dimension = 2\x00\nsubsection Geometry\nend\n"},
     error=r"case\.prm|Dimension", doc="a NUL byte in a line (stderr must not carry it)")
case("prm_unknown_entry", prm=P(rest=material(("Frobnicate", "1"))),
     error=r"Material/Frobnicate", doc="an unknown entry, named with its section")
case("prm_unknown_subsection", prm=P(rest=sec("Materials", s("Model", "stvk"))),
     error=r"Materials", doc="an unknown subsection")
case("prm_missing_end", prm="set Dimension = 2\nsubsection Material\n  set Model = stvk\n",
     error=r"(?i)\bend\b|subsection", doc="a subsection without end")
case("prm_entry_twice", prm=P(rest=material(("Young's modulus", "1e6"),
                                            ("Young's modulus", "2e6"))),
     error=r"Material/Young's modulus.*(?i:twice)",
     doc="the same entry set twice in one file")
case("prm_dirichlet_same_boundary_twice",
     prm=P(rest=fixed_left("  subsection Dirichlet 2\n    set Boundary ids = 0\n  end\n")),
     error=r"Boundary conditions/Dirichlet [12]/Boundary ids.*\b0\b",
     doc="the same boundary id in Dirichlet 1 and Dirichlet 2 (was accepted)")
case("prm_dirichlet3_bad_id",
     prm=P(rest=fixed_left("  subsection Dirichlet 3\n    set Boundary ids = 9\n  end\n")),
     error=r"Boundary conditions/Dirichlet 3/Boundary ids.*9",
     doc="a bad boundary id named as Dirichlet 3")
VERTEX_2 = "  subsection Dirichlet 2\n    set Vertices = %s\n  end\n"
case("prm_dirichlet_vertex_not_a_vertex",
     prm=P(rest=fixed_left(VERTEX_2 % "0.5, 0.5")),
     error=r"Boundary conditions/Dirichlet 2/Vertices: '0.5, 0.5' is not a "
           r"vertex of the mesh \(the nearest vertex is 0.707 m away",
     doc="a pulled point that is no mesh vertex, with the distance to the nearest")
mpi("mpi_dirichlet_vertex_not_a_vertex",
    prm=P(subdivisions="4, 4", rest=fixed_left(VERTEX_2 % "1, 1; 0.9, 0.1")),
    error=r"Boundary conditions/Dirichlet 2/Vertices: '0.9, 0.1' is not a vertex",
    doc="the second point no vertex, on 2 ranks (one rank sees no cell near it): no hang")
# Malformed Vertices entries: (name, value, message after the entry, doc).
for _name, _value, _message, _doc in [
        ("malformed", "1, one", r"'one' is not a number",
         "a vertex coordinate that is not a number"),
        ("3d_point_in_2d", "1, 1, 1", r"needs 2 numbers in 2D",
         "a 3D point as a vertex of a 2D problem"),
        ("infinite", "1, inf", r"'1, inf' is not a finite point",
         "an infinite vertex coordinate"),
        ("twice", "1, 1; 1, 1", r"'1, 1' is listed twice",
         "one vertex listed twice in one subsection")]:
    case("prm_dirichlet_vertex_" + _name,
         prm=P(rest=fixed_left(VERTEX_2 % _value)),
         error=r"Boundary conditions/Dirichlet 2/Vertices: " + _message, doc=_doc)
case("prm_dirichlet_vertex_in_two_subsections",
     prm=P(rest=fixed_left(VERTEX_2 % "1, 1" +
                           "  subsection Dirichlet 3\n    set Vertices = 1, 1\n"
                           "    set Components = y\n  end\n")),
     error=r"Boundary conditions/Dirichlet 3/Vertices: '1, 1' with component y "
           r"is already prescribed by Boundary conditions/Dirichlet 2",
     doc="one vertex component prescribed by two subsections (which wins?)")
case("prm_dirichlet_vertex_only_static_free_rotation",
     prm=P(rest=sec("Boundary conditions",
                    VERTEX_2 % "0, 0" + "  subsection Dirichlet 3\n"
                    "    set Vertices = 1, 0\n    set Components = x\n  end\n")),
     error=r"Boundary conditions: the Dirichlet boundaries leave 1 rigid motion",
     doc="two pinned vertices that leave a rotation free in a static problem")
case("prm_vector_second_component_syntax",
     prm=P(rest=fixed_left("  subsection Dirichlet 2\n    set Boundary ids = 1\n"
                           "    set Displacement = 0; 0.1*(t\n  end\n")),
     error=r"Boundary conditions/Dirichlet 2/Displacement",
     doc="a syntax error in the second component: exit 1 at parse time")
case("prm_muparser_unknown_function",
     prm=P(rest=fixed_left() + sec("Loading", s("Body force", "0; foo(x)"))),
     error=r"Loading/Body force", doc="an unknown function: one line")
case("prm_undefined_variable",
     prm=P(rest=sec("Initial state", s("Type", "displacement")
                    + s("Displacement", "0.1*w; 0"))),
     error=r"Initial state/Displacement.*\bw\b",
     doc="an undefined variable: one line, no muParser block")
case("prm_undefined_variable_traction",
     prm=P(rest=fixed_left("  subsection Traction 1\n    set Boundary ids = 1\n"
                           "    set Traction = q; 0\n  end\n")),
     error=r"Boundary conditions/Traction 1/Traction",
     doc="an undefined variable in a traction")
case("prm_expression_three_components_2d",
     prm=P(rest=fixed_left() + sec("Loading", s("Body force", "0; -9.81; 0"))),
     error=r"Loading/Body force.*2 expressions",
     doc="3 body force components in 2D (the text of the 3D default, '0; 0; 0', is taken as zero)")
case("prm_unknown_model", prm=P(rest=material(("Model", "rubber"))),
     error=r"Material/Model", doc="an unknown model")

# ======================================================================
# Numbers: refused naming the entry (overflow and subnormal as such).
OVERFLOW, SUBNORMAL = r".*(?i:overflow)", r".*(?i:subnormal)"
for tag, value, what in [("nan", "nan", ""), ("inf", "inf", ""),
                         ("overflow", "1e309", OVERFLOW),
                         ("subnormal", "1e-310", SUBNORMAL)]:
    case("num_youngs_modulus_" + tag,
         prm=P(rest=material(("Young's modulus", value))),
         error=r"Material/Young's modulus" + what, doc="Young's modulus = " + value)
for tag, value in [("nan", "nan"), ("half", "0.5")]:
    case("num_poissons_ratio_" + tag, prm=P(rest=material(("Poisson's ratio", value))),
         error=r"Material/Poisson's ratio", doc="Poisson's ratio = " + value)
for tag, value, what in [("inf", "inf", ""), ("subnormal", "1e-310", SUBNORMAL)]:
    case("num_density_" + tag,
         prm=P(rest=material(("Density", value)) + fixed_left() + dynamic()),
         error=r"Material/Density" + what, doc="Density = " + value)
for tag, value, what in [("nan", "nan", ""), ("zero", "0", ""),
                         ("subnormal", "1e-310", SUBNORMAL),
                         ("overflow", "1e309", OVERFLOW)]:
    case("num_time_step_" + tag, prm=P(rest=fixed_left() + dynamic(dt=value)),
         error=r"Time integration/Time step" + what, doc="Time step = " + value)
case("num_corner_nan", prm=P(geometry=s("Lower corner", "nan, 0")),
     error=r"Geometry/Lower corner", doc="a NaN corner")
case("num_corner_overflow", prm=P(geometry=s("Upper corner", "1e309, 1")),
     error=r"Geometry/Upper corner" + OVERFLOW, doc="an overflowing corner")
case("num_corner_subnormal", prm=P(geometry=s("Upper corner", "1e-310, 1")),
     error=r"Geometry/Upper corner" + SUBNORMAL, doc="a subnormal corner")
case("num_lower_above_upper",
     prm=P(geometry=s("Lower corner", "1, 1") + s("Upper corner", "0, 0")),
     error=r"Geometry/(Upper|Lower) corner", doc="lower corner above upper corner")
case("num_subdivisions_zero", prm=P(subdivisions="0, 1"),
     error=r"Geometry/Subdivisions", doc="zero subdivisions")
case("num_probe_inf", prm=P(rest=fixed_left() + dynamic(), output=s("Probe points", "inf, 0.5")),
     error=r"Output/Probe points", doc="an infinite probe point")
case("num_probe_overflow", prm=P(rest=fixed_left() + dynamic(), output=s("Probe points", "0.5, 1e309")),
     error=r"Output/Probe points" + OVERFLOW, doc="an overflowing probe point")
case("num_material_1_youngs_modulus_inf",
     prm=P(rest=sec("Material 1", s("Material ids", "0") + s("Young's modulus", "inf"))),
     error=r"Material 1/Young's modulus", doc="E = inf in Material 1, named as Material 1")

# ======================================================================
# Resources: refused up front (exit 1, quickly), saying how much was asked
# and how much is available; the mesh size may be blamed on the section
# Geometry (the product of several entries).
RES = r".*\d.*(?i:available|at most|limit|maximum|exceed|too many|too large|free|only)"
case("res_subdivisions_huge", prm=P(3, subdivisions="10000, 10000, 10000"),
     error=r"Geometry\b" + RES, timeout=6,
     doc="10^12 cells (allocates gigabytes)")
case("res_subdivisions_huge_mesh_info", args=["--mesh-info", "case.prm"],
     prm=P(3, subdivisions="10000, 10000, 10000"),
     error=r"Geometry\b" + RES, timeout=6, doc="the same in --mesh-info")
case("res_global_refinement_12", prm=P(3, geometry=s("Global refinement", "12")),
     error=r"Geometry\b" + RES, timeout=6, doc="8^12 cells")
case("res_time_step_tiny", prm=P(rest=static_steps("1", "1e-300")),
     error=r"(Loading|Time integration)/Time step" + RES, timeout=6,
     doc="10^300 static steps")
case("res_end_time_huge", prm=P(rest=static_steps("1e308", "1")),
     error=r"(Loading|Time integration)/(End time|Time step)" + RES, timeout=6,
     doc="10^308 steps")
case("res_steps_1e9_output_files", prm=P(rest=fixed_left() + dynamic(end="1e9", dt="1"),
                                         output=s("Output interval", "1")),
     error=r"(Time integration/(End time|Time step)|Output/Output interval)" + RES,
     timeout=6, doc="10^9 steps, each writing field files")
case("res_output_time_interval_files",
     prm=P(rest=fixed_left() + dynamic(end="1", dt="0.5", scheme="ida"),
           output=s("Output time interval", "1e-9")),
     error=r"Output/Output time interval" + RES, timeout=6,
     doc="IDA output every 1e-9 s for 1 s: 10^9 field files")
case("res_contour_resolution_huge", args=["--primary-contour", "case.prm"],
     prm=P(rest=sec("Primary contour", s("Resolution", "10000000") + s("Plot", "false"))),
     error=r"Primary contour/Resolution.*(Integer range 3\.\.\.4001)", timeout=6,
     doc="a 10^7 x 10^7 contour grid (own attack)")

# ======================================================================
# Meshes.
CUT = SQUARE[:SQUARE.index("$Elements") + 12]
case("mesh_missing_file", prm=mesh_prm("nothere.msh"),
     error=r"Geometry/Mesh file.*nothere\.msh", doc="a missing mesh file")
case("mesh_empty_file", prm=mesh_prm("empty.msh"), files={"empty.msh": ""},
     error=r"Geometry/Mesh file.*empty\.msh", doc="an empty mesh file")
case("mesh_truncated_gmsh", prm=mesh_prm("cut.msh"), files={"cut.msh": CUT},
     error=r"Geometry/Mesh file.*cut\.msh", doc="a Gmsh file cut in $Elements")
SQUARE_GEO = ("Point(1) = {0, 0, 0};\nPoint(2) = {1, 0, 0};\nPoint(3) = {1, 1, 0};\n"
              "Point(4) = {0, 1, 0};\nLine(1) = {1, 2};\nLine(2) = {2, 3};\n"
              "Line(3) = {3, 4};\nLine(4) = {4, 1};\nCurve Loop(1) = {1, 2, 3, 4};\n"
              "Plane Surface(1) = {1};\nPhysical Surface(1) = {1};\n"
              "Physical Curve(0) = {4};\nMesh.MeshSizeMax = 0.5;\n")
BINARY_MSH = (b"$MeshFormat\n2.2 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n$Nodes\n3\n"
              + b"\x01\x00\x00\x00" + bytes(24) + b"\n$EndNodes\n")
case("mesh_msh_binary", prm=mesh_prm("binary.msh"), files={"binary.msh": BINARY_MSH},
     error=r"Geometry/Mesh file: 'binary\.msh' is a binary MSH file \(file type 1\)",
     doc="a binary Gmsh 2.2 file: the error line carried its raw bytes (a control character, then a "
         "broken line)")
case("mesh_msh_binary_bytes_quoted", prm=mesh_prm("broken.msh"),
     files={"broken.msh": BINARY_MSH.replace(b"2.2 1 8", b"2.2 0 8")},
     error=r"Geometry/Mesh file: cannot read 'broken\.msh': .*\\x01\\x00",
     doc="a text MSH header over binary data: GridIn's message quotes the bytes, as \\xHH on one line")
case("mesh_geo_syntax_error", prm=mesh_prm("bad.geo"),
     files={"bad.geo": "Point(1) = {0, 0, 0\n"},
     error=r"Geometry/Mesh file: Gmsh cannot mesh 'bad.geo': 'bad.geo', line \d+: syntax error",
     doc="a Gmsh geometry script with a syntax error: Gmsh's message on one line")
case("mesh_geo_no_volume_in_3d", prm=mesh_prm("square.geo", dim=3),
     files={"square.geo": SQUARE_GEO},
     error=r"Geometry/Mesh file: the Gmsh script 'square.geo' yields no 3D elements",
     doc="a 2D geometry script with Dimension = 3")
case("mesh_geo_missing", prm=mesh_prm("nothere.geo"),
     error=r"Geometry/Mesh file.*nothere\.geo", doc="a missing geometry script")
case("mesh_geo_size_factor_zero",
     prm=P(2, geometry=s("Mesh source", "file") + s("Mesh file", "square.geo")
           + s("Mesh size factor", "0"), subdivisions=""),
     files={"square.geo": SQUARE_GEO},
     error=r"Geometry/Mesh size factor: must lie in \[1e-3, 1e3\]",
     doc="a zero mesh size factor (Gmsh would mesh forever or fail)")
case("mesh_geo_square_runs", prm=mesh_prm("square.geo", mode_rest=fixed_left()),
     files={"square.geo": SQUARE_GEO}, status=0,
     stdout_require=r"mesh: \d+ simplex cells",
     doc="a 2D Gmsh script meshed at run time; boundary id 0 from its physical curve")
case("mesh_coincident_nodes", prm=mesh_prm("flat.msh"),
     files={"flat.msh": gmsh([(0, 0, 0), (1, 0, 0), (1, 0, 0), (0, 1, 0)],
                             [(3, 1, [1, 2, 3, 4])])},
     error=r"Geometry/Mesh file.*flat\.msh.*(?i:cell)",
     doc="a quadrilateral with two coincident nodes (was accepted)")
case("mesh_repeated_node", prm=mesh_prm("rep.msh"),
     files={"rep.msh": gmsh(SQUARE_NODES, [(3, 1, [1, 2, 2, 4])])},
     error=r"Geometry/Mesh file.*rep\.msh", doc="a cell naming one node twice")
case("mesh_nan_coordinates_mesh_info", args=["--mesh-info", "case.prm"],
     prm=mesh_prm("nan.msh"),
     files={"nan.msh": gmsh([(0, 0, 0), ("nan", 0, 0), (1, 1, 0), (0, 1, 0)],
                            [(3, 1, [1, 2, 3, 4])])},
     error=r"Geometry/Mesh file.*nan\.msh", doc="NaN coordinates: refused, no nan bounds")
case("mesh_huge_coordinates_mesh_info", args=["--mesh-info", "case.prm"],
     prm=mesh_prm("huge.msh"),
     files={"huge.msh": gmsh([(0, 0, 0), ("1e309", 0, 0), (1, 1, 0), (0, 1, 0)],
                             [(3, 1, [1, 2, 3, 4])])},
     error=r"Geometry/Mesh file.*huge\.msh", doc="an overflowing coordinate (own attack)")
case("mesh_abaqus_bad", prm=mesh_prm("bad.inp"),
     files={"bad.inp": "*Heading\n*Node\n1, 0, 0\n2, 1, 0\n*Element, type=CPS4\n1, 1, 2, 3, 4\n"},
     error=r"Geometry/Mesh file.*bad\.inp",
     doc="an Abaqus file naming missing nodes: one line, no deal.II block")
case("mesh_abaqus_garbage", args=["--mesh-info", "case.prm"], prm=mesh_prm("junk.inp"),
     files={"junk.inp": "garbage\n"},
     error=r"Geometry/Mesh file.*junk\.inp", doc="an Abaqus file of garbage, --mesh-info")
case("mesh_2d_file_in_3d", prm=mesh_prm("square.msh", dim=3), files={"square.msh": SQUARE},
     error=r"Geometry/Mesh file.*(?i:dimension|2d|3d|two|three)",
     doc="a 2D mesh with Dimension = 3: say so")
case("mesh_fifo", prm=mesh_prm("pipe.msh"), files={"pipe.msh": FIFO},
     error=r"Geometry/Mesh file.*pipe\.msh", doc="a named pipe as mesh file: refused, no hang")
case("mesh_ok_gmsh", args=["--mesh-info", "case.prm"], prm=mesh_prm("square.msh"),
     files={"square.msh": SQUARE}, status=0, stdout_require=r"1 cells",
     doc="control: the good square")

# ======================================================================
# Non-finite values during the run: exit 1 naming the entry, the point and
# the time (the regex asks for the entry and 't = number').
AT_T = r".*\bt\s*=\s*[-+0-9.eE]+"
DIRICHLET_2 = "  subsection Dirichlet 2\n    set Boundary ids = 1\n    set Displacement = %s\n  end\n"
case("rt_dirichlet_sqrt_negative",
     prm=P(rest=fixed_left(DIRICHLET_2 % "0; sqrt(0.4-t)") + static_steps()),
     error=r"Boundary conditions/Dirichlet 2/Displacement" + AT_T,
     doc="a Dirichlet value NaN for t > 0.4 (was exit 0)")
case("rt_dirichlet_pole",
     prm=P(rest=fixed_left(DIRICHLET_2 % "0; 0.01/(t-0.5)") + static_steps()),
     error=r"Boundary conditions/Dirichlet 2/Displacement" + AT_T,
     doc="a Dirichlet value infinite at t = 0.5")
case("rt_dirichlet_nan_in_space",
     prm=P(rest=fixed_left(DIRICHLET_2 % "0; 0.01*sqrt(0.5-y)") + static_steps()),
     error=r"Boundary conditions/Dirichlet 2/Displacement",
     doc="a Dirichlet value NaN at y > 0.5 at every time")
case("rt_body_force_log",
     prm=P(rest=fixed_left() + sec("Loading", s("End time", "1") + s("Time step", "0.5")
                                   + s("Body force", "0; log(0.6-t)"))),
     error=r"Loading/Body force" + AT_T,
     doc="a body force NaN for t > 0.6 (hangs: Zeno steps towards t = 0.6)")
case("rt_traction_nan",
     prm=P(rest=fixed_left("  subsection Traction 1\n    set Boundary ids = 1\n"
                           "    set Traction = 0; 1000*sqrt(0.4-t)\n  end\n") + static_steps()),
     error=r"Boundary conditions/Traction 1/Traction" + AT_T,
     doc="a traction NaN for t > 0.4")
case("rt_dirichlet_nan_backward_euler",
     prm=P(rest=material(("Density", "1")) + fixed_left(DIRICHLET_2 % "0; sqrt(0.15-t)")
           + dynamic()),
     error=r"Boundary conditions/Dirichlet 2/Displacement" + AT_T,
     doc="a Dirichlet value NaN at t > 0.15 with backward Euler")
case("rt_dirichlet_nan_ida",
     prm=P(rest=material(("Density", "1")) + fixed_left(DIRICHLET_2 % "0; sqrt(0.15-t)")
           + dynamic(scheme="ida")),
     error=r"Boundary conditions/Dirichlet 2/Displacement" + AT_T,
     doc="the same with IDA")
case("rt_initial_velocity_nan",
     prm=P(rest=material(("Density", "1")) + fixed_left()
           + sec("Initial state", s("Velocity", "0; sqrt(-1-x)")) + dynamic()),
     error=r"Initial state/Velocity", doc="an initial velocity NaN everywhere")
case("rt_initial_displacement_nan",
     prm=P(rest=sec("Initial state", s("Type", "displacement")
                    + s("Displacement", "0; log(x-0.5)"))),
     error=r"Initial state/Displacement", doc="an initial displacement NaN at x < 0.5")

# ======================================================================
# Elements.
case("fe_degree2_one_quadrature_point",
     prm=P(rest=fixed_left() + sec("Finite element", s("Polynomial degree", "2")
                                   + s("Quadrature points", "1"))),
     error=r"Finite element/Quadrature points",
     doc="Q2 with 1 Gauss point: a singular stiffness (was accepted)")
case("fe_gauss_lobatto_simplex",
     prm=P(geometry=s("Cell type", "simplex"),
           rest=fixed_left() + sec("Finite element", s("Quadrature rule", "gauss lobatto"))),
     error=r"Finite element/Quadrature rule.*simplices",
     doc="the Gauss-Lobatto rule on triangles: it exists for tensor-product cells only")
case("fe_gauss_lobatto_one_point",
     prm=P(rest=fixed_left() + sec("Finite element", s("Quadrature rule", "gauss lobatto")
                                   + s("Quadrature points", "1"))),
     error=r"Finite element/Quadrature points",
     doc="a Gauss-Lobatto rule of one point (refused as under-integration: "
         "tensor-product cells need degree + 1 >= 2 points)")
case("fe_degree_9", prm=P(rest=sec("Finite element", s("Polynomial degree", "9"))),
     error=r"Finite element/Polynomial degree", doc="a degree that does not exist")
case("fe_cell_type_unknown", prm=P(geometry=s("Cell type", "hexagon")),
     error=r"Geometry/Cell type", doc="a cell type that does not exist")

# ======================================================================
# --material-point: one error line naming the input line.
MP = ["--material-point", "case.prm"]
MP_PRM = "set Dimension = 2\n"
NO_NULL = r"(?i)\bnull\b|(?<![a-z_])[-+]?(nan|inf)(?![a-z_])"
case("mp_malformed_line", args=MP, prm=MP_PRM, stdin="1 0 x 1\n",
     error=r"(?i)line 1", stdout_forbid=NO_NULL, doc="a word among the numbers")
case("mp_too_few_numbers", args=MP, prm=MP_PRM, stdin="1 0 0\n",
     error=r"(?i)line 1.*\b4\b", stdout_forbid=NO_NULL, doc="3 numbers in 2D")
case("mp_overflowing_F", args=MP, prm=MP_PRM, stdin="1e200 0 0 1e200\n",
     error=r"(?i)line 1", stdout_forbid=NO_NULL,
     doc="J = 1e400: not 'null' with exit 0")
case("mp_nan_in_F", args=MP, prm=MP_PRM, stdin="nan 0 0 1\n",
     error=r"(?i)line 1", stdout_forbid=NO_NULL, doc="NaN in F")
case("mp_second_line_bad", args=MP, prm=MP_PRM, stdin="1 0 0 1\n# c\n1 0 0\n",
     error=r"(?i)line 3", stdout_require=r'^\{"psi"', stdout_forbid=NO_NULL,
     doc="a good line, a comment, a bad line: line 1 answered, one error line naming line 3")
case("mp_stdin_directory", args=MP, prm=MP_PRM, stdin=DIR, status=(1, 5),
     error=r"(?i)standard input|stdin", doc="standard input is a directory (was exit 0)")
case("mp_binary_stdin", args=MP, prm=MP_PRM,
     stdin=bytes((i * 31 + 7) % 256 for i in range(300)), error=r"(?i)line",
     stdout_forbid=NO_NULL, doc="binary standard input: printable error line(s)")
case("mp_huge_line", args=MP, prm=MP_PRM, stdin="1 " * 500000 + "\n",
     error=r"(?i)line 1", stdout_forbid=NO_NULL, doc="a line of half a million numbers")
case("mp_huge_modulus_tangent_overflow", args=MP,
     prm="set Dimension = 2\n" + material(("Young's modulus", "1.7e308")),
     stdin="1.5 0 0 1\n", error=r"(?i)line 1|Young's modulus|overflow", stdout_forbid=NO_NULL,
     doc="E = 1.7e308 at F = diag(1.5, 1): a null in dPdF with exit 0 before (own attack)")
case("mp_bad_parameter_file", args=MP, prm=P(rest=material(("Young's modulus", "nan"))),
     stdin="1 0 0 1\n", error=r"Material/Young's modulus",
     doc="--material-point with a bad parameter file")

# ======================================================================
# --primary-contour.
PC = ["--primary-contour", "case.prm"]


def pc(body, plot="false"):
    return "set Dimension = 2\n" + sec("Primary contour", s("Resolution", "11")
                                       + s("Plot", plot) + body)


case("pc_min_above_max", args=PC, prm=pc(s("Minimum stretch", "2") + s("Maximum stretch", "1")),
     error=r"Primary contour/(Minimum|Maximum) stretch", doc="min stretch > max stretch")
case("pc_nan_range", args=PC, prm=pc(s("Minimum stretch", "nan")),
     error=r"Primary contour/Minimum stretch", doc="a NaN range")
case("pc_ife_no_nan_grid", args=PC,
     prm=pc("") + material(("Extension", "ife")), status=(0, 1),
     forbid_in_files={"primary_contour/grid.csv": r"(?i)nan|inf",
                      "primary_contour/contour.csv": r"(?i)nan|inf"},
     doc="IFE has no energy: refused (1) or a finite field (0), never a grid of NaN")
case("pc_shell_injection_quote", args=PC,
     prm=pc(s("Output folder", "x'; touch PWNED; echo '"), plot="true"), status=0,
     absent=["PWNED"], present=["x'; touch PWNED; echo '/primary_contour.png"],
     timeout=30, doc="a shell command in the folder name must not run (ran with an earlier binary)")
case("pc_shell_injection_dollar", args=PC,
     prm=pc(s("Output folder", "y$(touch PWNED)"), plot="true"), status=0,
     absent=["PWNED"], present=["y$(touch PWNED)/primary_contour.png"], timeout=30,
     doc="$(...) in the folder name")
case("pc_apostrophe_folder", args=PC, prm=pc(s("Output folder", "it's mine"), plot="true"),
     status=0, present=["it's mine/primary_contour.png"], timeout=30,
     doc="an apostrophe in the folder name must work")
case("pc_output_folder_under_file", args=PC, prm=pc(s("Output folder", "afile/contour")),
     files={"afile": "x\n"}, status=5, error=r"afile", doc="a folder under a regular file")

# ======================================================================
# Results folders.
GOOD = P()
NONCONVERGING = P(rest=fixed_left(DIRICHLET_2 % "-3*t; 0")
                  + sec("Nonlinear solver", s("Maximum iterations", "2")
                        + s("Continue while converging", "false")
                        + s("Maximum step halvings", "1")))
EARLIER = {"results/marker": "earlier run\n"}
USERS_OLD = {"results/marker": "earlier run\n", "results.old/marker": "the user's\n"}
case("out_results_old_survives_success", prm=GOOD, pre_runs=[(["case.prm"], 0)],
     after_pre=USERS_OLD, status=0, replaced=["results"], present=["results/statistics.csv"],
     doc="a user's results.old/ survives a successful run (was deleted or refused)")
case("out_results_old_survives_failure", prm=P(rest=material(("Young's modulus", "nan"))),
     files={"good.prm": GOOD}, pre_runs=[(["good.prm"], 0)], after_pre=USERS_OLD,
     error=r"Material/Young's modulus", doc="results/ and results.old/ survive a bad-input run")
case("out_results_untouched_by_nonconvergence", prm=NONCONVERGING,
     files={"good.prm": GOOD}, pre_runs=[(["good.prm"], 0)], after_pre=EARLIER,
     status=4, error=r"(?i)converge",
     doc="an earlier results/ survives a run that does not converge")
case("out_results_untouched_by_runtime_nan",
     prm=P(rest=fixed_left(DIRICHLET_2 % "0; sqrt(0.4-t)") + static_steps()),
     files={"good.prm": GOOD}, pre_runs=[(["good.prm"], 0)], after_pre=USERS_OLD,
     error=r"Boundary conditions/Dirichlet 2/Displacement",
     doc="results/ and results.old/ survive a run stopped by a NaN boundary value")
LOCKED = r"(?i)(lock|running|in use|busy).*results|results.*(lock|running|in use|busy)"
case("out_lock_concurrent", prm=GOOD, files={"long.prm": long_run()}, special="lock",
     status=(1, 5), error=LOCKED, timeout=30,
     doc="a second run into the folder of a running one is refused; the first completes")
case("out_stale_lock_after_sigkill", prm=GOOD, files={"long.prm": long_run()},
     special="stale_lock", status=0, present=["results/statistics.csv"], timeout=30,
     doc="a lock left by a run killed by SIGKILL does not block the next run")
FULL = dict(fsize=1500, status=5, error=r"(?i)\.(vtu|pvtu|pvd|csv)\b")
case("out_full_disk", prm=GOOD, doc="RLIMIT_FSIZE 1500 B: exit 5 naming the file, nothing published",
     **FULL)
case("out_full_disk_keeps_results", prm=GOOD, files={"good.prm": GOOD},
     pre_runs=[(["good.prm"], 0)], after_pre=EARLIER,
     doc="a full disk leaves an earlier results/ untouched", **FULL)
case("out_full_disk_statistics", prm=P(output=s("Write fields", "false")), fsize=100,
     status=5, error=r"statistics\.csv", doc="not even statistics.csv's header fits")
case("out_unwritable_proc", prm=P(output=s("Output folder", "/proc/forbidden/x")),
     status=5, error=r"/proc/forbidden/x", doc="an output folder that cannot be created")
case("out_under_regular_file", prm=P(output=s("Output folder", "afile/x")),
     files={"afile": "x\n"}, status=5, error=r"afile/x",
     doc="an output folder under a regular file")
case("out_folder_is_user_file", prm=P(output=s("Output folder", "notes.txt")),
     files={"notes.txt": "mine\n"}, status=1, error=r"Output/Output folder.*notes\.txt",
     doc="an Output folder that is the user's file: refused, the file kept")
case("out_folder_dotdot", prm=P(output=s("Output folder", "./results/../results")),
     status=(0, 1), absent=["results.old"],
     doc="a non-normalized folder name works or is refused, never exit 5 with "
         "results.old and results.partial left behind (own attack)")

# ======================================================================
# Restart.
case("rs_missing_folder", args=["--restart", "nothere", "case.prm"], prm=CHECKPOINTED,
     error=r"nothere", doc="restart from a folder that does not exist")
case("rs_folder_without_checkpoint", args=["--restart", "results", "case.prm"],
     prm=CHECKPOINTED, files={"results": DIR}, error=r"results.*(?i:no checkpoint)",
     doc="restart from a folder without checkpoint")
# Found by the second attack (session 4).
case("zeno_push_through_itself",
     prm=P(rest=fixed_left(DIRICHLET_2 % "-2*t; 0")),
     status=4, error=r"did not converge with a step of", timeout=20,
     doc="a boundary pushed through the body: steps crept towards t = 0.5 with dt = 1e-17 forever")
case("ida_end_time_tiny",
     prm=P(rest=material(("Density", "1")) + fixed_left()
           + sec("Loading", s("Gravity", "0, -1"))
           + dynamic(end="1e-300", dt="0.1", scheme="ida")),
     error=r"Time integration/End time", doc="IDA with End time 1e-300 hung at t = 0")
case("ida_absolute_tolerance_zero",
     prm=P(rest=material(("Density", "1")) + fixed_left()
           + dynamic(scheme="ida", extra="  subsection IDA\n" + s("Absolute tolerance", "0")
                     + "  end\n")),
     error=r"Time integration/IDA/Absolute tolerance", doc="atol = 0: IDA's ewt = 0 at rest (was exit 4)")
case("out_lock_is_user_file", prm=P(), files={"results.lock": "my notes\n"},
     error=r"results\.lock.*not a lock file", status=5,
     doc="a user's file named FOLDER.lock was truncated and deleted")
case("out_lock_is_symlink", prm=P(),
     files={"precious.txt": "keep\n", "results.lock": ("symlink", "precious.txt")},
     status=5, error=r"results\.lock.*symbolic link",
     doc="FOLDER.lock a symbolic link: its target got the pid")
case("out_folder_parent_missing", prm=P(output=s("Output folder", "runs/deep/case1")),
     status=0, present=["runs/deep/case1/statistics.csv"],
     doc="an Output folder whose parents do not exist is created")
case("out_reference_displacement_nan",
     prm=P(rest=fixed_left(), output=s("Reference displacement", "sqrt(-x-1); 0")),
     error=r"Output/Reference displacement", doc="a NaN reference solution (was exit 0 printing nan)")
mpi("mpi_mesh_info_once", args=["--mesh-info", "case.prm"], prm=P(), status=0,
    stdout_require=r"^mesh: ",
    doc="--mesh-info under mpirun prints once")
case("rs_damaged_header", args=["--restart", "results", "case.prm"], prm=CHECKPOINTED,
     pre_runs=[(["case.prm"], 0)],
     after_pre={"results/checkpoint/header.txt": "scheme backward_euler\nranks 1\ndofs eighteen\n"},
     error=r"(?i)checkpoint", doc="a damaged checkpoint header; results/ untouched")
case("rs_header_nan_time", args=["--restart", "results", "case.prm"], prm=CHECKPOINTED,
     pre_runs=[(["case.prm"], 0)],
     after_pre={"results/checkpoint/header.txt":
                "scheme backward_euler\nranks 1\ndofs 18\nstep 7\ntime nan\nnext_step 0.0125\n"
                "work 0\ndissipation 0\ninitial_total 920\ninitial_momentum 0 0 0\nfields 7 0.2\n"},
     error=r"(?i)checkpoint", doc="a NaN time in the checkpoint header (own attack)")
case("rs_truncated_vectors", args=["--restart", "results", "case.prm"], prm=CHECKPOINTED,
     pre_runs=[(["case.prm"], 0)],
     after_pre={"results/checkpoint/vectors.0.bin": b"\x01\x02\x03"},
     error=r"(?i)checkpoint|vectors", doc="a truncated vector file")
case("rs_other_mesh", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("Subdivisions = 2, 2", "Subdivisions = 3, 3")},
     pre_runs=[(["case.prm"], 0)], error=r"(?i)checkpoint|degrees of freedom",
     doc="a checkpoint from another mesh")
case("rs_changed_material", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("set Young's modulus = 1000", "set Young's modulus = 2000")},
     pre_runs=[(["case.prm"], 0)], error=r"Material/Young's modulus.*'2000'.*'1000'",
     doc="a restart with another Young's modulus was accepted silently")
case("rs_changed_extension", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("set Extension = c2", "set Extension = c1")},
     pre_runs=[(["case.prm"], 0)], error=r"Material/Extension",
     doc="a restart with another extension was accepted silently")
case("rs_longer_end_time", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("set End time = 0.2", "set End time = 0.3")},
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"],
     present=["results/statistics.csv"], absent=["results.partial"],
     doc="a restart may go on to a later End time")
case("rs_damaged_statistics", args=["--restart", "results", "case.prm"], prm=CHECKPOINTED,
     pre_runs=[(["case.prm"], 0)], after_pre={"results/statistics.csv": "step,time,\nbroken row\n"},
     status=5, error=r"statistics\.csv", absent=["results.partial"],
     doc="a damaged statistics.csv moved the finished folder to FOLDER.partial before failing")

# ======================================================================
# Verdicts: inverted elements at the end. The warning may be on stdout or
# stderr ('warning:' at the start of a line, optionally after the program's
# name); Output/Require no inverted elements = true turns it into exit 6.
INVERTED = P(rest=material(("Extension", "c2")) + fixed_left(DIRICHLET_2 % "-2*t; 0"))
REQUIRE = s("Require no inverted elements", "true")
REQUIRED = INVERTED.replace("  set Timer summary = false\n",
                            "  set Timer summary = false\n" + REQUIRE)
WARNING = r"(?m)^(invertible-elasticity: )?warning:.*(?i:invert)"
case("verdict_inverted_warns", prm=INVERTED, status=0, error=WARNING,
     present=["results/statistics.csv"],
     doc="a run ending with an inverted element (boundary pushed through) warns and exits 0")
case("verdict_inverted_required", prm=REQUIRED, status=6, error=r"(?i)invert",
     doc="the same with Require no inverted elements = true: exit 6")
case("verdict_required_ok", prm=P(output=REQUIRE), status=0,
     present=["results/statistics.csv"], doc="the requirement met: exit 0")
case("verdict_scattered_one_small_step", prm=P(
    2, subdivisions="2, 2",
    rest=material(("Extension", "c2"), ("Tangent projection", "blocks"),
                  ("Young's modulus", "1000"), ("Density", "1"))
    + sec("Initial state", s("Type", "scattered")) + dynamic(end="1e-4", dt="1e-4")
    + sec("Linear solver", s("Type", "direct"))),
     status=0, error=WARNING,
     doc="a scattered square after one tiny step is still inverted: a warning")

# ======================================================================
# Two MPI ranks: exactly one error line (rank 0's), no hang.
mpi("mpi_bad_entry", prm=P(rest=material(("Young's modulus", "nan"))),
    error=r"Material/Young's modulus", doc="a bad entry on 2 ranks")
mpi("mpi_include_cycle", prm="set Dimension = 2\ninclude b.prm\n",
    files={"b.prm": "include case.prm\n"}, error=r"(?i)include", timeout=15,
    doc="an include cycle on 2 ranks")
mpi("mpi_runtime_nan_dirichlet",
    prm=P(subdivisions="2, 2", rest=fixed_left(DIRICHLET_2 % "0; sqrt(0.4-t)") + static_steps()),
    error=r"Boundary conditions/Dirichlet 2/Displacement" + AT_T, timeout=15,
    doc="a NaN Dirichlet value at t > 0.4 on 2 ranks")
mpi("mpi_body_force_nonfinite",
    prm=P(subdivisions="2, 2", rest=fixed_left() + sec(
        "Loading", s("End time", "1") + s("Time step", "0.5") + s("Body force", "0; log(0.6-t)"))),
    error=r"Loading/Body force" + AT_T, timeout=15,
    doc="a body force non-finite during the run on 2 ranks")
mpi("mpi_bad_mesh", prm=mesh_prm("cut.msh"), files={"cut.msh": CUT},
    error=r"Geometry/Mesh file.*cut\.msh", timeout=15, doc="a truncated mesh on 2 ranks")
mpi("mpi_abaqus_bad", prm=mesh_prm("bad.inp"),
    files={"bad.inp": "*Heading\n*Node\n1, 0, 0\n2, 1, 0\n*Element, type=CPS4\n1, 1, 2, 3, 4\n"},
    error=r"Geometry/Mesh file.*bad\.inp", timeout=15, doc="a bad Abaqus file on 2 ranks")
mpi("mpi_lock", prm=GOOD, files={"long.prm": long_run(15000)}, special="lock",
    status=(1, 5), error=LOCKED, timeout=30,
    doc="a 2-rank run into the folder of a running serial run")
mpi("mpi_restart_other_ranks", args=["--restart", "results", "case.prm"], prm=CHECKPOINTED,
    pre_runs=[(["case.prm"], 0)], error=r"(?i)rank", timeout=15,
    doc="a serial checkpoint restarted on 2 ranks")
mpi("mpi_resources_huge", prm=P(3, subdivisions="10000, 10000, 10000"),
    error=r"Geometry\b" + RES, timeout=10, doc="10^12 cells on 2 ranks")
mpi("mpi_verdict_required", prm=REQUIRED, status=6, error=r"(?i)invert",
    timeout=15, doc="exit 6 on 2 ranks")
mpi("mpi_bad_command_line", args=["--frobnicate", "case.prm"], prm=P(), status=2,
    error=r"--frobnicate", doc="a bad command line on 2 ranks")
mpi("mpi_ok_control", prm=P(subdivisions="2, 2"), status=0,
    present=["results/statistics.csv"], timeout=15, doc="control: a good run on 2 ranks")

mpi("mpi_ida_initial_condition_fails",
    prm=P(subdivisions="2, 2", rest=material(("Density", "1"))
          + sec("Initial state", s("Type", "collapsed"))
          + dynamic(scheme="ida", extra="  subsection IDA\n" + s("Initial condition", "ida") + "  end\n")),
    status=4, error=r"IDACalcIC.*not defined", timeout=15,
    doc="IDACalcIC's failure on 2 ranks: one line, not SUNDIALS' block per rank")

# ======================================================================
# Third round (session 5): overflowing scales, the contour's NaN rows,
# unchecked text, IDACalcIC.
case("scale_gravity_overflow",
     prm=P(rest=material(("Density", "1e10")) + fixed_left() + sec("Loading", s("Gravity", "0, -1e300"))),
     error=r"Loading/Gravity.*1e100", doc="rho g = 1e310 ended as exit 4 'energy not defined'")
case("scale_density_huge",
     prm=P(rest=material(("Density", "1e308")) + fixed_left() + dynamic()),
     error=r"Material/Density.*1e100", doc="Density 1e308: exit 4 before")
case("scale_youngs_modulus_huge",
     prm=P(rest=material(("Young's modulus", "1e308")) + fixed_left(DIRICHLET_2 % "0.1*t; 0")),
     error=r"Material/Young's modulus.*1e100", doc="E = 1e308 under load")
case("scale_youngs_modulus_tiny", prm=P(rest=material(("Young's modulus", "1e-200"))),
     error=r"Material/Young's modulus", doc="E = 1e-200: energies below any tolerance")
case("scale_backward_euler_step_tiny",
     prm=P(rest=material(("Density", "1")) + fixed_left() + dynamic(end="1e-300", dt="1e-301")),
     error=r"Time integration/Time step.*1e100",
     doc="1/dt^2 overflows (was a message about IDA's Minimum step with backward Euler)")
case("scale_scatter_box_huge",
     prm=P(rest=material(("Extension", "c2")) + sec("Initial state", s("Type", "scattered")
           + s("Scatter lower corner", "-1e300, -1e300") + s("Scatter upper corner", "1e300, 1e300"))),
     error=r"Initial state/Scatter upper corner", doc="a scatter box of 1e300 (exit 4 before)")
case("scale_c1_stiffness_huge",
     prm=P(rest=material(("Extension", "c1"), ("C1 stiffness", "1e200"))),
     error=r"Material/C1 stiffness", doc="k = 1e200 E")
case("pc_threshold_tiny", args=PC, prm=pc("") + material(("Extension", "c2"), ("Threshold", "1e-15")),
     error=r"Material/Threshold", doc="c2 Threshold 1e-15 wrote NaN rows with exit 0")
case("pc_overflow_refused", args=PC,
     prm=pc(s("Minimum stretch", "-100000") + s("Maximum stretch", "100000")).replace("Dimension = 2", "Dimension = 3")
     .replace("Resolution = 11", "Resolution = 41")
     + material(("Young's modulus", "1e100"), ("Extension", "c2"), ("Threshold", "1e-6")),
     error=r"Primary contour.*overflow", absent=["primary_contour/grid.csv"],
     doc="derivatives that overflow on part of the grid wrote NaN rows with exit 0")
case("ida_initial_condition_fails",
     prm=P(rest=material(("Density", "1")) + sec("Initial state", s("Type", "collapsed"))
           + dynamic(scheme="ida", extra="  subsection IDA\n" + s("Initial condition", "ida") + "  end\n")),
     status=4, error=r"IDACalcIC.*not defined",
     doc="IDACalcIC's failure printed SUNDIALS' 3-line block and blamed IDASolve")
case("ids_listed_twice", prm=P(rest=sec("Boundary conditions",
                                       "  subsection Dirichlet 1\n    set Boundary ids = 0, 0\n  end\n")),
     error=r"Dirichlet 1/Boundary ids.*twice", doc="'0, 0' was accepted")
case("scatter_corner_three_numbers_2d",
     prm=P(rest=sec("Initial state", s("Type", "scattered") + s("Scatter lower corner", "0, 0, 5")
                    + s("Scatter upper corner", "1, 1, 6"))),
     error=r"Initial state/Scatter (lower|upper) corner.*2D", doc="a third coordinate in 2D was dropped")
case("unused_traction_bad_expression",
     prm=P(rest=sec("Boundary conditions", "  subsection Traction 3\n    set Traction = sin(; 0\n  end\n")),
     error=r"Traction 3/Traction", doc="a broken expression in an unused subsection was never checked")
case("unused_material_bad_value", prm=P(rest=sec("Material 2", s("Poisson's ratio", "0.7"))),
     error=r"Material 2/Poisson's ratio", doc="a bad value in an unused Material subsection")
case("out_base_name_too_long", prm=P(output=s("Base name", "b" * 250)),
     error=r"Output/Base name.*200", doc="a 250-character base name failed at the first write (exit 5)")
case("out_folder_component_too_long", prm=P(output=s("Output folder", "f" * 250)),
     error=r"Output/Output folder.*200", doc="a 250-character folder name")
case("mp_hexadecimal", args=MP, prm=MP_PRM, stdin="0x1 0 0 1\n", error=r"(?i)line 1.*0x1",
     stdout_forbid=NO_NULL, doc="C hexadecimal floats are not input numbers")
case("prm_hexadecimal_gravity", prm=P(rest=sec("Loading", s("Gravity", "0x1p3, 0"))),
     error=r"Loading/Gravity", doc="0x1p3 read as 8")
case("mesh_physical_tag_huge", prm=mesh_prm("big.msh"),
     files={"big.msh": gmsh(SQUARE_NODES, [(3, 300, [1, 2, 3, 4])])},
     error=r"Geometry/Mesh file.*300", doc="a physical tag the parameter file cannot name")
case("ife_energy_not_nan",
     prm=P(rest=material(("Extension", "ife"), ("Density", "1")) + sec("Initial state", s("Type", "collapsed"))
           + dynamic(end="0.1") + sec("Nonlinear solver", s("Method", "kinsol"))
           + sec("Linear solver", s("Type", "direct"))),
     status=(0, 4), stdout_require=r"initial state +energy n/a",
     doc="IFE has no energy: printed as nan before, now n/a")

# Found by the third attack (session 5).
case("simplex_global_refinement", prm=P(geometry=s("Cell type", "simplex") + s("Global refinement", "1")),
     status=0, present=["results/statistics.csv"], doc="any simplex mesh with Global refinement >= 1 segfaulted")
mpi("mpi_simplex_global_refinement", prm=P(3, geometry=s("Cell type", "simplex") + s("Global refinement", "1")),
    status=0, present=["results/statistics.csv"], timeout=20, doc="the same in 3D on 2 ranks")
case("rs_failed_restart_keeps_results", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("set End time = 0.2", "set End time = 0.4")
            .replace("subsection Linear solver", "subsection Nonlinear solver\n  set Maximum iterations = 1\n"
                     "  set Continue while converging = false\n"
                     "  set Maximum step halvings = 0\nend\nsubsection Linear solver")},
     pre_runs=[(["case.prm"], 0)], status=4, error=r"did not converge",
     present=["results/statistics.csv", "results/checkpoint/header.txt"],
     doc="a failed restart of a finished run left only results.partial (the published results were moved)")
case("rs_end_time_before_checkpoint", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("set End time = 0.2", "set End time = 0.1")},
     pre_runs=[(["case.prm"], 0)], error=r"--restart results.*End time",
     doc="a restart before the checkpoint's time reported t = 0 with exit 0 and republished")
case("rs_changed_probe_points", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("set Checkpoint interval = 1", "set Checkpoint interval = 1\n  set Probe points = 0.5, 0.5")},
     pre_runs=[(["case.prm"], 0)], error=r"Output/Probe points",
     doc="probes.csv silently mixed two probe sets")
case("static_free_rigid_motion",
     prm=P(rest=sec("Boundary conditions", "  subsection Dirichlet 1\n    set Boundary ids = 0\n    set Components = x\n  end\n"
                    "  subsection Dirichlet 2\n    set Boundary ids = 1\n    set Components = x\n    set Displacement = 0.1*t; 0\n  end\n")),
     error=r"Boundary conditions.*rigid motion.*translation in y",
     doc="x-only Dirichlet faces left y free: exit 0 with a solver-dependent answer")
case("mesh_2d_off_plane", prm=mesh_prm("z.msh"),
     files={"z.msh": gmsh([(0, 0, 5), (1, 0, 5), (1, 1, 5), (0, 1, 5)], [(3, 1, [1, 2, 3, 4])])},
     error=r"Geometry/Mesh file.*z = 0", doc="a 2D mesh at z = 5 was flattened silently")
case("material_ids_absent", prm=P(rest=sec("Material 1", s("Material ids", "7"))),
     error=r"Material 1/Material ids.*7", doc="an id no cell has was accepted (the default material used)")
case("pc_slice_stretch_zero", args=PC,
     prm=pc(s("Slice stretch", "0")).replace("Dimension = 2", "Dimension = 3"),
     error=r"Primary contour.*Slice stretch", doc="the message blamed IFE for J = 0 on the whole slice")
case("out_base_name_dot", prm=P(output=s("Base name", ".")), error=r"Output/Base name",
     doc="Base name = . wrote hidden files ..pvd")
case("small_body_converges",
     prm=P(3, geometry=s("Scale", "1e-7"), rest=material(("Poisson's ratio", "0"))
           + sec("Boundary conditions", "  subsection Dirichlet 1\n    set Boundary ids = 0\n  end\n"
                 "  subsection Traction 1\n    set Boundary ids = 1\n    set Traction = 1e5; 0; 0\n  end\n")),
     status=0, stdout_require=r"nonlinear +[2-9]",
     doc="a 0.1 um cube stopped after one Newton iteration, 7 % off (absolute tolerance 1e-10 N)")


# ======================================================================
# Issue 16, class 1: a checkpoint is verified before anything is trusted
# or touched. KILLED: a finished run's folder renamed to results.partial,
# as a run killed after its last checkpoint leaves it.
KILLED = [("move", "results", "results.partial")]
KILLED_ARGS = ["--restart", "results.partial", "case.prm"]
CK = "results.partial/checkpoint/"
DAMAGED = r"(?i)--restart results\.partial: damaged checkpoint: .*"
OTHER_E = CHECKPOINTED.replace("set Young's modulus = 1000", "set Young's modulus = 2000") \
    .replace("  set Checkpoint interval = 1", "  set Checkpoint interval = 1\n  set Output folder = other")
TWIN = CHECKPOINTED.replace("  set Checkpoint interval = 1",
                            "  set Checkpoint interval = 1\n  set Output folder = twin")
LONGER = CHECKPOINTED.replace("set End time = 0.2", "set End time = 0.3")
case("ck_vectors_bit_flip", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("flip", CK + "vectors.0.bin", 100)],
     error=DAMAGED + r"vectors\.0\.bin.*checksum",
     doc="one flipped bit in the vectors was restarted with exit 0 and answers off by 1e-3")
case("ck_vectors_flip_last_byte", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("flip", CK + "vectors.0.bin", -1)], error=DAMAGED + r"vectors\.0\.bin",
     doc="a flipped bit in the stored checksum itself")
case("ck_vectors_of_other_problem", args=KILLED_ARGS, prm=CHECKPOINTED,
     files={"other.prm": OTHER_E}, pre_runs=[(["case.prm"], 0), (["other.prm"], 0)],
     ops=KILLED + [("copy", CK + "vectors.0.bin", "other/checkpoint/vectors.0.bin")],
     error=DAMAGED + r"vectors\.0\.bin.*another checkpoint",
     doc="the vectors of a run with another Young's modulus were accepted")
case("ck_vectors_of_twin_run", args=KILLED_ARGS, prm=CHECKPOINTED,
     files={"twin.prm": TWIN}, pre_runs=[(["case.prm"], 0), (["twin.prm"], 0)],
     ops=KILLED + [("copy", CK + "vectors.0.bin", "twin/checkpoint/vectors.0.bin")],
     error=DAMAGED + r"vectors\.0\.bin.*another checkpoint",
     doc="the vectors of another checkpoint of the same problem (its own id)")
case("ck_checkpoint_of_twin_run", args=KILLED_ARGS, prm=CHECKPOINTED,
     files={"twin.prm": TWIN}, pre_runs=[(["case.prm"], 0), (["twin.prm"], 0)],
     ops=KILLED + [("copy", CK + f, "twin/checkpoint/" + f)
                   for f in ("vectors.0.bin", "header.txt", "parameters.txt")],
     error=r"--restart results\.partial: .*statistics\.csv.*no row of step [0-9]+",
     doc="a whole checkpoint of another run put into this run's folder")
case("ck_header_cut_short", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("keep_lines", CK + "header.txt", 4)], error=DAMAGED + r"header\.txt.*checksum",
     doc="a header cut short restarted from step 0 and truncated statistics.csv to two rows")
case("ck_header_empty", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("keep_lines", CK + "header.txt", 0)], error=DAMAGED + r"header\.txt.*empty",
     doc="an empty header was 'written by 0 ranks'")
# The container's keys and the parts' records' entries (NAME.KEY); the
# contact record's only with contact (CONTACT_CK below).
for key in ("ranks", "dofs", "step", "time.time", "time.time_step", "energy.work",
            "energy.friction_dissipation", "identity", "statistics_row", "time.anchor",
            "output.fields", "vectors"):
    case("ck_header_without_" + key.split(".")[-1], args=KILLED_ARGS, prm=CHECKPOINTED,
         pre_runs=[(["case.prm"], 0)],
         ops=KILLED + [("header_edit", CK + "header.txt", key, None)],
         error=DAMAGED + r"header\.txt.*'%s'.*missing" % re.escape(key),
         doc="a header without its '%s' line (valid checksum) is refused by name" % key)
# The checkpointed run with a plane far below it (contact on, never
# touched): its header's barrier stiffness must be one the run can reach.
CONTACT_CK = CHECKPOINTED.replace(
    "subsection Output",
    sec("Contact", s("Number of obstacles", "1") + s("Barrier stiffness", "1000")
        + s("Adaptive barrier stiffness", "true") + s("Maximum barrier stiffness", "8000")
        + sec("Obstacle 1", s("Centre", "0; -10"))) + "subsection Output", 1)
case("ck_header_without_barrier", args=KILLED_ARGS, prm=CONTACT_CK, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "contact.barrier", None)],
     error=DAMAGED + r"header\.txt.*'contact\.barrier'.*missing",
     doc="a contact run's header without contact's record (valid checksum) is refused by name")
case("ck_header_barrier_unreachable", args=KILLED_ARGS, prm=CONTACT_CK, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "contact.barrier", "3000 -1")],
     error=r"--restart results\.partial: the checkpoint's barrier stiffness \(3000 Pa\).*not one "
           r"this Contact section can reach",
     doc="a barrier stiffness (valid checksum) that no doubling of 1000 Pa up to 8000 Pa gives")
case("ck_header_barrier_doubled", args=KILLED_ARGS, prm=CONTACT_CK, status=0,
     pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "contact.barrier", "4000 0.5")],
     replaced=["results.partial"], present=["results/statistics.csv"],
     doc="a reachable barrier stiffness (1000 Pa doubled twice, valid checksum) is restarted")
case("ck_header_other_step", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "step", "2")],
     error=DAMAGED + r"vectors\.0\.bin.*another checkpoint",
     doc="a header whose step was changed (valid checksum): the vectors are of step 4")
case("ck_header_nan_work", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "energy.work", "nan")],
     error=DAMAGED + r"'energy\.work' is not a finite number",
     doc="a NaN in the header (valid checksum)")
case("ck_header_number_and_word", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "time.next_step", "0.25 junk")],
     error=DAMAGED + r"'time\.next_step' is not a finite number \('0\.25 junk'\)",
     doc="a number with a word left over (valid checksum) is refused, not read as the number")
case("ck_header_unknown_entry", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "energy.work", "0\nenergy.bogus 1")],
     error=DAMAGED + r"'energy\.bogus' is not one this program writes",
     doc="an entry the energy account does not write (valid checksum) is refused by name")
case("ck_header_duplicate_key", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("header_edit", CK + "header.txt", "scheme", "backward_euler\nscheme static")],
     error=DAMAGED + r"'scheme' is there twice", doc="a key twice (valid checksum)")
case("ck_parameters_edited", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("flip", CK + "parameters.txt", 3)],
     error=DAMAGED + r"parameters\.txt.*checksum", doc="parameters.txt changed by hand")
case("ck_statistics_of_other_run", args=KILLED_ARGS, prm=CHECKPOINTED,
     files={"other.prm": OTHER_E}, pre_runs=[(["case.prm"], 0), (["other.prm"], 0)],
     ops=KILLED + [("copy", "results.partial/statistics.csv", "other/statistics.csv")],
     error=r"statistics\.csv.*no row of step [0-9]+ as the checkpoint recorded it",
     doc="the statistics.csv of another run in the folder being continued")
case("ck_header_fifo", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("remove", CK + "header.txt")], after_pre={CK + "header.txt": FIFO},
     error=r"header\.txt' is a FIFO", doc="a FIFO as header.txt must not block the restart")
case("ck_vectors_symlink", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("move", CK + "vectors.0.bin", "elsewhere.bin")],
     after_pre={CK + "vectors.0.bin": ("symlink", "../../elsewhere.bin")},
     error=r"vectors\.0\.bin' is a symbolic link", doc="a symbolic link in the checkpoint")
case("ck_statistics_fifo", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("remove", "results.partial/statistics.csv")],
     after_pre={"results.partial/statistics.csv": FIFO},
     error=r"statistics\.csv' is a FIFO", doc="a FIFO as statistics.csv must not block the restart")
case("ck_results_fifo_entry", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER}, pre_runs=[(["case.prm"], 0)],
     after_pre={"results/pipe": FIFO}, error=r"results/pipe' is a FIFO", absent=["results.partial"],
     doc="a FIFO in the finished folder (copied to results.partial) must not block")
case("ck_checkpoint_folder_symlink", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0)],
     ops=KILLED + [("move", "results.partial/checkpoint", "elsewhere")],
     after_pre={"results.partial/checkpoint": ("symlink", "../elsewhere")},
     error=r"checkpoint' is a symbolic link", doc="the checkpoint folder as a symbolic link")
case("ck_other_output_folder", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": CHECKPOINTED.replace("set End time = 0.2", "set End time = 0.3").replace(
         "  set Checkpoint interval = 1", "  set Checkpoint interval = 1\n  set Output folder = elsewhere")},
     pre_runs=[(["case.prm"], 0)], error=r"--restart results: .*Output folder is 'elsewhere'",
     absent=["elsewhere", "elsewhere.partial"],
     doc="a restart into another Output folder continued there with only the later rows")
case("ck_values_not_text", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("set Young's modulus = 1000", "set Young's modulus = 1e3")
            .replace("set Subdivisions = 2, 2", "set Subdivisions = 2,2")},
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"], present=["results/statistics.csv"],
     doc="entries are compared as values: 1e3 is 1000 and '2,2' is '2, 2'")
case("ck_changed_time_step", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("set Time step = 0.05", "set Time step = 0.025")},
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"], present=["results/statistics.csv"],
     stdout_require=r"restart: Time step 2\.500e-02 instead of the checkpoint's 5\.000e-02: the time axis "
                    r"starts anew at t = ",
     doc="a restart with another Time step (once silently ignored, then refused) continues on a time axis "
         "that starts anew at the checkpoint's time, and says so")
case("ck_changed_initial_state", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("set Type = scattered", "set Type = scattered\n  set Random seed = 7")},
     pre_runs=[(["case.prm"], 0)], error=r"Initial state/Random seed",
     doc="any problem-defining entry of any section is compared")
case("ck_changed_rayleigh", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("set Time step = 0.05", "set Time step = 0.05\n  set Rayleigh mass coefficient = 1")},
     pre_runs=[(["case.prm"], 0)], error=r"Time integration/Rayleigh mass coefficient",
     doc="damping is part of the problem")
case("ck_changed_quadrature", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("subsection Linear solver", "subsection Finite element\n  set Quadrature points = 3\nend\nsubsection Linear solver")},
     pre_runs=[(["case.prm"], 0)], error=r"Finite element/Quadrature points",
     doc="every section defines the problem unless its part lists the entry as free")
case("ck_changed_gravity", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("subsection Linear solver", "subsection Loading\n  set Gravity = 0, -1\nend\nsubsection Linear solver")},
     pre_runs=[(["case.prm"], 0)], error=r"Loading/Gravity",
     doc="the loads define the problem")
case("ck_free_entries_changed", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("set Type = direct", "set Type = gmres")
            .replace("subsection Linear solver", "subsection Nonlinear solver\n  set Relative tolerance = 1e-10\n  set Maximum iterations = 40\nend\n"
                     "subsection Primary contour\n  set Resolution = 21\nend\nsubsection Linear solver")
            .replace("set Checkpoint interval = 1", "set Checkpoint interval = 2")},
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"], present=["results/statistics.csv"],
     doc="the end time, the solvers, the primary contour and most output entries are free to change on a restart")
case("ck_changed_tangent_projection", args=["--restart", "results", "other.prm"], prm=CHECKPOINTED,
     files={"other.prm": LONGER.replace("set Tangent projection = blocks", "set Tangent projection = adaptive")},
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"], present=["results/statistics.csv"],
     doc="a tangent projection changes the Newton directions, not the problem: free to change on a restart")
case("ck_finished_same_end_time", args=["--restart", "results", "case.prm"], prm=CHECKPOINTED,
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"],
     stdout_require=r"restart at step [0-9]+, t = 2\.0+e-01(.|\n)*energy balance",
     stdout_forbid=r"(?i)(?<![a-z_])[-+]?(nan|inf)(?![a-z_])|t = 0\.0+e\+00",
     doc="a finished run restarted with the same End time reported t = 0 and balance 0")
case("ck_finished_same_end_time_ida", args=["--restart", "results", "case.prm"],
     prm=CHECKPOINTED.replace("set Scheme = backward euler", "set Scheme = ida"),
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"],
     stdout_require=r"restart at step [0-9]+, t = 2\.0+e-01(.|\n)*final state: t = (2\.0|1\.9999)[0-9]*e-01(.|\n)*energy balance",
     doc="the same under IDA: the checkpoint's final state is reported")
case("ck_base_name_with_spaces", args=["--restart", "results", "other.prm"],
     prm=CHECKPOINTED.replace("  set Checkpoint interval = 1", "  set Checkpoint interval = 1\n  set Base name = my run"),
     files={"other.prm": LONGER.replace("  set Checkpoint interval = 1",
                                        "  set Checkpoint interval = 1\n  set Base name = my run")},
     pre_runs=[(["case.prm"], 0)], status=0, replaced=["results"],
     present=["results/my run_0006.pvtu"], forbid_in_files={"results/my run.pvd": r'file="run'},
     doc="a Base name with spaces broke the checkpoint's list of field files")
# The running writer has no checkpoint yet: a restart that reads before it
# locks says "no checkpoint" (exit 1); one that locks first is refused as
# locked (exit 5), whatever the disk's speed.
case("ck_restart_racing_writer", args=["--restart", "results.partial", "long.prm"], prm=GOOD,
     files={"long.prm": long_run()}, special="lock", status=5, error=LOCKED, timeout=30,
     doc="a restart racing a running writer read its checkpoint before taking the lock (exit 1)")
mpi("mpi_ck_vectors_bit_flip", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0, 2)],
    ops=KILLED + [("flip", CK + "vectors.1.bin", 120)], error=DAMAGED + r"vectors\.1\.bin.*checksum",
    timeout=15, doc="a flipped bit on 2 ranks: every rank stops, one line")
mpi("mpi_ck_header_cut_short", args=KILLED_ARGS, prm=CHECKPOINTED, pre_runs=[(["case.prm"], 0, 2)],
    ops=KILLED + [("keep_lines", CK + "header.txt", 6)], error=DAMAGED + r"header\.txt",
    timeout=15, doc="a header cut short on 2 ranks")

# ======================================================================
# Issue 16, class 2: a Gmsh geometry script is a mesh description, not a
# program (doc/simulation.md, "the trust model of a .geo script"). Every
# refused command is an input error naming FILE:LINE, and no user file is
# written: run_case checks that files made before the run are unchanged.
GEO_REFUSED = " a \.geo script may only describe geometry"
VICTIM = {"victim.txt": "precious\n"}


def geo_case(name, line, error, extra_files=None, **kw):
    """SQUARE_GEO (13 lines) with LINE appended as line 14."""
    files = {"square.geo": SQUARE_GEO + line + "\n"}
    files.update(VICTIM)
    files.update(extra_files or {})
    kw.setdefault("absent", ["PWNED"])
    return case(name, prm=mesh_prm("square.geo", mode_rest=fixed_left()),
                files=files, error=error, **kw)


geo_case("geo_systemcall", 'SystemCall "touch PWNED";',
         r"Geometry/Mesh file: square\.geo:14: 'SystemCall' runs a shell command;" + GEO_REFUSED,
         doc="SystemCall ran a shell command")
geo_case("geo_system", 'System "touch PWNED";',
         r"square\.geo:14: 'System' runs a shell command", doc="the old name of SystemCall")
geo_case("geo_nonblocking_systemcall", 'NonBlockingSystemCall "touch PWNED";',
         r"square\.geo:14: 'NonBlockingSystemCall' runs a shell command",
         doc="a shell command in the background")
geo_case("geo_onelabrun", 'OnelabRun("x", "touch PWNED");',
         r"square\.geo:14: 'OnelabRun' runs a program", doc="OnelabRun starts a program")
geo_case("geo_save", 'Save "victim.txt";', r"square\.geo:14: 'Save' writes a file",
         doc="Save overwrote a user's file with a mesh")
geo_case("geo_print", 'Print "victim.txt";', r"square\.geo:14: 'Print' writes a file",
         doc="Print writes a picture")
geo_case("geo_printf_to_file", 'Printf("pwned %g", 1) > "victim.txt";',
         r"square\.geo:14: 'Printf\(\.\.\.\) >' writes a file", doc="Printf > file overwrote a file")
geo_case("geo_printf_append", 'Printf("pwned") >> "victim.txt";',
         r"square\.geo:14: 'Printf\(\.\.\.\) >>' writes a file", doc="Printf >> file appended to a file")
geo_case("geo_printf_plain_runs", 'Printf("hello %g", 1 > 0);', None, status=0,
         stdout_forbid=r"hello", stdout_require=r"mesh: \d+ simplex cells",
         doc="Printf without a file (a '>' inside it is a comparison) is allowed and prints nothing")
geo_case("geo_exit", 'Exit;', r"square\.geo:14: 'Exit' ends the program",
         doc="Exit ended the program with status 0 and no output")
geo_case("geo_abort", 'Abort;', r"square\.geo:14: 'Abort' stops the script",
         doc="Abort stopped the script quietly")
geo_case("geo_createdir", 'CreateDir "PWNED";', r"square\.geo:14: 'CreateDir' creates a folder",
         doc="CreateDir made a folder")
geo_case("geo_sleep", 'Sleep 1000;', r"square\.geo:14: 'Sleep' waits", doc="Sleep waited 1000 s")
geo_case("geo_plugin", 'Plugin(NewView).Run;', r"square\.geo:14: 'Plugin' runs a Gmsh plugin",
         doc="a plugin (some write files)")
geo_case("geo_general_option", 'General.ErrorFileName = "victim.txt";',
         r"square\.geo:14: 'General' sets General options",
         doc="General.ErrorFileName names a file Gmsh writes its log to")
geo_case("geo_solver_option", 'Solver.Executable0 = "/bin/sh";',
         r"square\.geo:14: 'Solver' sets solver options", doc="a program for OnelabRun")
geo_case("geo_mesh_command", 'Mesh 2;', r"square\.geo:14: 'Mesh' meshes in the script",
         doc="Mesh 2 in the script meshed before the size checks")
geo_case("geo_refinemesh", 'RefineMesh;', r"square\.geo:14: 'RefineMesh' meshes in the script",
         doc="RefineMesh multiplies the elements")
geo_case("geo_comments_and_strings_run",
         '// SystemCall "touch PWNED"; Exit;\n/* Save "victim.txt";\nExit; */\n'
         'name = "SystemCall Exit Save";\nMesh.Algorithm = 6;',
         None, status=0, stdout_require=r"mesh: \d+ simplex cells",
         doc="refused words in comments and strings, and Mesh options, are allowed")
geo_case("geo_merge_script", 'Merge "other.geo";',
         r"square\.geo:14: 'Merge \"other\.geo\"': only CAD files",
         extra_files={"other.geo": 'SystemCall "touch PWNED";\n'},
         doc="Merge of a .geo ran it unscanned")
geo_case("geo_include_literal_only", 'Include StrCat("oth", "er.geo");',
         r"square\.geo:14: 'Include' needs a file name in quotes",
         extra_files={"other.geo": 'SystemCall "touch PWNED";\n'},
         doc="an Include of a computed name would not be scanned")
geo_case("geo_include_missing", 'Include "parts/none.geo";',
         r"square\.geo:14: 'Include \"parts/none\.geo\"': 'parts/none\.geo' does not exist",
         doc="an Include of a missing file")
geo_case("geo_include_self", 'Include "square.geo";',
         r"square\.geo:14: 'Include \"square\.geo\"' closes a cycle of includes \(square\.geo -> square\.geo\)",
         timeout=10, doc="a script including itself looped until Gmsh failed with a misleading message")
case("geo_include_mutual", prm=mesh_prm("a.geo"),
     files={"a.geo": 'Include "sub/b.geo";\n', "sub/b.geo": '// b\nInclude "../a.geo";\n'},
     error=r"sub/b\.geo:2: 'Include \"\.\./a\.geo\"' closes a cycle of includes "
           r"\(a\.geo -> sub/b\.geo -> a\.geo\)",
     doc="two scripts including each other")
case("geo_include_evil_part", prm=mesh_prm("main.geo"),
     files={"main.geo": 'Include "parts/evil.geo";\n', "parts/evil.geo": '\nSystemCall "touch PWNED";\n'},
     absent=["PWNED", "parts/PWNED"],
     error=r"parts/evil\.geo:2: 'SystemCall' runs a shell command",
     doc="a refused command in an included file names that file and line")
SUB_GEO = {"main.geo": 'Include "parts/square.geo";\n',
           "parts/square.geo": SQUARE_GEO.replace("Mesh.MeshSizeMax = 0.5;\n", 'Include "sizes.geo";\n'),
           "parts/sizes.geo": "Mesh.MeshSizeMax = 0.5;\n"}
case("geo_include_subfolder_runs", prm=mesh_prm("main.geo", mode_rest=fixed_left()),
     files=SUB_GEO, status=0, stdout_require=r"mesh: \d+ simplex cells",
     doc="includes are resolved relative to the including script (parts/sizes.geo from parts/square.geo)")
mpi("mpi_geo_include_subfolder_runs", prm=mesh_prm("main.geo", mode_rest=fixed_left()),
    files=SUB_GEO, status=0, timeout=20, doc="the same on 2 ranks")
mpi("mpi_geo_systemcall", prm=mesh_prm("square.geo", mode_rest=fixed_left()),
    files={"square.geo": SQUARE_GEO + 'SystemCall "touch PWNED";\n'}, absent=["PWNED"],
    error=r"square\.geo:14: 'SystemCall' runs a shell command", timeout=20,
    doc="SystemCall on 2 ranks: one line, no command run")
CUBE_GEO = ("SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
            "Physical Volume(1) = {1};\nPhysical Surface(0) = {1};\n")
case("geo_huge_3d", prm=mesh_prm("cube.geo", dim=3),
     files={"cube.geo": CUBE_GEO + "Mesh.MeshSizeMax = 1e-3;\n"}, timeout=10,
     error=r"Geometry/Mesh file: the Gmsh script 'cube\.geo' would make about \S+ tetrahedra "
           r"\(estimated from its 1D mesh; Geometry/Mesh size factor = 1\): a mesh of .* would need about .* "
           r"of memory",
     doc="a unit cube at mesh size 1e-3 (about 1e10 tetrahedra) ran Gmsh until memory ran out")
mpi("mpi_geo_huge_3d", prm=mesh_prm("cube.geo", dim=3),
    files={"cube.geo": CUBE_GEO + "Mesh.MeshSizeMax = 1e-3;\n"}, timeout=20,
    error=r"'cube\.geo' would make about \S+ tetrahedra \(estimated from its 1D mesh",
    doc="the same on 2 ranks")
case("geo_huge_2d_address_limit",
     prm=P(2, geometry=s("Mesh source", "file") + s("Mesh file", "square.geo") + s("Mesh size factor", "0.004"),
           subdivisions=""),
     files={"square.geo": SQUARE_GEO}, timeout=10,
     error=r"'square\.geo' would make about \S+ triangles \(estimated from its 1D mesh; Geometry/Mesh size "
           r"factor = 0\.004\): a mesh of .* would need about .* of memory",
     doc="a unit square at Mesh size factor = 0.004 (about 9e6 triangles, 9 GB: less than the machine has) "
         "under the harness's 6 GB address-space limit: Gmsh meshed until it crashed (Aborted); refused "
         "from the 1D mesh in a second")
case("geo_huge_2d", prm=mesh_prm("square.geo"),
     files={"square.geo": SQUARE_GEO.replace("0.5;", "1e-5;")}, timeout=10,
     error=r"'square\.geo' would make about \S+ triangles \(estimated from its 1D mesh",
     doc="a unit square at mesh size 1e-5 (about 1e10 triangles)")
case("geo_cube_runs", prm=mesh_prm("cube.geo", dim=3,
                                   mode_rest=sec("Boundary conditions", "  subsection Dirichlet 1\n    set Boundary ids = 0\n  end\n")),
     files={"cube.geo": CUBE_GEO + "Mesh.MeshSizeMax = 0.5;\n"}, status=0,
     stdout_require=r"mesh: \d+ simplex cells", timeout=20,
     doc="control: a small OpenCASCADE cube passes the estimates")
case("geo_gmsh_fails", prm=mesh_prm("bad.geo"),
     files={"bad.geo": "Point(1) = {0, 0, 0};\nLine(1) = {1, 7};\n"},
     error=r"Geometry/Mesh file: Gmsh cannot mesh 'bad\.geo': .*",
     doc="a script Gmsh refuses (a line to a missing point): Gmsh's message on one line")
TWO_SQUARES = SQUARE_GEO.replace("Mesh.MeshSizeMax = 0.5;\n", "") + (
    "Point(5) = {2, 0, 0};\nPoint(6) = {2, 1, 0};\nLine(5) = {2, 5};\nLine(6) = {5, 6};\n"
    "Line(7) = {6, 3};\nCurve Loop(2) = {5, 6, 7, -2};\nPlane Surface(2) = {2};\n"
    "Mesh.MeshSizeMax = 0.5;\n")
case("geo_surface_without_group", prm=mesh_prm("two.geo"), files={"two.geo": TWO_SQUARES},
     error=r"Geometry/Mesh file: the Gmsh script 'two\.geo': surface 2 has no physical group",
     doc="a surface outside every physical group was dropped from the mesh silently")
case("geo_volume_without_group", prm=mesh_prm("cubes.geo", dim=3),
     files={"cubes.geo": "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
            "Box(2) = {2, 0, 0, 1, 1, 1};\nPhysical Volume(1) = {1};\nMesh.MeshSizeMax = 0.5;\n"},
     error=r"'cubes\.geo': volume 2 has no physical group", doc="the same for a volume")
case("geo_tmpdir_a_file", prm=mesh_prm("square.geo"),
     files={"square.geo": SQUARE_GEO, "notafolder": "a file\n", "mpi": DIR},
     env={"TMPDIR": "notafolder", "OMPI_MCA_orte_tmpdir_base": "mpi"},
     status=5, error=r"TMPDIR: 'notafolder' is not a folder",
     doc="a TMPDIR that is a file ended as an internal error (exit 3)")

# ======================================================================
# Issue 16, smaller classes: every numeric entry refuses C hexadecimal
# floats with the same line (before, Time integration/Time step and End
# time took 0x1p-3 as 0.125); a mesh file of an unknown format is named once
# (it was "Geometry/Mesh file: cannot read ...: Geometry/Mesh file: unknown
# format"); Require no inverted elements publishes nothing; a primary
# contour folder whose name starts with '-' is plotted.
def hexadecimal(entry, literal):
    """The one line every entry gives for a hexadecimal literal."""
    return (r"^invertible-elasticity: error: case\.prm:\d+: %s: the number %s "
            r"is hexadecimal; write numbers in decimal\.$"
            % (re.escape(entry), re.escape(literal)))


for tag, prm, entry, literal in [
        ("time_step", P(rest=fixed_left() + dynamic(dt="0x1p-3")),
         "Time integration/Time step", "0x1p-3"),
        ("end_time", P(rest=fixed_left() + dynamic(end="0x1p-2")),
         "Time integration/End time", "0x1p-2"),
        ("static_end_time", P(rest=fixed_left() + static_steps(end="0x1")),
         "Loading/End time", "0x1"),
        ("static_time_step", P(rest=fixed_left() + static_steps(dt="0X.8P0")),
         "Loading/Time step", "0X.8P0"),
        ("youngs_modulus", P(rest=material(("Young's modulus", "0x1p10"))),
         "Material/Young's modulus", "0x1p10"),
        ("threshold", P(rest=material(("Extension", "c2"), ("Threshold", "0x1.cp-1"))),
         "Material/Threshold", "0x1.cp-1"),
        ("negative_density", P(rest=material(("Density", "-0x1p0")) + fixed_left() + dynamic()),
         "Material/Density", "0x1p0"),
        ("subdivisions", P(subdivisions="0x2, 1"), "Geometry/Subdivisions", "0x2"),
        ("probe_points", P(output=s("Probe points", "0.5, 0.5; 0x1p-1, 0.25")),
         "Output/Probe points", "0x1p-1"),
        ("body_force", P(rest=fixed_left() + sec("Loading", s("Body force", "0x1p3*t; 0"))),
         "Loading/Body force", "0x1p3"),
        ("random_seed", P(rest=sec("Initial state", s("Type", "scattered") + s("Random seed", "0x10"))),
         "Initial state/Random seed", "0x10"),
        ("ida_initial_step", P(rest=fixed_left() + dynamic(scheme="ida", extra=s("Initial step", "0x1p-10"))),
         "Time integration/Initial step", "0x1p-10")]:
    case("num_hexadecimal_" + tag, prm=prm, error=hexadecimal(entry, literal),
         doc="%s = %s: refused like every entry's hexadecimal float" % (entry, literal))
mpi("mpi_num_hexadecimal_time_step", prm=P(rest=fixed_left() + dynamic(dt="0x1p-3")),
    error=hexadecimal("Time integration/Time step", "0x1p-3"), timeout=15,
    doc="Time step = 0x1p-3 on 2 ranks: one line, rank 0's")
case("num_hexadecimal_in_base_name", prm=P(output=s("Base name", "0x1p3")), status=0,
     present=["results/0x1p3.pvd"], doc="control: a name is not a number")
case("num_hexadecimal_like_word", prm=P(rest=material(("Model", "0xylophone"))),
     error=r"Material/Model: The entry value 0xylophone ",
     doc="control: '0x' before a letter that is no hex digit is a word, not a number")
# A mesh file of an unknown format: the entry once.
ONE_MESH_FILE = r"^invertible-elasticity: error: Geometry/Mesh file: unknown format '%s' of '%s'(?!.*Geometry/Mesh file)"
case("mesh_unknown_extension_named_once", prm=mesh_prm("square.stl"), files={"square.stl": SQUARE},
     error=ONE_MESH_FILE % (r"\.stl", r"square\.stl"),
     doc="'Geometry/Mesh file: cannot read ...: Geometry/Mesh file: unknown format'")
case("mesh_no_extension_named_once", args=["--mesh-info", "case.prm"], prm=mesh_prm("square"),
     files={"square": SQUARE}, error=ONE_MESH_FILE % ("", "square"),
     doc="a mesh file without extension, --mesh-info")
mpi("mpi_mesh_unknown_extension_named_once", prm=mesh_prm("square.stl"), files={"square.stl": SQUARE},
    error=ONE_MESH_FILE % (r"\.stl", r"square\.stl"), timeout=15, doc="the same on 2 ranks")
# Exit 6 publishes nothing: the earlier results/ stays (checked
# byte for byte), the failed run's state is in results.partial/.
case("verdict_required_keeps_earlier_results", prm=REQUIRED, files={"ok.prm": P()},
     pre_runs=[(["ok.prm"], 0)], status=6,
     error=r"^invertible-elasticity: error: Output/Require no inverted elements: .*results\.partial",
     present=["results/statistics.csv", "results.partial/statistics.csv"],
     doc="README/doc say exit 6 leaves the results in FOLDER.partial (the entry's doc said published)")
case("pc_plot_folder_leading_dash", args=PC, prm=pc(s("Output folder", "-pc out"), plot="true"),
     status=0, present=["-pc out/primary_contour.png"], timeout=30,
     doc="the plotting script took a folder starting with '-' for an option")


# ======================================================================
# Issue 16, class 3: dynamics for every expression. Overflowing damping and
# initial velocity refused by entry; rates of a displacement with no value
# at t < 0; the remainder of the time axis.
def damped(scheme, entry, value):
    return P(rest=material(("Density", "1000")) + fixed_left()
             + sec("Loading", s("Gravity", "0, -9.81"))
             + dynamic(scheme=scheme, extra=s(entry, value)))


for _scheme in ("backward euler", "ida"):
    _tag = _scheme.split()[0]
    case("dyn_rayleigh_mass_overflow_" + _tag,
         prm=damped(_scheme, "Rayleigh mass coefficient", "1e160"),
         error=r"Time integration/Rayleigh mass coefficient.*1e100",
         doc="a = 1e160 ran to exit 0 with a subnormal kinetic energy")
    case("dyn_rayleigh_stiffness_overflow_" + _tag,
         prm=damped(_scheme, "Rayleigh stiffness coefficient", "1e160"),
         error=r"Time integration/Rayleigh stiffness coefficient.*1e100",
         doc="b = 1e160 ran to exit 0 with a damping term of 1e166")
    case("dyn_initial_velocity_overflow_" + _tag,
         prm=P(rest=material(("Density", "1000")) + fixed_left()
               + sec("Initial state", s("Velocity", "1e160; 0"))
               + dynamic(scheme=_scheme)),
         error=r"Initial state/Velocity.*1e100",
         doc="v0 = 1e160: exit 4 (backward Euler) or exit 0 with kinetic inf (IDA)")
    case("dyn_rate_sqrt_at_zero_" + _tag,
         prm=P(rest=material(("Density", "1"))
               + fixed_left(DIRICHLET_2 % "0.1*t^1.5; 0")
               + dynamic(scheme=_scheme)),
         status=0, present=["results/statistics.csv"],
         doc="the rate of 0.1*t^1.5 at t = 0 was a difference at t = -1e-6 (NaN, exit 1)")
case("dyn_ida_end_between_reports",
     prm=P(rest=material(("Density", "1")) + fixed_left()
           + sec("Loading", s("Gravity", "0, -1"))
           + dynamic(scheme="ida", end="0.25", dt="0.1")),
     status=0, stdout_require=r"final state: t = 2\.500000000000e-01",
     doc="IDA's last report was at 0.2499999999, a hair before End time")

def processors(c):
    return 2 if c["ranks"] == 2 or c["special"] in ("lock",) else 1


def get(name):
    for c in CASES:
        if c["name"] == name:
            return c
    raise KeyError(name)


if __name__ == "__main__":
    if len(sys.argv) == 2 and sys.argv[1] == "--list":
        for c in CASES:
            print(c["name"], processors(c))
    elif len(sys.argv) == 3 and sys.argv[1] == "--show":
        import pprint
        pprint.pprint(get(sys.argv[2]))
    else:
        sys.exit(__doc__)
