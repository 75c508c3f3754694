#!/usr/bin/python3
"""Outcome checks of the paper's experiments: each runs a parameter file of
parameter_files/experiments/ (coarsened where that keeps the outcome) and
checks what the paper claims, from probes.csv and statistics.csv.

Usage: check.py EXECUTABLE EXPERIMENTS_DIR CHECK

  fig1   the mattress stretched to 3x its length (10 x 5 squares, 10 load
         steps): corotated ends with inverted cells and its centre probe at
         J < 0, on the uniaxial contour of corotated, sigma_2 = 1 -
         nu/(1-nu) (sigma_1 - 1) (within 0.1); fixed corotated and c2
         Neo-Hookean never invert (no cell at a quadrature point or vertex
         in any step, J > 0 at every probe) and thin in width (sigma_2 < 0.5
         at the centre at the end)
  fig2   three triangles relax from deformed states (heavy damping): the
         corotated one that starts at sigma = (3, 0.05) inverts (sigma_2 <
         0 in some step), the c2 Neo-Hookean one never has J <= 0 and its
         sigma_2 grows in the first step; all six end at rest (sigma = 1
         within 1e-3)
  fig3   one tetrahedron, base sliding on a plane, top vertex pulled along
         the axis (to 3.55x its height at t = 0.85, IDA): corotated's
         lateral stretch follows its uniaxial minimum s(c) = (2 mu +
         lambda (3 - c)) / (2 mu + 2 lambda) within 0.02 up to c = 3 and
         sits at the kink (|s| < 0.01) from c = 3.35 on; fixed corotated
         and c2 Neo-Hookean keep s > 0.5 and J > 0.9, with sigma_2 =
         sigma_3 (the symmetric solution)
  fig6   the bar pulled to 4x its length with inertia (as shipped, 8 x 2 x
         2): corotated inverts (an inverted cell in some step, or the run
         stops with exit 4 once it does) before reaching 3.2x; fixed
         corotated and c2 Neo-Hookean end at t = 1.5 with no inverted cell
         in any step and min J > 0.5
  fig7   the character of fig7_character.geo, meshed by Gmsh at run time
         (Mesh size factor 2: ~300 tetrahedra), scattered at random,
         relaxing with c2 Neo-Hookean to t = 1.5 on 1 and on 2 MPI ranks:
         at least a third of the cells inverted at the start, none (at
         quadrature points or vertices) at the end, the elastic energy
         below 1e-9 of its start and min J > 0.999; both runs see the same
         mesh and start (the same initial energy)
  study  scripts/robustness_study on a 2D subset (hex and tet, static and
         backward Euler, nu = 0.3, collapsed and one scatter; c2
         Neo-Hookean, corotated, Stable Neo-Hookean): its CSV has one row
         per case, study.md and a heat map per variant exist; c2
         Neo-Hookean with backward Euler recovers from both starts on both
         meshes; Stable Neo-Hookean's collapsed start is reported as not
         recovered although the run exits with 0 (F = 0 is a stationary
         point of that energy: P(0) = 0), which the verdict must catch;
         every case that does not recover has a stability verdict,
         --report-only rebuilds the same study.md from study.csv, and
         C1 at nu = 0.495, whose energy falls below rest, gets that
         verdict, as does isochoric Neo-Hookean + C1 on tetrahedra from a
         scatter, whose energy Newton finds the energy unbounded below
         (exit 4 with that message; every converged step has E > 0)
  collapse_3d  the 3D collapse (every node at the centre) of the study's
         cube, hexahedra and tetrahedra, nu = 0.3 and 0.45: C2 Neo-Hookean
         with backward Euler recovers (the hexahedral one at nu = 0.3
         failed in its first step before the exact finish of the blocks
         projection); and hexahedra at nu = 0 and 0.49, which end folded
         with 2 Gauss points per direction, recover with 3 (hexq3) and
         with the Gauss-Lobatto vertex rule (hexgl)
"""
import csv
import glob
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import check_tools  # noqa: E402
from check_tools import check, failures  # noqa: E402

