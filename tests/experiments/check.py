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
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import check_tools  # noqa: E402

EXE, SOURCE = sys.argv[1], sys.argv[2]
failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message)
    if not condition:
        failures.append(message)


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


CHECKS = {"fig1": fig1}
if len(sys.argv) != 4 or sys.argv[3] not in CHECKS:
    sys.exit(__doc__)
CHECKS[sys.argv[3]]()
sys.exit(1 if failures else 0)
