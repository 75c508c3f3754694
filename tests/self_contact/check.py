#!/usr/bin/python3
"""Checks of self- and body-body contact (issue 31) against answers known in
advance. The meshes of several bodies are written here (blocks.py).

Usage: check.py EXECUTABLE SOURCE_DIR CHECK

  pressed   pressed.prm: a block pressed onto another through self-contact
            alone (the upper one's top moved down 2 cm in static steps), in
            2D on 4 x 4 and 8 x 8 quadrilaterals, in 3D on hexahedra and on
            tetrahedra, the tetrahedra also on 2 MPI ranks: the load at the
            top reaches the clamped bottom (the reactions balance to 1e-8
            and are those of a real compression, above 1 kN); at every step
            the smallest distance between the bodies' surfaces is positive,
            at the end below d_hat; the gap at the middle of the interface
            is the same on the coarse and the fine 2D mesh (1 %: the
            primitives' area weights and the inclusion-exclusion terms make
            the barrier's pressure independent of the mesh size), and on
            3^3 and 6^3 hexahedra per block (1 %); 2 ranks
            give the serial energies and distance (1e-8).
  collide   collide.prm: two free blocks flying at each other at 5 m/s
            (backward Euler, frictionless), serial and on 2 ranks, and
            with the second block made by Geometry/Copies (the first
            turned by pi/2 and moved; it parts with the mesh file's
            kinetic energy, 1e-4), and that copy's run with the blocks'
            velocities by Initial state/Velocity by material ids instead
            of the expression (the expression's run in every step
            serially; its initial kinetic energy on 2 ranks), and one
            body of two material ids whose shared nodes take the larger
            listed id's velocity (the lumped mass's kinetic energy, 1e-12,
            on 1 and 2 ranks): the
            total momentum stays zero (1e-9 of one block's); the total
            energy (kinetic, stored, barrier) never grows from a step to the
            next; they meet (barrier energy above 0), never cross (the
            facing sides' middles stay apart at every step) and part, each
            moving back.
  thin      thin.prm: a block at 100 m/s against a plate 2 cm thick, steps
            of 1 m of free flight: the block's bottom stays above the
            plate's top at every step, the smallest distance is positive at
            every step, the block rebounds.
  driven    driven.prm: a face driven by its Dirichlet values into a free
            block: the steps whose prescribed jump would bring the surfaces
            too close are refused and halved (the refusal's line is
            printed), the driven face and the block's top stay apart at
            every step, the run reaches its End time and the block is
            pushed along (downward velocity).
  balls     parameter_files/scenes/two_balls_collide.prm, the shipped
            scene (two tetrahedral balls from a Gmsh script at 1 m/s
            head-on, backward Euler), serial and on 2 ranks: the momentum
            does not change (1e-9 of one ball's), no step gains energy, the
            smallest distance is positive at every step, the facing poles
            never cross, no face of one crosses the other's at any output
            (check_tools.surface_crossings), the balls part (far sides
            moving apart at the end); 2 ranks end with the serial kinetic
            energy (1e-6).
  slide     slide.prm: a block thrown at 1 m/s along another under gravity
            with Body-body friction coefficient mu = 0.3 (backward Euler),
            in 2D serial and on 2 ranks, on hexahedra, on tetrahedra on 2
            ranks: Coulomb's law, it decelerates at mu g (1 %) and stops
            after v0^2 / (2 mu g) (plus at most the first step's slide,
            before any pair is within d_hat); 2 ranks stop where 1 does
            (1e-8 m); the columns self_contact_force_B_*: the two
            bodies' forces opposite (1e-9), the upper one's its weight
            (1e-3) and -mu W while it slides (1 %); the VTU fields
            self_contact_distance / _pressure / _active: below d_hat and
            about the weight per length at the interface, none away from
            it; with Self friction coefficient instead (one body's
            surface), it slides on unbraked; Friction by material ids
            2, 1: 0.3 brakes it at mu g before a Body-body coefficient of
            0.1, pairs of other ids do not.
  restart   pressed.prm stopped at t = 0.6 (a checkpoint every step) and
            continued with --restart: the uninterrupted run's energies and
            smallest distance (1e-9, the solver's tolerance).
  refusals  bodies closer than d_hat at rest are refused naming
            Contact/Activation distance and the distance found; an initial
            displacement that moves one block through the other is refused
            naming Initial state (no results folder); a Self friction
            coefficient without Self contact is refused naming it, so are
            Friction by material ids without it and malformed, twice
            given, out-of-range, negative and absent ids' entries of it,
            contact friction with Scheme = generalized alpha naming the
            Scheme, and
            Copies of a wrong length or Copy material ids of another
            count naming those, Velocity by material ids malformed, with
            a wrong count, out of range, twice given or absent (on 2
            ranks) naming it;
            self-contact with Scheme = ida is refused naming Contact/Self
            contact; all with exit status 1.
  pile      parameter_files/scenes/pile_of_characters.prm, the shipped
            scene at twice the mesh size (1136 tetrahedra), to t = 0.8 s on
            2 ranks: four characters dropped into an open box from an STL
            file: the smallest distance positive at every step, no face of
            a character crossing another's or the box's at any output
            (check_tools.surface_crossings), all four touching at the end
            and the box carrying them, no energy gained (backward Euler
            dissipates), no inverted cell.
  coil      parameter_files/scenes/twisted_bar_coil.prm, the shipped
            twisted bar coarse (50 x 2 x 2 cells, 20 ms steps, to 4.6 s),
            on hexahedra on 2 ranks and on tetrahedra serially and on 2
            ranks: the loop closes on the bar (self-contact pairs), the
            smallest distance positive at every step, no inverted cell,
            the bar's middle more than 5 cm off its axis at the end, no
            face crossing another at any output, no energy gained; the
            tetrahedra on 2 ranks take the serial states (1e-8) and
            Newton iterations (5 %) to t = 3.9 s; without Self contact
            the hexahedral bar crosses itself (the crossing check finds
            them).
  surface_rest  surface_rest.prm: a block resting under gravity on a rigid
            plate from an STL file (Contact/Surface obstacle 1), on
            hexahedra and tetrahedra, the plate as 2 and as 128 triangles,
            ASCII and binary STL and as 3 x 3 quadrilaterals of a Gmsh
            file, the tetrahedra also on 2 MPI ranks, and
            in 2D on a floor of lines from a Gmsh file: the plate's force
            on the block (surface_obstacle_force_1_*) is its weight rho g
            V (1e-8, with the solver's Relative tolerance 1e-11), and what
            the plate pushes
            sideways (the edge-edge pairs' pull at the plate's edges, see
            doc/simulation.md) is what the rollers hold (1e-6 of the
            weight); the smallest distance lies in (0, d_hat); 2 ranks give
            the serial answer (1e-8).
  surface_press surface_press.prm: a plate of lines (a Gmsh file) pressed 5
            cm into a block fixed at its bottom in 10 static steps,
            straight and tilting by 0.05 t rad as it goes: no step is
            halved (the nodes it reaches go along with it), every top node
            stays below the plate's line at every step, the plate's force
            balances the support's reaction (1e-8) and is normal to the
            plate (frictionless: its angle to the vertical is the tilt,
            1e-3); straight, it is the force of the analytic half-space
            obstacle moved alike (Contact/Obstacle 1) to 0.5 %; stopped at
            t = 0.6 and continued with --restart it ends as the
            uninterrupted run (1e-9); with backward Euler the energy
            balance, which counts the plate's work on the body, closes to
            1 % of that work.
  surface_blade surface_blade.prm: a rigid blade 4 cm thick (an STL box)
            pressed 5 cm into the middle of a top cell of a block of 3^3
            hexahedra and of tetrahedra, the tetrahedra also on 2 ranks:
            at every step the blade's bottom edge stays above the body's
            dented top under it (the edges and corners of the obstacle
            are kept clear of the body's faces, not only the body's nodes
            of the obstacle), the dent follows the blade to 2 d_hat, no
            step is halved, forces balance (1e-8), 2 ranks give the serial
            answer (1e-8).
  surface_friction  a block thrown at 1 m/s on a floor of lines (a Gmsh
            file) with the surface obstacle's Friction coefficient mu =
            0.3 (backward Euler) decelerates at mu g (1 %) and stops after
            v0^2 / (2 mu g) plus at most one step's slide; on the same
            floor moving at 1 m/s (a conveyor), the block at rest
            accelerates at mu g (1 %) to the floor's speed (1e-6), and the
            energy balance, which counts the floor's work through friction
            (its kinetic energy and the dissipation), closes to backward
            Euler's own 1.5 J as on the fixed floor; the fields are written
            from t = 0 on.
  surface_refusals  a surface obstacle with no file, a missing file, an
            unknown extension, an STL file in 2D, broken ASCII STL, a
            triangle of no area, a Gmsh file of no lines, one through the
            body, touching it or inside it at t = 0, one with coordinates
            too large to resolve d_hat, an expression of its
            Centre
            that is not one, and a surface obstacle with Scheme = ida are
            refused naming the entry; all with exit status 1.
"""
import math
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, HERE)
import check_tools  # noqa: E402
from check_tools import check, failures  # noqa: E402
from blocks import blocks  # noqa: E402
import surface_files  # noqa: E402