EXE, SOURCE = sys.argv[1], sys.argv[2]


def fig1():
    nu = 0.45
    for model in ("corotated", "fixed_corotated", "neo_hookean_c2"):
        path = check_tools.make_prm(
            os.path.join(SOURCE, "fig1_mattress_%s.prm" % model), model,
            Subdivisions="10, 5", Time_step="0.1")
        check_tools.run(EXE, path)
        stats = check_tools.table(model, "statistics.csv")
        probes = check_tools.table(model, "probes.csv")
        centre = [r for r in probes if r["probe"] == 1]
        last = centre[-1]
        inverted = [r["inverted_cells"] + r["inverted_at_vertices"] for r in stats]
        if model == "corotated":
            check(stats[-1]["inverted_cells"] > 0,
                  "corotated: %d of 50 cells inverted at the end"
                  % stats[-1]["inverted_cells"])
            check(last["J"] < 0, "corotated: J = %.3f at the centre at the end"
                  % last["J"])
            error = max(abs(r["sigma_2"] - (1 - nu / (1 - nu) * (r["sigma_1"] - 1)))
                        for r in centre)
            check(error < 0.1, "corotated: the centre follows the uniaxial "
                  "contour within %.3f (bound 0.1)" % error)
        else:
            check(max(inverted) == 0, "%s: no inverted cell in any step "
                  "(largest count %d)" % (model, max(inverted)))
            min_J = min(r["J"] for r in probes)
            check(min_J > 0, "%s: J > 0 at every probe (min %.3f)" % (model, min_J))
            check(last["sigma_2"] < 0.5 and last["sigma_1"] > 2.5,
                  "%s: the centre ends at sigma = (%.3f, %.3f)"
                  % (model, last["sigma_1"], last["sigma_2"]))


def fig2():
    mesh = os.path.join(SOURCE, "fig2_triangles.msh")
    for model in ("corotated", "neo_hookean_c2"):
        path = check_tools.make_prm(
            os.path.join(SOURCE, "fig2_triangles_%s.prm" % model), model,
            Mesh_file=mesh)
        check_tools.run(EXE, path)
        probes = check_tools.table(model, "probes.csv")
        first = [r for r in probes if r["probe"] == 1]
        if model == "corotated":
            low = min(r["sigma_2"] for r in first)
            check(low < 0, "corotated: the first triangle inverts (sigma_2 "
                  "down to %.3f)" % low)
        else:
            low = min(r["J"] for r in first)
            check(low > 0 and first[1]["sigma_2"] > first[0]["sigma_2"],
                  "c2 Neo-Hookean: J >= %.3f, sigma_2 %.3f -> %.3f in the "
                  "first step" % (low, first[0]["sigma_2"], first[1]["sigma_2"]))
        last = [r for r in probes if r["step"] == probes[-1]["step"]]
        error = max(abs(r["sigma_%d" % i] - 1) for r in last for i in (1, 2))
        check(error < 1e-3, "%s: all three at rest at the end (|sigma - 1| "
              "<= %.1e)" % (model, error))