EXE, SOURCE = sys.argv[1], sys.argv[2]
# The coarse coil (check_coil) runs to a little after its loop closes.
COIL_END = "4.6"
D_HAT = 1e-3


def prm(name, folder, **entries):
    return check_tools.make_prm(os.path.join(SOURCE, name), folder, **entries)


def reactions(out):
    """{section number: {component: force}} of the final report."""
    result = {}
    for k, line in re.findall(r"reaction force on Dirichlet (\d+):(.*)", out):
        result[int(k)] = {c: float(v)
                          for c, v in re.findall(r"([xyz]) (\S+)", line)}
    return result


def probes_at(folder, step=None):
    rows = check_tools.table(folder, "probes.csv")
    if step is None:
        step = rows[-1]["step"]
    return [r for r in rows if r["step"] == step]


def pressed():
    blocks("blocks_2d.msh", 2, [([0, 0], [1, 1], [4, 4], 1),
                                ([0, 1.01], [1, 2.01], [4, 4], 2)])
    blocks("blocks_2d_fine.msh", 2, [([0, 0], [1, 1], [8, 8], 1),
                                     ([0, 1.01], [1, 2.01], [8, 8], 2)])
    for simplex, n, name in ((False, 3, "blocks_3d.msh"),
                             (False, 6, "blocks_3d_fine.msh"),
                             (True, 3, "blocks_3d_tet.msh")):
        blocks(name, 3, [([0, 0, 0], [1, 1, 1], [n, n, n], 1),
                         ([0, 0, 1.01], [1, 1, 2.01], [n, n, n], 2)],
               simplex=simplex)
    middle = {}
    finals = {}
    for case, source, mesh, ranks in (
            ("coarse", "pressed.prm", "blocks_2d.msh", 1),
            ("fine", "pressed.prm", "blocks_2d_fine.msh", 1),
            ("hex", "pressed_3d.prm", "blocks_3d.msh", 1),
            ("hex_fine", "pressed_3d.prm", "blocks_3d_fine.msh", 1),
            ("tet", "pressed_3d.prm", "blocks_3d_tet.msh", 1),
            ("tet2", "pressed_3d.prm", "blocks_3d_tet.msh", 2)):
        entries = dict(Mesh_file=mesh)
        if source == "pressed.prm":
            entries["Probe_points"] = ("0.5, 1; 0.5, 1.01; 0.75, 1; "
                                       "0.75, 1.01")
        _, out, _ = check_tools.run(EXE, prm(source, case, **entries), ranks)
        r = reactions(out)
        axis = "y" if source == "pressed.prm" else "z"
        top, bottom = r[3][axis], r[1][axis]
        check(abs(top + bottom) <= 1e-8 * abs(top) and abs(top) > 1e3,
              "%s: the top's load reaches the bottom through contact "
              "(reactions %.10g and %.10g N)" % (case, top, bottom))
        rows = check_tools.table(case, "statistics.csv")
        distances = [row["min_self_distance"] for row in rows]
        check(min(distances) > 0 and distances[-1] < D_HAT,
              "%s: smallest distance positive at every step (least %.4g m), "
              "%.6g m < d_hat at the end" % (case, min(distances),
                                             distances[-1]))
        finals[case] = rows[-1]
        p = probes_at(case)
        middle[case] = (1.01 + p[1]["u_" + axis]) - (1 + p[0]["u_" + axis])
    check(abs(middle["coarse"] - middle["fine"]) < 1e-2 * middle["fine"],
          "the gap at the middle on 4 x 4 and 8 x 8 cells: %.8g and %.8g m"
          % (middle["coarse"], middle["fine"]))
    check(abs(middle["hex"] - middle["hex_fine"]) < 1e-2 * middle["hex_fine"],
          "the gap at the middle on 3^3 and 6^3 hexahedra: %.8g and %.8g m"
          % (middle["hex"], middle["hex_fine"]))
    a, b = finals["tet"], finals["tet2"]
    difference = max(abs(a[k] - b[k]) / max(abs(a[k]), 1e-300)
                     for k in ("elastic_energy", "self_contact_energy",
                               "min_self_distance"))
    check(difference < 1e-8 and a["active_self_pairs"] == b["active_self_pairs"],
          "tetrahedra on 2 ranks give the serial energies, distance and %d "
          "active pairs (largest relative difference %.1e)"
          % (a["active_self_pairs"], difference))


def copies_prm():
    """collide.prm with the second block a copy of the first (Geometry/
    Copies: the unit square of 4 x 4 cells turned by pi/2 and moved by
    (2.1, 0), material id 2): the same two blocks."""
    text = open(os.path.join(SOURCE, "collide.prm")).read().replace(
        "  set Mesh source = file\n  set Mesh file   = collide.msh\n",
        "  set Mesh source = generator\n  set Lower corner = 0, 0\n"
        "  set Upper corner = 1, 1\n  set Subdivisions = 4, 4\n"
        "  set Copies = 2.1, 0, 1.5707963267948966\n"
        "  set Copy material ids = 2\n", 1)
    open("collide_copies_source.prm", "w").write(text)
    return "collide_copies_source.prm"


def strip_msh():
    """strip.msh (Gmsh 2.2): 8 x 2 squares of 0.25 m, [0, 2] x [0, 0.5],
    material id 1 for y < 0.25 and 2 above, one body."""
    nodes = [(0.25 * i, 0.25 * j) for j in range(3) for i in range(9)]
    quads = []
    for j in range(2):
        for i in range(8):
            n = j * 9 + i + 1
            quads.append((2 if j >= 1 else 1, [n, n + 1, n + 10, n + 9]))
    with open("strip.msh", "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n"
                % len(nodes))
        for k, (x, y) in enumerate(nodes):
            f.write("%d %r %r 0\n" % (k + 1, x, y))
        f.write("$EndNodes\n$Elements\n%d\n" % len(quads))
        for k, (material, q) in enumerate(quads):
            f.write("%d 3 2 %d %d %s\n" % (k + 1, material, material,
                                           " ".join(map(str, q))))
        f.write("$EndElements\n")


def collide():
    blocks("collide.msh", 2, [([0, 0], [1, 1], [4, 4], 1),
                              ([1.1, 0], [2.1, 1], [4, 4], 2)])
    kinetic = {}
    for ranks, folder, source in ((1, "collide_1", "collide.prm"),
                                  (2, "collide_2", "collide.prm"),
                                  (1, "collide_copies", None),
                                  (1, "collide_ids", None),
                                  (2, "collide_ids_2", None)):
        path = (prm(source, folder) if source else
                check_tools.make_prm(copies_prm(), folder))
        if folder.startswith("collide_ids"):
            # The blocks' velocities by their material ids (0: the mesh's
            # block, 2: its copy) instead of the expression of x.
            text = open(path).read()
            assert "  set Velocity = if(x < 1.05, 5, -5); 0\n" in text
            open(path, "w").write(text.replace(
                "  set Velocity = if(x < 1.05, 5, -5); 0\n",
                "  set Velocity =\n"
                "  set Velocity by material ids = 2: -5, 0; 0: 5, 0\n"))
        _, out, _ = check_tools.run(EXE, path, ranks)
        m = re.search(r"linear momentum: x (\S+) y (\S+) \(change since t = 0: "
                      r"(\S+)\)", out)
        change = float(m.group(3))
        check(change < 1e-9 * 5000.,
              "%s: the total momentum stays zero (change %.2e N s)"
              % (folder, change))
        rows = check_tools.table(folder, "statistics.csv")
        total = [r["kinetic_energy"] + r["elastic_energy"] + r["contact_energy"]
                 for r in rows]
        growth = max(b - a for a, b in zip(total, total[1:]))
        check(growth <= 1e-9 * total[0],
              "%s: no step gains energy (largest change %.3g J of "
              "%.6g J)" % (folder, growth, total[0]))
        check(max(r["contact_energy"] for r in rows) > 0,
              "%s: the blocks meet" % folder)
        table = check_tools.table(folder, "probes.csv")
        steps = sorted(set(r["step"] for r in table))
        apart = True
        for s in steps:
            a, b = [r for r in table if r["step"] == s]
            apart = apart and 1 + a["u_x"] < 1.1 + b["u_x"]
        a, b = probes_at(folder)
        check(apart and a["v_x"] < 0 < b["v_x"],
              "%s: the facing sides never cross, and they part "
              "(velocities %.3g and %.3g m/s)" % (folder, a["v_x"], b["v_x"]))
        kinetic[folder] = rows[-1]["kinetic_energy"]
    # Copies in 3D keep the mesh's boundary ids (each copy its faces of
    # every id) and take their material ids, on hexahedra and tetrahedra
    # (--mesh-info of a 2 x 2 x 2 box, each cube 5 tetrahedra in
    # simplices, and two turned or moved copies).
    for cells, per_cell in (("tensor product", 1), ("simplex", 5)):
        path = "copies_3d.prm"
        open(path, "w").write(
            "set Dimension = 3\nsubsection Geometry\n"
            "  set Cell type = %s\n  set Subdivisions = 2, 2, 2\n"
            "  set Copies = 2.1, 0, 0, 1.5707963267948966, 0, 0, 1; "
            "0, 0, 1.2, 0.5, 1, 1, 0\n  set Copy material ids = 2, 3\n"
            "end\n" % cells)
        info = subprocess.run([EXE, "--mesh-info", path], capture_output=True,
                              text=True).stdout
        faces = dict(re.findall(r"(\d+): (\d+)", re.search(
            r"boundary faces per boundary id:(.*)", info).group(1)))
        materials = dict(re.findall(r"(\d+): (\d+)", re.search(
            r"cells per material id:(.*)", info).group(1)))
        one_face = 4 * (2 if cells == "simplex" else 1)
        one_body = 8 * per_cell
        check(faces == {str(b): str(3 * one_face) for b in range(6)} and
              materials == {"0": str(one_body), "2": str(one_body),
                            "3": str(one_body)},
              "Copies on %s: boundary faces per id %s, cells per material "
              "id %s (three times the box's)" % (cells, faces, materials))
    # The velocities by material ids are the expression's, node by node:
    # the same steps to the last digit written, and on 2 ranks (where the
    # owned and ghost cells give every owned node its id) the same
    # initial kinetic energy.
    def steps(folder):
        return [{k: v for k, v in r.items() if k != "wall_seconds"}
                for r in check_tools.table(folder, "statistics.csv")]
    expression, ids, ids_2 = (steps(f) for f in (
        "collide_copies", "collide_ids", "collide_ids_2"))
    check(expression == ids,
          "Initial state/Velocity by material ids gives the expression's "
          "run in every step (final kinetic energy %.10g and %.10g J)"
          % (kinetic["collide_ids"], kinetic["collide_copies"]))
    check(abs(ids_2[0]["kinetic_energy"] - expression[0]["kinetic_energy"])
          <= 1e-12 * expression[0]["kinetic_energy"],
          "and on 2 ranks the same initial kinetic energy (%.12g and "
          "%.12g J)" % (ids_2[0]["kinetic_energy"],
                        expression[0]["kinetic_energy"]))
    # One body of two material ids sharing the nodes at y = 0.25 (8 x 2
    # squares of 0.25 m, ids 1 below and 2 above): those nodes take id 2's
    # velocity, the largest listed; on 2 ranks too, where each rank owns a
    # row of cells (the mesh file's order) and the owner of the shared
    # nodes may see id 2 only in its ghost cells. The lumped mass of a node is a
    # quarter of each of its squares' (rho h^2 / 4 each, 1000 kg/m^3).
    strip_msh()
    v = {1: (1.0, 0.5), 2: (3.0, -2.0)}
    expected = 0.
    for i in range(9):
        for j in range(3):
            cells = [(a, b) for a in (i - 1, i) for b in (j - 1, j)
                     if 0 <= a < 8 and 0 <= b < 2]
            vx, vy = v[2 if j >= 1 else 1]
            expected += 0.5 * len(cells) * 1000 * 0.25 ** 2 / 4 * (
                vx * vx + vy * vy)
    for ranks in (1, 2):
        folder = "strip_ids_%d" % ranks
        open(folder + ".prm", "w").write(
            "set Dimension = 2\nsubsection Geometry\n"
            "  set Mesh source = file\n  set Mesh file = strip.msh\nend\n"
            "subsection Material\n  set Density = 1000\nend\n"
            "subsection Initial state\n"
            "  set Velocity by material ids = 1: 1, 0.5; 2: 3, -2\nend\n"
            "subsection Time integration\n  set Scheme = backward euler\n"
            "  set End time = 0.001\n  set Time step = 0.001\nend\n"
            "subsection Output\n  set Output folder = %s\n"
            "  set Write fields = false\nend\n" % folder)
        check_tools.run(EXE, folder + ".prm", ranks)
        got = check_tools.table(folder, "statistics.csv")[0]["kinetic_energy"]
        check(abs(got - expected) <= 1e-12 * expected,
              "one body of ids 1 and 2 on %d rank(s): the nodes they share "
              "take id 2's velocity (initial kinetic energy %.12g J, %.12g "
              "J expected)" % (ranks, got, expected))
    # The copy is the second block: the same collision (to the round-off
    # that the stiff barrier amplifies at the first touch: measured 5e-6).
    check(abs(kinetic["collide_copies"] - kinetic["collide_1"]) <
          1e-4 * kinetic["collide_1"],
          "Geometry/Copies (the square turned and moved): the blocks part "
          "with the kinetic energy of the mesh file's (%.10g and %.10g J)"
          % (kinetic["collide_copies"], kinetic["collide_1"]))


def thin():
    blocks("thin.msh", 2, [([0, 0], [1, 0.02], [10, 1], 1),
                           ([0.3, 0.1], [0.7, 0.5], [4, 4], 2)])
    check_tools.run(EXE, prm("thin.prm", "thin"))
    table = check_tools.table("thin", "probes.csv")
    steps = sorted(set(r["step"] for r in table))
    above = True
    for s in steps:
        block, plate = [r for r in table if r["step"] == s]
        above = above and 0.1 + block["u_y"] > 0.02 + plate["u_y"]
    rows = check_tools.table("thin", "statistics.csv")
    block, plate = probes_at("thin")
    check(above and len(steps) > 3,
          "the block's bottom stays above the plate's top at all %d steps"
          % len(steps))
    check(min(r["min_self_distance"] for r in rows) > 0 and block["v_y"] > 0,
          "smallest distance positive at every step, the block rebounds "
          "(v = %.4g m/s)" % block["v_y"])


def driven():
    blocks("driven.msh", 2, [([0, 1.01], [1, 2.01], [4, 4], 1),
                             ([0, 0], [1, 1], [4, 4], 2)])
    _, out, _ = check_tools.run(EXE, prm("driven.prm", "driven"))
    refused = out.count("the step's prescribed motion")
    table = check_tools.table("driven", "probes.csv")
    steps = sorted(set(r["step"] for r in table))
    gaps = []
    for s in steps:
        face, top = [r for r in table if r["step"] == s]
        gaps.append((1.01 + face["u_y"]) - (1 + top["u_y"]))
    rows = check_tools.table("driven", "statistics.csv")
    _, top = probes_at("driven")
    check(refused > 0 and min(gaps) > 0 and abs(rows[-1]["time"] - 0.1) < 1e-12
          and top["v_y"] < -0.5,
          "%d steps refused for their prescribed jump; the driven face stays "
          "above the block (least gap %.3g m), the run ends at t = %g, the "
          "block is pushed (v = %.3g m/s)" % (refused, min(gaps),
                                             rows[-1]["time"], top["v_y"]))