def fig3():
    nu = 0.45
    mu, lam = 1 / (2 * (1 + nu)), nu / ((1 + nu) * (1 - 2 * nu))
    mesh = os.path.join(SOURCE, "fig3_tetrahedron.msh")
    for model in ("corotated", "fixed_corotated", "neo_hookean_c2"):
        path = check_tools.make_prm(
            os.path.join(SOURCE, "fig3_tetrahedron_%s.prm" % model), model,
            Mesh_file=mesh, End_time="0.85")
        check_tools.run(EXE, path)
        probes = check_tools.table(model, "probes.csv")
        stretch = [(1 + 3 * r["time"], r["sigma_2"], r["sigma_3"], r["J"])
                   for r in probes]
        check(abs(probes[-1]["time"] - 0.85) < 1e-9 and len(probes) == 171,
              "%s: 171 reports up to t = 0.85 (%d)" % (model, len(probes)))
        if model == "corotated":
            error = max(abs(s - (2 * mu + lam * (3 - c)) / (2 * mu + 2 * lam))
                        for c, s, _, _ in stretch if c <= 3)
            check(error < 0.02, "corotated: lateral stretch on its uniaxial "
                  "minimum up to c = 3 (error %.2e)" % error)
            kink = max(max(abs(s), abs(t)) for c, s, t, _ in stretch if c >= 3.35)
            check(kink < 0.01, "corotated: at the kink from c = 3.35 on "
                  "(|sigma_2|, |sigma_3| <= %.1e)" % kink)
        else:
            low = min(min(s, t) for _, s, t, _ in stretch)
            j = min(r[3] for r in stretch)
            asym = max(abs(s - t) for _, s, t, _ in stretch)
            check(low > 0.5 and j > 0.9 and asym < 1e-6,
                  "%s: lateral stretch >= %.3f, J >= %.3f, |sigma_2 - "
                  "sigma_3| <= %.1e" % (model, low, j, asym))


def fig6():
    for model in ("corotated", "fixed_corotated", "neo_hookean_c2"):
        path = check_tools.make_prm(
            os.path.join(SOURCE, "fig6_bar_%s.prm" % model), model)
        status, _, _ = check_tools.run(EXE, path, allowed=(0, 4))
        folder = model if status == 0 else model + ".partial"
        stats = check_tools.table(folder, "statistics.csv")
        inverted = max(r["inverted_cells"] + r["inverted_at_vertices"] for r in stats)
        if model == "corotated":
            length = 1 + 12 * min(stats[-1]["time"], 1) / 4
            check(status == 4 or inverted > 0,
                  "corotated inverts: exit %d, largest inverted count %d"
                  % (status, inverted))
            check(length < 3.2, "corotated: the last converged state is at "
                  "%.2fx the length" % length)
        else:
            check(status == 0 and abs(stats[-1]["time"] - 1.5) < 1e-9,
                  "%s reaches t = 1.5 (exit %d)" % (model, status))
            check(inverted == 0, "%s: no inverted cell in any step (%d)"
                  % (model, inverted))
            check(stats[-1]["min_J"] > 0.5, "%s: min J = %.3f at the end"
                  % (model, stats[-1]["min_J"]))


def fig7():
    geo = os.path.join(SOURCE, "fig7_character.geo")
    start = {}
    for ranks in (1, 2):
        folder = "character_%d" % ranks
        path = check_tools.make_prm(
            os.path.join(SOURCE, "fig7_character_neo_hookean_c2.prm"), folder,
            Mesh_file=geo, Mesh_size_factor="2", End_time="1.5")
        check_tools.run(EXE, path, ranks=ranks)
        stats = check_tools.table(folder, "statistics.csv")
        first, last = stats[0], stats[-1]
        start[ranks] = first["elastic_energy"]
        check(first["inverted_cells"] > 90,
              "%d rank(s): %d cells inverted at the start" % (ranks, first["inverted_cells"]))
        check(last["inverted_cells"] == 0 and last["inverted_at_vertices"] == 0,
              "%d rank(s): no inverted cell at the end" % ranks)
        check(last["elastic_energy"] < 1e-9 * first["elastic_energy"]
              and last["min_J"] > 0.999,
              "%d rank(s): elastic energy %.3e -> %.3e, min J %.6f"
              % (ranks, first["elastic_energy"], last["elastic_energy"], last["min_J"]))
    check(abs(start[1] - start[2]) <= 1e-9 * start[1],
          "the same mesh and scatter on 1 and 2 ranks (initial energy %.10e, %.10e)"
          % (start[1], start[2]))