def balls():
    scene = os.path.join(SOURCE, "..", "..", "parameter_files", "scenes")
    kinetic = {}
    for ranks in (1, 2):
        folder = "balls_%d" % ranks
        path = check_tools.make_prm(
            os.path.join(scene, "two_balls_collide.prm"), folder,
            Mesh_file=os.path.join(scene, "two_balls.geo"))
        _, out, _ = check_tools.run(EXE, path, ranks)
        m = re.search(r"linear momentum: x (\S+) y (\S+) z (\S+) \(change "
                      r"since t = 0: (\S+)\)", out)
        check(float(m.group(4)) < 1e-9 * 523.6,
              "%d rank(s): the momentum does not change (%.2e N s)"
              % (ranks, float(m.group(4))))
        rows = check_tools.table(folder, "statistics.csv")
        total = [r["kinetic_energy"] + r["elastic_energy"] + r["contact_energy"]
                 for r in rows]
        growth = max(b - a for a, b in zip(total, total[1:]))
        check(growth <= 1e-9 * total[0] and
              min(r["min_self_distance"] for r in rows) > 0 and
              max(r["self_contact_energy"] for r in rows) > 0,
              "%d rank(s): no step gains energy (largest change %.3g J), "
              "the balls touch, the smallest distance stays positive"
              % (ranks, growth))
        table = check_tools.table(folder, "probes.csv")
        apart = all(-0.15 + a["u_x"] < 0.15 + b["u_x"]
                    for a, b in zip(table[0::4], table[1::4]))
        left, right = table[-2], table[-1]
        check(apart and left["v_x"] < 0 < right["v_x"],
              "%d rank(s): the poles never cross, the balls part (far sides "
              "at %.3g and %.3g m/s)" % (ranks, left["v_x"], right["v_x"]))
        crossing = crossings(folder)[0]
        check(crossing == 0, "%d rank(s): no face of one ball crosses the "
              "other's at any output" % ranks)
        kinetic[ranks] = rows[-1]["kinetic_energy"]
    check(abs(kinetic[1] - kinetic[2]) < 1e-6 * kinetic[1],
          "2 ranks end with the serial kinetic energy (%.10g and %.10g J)"
          % (kinetic[1], kinetic[2]))


def frames(folder):
    """The .pvtu files of a results folder, in the order of their steps."""
    return sorted(f for f in os.listdir(folder) if f.endswith(".pvtu"))


def crossings(folder, obstacles=False):
    """check_tools.surface_crossings over every output of @p folder (with
    @p obstacles, against each output's _obstacles.vtu too): the most
    crossing pairs, the number of outputs and the fewest boundary
    triangles of the body found in one."""
    most, fewest, names = 0, None, frames(folder)
    for name in names:
        crossing, triangles = check_tools.surface_crossings(
            os.path.join(folder, name),
            os.path.join(folder, name.replace(".pvtu", "_obstacles.vtu"))
            if obstacles else None)
        most = max(most, crossing)
        fewest = triangles if fewest is None else min(fewest, triangles)
    return most, len(names), fewest


def pile():
    scene = os.path.join(SOURCE, "..", "..", "parameter_files", "scenes")
    folder = "pile_2"
    path = check_tools.make_prm(
        os.path.join(scene, "pile_of_characters.prm"), folder,
        Mesh_file=os.path.join(scene, "pile_character.geo") +
        "\n  set Mesh size factor = 2",
        Surface_file=os.path.join(scene, "open_box.stl"), End_time="0.8")
    _, out, _ = check_tools.run(EXE, path, 2)
    rows = check_tools.table(folder, "statistics.csv")
    check(min(r["min_self_distance"] for r in rows) > 0 and
          "inverted cells = 0" in out,
          "the smallest distance positive at every step (least %.3g m), no "
          "inverted cell at the end" % min(r["min_self_distance"]
                                           for r in rows))
    worst, checked, _ = crossings(folder, obstacles=True)
    check(worst == 0 and checked >= 17,
          "no face of a character crosses another's or the box's at any of "
          "the %d outputs (most crossing pairs %d)" % (checked, worst))
    last = rows[-1]
    touched = [b for b in range(1, 5)
               if abs(last["self_contact_force_%d_z" % b]) > 1.]
    check(len(touched) == 4 and last["surface_obstacle_force_1_z"] > 0,
          "at t = 0.8 s all four characters touch (bodies %s), the box "
          "carries %.5g N" % (touched, last["surface_obstacle_force_1_z"]))
    m = re.search(r"work of loads and boundaries (\S+), .* balance error "
                  r"(\S+)", out)
    work, error = float(m.group(1)), float(m.group(2))
    check(error <= 1e-6 * work,
          "no energy gained: the balance's remainder %.5g J of %.5g J of "
          "work is backward Euler's dissipation" % (error, work))


def coil():
    scene = os.path.join(SOURCE, "..", "..", "parameter_files", "scenes")

    def coarse(folder, **entries):
        return check_tools.make_prm(
            os.path.join(scene, "twisted_bar_coil.prm"), folder,
            Subdivisions="50, 2, 2", Time_step="0.02", End_time=COIL_END,
            Output_interval="5", **entries)

    for cells, ranks in (("tensor product", 2), ("simplex", 1),
                         ("simplex", 2)):
        folder = "coil_%s_%d" % (cells[0], ranks)
        path = coarse(folder, Cell_type=cells)
        open(path, "a").write("subsection Output\n  set Probe points = 0, 0, "
                              "0\nend\n")
        _, out, _ = check_tools.run(EXE, path, ranks)
        rows = check_tools.table(folder, "statistics.csv")
        touching = [r["time"] for r in rows if r["active_self_pairs"] > 0]
        check(touching and min(r["min_self_distance"] for r in rows) > 0 and
              max(r["inverted_cells"] for r in rows) == 0,
              "%s, %d rank(s): the loop closes on the bar at t = %s s, the "
              "smallest distance positive at every step (least %.3g m), no "
              "cell inverted" % (cells, ranks,
                                 touching[0] if touching else "-",
                                 min(r["min_self_distance"] for r in rows)))
        middle = check_tools.table(folder, "probes.csv")[-1]
        aside = math.hypot(middle["u_y"], middle["u_z"])
        check(aside > 0.05,
              "%s, %d rank(s): the bar's middle %.3g m off the axis at the "
              "end (coiled)" % (cells, ranks, aside))
        worst, checked, fewest = crossings(folder)
        # The bar's 50 x 2 x 2 cells have 2 (50 * 4 + 4) quadrilaterals on
        # their boundary, two triangles each, on both meshes.
        check(worst == 0 and checked >= 10 and fewest == 816,
              "%s, %d rank(s): no face of the bar crosses another at any of "
              "the %d outputs (most crossing pairs %d, of %s boundary "
              "triangles)" % (cells, ranks, checked, worst, fewest))
        m = re.search(r"work of loads and boundaries (\S+), .* balance error "
                      r"(\S+)", out)
        if not m:
            check(False, "%s, %d rank(s): the energy balance is reported"
                  % (cells, ranks))
            continue
        work, error = float(m.group(1)), float(m.group(2))
        check(work > 0 and error <= 1e-6 * work,
              "%s, %d rank(s): no energy gained: the balance's remainder "
              "%.5g J of %.5g J of the clamps' work" % (cells, ranks, error,
                                                        work))
    # 2 ranks go the serial way on tetrahedra until the loop snaps shut
    # (from t = 3.94 s the two take different branches of an unstable
    # state, from round-off: CG's answers differ with the partition): the
    # same energy at every step to 1e-8 and the same Newton iterations
    # within 5 %. A ghost DoF constrained on one rank only (the fully
    # distributed mesh's ghost layer once was) drops a pair's columns
    # there, and 2 ranks needed twice the iterations.
    one, two = (check_tools.table("coil_s_%d" % n, "statistics.csv")
                for n in (1, 2))
    one, two = ([r for r in rows if r["time"] <= 3.9] for rows in (one, two))
    scale = max(abs(r["elastic_energy"]) for r in one)
    gap = max(abs(a["elastic_energy"] - b["elastic_energy"])
              for a, b in zip(two, one)) / scale
    newton = [sum(r["newton_iterations"] for r in rows) for rows in (one, two)]
    check(len(one) == len(two) and len(one) > 150 and
          all(a["time"] == b["time"] for a, b in zip(one, two)) and
          gap <= 1e-8 and
          abs(newton[1] - newton[0]) <= 0.05 * newton[0],
          "simplex: 2 ranks give the serial states to t = 3.9 s (%d steps, "
          "largest energy difference %.2g of the largest energy; Newton "
          "iterations %d "
          "serially, %d on 2 ranks)" % (len(two), gap, newton[0], newton[1]))
    # The same bar without self-contact passes through itself: the check
    # of the crossings finds them on hexahedra.
    path = coarse("coil_free", Self_contact="false")
    check_tools.run(EXE, path)
    worst = crossings("coil_free")[0]
    check(worst > 10, "without Self contact the coarse hexahedral bar "
          "crosses itself (%d crossing pairs at most)" % worst)


def slide():
    mu, g, v0, dt = 0.3, 9.81, 1.0, 0.01
    stop = v0 * v0 / (2 * mu * g)
    blocks("slide.msh", 2, [([0, 0], [2, 0.2], [10, 1], 1),
                            ([0.2, 0.20105], [0.6, 0.40105], [4, 2], 2)])
    for simplex, name in ((False, "slide_3d.msh"), (True, "slide_tet.msh")):
        blocks(name, 3, [([0, 0, 0], [2, 1, 0.2], [5, 2, 1], 1),
                         ([0.2, 0.3, 0.20105], [0.6, 0.7, 0.40105], [2, 2, 2],
                          2)], simplex=simplex)
    three = dict(Dimension=3, Gravity="0, 0, -9.81",
                 Velocity="if(z > 0.2005, 1, 0); 0; 0", Components="x, y, z",
                 Probe_points="0.4, 0.5, 0.30105")
    finals = {}
    weights = {2: 0.4 * 0.2 * 1000 * g, 3: 0.4 * 0.4 * 0.2 * 1000 * g}
    for case, ranks, entries in (
            ("slide_2d", 1, dict(Write_fields="true\n"
                                 "  set Output interval = 50")),
            ("slide_2d_2", 2, {}),
            ("slide_hex", 1, dict(three, Mesh_file="slide_3d.msh")),
            ("slide_tet_2", 2, dict(three, Mesh_file="slide_tet.msh"))):
        check_tools.run(EXE, prm("slide.prm", case, **entries), ranks)
        rows = {round(r["time"], 6): r for r in check_tools.table(
            case, "probes.csv")}
        slope = (rows[0.05]["v_x"] - rows[0.25]["v_x"]) / 0.2
        final = rows[0.5]
        check(abs(slope - mu * g) < 1e-2 * mu * g,
              "%s: sliding, the block decelerates at %.5g m/s^2 (mu g = "
              "%.5g)" % (case, slope, mu * g))
        check(abs(final["v_x"]) < 1e-3 and
              stop <= final["u_x"] <= stop + v0 * dt,
              "%s: it stops (v = %.2g m/s) after %.5g m (v0^2 / (2 mu g) = "
              "%.5g, plus at most the first step's free slide)"
              % (case, final["v_x"], final["u_x"], stop))
        finals[case] = final["u_x"]
        # The surfaces' force on each body (statistics.csv): equal and
        # opposite; on the upper block (body 2) its weight, and while it
        # slides mu times that against the motion.
        dim = 3 if "Dimension" in entries else 2
        stats = {round(r["time"], 6): r for r in check_tools.table(
            case, "statistics.csv")}
        up = "xyz"[dim - 1]
        opposite = max(abs(r["self_contact_force_1_" + c] +
                           r["self_contact_force_2_" + c])
                       for r in stats.values() for c in "xyz"[:dim])
        W = weights[dim]
        check(opposite < 1e-9 * W and
              abs(stats[0.5]["self_contact_force_2_" + up] - W) < 1e-3 * W and
              abs(stats[0.1]["self_contact_force_2_x"] + mu * W) <
              1e-2 * mu * W,
              "%s: the bodies' contact forces are opposite (to %.1e N), the "
              "upper one's is its weight %.6g N (%.6g) and while sliding "
              "-mu W = %.5g N (%.5g)"
              % (case, opposite, W, stats[0.5]["self_contact_force_2_" + up],
                 -mu * W, stats[0.1]["self_contact_force_2_x"]))
    # Self-contact's boundary fields at the end of the 2D run: where the
    # barrier acts (the upper block's bottom, the lower one's top under
    # it) the distance is below d_hat and the pressure about the weight per
    # length; elsewhere no pressure and no pair nearer than 10 d_hat.
    points, fields = check_tools.read_vtu(
        os.path.join("slide_2d", "solution_0050.pvtu"))
    touching = [k for k, p in enumerate(points)
                if fields["self_contact_active"][k][0] > 0]
    far = [k for k, p in enumerate(points) if p[1] > 0.3 or p[1] < 0.1]
    pressures = [fields["self_contact_pressure"][k][0] for k in touching]
    check(len(touching) > 4 and
          all(fields["self_contact_distance"][k][0] < D_HAT
              for k in touching) and
          all(fields["self_contact_pressure"][k][0] == 0 and
              fields["self_contact_distance"][k][0] > 9.99 * D_HAT
              for k in far) and
          0.5 < max(pressures) / (weights[2] / 0.4) < 1.5,
          "the VTU fields: %d nodes in contact, nearer than d_hat, largest "
          "pressure %.5g Pa (weight per length %.5g Pa); none at the %d "
          "nodes away from the interface"
          % (len(touching), max(pressures), weights[2] / 0.4, len(far)))
    check(abs(finals["slide_2d"] - finals["slide_2d_2"]) < 1e-8,
          "2 ranks stop where 1 does (%.10g and %.10g m)"
          % (finals["slide_2d"], finals["slide_2d_2"]))
    # The coefficient of one body's surface does not act between two; one
    # by material ids does, before the others, and only for its pair.
    for folder, entries, braked in (
            ("slide_self", "0\n  set Self friction coefficient = 0.3",
             False),
            ("slide_materials", "0.1\n  set Friction by material ids = "
             "2, 1: 0.3; 1, 1: 0.9", True),
            ("slide_materials_other", "0\n  set Friction by material ids "
             "= 1, 1: 0.3; 2, 2: 0.3", False)):
        check_tools.run(EXE, prm("slide.prm", folder, **{
            "Body-body_friction_coefficient": entries}))
        rows = {round(r["time"], 6): r for r in check_tools.table(
            folder, "probes.csv")}
        if braked:
            slope = (rows[0.05]["v_x"] - rows[0.25]["v_x"]) / 0.2
            check(abs(slope - mu * g) < 1e-2 * mu * g,
                  "Friction by material ids 2, 1: 0.3 (Body-body 0.1): it "
                  "decelerates at %.5g m/s^2 (mu g = %.5g)" % (slope, mu * g))
        else:
            check(rows[0.5]["v_x"] > 0.999 * v0,
                  "%s: not the pair of these bodies' ids, the block slides "
                  "on at %.6g m/s" % (entries.split("\n")[1].strip(),
                                      rows[0.5]["v_x"]))


def restart():
    blocks("blocks_2d.msh", 2, [([0, 0], [1, 1], [4, 4], 1),
                                ([0, 1.01], [1, 2.01], [4, 4], 2)])
    check_tools.run(EXE, prm("pressed.prm", "whole"))
    path = prm("pressed.prm", "half", End_time="0.6")
    text = open(path).read().replace(
        "subsection Output\n",
        "subsection Output\n  set Checkpoint interval = 1\n", 1)
    open(path, "w").write(text)
    check_tools.run(EXE, path)
    open(path, "w").write(text.replace("set End time  = 0.6",
                                       "set End time  = 1"))
    result = subprocess.run([EXE, "--restart", "half", path],
                            capture_output=True, text=True)
    check(result.returncode == 0, "--restart half exits 0%s"
          % ("" if result.returncode == 0 else ": " + result.stderr[-400:]))
    a = check_tools.table("whole", "statistics.csv")[-1]
    b = check_tools.table("half", "statistics.csv")[-1]
    difference = max(abs(a[k] - b[k]) / abs(a[k])
                     for k in ("elastic_energy", "self_contact_energy",
                               "min_self_distance"))
    # (The restart builds its solver afresh, and its first step's guess
    # has no earlier increment to go on: its solves differ within the
    # solver's tolerance, as contact/check_adaptive's.)
    check(a["time"] == b["time"] and difference < 1e-9,
          "the restart continues the uninterrupted run (largest relative "
          "difference %.1e)" % difference)