def study():
    script = os.path.join(SOURCE, "..", "..", "scripts", "robustness_study")
    variants = ["neo_hookean+c2", "corotated", "stable_neo_hookean"]
    result = subprocess.run(
        ["/usr/bin/python3", script, "study", "--exe", EXE, "--variants",
         ",".join(variants), "--dims", "2", "--meshes", "hex,tet",
         "--schemes", "static,be", "--nu", "0.3",
         "--starts", "collapsed,scatter1"], capture_output=True, text=True)
    print(result.stdout.strip())
    check(result.returncode == 0, "robustness_study exits with 0 (%d)"
          % result.returncode)
    with open(os.path.join("study", "study.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 3 * 2 * 2 * 2, "study.csv has %d rows (24)" % len(rows))
    for name in ["study.md"] + ["heatmap_%s.png" % v for v in variants]:
        check(os.path.getsize(os.path.join("study", name)) > 0, name + " written")

    def pick(variant, scheme, start):
        return [r for r in rows if r["variant"] == variant and
                r["scheme"] == scheme and r["start"] == start]
    c2 = pick("neo_hookean+c2", "be", "collapsed") + pick("neo_hookean+c2", "be", "scatter1")
    check(len(c2) == 4 and all(r["recovered"] == "1" for r in c2),
          "c2 Neo-Hookean, backward Euler: %s of 4 recovered"
          % sum(r["recovered"] == "1" for r in c2))
    collapsed = pick("stable_neo_hookean", "static", "collapsed")
    check(len(collapsed) == 2 and all(r["status"] == "0" and r["recovered"] == "0"
                                      and int(r["inverted_cells"]) > 0
                                      for r in collapsed),
          "Stable Neo-Hookean from the collapse: exit 0, every cell still "
          "inverted, not recovered")
    known = {"recovered", "local minimum", "saddle", "degenerate", "moving",
             "energy below rest", "solver failure", "timeout", "not computed"}
    verdicts = [(r["variant"], r["mesh"], r["scheme"], r["start"],
                 r["verdict"]) for r in rows]
    check(all(v[-1] in known for v in verdicts) and
          all((r["verdict"] == "recovered") == (r["recovered"] == "1")
              for r in rows),
          "every case has a verdict (%s)" % ", ".join(
              "%s %s %s %s: %s" % v for v in verdicts
              if v[-1] != "recovered"))
    # The report rebuilt from study.csv alone is the same.
    result = subprocess.run(
        ["/usr/bin/python3", script, "report", "--report-only", "--from",
         os.path.join("study", "study.csv")], capture_output=True, text=True)
    same = (result.returncode == 0 and
            open(os.path.join("report", "study.md")).read() ==
            open(os.path.join("study", "study.md")).read())
    check(same, "--report-only rebuilds the same study.md from study.csv%s"
          % ("" if result.returncode == 0 else ": " + result.stderr[-300:]))
    # C1 on Neo-Hookean at nu = 0.495 from a scatter: the energy falls
    # below the rest state's (the C1 extension's inverted states at large
    # nu, doc/results.md) and the run stops with exit 4; the study must
    # call it that, not a solver failure.
    result = subprocess.run(
        ["/usr/bin/python3", script, "below", "--exe", EXE, "--variants",
         "neo_hookean+c1", "--dims", "3", "--meshes", "hex", "--schemes",
         "be", "--nu", "0.495", "--starts", "scatter1"],
        capture_output=True, text=True)
    with open(os.path.join("below", "study.csv")) as f:
        below = list(csv.DictReader(f))
    check(result.returncode == 0 and len(below) == 1 and
          below[0]["status"] == "4" and
          below[0]["verdict"] == "energy below rest",
          "C1 at nu = 0.495 from scatter 1: %s"
          % (below[0]["verdict"] if below else "no row"))
    # Isochoric Neo-Hookean + C1 on tetrahedra from a scatter: the energy
    # Newton falls without bound (to -1e205 J before the check) from the
    # first step on; the program says so (exit 4) and the study calls it
    # energy below rest although no converged step has a negative energy.
    shutil.rmtree("unbounded", ignore_errors=True)
    result = subprocess.run(
        ["/usr/bin/python3", script, "unbounded", "--exe", EXE, "--variants",
         "neo_hookean_isochoric+c1", "--dims", "3", "--meshes", "tet",
         "--schemes", "be", "--nu", "0", "--starts", "scatter1", "--keep"],
        capture_output=True, text=True)
    with open(os.path.join("unbounded", "study.csv")) as f:
        unbounded = list(csv.DictReader(f))
    check(result.returncode == 0 and len(unbounded) == 1 and
          unbounded[0]["status"] == "4" and
          unbounded[0]["verdict"] == "energy below rest",
          "isochoric C1 on tetrahedra from scatter 1: %s"
          % (unbounded[0]["verdict"] if unbounded else "no row"))
    # Its converged steps keep a positive energy: the verdict came from the
    # program's message, not from statistics.csv.
    kept = glob.glob(os.path.join("unbounded", "work_*", "case_*",
                                  "results.partial", "statistics.csv"))
    with open(kept[0]) as f:
        energies = [float(r["elastic_energy"]) for r in csv.DictReader(f)]
    check(len(kept) == 1 and min(energies) > 0,
          "its converged steps have positive energies (smallest %.3e J)"
          % min(energies))


def collapse_study(folder, meshes, nu, cases=4):
    """The 3D C2 backward Euler collapse of robustness_study on these
    meshes and Poisson's ratios; its rows."""
    script = os.path.join(SOURCE, "..", "..", "scripts", "robustness_study")
    result = subprocess.run(
        ["/usr/bin/python3", script, folder, "--exe", EXE, "--variants",
         "neo_hookean+c2", "--dims", "3", "--meshes", meshes,
         "--schemes", "be", "--nu", nu, "--starts", "collapsed"],
        capture_output=True, text=True)
    print(result.stdout.strip())
    check(result.returncode == 0, "robustness_study exits with 0 (%d)"
          % result.returncode)
    with open(os.path.join(folder, "study.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == cases, "%d cases (%d)" % (len(rows), cases))
    return rows


def collapse_3d():
    for r in collapse_study("collapse", "hex,tet", "0.3,0.45"):
        check(r["recovered"] == "1",
              "3D %s collapse, nu = %s, backward Euler: %s (exit %s, "
              "inverted %s cells, %s at vertices, shape error %s)"
              % (r["mesh"], r["nu"], "recovered" if r["recovered"] == "1"
                 else r["verdict"], r["status"], r["inverted_cells"],
                 r["inverted_at_vertices"], r["shape_error"]))
    # The two hexahedral collapses that end folded with 2 Gauss points per
    # direction (a corner folded through its cell, unseen by the 8 points:
    # a strict local minimum of that discrete energy) recover with 3 and
    # with the Gauss-Lobatto vertex rule, whose points see the fold; with
    # 2 the end may be that folded minimum (today) or the rest shape, never
    # a solver failure.
    for r in collapse_study("folded", "hex,hexq3,hexgl", "0,0.49", 6):
        expected = ("recovered" if r["mesh"] in ("hexq3", "hexgl")
                    else "recovered or local minimum")
        check(r["verdict"] in expected.split(" or "),
              "3D %s collapse, nu = %s: %s (%s expected; inverted %s cells, "
              "%s at vertices, shape error %s)"
              % (r["mesh"], r["nu"], r["verdict"], expected,
                 r["inverted_cells"], r["inverted_at_vertices"],
                 r["shape_error"]))


CHECKS = {"fig1": fig1, "fig2": fig2, "fig3": fig3, "fig6": fig6, "fig7": fig7, "study": study,
          "collapse_3d": collapse_3d}
if len(sys.argv) != 4 or sys.argv[3] not in CHECKS:
    sys.exit(__doc__)
CHECKS[sys.argv[3]]()
sys.exit(1 if failures else 0)