def refusals():
    blocks("touching.msh", 2, [([0, 0], [1, 1], [2, 2], 1),
                               ([0, 1.0005], [1, 2.0005], [2, 2], 2)])
    path = prm("pressed.prm", "touching", Mesh_file="touching.msh")
    status, _, err = check_tools.run(EXE, path, allowed=(1,))
    check(status == 1 and err.count("\n") == 1 and
          "Contact/Activation distance: the body's surface comes within "
          "0.0005 m of itself at rest" in err,
          "bodies 0.5 mm apart with d_hat = 1 mm: exit %d, %s"
          % (status, err.strip()))
    blocks("collide.msh", 2, [([0, 0], [1, 1], [4, 4], 1),
                              ([1.1, 0], [2.1, 1], [4, 4], 2)])
    # An initial displacement that moves the right block 0.2 m into the
    # left one.
    path = prm("collide.prm", "crossed")
    text = open(path).read().replace(
        "subsection Initial state\n",
        "subsection Initial state\n  set Type = displacement\n"
        "  set Displacement = if(x > 1.05, -0.2, 0); 0\n", 1)
    open(path, "w").write(text)
    status, _, err = check_tools.run(EXE, path, allowed=(1,))
    check(status == 1 and err.count("\n") == 1 and
          "Initial state: the initial displacement" in err and
          not os.path.exists("crossed"),
          "an initial state through itself: exit %d, %s"
          % (status, err.strip()))
    path = prm("collide.prm", "self_friction", Self_contact="false\n"
               "  set Self friction coefficient = 0.2")
    status, _, err = check_tools.run(EXE, path, allowed=(1,))
    check(status == 1 and err.count("\n") == 1 and
          "Contact/Self friction coefficient: friction between surfaces "
          "needs their contact" in err,
          "a friction coefficient without self-contact: exit %d, %s"
          % (status, err.strip()))
    path = prm("collide.prm", "material_friction", Self_contact="false\n"
               "  set Friction by material ids = 1, 2: 0.2")
    status, _, err = check_tools.run(EXE, path, allowed=(1,))
    check(status == 1 and err.count("\n") == 1 and
          "Contact/Friction by material ids: friction between surfaces "
          "needs their contact" in err,
          "friction by material ids without self-contact: exit %d, %s"
          % (status, err.strip()))
    for text, message in (("1: 0.2", "is not 'a, b: mu'"),
                          ("1, 2: 0.2; 2, 1: 0.3", "the pair 1, 2 is given "
                           "twice"),
                          ("1, 300: 0.2", "not a material id"),
                          ("1, 2: -1", "needs a finite coefficient"),
                          ("1, 7: 0.2", "the mesh has no cell with material "
                           "id 7 (it has 1, 2)")):
        path = prm("collide.prm", "material_friction", Self_contact="true\n"
                   "  set Friction by material ids = " + text)
        status, _, err = check_tools.run(EXE, path, allowed=(1,))
        check(status == 1 and err.count("\n") == 1 and message in err,
              "Friction by material ids = %s: exit %d, %s"
              % (text, status, err.strip()))
    for text, message in (("2 -5, 0", "'2 -5, 0' is not 'id: vx, vy'"),
                          ("2: -5", "'2: -5' is not 'id: vx, vy'"),
                          ("300: 1, 0", "has 300, not a material id"),
                          ("2: 1, 0; 2: 3, 0", "material id 2 is given "
                           "twice"),
                          ("1: 1, 0; 7: 1, 0", "the mesh has no cell with "
                           "material id 7 (it has 1, 2)")):
        path = prm("collide.prm", "bad_velocity_ids", Velocity="0; 0\n"
                   "  set Velocity by material ids = " + text)
        # The mesh's ids are gathered from the ranks: the last on 2 (where
        # mpirun adds its own lines about the exit status).
        status, _, err = check_tools.run(
            EXE, path, 2 if text.startswith("1:") else 1, allowed=(1,))
        lines = [l for l in err.splitlines() if "error:" in l]
        check(status == 1 and len(lines) == 1 and
              "Initial state/Velocity by material ids: " in lines[0] and
              message in lines[0] and
              (len(err.strip().splitlines()) == 1 or text.startswith("1:")),
              "Velocity by material ids = %s: exit %d, %s"
              % (text, status, lines))
    path = prm("collide.prm", "static_velocity_ids", Scheme="static",
               Velocity="\n  set Velocity by material ids = 1: 1, 0")
    status, _, err = check_tools.run(EXE, path, allowed=(1,))
    check(status == 1 and err.count("\n") == 1 and
          "Initial state/Velocity by material ids: needs a dynamic" in err,
          "Velocity by material ids with Scheme = static: exit %d, %s"
          % (status, err.strip()))
    for entries, message in (
            (dict(Copies="2.1, 0, 1.57, 1"), "Geometry/Copies: '2.1, 0, "
             "1.57, 1' has 4 numbers"),
            ({"Copy_material_ids": "2, 3"}, "Geometry/Copy material ids: 2 "
             "ids for 1 Copies")):
        path = check_tools.make_prm(copies_prm(), "bad_copies", **entries)
        status, _, err = check_tools.run(EXE, path, allowed=(1,))
        check(status == 1 and err.count("\n") == 1 and message in err,
              "bad copies: exit %d, %s" % (status, err.strip()))
    path = prm("slide.prm", "slide_alpha", Scheme="generalized alpha")
    status, _, err = check_tools.run(EXE, path, allowed=(1,))
    check(status == 1 and err.count("\n") == 1 and
          "Time integration/Scheme: generalized alpha does not take contact "
          "friction yet" in err and not os.path.exists("slide_alpha"),
          "friction with generalized alpha: exit %d, %s"
          % (status, err.strip()))
    path = prm("collide.prm", "ida", Scheme="ida")
    status, _, err = check_tools.run(EXE, path, allowed=(1,))
    check(status == 1 and err.count("\n") == 1 and
          "Contact/Self contact: contact needs a Scheme" in err,
          "self-contact with IDA: exit %d, %s" % (status, err.strip()))


def surface_report(out):
    """The surface obstacle's force (the final report), the smallest
    distance of the surface pairs."""
    force = {c: float(v) for c, v in re.findall(
        r"([xyz]) (\S+)", re.search(r"contact force of Surface obstacle 1 "
                                    r"on the bodies:(.*)", out).group(1))}
    distance = float(re.search(r"smallest distance (\S+) m", out).group(1))
    return force, distance


def rest_prm(folder, dim=3, **entries):
    """surface_rest.prm (in 2D: a square of 4 x 4 cells on a floor of
    lines, rollers on its side x = 0) with @p entries."""
    text = open(os.path.join(SOURCE, "surface_rest.prm")).read()
    if dim == 2:
        for a, b in (("Dimension = 3", "Dimension = 2"),
                     ("0, 0, 0.0005", "0, 0.0005"),
                     ("1, 1, 1.0005", "1, 1.0005"),
                     ("Subdivisions = 3, 3, 3", "Subdivisions = 4, 4"),
                     ("0, 0, -9.81", "0, -9.81"),
                     ("  subsection Dirichlet 2\n    set Boundary ids = 2\n"
                      "    set Components   = y\n  end\n", ""),
                     ("plate.stl", "floor.msh")):
            assert a in text
            text = text.replace(a, b)
    if "Centre" in entries:
        text = text.replace("    set Surface file = plate.stl\n",
                            "    set Surface file = plate.stl\n"
                            "    set Centre = 0; 0; 0\n")
    source = folder + "_source.prm"
    open(source, "w").write(text)
    return check_tools.make_prm(source, folder, **entries)


def surface_rest():
    triangles = surface_files.plate_triangles(-1, 2, 0., 1)
    surface_files.write_stl("plate.stl", triangles)
    surface_files.write_stl("plate_binary.stl", triangles, binary=True)
    surface_files.write_stl("plate128.stl",
                            surface_files.plate_triangles(-1, 2, 0., 8))
    surface_files.write_lines("floor.msh", [(-1, 0), (0.3, 0), (2, 0)])
    surface_files.write_quad_plate("plate_quads.msh", -1, 2, 0., 3)
    finals = {}
    for case, ranks, entries in (
            ("rest_hex", 1, {}),
            ("rest_binary", 1, dict(Surface_file="plate_binary.stl")),
            ("rest_fine", 1, dict(Surface_file="plate128.stl")),
            ("rest_quads", 1, dict(Surface_file="plate_quads.msh")),
            ("rest_tet", 1, dict(Cell_type="simplex")),
            ("rest_tet_2", 2, dict(Cell_type="simplex")),
            ("rest_2d", 1, {})):
        dim = 2 if case == "rest_2d" else 3
        _, out, _ = check_tools.run(EXE, rest_prm(case, dim, **entries),
                                    ranks)
        weight = 1000 * 9.81 * 1.
        force, distance = surface_report(out)
        up = "xyz"[dim - 1]
        check(abs(force[up] - weight) < 1e-8 * weight,
              "%s: the plate carries the weight: %.10g N (rho g V = %.10g)"
              % (case, force[up], weight))
        r = reactions(out)
        sideways = max(abs(force[c] + sum(r[k].get(c, 0.) for k in r))
                       for c in "xyz"[:dim - 1])
        check(sideways < 1e-6 * weight,
              "%s: the rollers hold what the plate pushes sideways "
              "(%s N; unbalanced %.2e N)"
              % (case, ", ".join("%.4g" % force[c] for c in "xyz"[:dim - 1]),
                 sideways))
        check(0. < distance < D_HAT, "%s: smallest distance %.6g m in (0, "
              "d_hat)" % (case, distance))
        finals[case] = (force[up], distance)
    a, b = finals["rest_tet"], finals["rest_tet_2"]
    check(abs(a[1] - b[1]) < 1e-8 * a[1] and abs(a[0] - b[0]) < 1e-8 * a[0],
          "tetrahedra on 2 ranks: the serial force and distance (%.10g, "
          "%.10g m)" % b)
    check(finals["rest_binary"] == finals["rest_hex"],
          "binary STL gives the ASCII file's answer")


def top_probes(dim):
    if dim == 2:
        return "; ".join("%g, 1" % (i / 8) for i in range(9))
    return "; ".join("%g, %g, 1" % (i / 3, j / 3) for i in range(4)
                     for j in range(4))


def surface_press():
    import math
    surface_files.write_lines("top.msh", [(2, 0), (0.5, 0), (-1, 0)])
    forces = {}
    for case, tilt, extra in (("press", 0., {}),
                              ("press_tilt", 0.05,
                               dict(Rotation_angle="0.05*t"))):
        _, out, _ = check_tools.run(EXE, prm(
            "surface_press.prm", case,
            Timer_summary="false\n  set Probe points = " + top_probes(2),
            **extra))
        steps = [r["dt"] for r in check_tools.table(case, "statistics.csv")
                 [1:]]
        check(len(steps) == 10 and all(abs(dt - 0.1) < 1e-12 for dt in steps),
              "%s: 10 steps of 0.1, none halved" % case)
        worst = 1.
        for row in check_tools.table(case, "probes.csv"):
            t = row["time"]
            x = (row["probe"] - 1) / 8 + row["u_x"]
            y = 1 + row["u_y"]
            a = tilt * t
            # The line through (0, c) along (cos a, sin a); the body below.
            worst = min(worst, math.sin(a) * x - math.cos(a) *
                        (y - (1.0005 - 0.05 * t)))
        check(worst > 0, "%s: every top node stays below the plate at every "
              "step (least distance %.4g m)" % (case, worst))
        force, _ = surface_report(out)
        r = reactions(out)[1]
        check(abs(force["y"] + r["y"]) < 1e-8 * abs(force["y"]) and
              abs(force["x"] + r["x"]) < 1e-8 * abs(force["y"]),
              "%s: the plate's force (%.10g, %.10g) N balances the support's"
              % (case, force["x"], force["y"]))
        angle = math.atan2(force["x"], -force["y"])
        check(abs(angle - tilt) < 1e-3,
              "%s: the force is normal to the plate (%.6f rad from the "
              "vertical, tilt %.2f)" % (case, angle, tilt))
        forces[case] = force["y"]
    # The analytic half-space moved alike: the body below the plane y = c.
    path = prm("surface_press.prm", "press_analytic",
               Number_of_surface_obstacles="0\n  set Number of obstacles = 1")
    text = open(path).read().replace(
        "subsection Surface obstacle 1", "subsection Obstacle 1\n"
        "    set Axis = 0, -1").replace("    set Surface file   = top.msh\n",
                                       "").replace(
        "    set Rotation angle = 0\n", "")
    open(path, "w").write(text)
    _, out, _ = check_tools.run(EXE, path)
    analytic = float(re.search(r"contact force of Obstacle 1 on the body: "
                               r"x \S+ y (\S+)", out).group(1))
    check(abs(forces["press"] - analytic) < 5e-3 * abs(analytic),
          "the plate's force %.8g N against the analytic half-space's "
          "%.8g N" % (forces["press"], analytic))
    # Stopped at t = 0.6 (a checkpoint every step) and continued with
    # --restart: the uninterrupted run's energies and distance.
    path = prm("surface_press.prm", "press_half", End_time="0.6",
               Timer_summary="false\n  set Checkpoint interval = 1")
    check_tools.run(EXE, path)
    text = open(path).read()
    open(path, "w").write(text.replace("set End time  = 0.6",
                                       "set End time  = 1"))
    result = subprocess.run([EXE, "--restart", "press_half", path],
                            capture_output=True, text=True)
    a = check_tools.table("press", "statistics.csv")[-1]
    b = check_tools.table("press_half", "statistics.csv")[-1]
    difference = max(abs(a[k] - b[k]) / abs(a[k])
                     for k in ("elastic_energy", "self_contact_energy",
                               "min_self_distance",
                               "surface_obstacle_force_1_y"))
    check(result.returncode == 0 and a["time"] == b["time"] and
          difference < 1e-9,
          "the restart at t = 0.6 continues the uninterrupted run (largest "
          "relative difference %.1e)" % difference)
    _, out, _ = check_tools.run(EXE, prm("surface_press.prm", "press_be",
                                         Scheme="backward euler",
                                         Centre="0; 1.0015 - 0.1*t"))
    m = re.search(r"work of loads and boundaries (\S+), dissipated by "
                  r"damping (\S+), balance error (\S+)", out)
    work, error = float(m.group(1)), float(m.group(3))
    steps = [r["dt"] for r in check_tools.table("press_be",
                                                "statistics.csv")[1:]]
    check(work > 1000. and abs(error) < 1e-2 * work and len(steps) == 10,
          "backward Euler: the plate's work %.2f J, balance error %.3f J, "
          "%d steps" % (work, error, len(steps)))


def surface_blade():
    surface_files.write_stl("blade.stl", surface_files.box_triangles(
        (0.48, -0.5, 0.), (0.52, 1.5, 0.2)))
    finals = {}
    for case, ranks, entries in (("blade_hex", 1, {}),
                                 ("blade_tet", 1, dict(Cell_type="simplex")),
                                 ("blade_tet_2", 2,
                                  dict(Cell_type="simplex"))):
        _, out, _ = check_tools.run(EXE, prm("surface_blade.prm", case,
                                             **entries), ranks)
        steps = [r["dt"] for r in check_tools.table(case, "statistics.csv")
                 [1:]]
        check(len(steps) == 5 and all(abs(dt - 0.2) < 1e-12 for dt in steps),
              "%s: 5 steps of 0.2, none halved" % case)
        least, follow = 1., 0.
        for row in check_tools.table(case, "probes.csv"):
            if row["probe"] != 1 or row["step"] == 0:
                continue
            blade = 1.0005 - 0.05 * row["time"]
            top = 1 + row["u_z"]
            least = min(least, blade - top)
            follow = max(follow, blade - top)
        check(least > 0 and follow < 2 * D_HAT,
              "%s: the blade's edge stays above the dented top under it "
              "(%.4g to %.4g m, below 2 d_hat: the dent follows it)"
              % (case, least, follow))
        force, distance = surface_report(out)
        r = reactions(out)[1]
        check(abs(force["z"] + r["z"]) < 1e-8 * abs(force["z"]) and
              abs(force["z"]) > 1e4,
              "%s: the blade's force %.10g N balances the support's"
              % (case, force["z"]))
        finals[case] = (force["z"], distance)
    a, b = finals["blade_tet"], finals["blade_tet_2"]
    check(abs(a[0] - b[0]) < 1e-8 * abs(a[0]) and
          abs(a[1] - b[1]) < 1e-8 * a[1],
          "tetrahedra on 2 ranks: the serial force and distance")


def surface_friction():
    mu, g, v0, dt = 0.3, 9.81, 1.0, 0.01
    surface_files.write_lines("floor.msh", [(-1, 0), (0.7, 0), (3, 0)])
    text = ("set Dimension = 2\nsubsection Geometry\n  set Generator = box\n"
            "  set Lower corner = 0.2, 0.00105\n"
            "  set Upper corner = 0.6, 0.20105\n  set Subdivisions = 4, 2\n"
            "end\nsubsection Material\n  set Model = neo_hookean\n"
            "  set Extension = c2\n  set Young's modulus = 1e7\n"
            "  set Poisson's ratio = 0.3\n  set Density = 1000\nend\n"
            "subsection Loading\n  set Gravity = 0, -9.81\nend\n"
            "subsection Initial state\n  set Velocity = %s; 0\nend\n"
            "subsection Contact\n  set Activation distance = 1e-3\n"
            "  set Number of surface obstacles = 1\n"
            "  subsection Surface obstacle 1\n"
            "    set Surface file = floor.msh\n"
            "    set Friction coefficient = 0.3\n    set Centre = %s\n  end\n"
            "end\nsubsection Time integration\n"
            "  set Scheme = backward euler\n  set End time = 0.5\n"
            "  set Time step = 0.01\nend\nsubsection Output\n"
            "  set Write fields = true\n  set Output interval = 25\n"
            "  set Timer summary = false\n"
            "  set Probe points = 0.4, 0.10105\nend\n")
    errors = {}
    for case, velocity, centre in (("floor_slide", "1", "0; 0"),
                                   ("conveyor", "0", "t; 0")):
        source = case + "_source.prm"
        open(source, "w").write(text % (velocity, centre))
        _, out, _ = check_tools.run(EXE, check_tools.make_prm(source, case))
        rows = {round(r["time"], 6): r for r in check_tools.table(
            case, "probes.csv")}
        # The fields at t = 0 (before any lag) and at the end: the
        # friction traction under the block is mu times the pressure.
        _, fields = check_tools.read_vtu(os.path.join(
            case, "solution_0000.pvtu"))
        check("friction_traction" in fields,
              "%s: the fields written from t = 0 on" % case)
        slope = abs(rows[0.05]["v_x"] - rows[0.25]["v_x"]) / 0.2
        check(abs(slope - mu * g) < 1e-2 * mu * g,
              "%s: friction accelerates the block at %.5g m/s^2 (mu g = "
              "%.5g)" % (case, slope, mu * g))
        m = re.search(r"balance error (\S+)", out)
        errors[case] = float(m.group(1))
        if case == "floor_slide":
            stop = v0 * v0 / (2 * mu * g)
            check(abs(rows[0.5]["v_x"]) < 1e-3 and
                  stop <= rows[0.5]["u_x"] <= stop + v0 * dt,
                  "on the fixed floor it stops after %.5g m (v0^2 / (2 mu g)"
                  " = %.5g)" % (rows[0.5]["u_x"], stop))
        else:
            check(abs(rows[0.5]["v_x"] - 1.) < 1e-6,
                  "on the conveyor it reaches the belt's speed (%.8f m/s)"
                  % rows[0.5]["v_x"])
    check(abs(errors["conveyor"] - errors["floor_slide"]) < 0.05 and
          abs(errors["conveyor"]) < 1.5,
          "the energy balance on the conveyor (its work through friction "
          "counted) closes as on the fixed floor: %.4f and %.4f J"
          % (errors["conveyor"], errors["floor_slide"]))


def surface_refusals():
    surface_files.write_stl("plate.stl",
                            surface_files.plate_triangles(-1, 2, 0., 1))
    open("broken.stl", "w").write("solid x\n facet normal 0 0 1\n  outer "
                                  "loop\n   vertex 0 0 zero\n")
    degenerate = surface_files.plate_triangles(-1, 2, 0., 1)
    degenerate.append(((0, 0, 0), (1, 1, 0), (2, 2, 0)))
    surface_files.write_stl("degenerate.stl", degenerate)
    surface_files.write_lines("floor.msh", [(-1, 0), (0.3, 0), (2, 0)])
    open("plate.obj", "w").write("v 0 0 0\n")
    surface_files.write_stl("huge.stl", [((-1e300, -1e300, 0.),
                                          (1e300, -1e300, 0.),
                                          (0., 1e300, 0.))])
    surface_files.write_stl("inner.stl", surface_files.box_triangles(
        (0.4, 0.4, 0.4), (0.6, 0.6, 0.6)))
    open("points.msh", "w").write(
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n"
        "$EndNodes\n$Elements\n1\n1 15 2 1 1 1\n$EndElements\n")
    surface = "Contact/Surface obstacle 1/"
    for case, entries, message in (
            ("no_file", dict(Surface_file=""), surface + "Surface file: "
             "empty"),
            ("missing", dict(Surface_file="nowhere.stl"), surface +
             "Surface file"),
            ("extension", dict(Surface_file="plate.obj"), surface +
             "Surface file: unknown format '.obj'"),
            ("broken", dict(Surface_file="broken.stl"), surface +
             "Surface file: 'broken.stl': vertex 1 has the coordinate "
             "'zero', not a number"),
            ("degenerate", dict(Surface_file="degenerate.stl"), surface +
             "Surface file: 'degenerate.stl': triangle 3 (at 0 0 0) has no "
             "area"),
            ("stl_2d", dict(dim=2, Surface_file="plate.stl"), surface +
             "Surface file: 'plate.stl' is an STL file"),
            ("no_lines", dict(dim=2, Surface_file="points.msh"), surface +
             "Surface file"),
            ("through", dict(Lower_corner="0, 0, -0.5",
                             Upper_corner="1, 1, 0.5"), surface +
             "Centre: at t = 0 the surface passes through the body's "
             "surface"),
            # (Its faces on the plate's: CCD's coplanar test finds the
            # edges on them, a crossing too.)
            ("touching", dict(Lower_corner="0, 0, 0",
                              Upper_corner="1, 1, 1"), surface +
             "Centre: at t = 0 the surface passes through the body's"),
            ("huge", dict(Surface_file="huge.stl"), surface +
             "Surface file: its vertices at t = 0 (up to"),
            ("inside", dict(Surface_file="inner.stl"), surface +
             "Centre: its vertex (0.4 0.4 0.4) lies inside the body at t = "
             "0"),
            ("centre", dict(Centre="0; 0; sin(", Surface_file="plate.stl"),
             surface + "Centre: "),
            ("ida", dict(Scheme="ida"), "Contact/Number of surface "
             "obstacles: contact needs a Scheme")):
        dim = entries.pop("dim", 3)
        path = rest_prm(case, dim, **entries)
        status, _, err = check_tools.run(EXE, path, allowed=(1,))
        check(status == 1 and err.count("\n") == 1 and message in err and
              not os.path.exists(case),
              "%s: exit %d, %s" % (case, status, err.strip()))


{"pressed": pressed, "collide": collide, "thin": thin, "driven": driven,
 "balls": balls, "slide": slide,
 "restart": restart,
 "refusals": refusals, "surface_rest": surface_rest, "pile": pile,
 "coil": coil,
 "surface_press": surface_press, "surface_blade": surface_blade,
 "surface_friction": surface_friction,
 "surface_refusals": surface_refusals}[sys.argv[3]]()
if failures:
    sys.exit(1)
