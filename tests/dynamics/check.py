#!/usr/bin/python3
"""Checks of the dynamic schemes that need the numbers of a run's probes.csv
and statistics.csv, not just its standard output.

Usage: check.py EXECUTABLE SOURCE_DIR CHECK

Each check runs the program on parameter files of SOURCE_DIR (with some
entries replaced), prints what it measured and exits non-zero when a bound
is violated:

  free_fall       backward Euler: u_z = -g t (t + dt) / 2 exactly; IDA:
                  -g t^2 / 2 to IDA's tolerance (free_fall.prm)
  free_fall_2d, free_fall_3d
                  a free body under gravity (2D: a ball of non-affine
                  quadrilaterals or triangles; 3D: a box of hexahedra or
                  tetrahedra) for Q1, Q2, P1, P2, lumped and consistent
                  mass, backward Euler (and IDA for P2 lumped, in 2D also
                  Q2 consistent): no strain energy (below 1e-12 of the
                  kinetic energy; 6.7 J of 120 J for 3D P2 lumped before
                  the weight was M_L g) and u = -g t (t + dt) / 2 to 1e-12
                  (backward Euler) or -g t^2 / 2 to 1e-6 (IDA, whose
                  energy balance error stays below 1e-5 of the work);
                  in 2D also the P1 disc refined twice, serial and on 2
                  ranks: its kinetic energy is that of the regular 64-gon
                  (1e-10: the refined boundary lies on the circle)
  time_axis       End time and Time step as rounded decimals that leave a
                  remainder of 2e-11 s after 800 steps: the run ends with
                  exit 0 after 800 steps, its last row at exactly End time
                  (backward Euler and IDA); a Dirichlet displacement
                  0.1*t^1.5 (undefined at t < 0) runs from t = 0 under both
  bar_period      undamped bar, IDA, consistent mass: the period of the tip
                  displacement against 4 L / sqrt(E / rho) under refinement
                  (8, 16, 32 elements): the error is below 0.25 % at 8 and
                  falls by at least 3x per refinement (bar_vibration.prm)
  energy          the same bar: IDA keeps the total energy within 1e-5 of
                  the initial energy; backward Euler's total energy never
                  increases (no external work), and it loses energy; a
                  clamped square under gravity (IDA, reporting slower than
                  it vibrates): the work of gravity is positive and the
                  balance error below 5 % of it
  parallel        serial against 2 MPI ranks: the IDA bar (probes to 1e-6
                  of the amplitude: IDA's step choice differs by round-off,
                  and its error is ~1e-6 at rtol 1e-8) and the backward
                  Euler scattered cube (probes to 1e-10)
  restart         the backward Euler scattered cube, on 1 and 2 ranks, run
                  with checkpoints, killed (SIGKILL) after its first
                  checkpoint and continued with --restart, ends with the
                  same probes (to 1e-12) and statistics rows as an
                  uninterrupted run; a finished run restarted from its
                  published folder ends as it did; the IDA bar restarted
                  from step 200 agrees with an uninterrupted run to 1e-5 of
                  the amplitude (IDA starts afresh)
  second_order    Newmark (average acceleration) and generalized alpha:
                  (1) the cantilever of beam_bending.prm started in its
                  first bending mode at 20, 40, 80 and 160 steps per period:
                  the semi-discrete period (Richardson from the two finest)
                  within 1 % of Euler-Bernoulli's 1.9576 s (shear and rotary
                  inertia make the solid's 0.6 % longer); every Newmark
                  period within 2e-4 of the trapezoidal rule's closed form
                  T (W dt/2) / atan(W dt/2); the differences between
                  successive refinements fall by 3.5-4.5x (second order),
                  also for generalized alpha (rho_inf = 0.8); (2) the axial
                  bar (bar_vibration.prm) over 10 periods at 40 steps per
                  period: Newmark's total energy within 1e-6 of the initial
                  one (balance error too), generalized alpha's below it;
                  (3) the bar at dt = 100 periods (omega dt -> infinity):
                  the geometric mean of the roots of the recurrence fitted
                  to the tip velocity is rho_inf (0.5, 0.8, 1;
                  Newmark: 1) to 1e-3; (4) restart: a run restarted from
                  its checkpoint at step 20 ends at step 40 with the
                  statistics and probes of an uninterrupted run, digit for
                  digit, both schemes; (5) the
                  bar on tetrahedra, 1 against 2 ranks (probes to 1e-10);
                  (6) the spinning free body of momentum_free_body_tet_3d:
                  its linear momentum changes by less than 1e-8
  rest_shape      the scattered cube (hex and tet) relaxes with damping
                  under backward Euler and IDA: no inverted cell, elastic
                  energy < 1e-6 of the initial, and the distances between
                  the corner probes are those of the reference cube to 1e-4
"""
import csv
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import check_tools  # noqa: E402
from check_tools import check, failures  # noqa: E402

EXE, SOURCE = sys.argv[1], sys.argv[2]


def prm(name, folder, **entries):
    """The parameter file NAME of SOURCE with the given entries replaced
    (underscores in keys stand for spaces) and Output folder = FOLDER;
    returns its path."""
    return check_tools.make_prm(os.path.join(SOURCE, name), folder, **entries)


def run(path, ranks=1):
    return check_tools.run(EXE, path, ranks)[1]


launcher = check_tools.launcher
table = check_tools.table


def free_fall():
    g, dt = 9.81, 0.01
    run(prm("free_fall.prm", "be"))
    rows = [r for r in table("be", "probes.csv")]
    error = max(abs(r["u_z"] + 0.5 * g * r["time"] * (r["time"] + dt))
                for r in rows)
    check(error < 1e-13, "backward Euler: max |u_z + g t (t + dt)/2| = %.2e"
          % error)
    lateral = max(max(abs(r["u_x"]), abs(r["u_y"])) for r in rows)
    check(lateral < 1e-13, "backward Euler: max lateral displacement %.2e"
          % lateral)
    run(prm("free_fall.prm", "ida", Scheme="ida"))
    rows = table("ida", "probes.csv")
    error = max(abs(r["u_z"] + 0.5 * g * r["time"] ** 2) for r in rows)
    check(error < 1e-6, "IDA: max |u_z + g t^2/2| = %.2e (u_z(0.1) = %.6f)"
          % (error, rows[-1]["u_z"]))


def falling_body(folder, dim, simplex, degree, mass, scheme, end="0.05",
                 dt="0.01", refinement=0, ranks=1):
    """A free body under gravity (2D: a ball of non-affine quadrilaterals
    or the triangles split from it; 3D: a box of hexahedra or tetrahedra)
    of the given element, mass matrix and scheme; returns (stdout,
    statistics rows, probe rows)."""
    g = "0, -9.81" if dim == 2 else "0, 0, -9.81"
    if dim == 2:
        geometry = "  set Generator = ball\n"
    else:
        geometry = "  set Subdivisions = %s\n" % ("1, 1, 1" if simplex
                                                  else "2, 1, 1")
    if simplex:
        geometry += "  set Cell type = simplex\n"
    geometry += "  set Global refinement = %d\n" % refinement
    probes = "0.1, 0.2; 0, 0" if dim == 2 else "0.5, 0.5, 0.5; 1, 1, 1"
    open(folder + ".prm", "w").write(
        "set Dimension = %d\nsubsection Geometry\n%send\n"
        "subsection Finite element\n  set Polynomial degree = %d\nend\n"
        "subsection Material\n  set Young's modulus = 1e6\n"
        "  set Density = 1000\nend\n"
        "subsection Loading\n  set Gravity = %s\nend\n"
        "subsection Time integration\n  set Scheme = %s\n"
        "  set End time = %s\n  set Time step = %s\n"
        "  set Mass matrix = %s\nend\n"
        "subsection Linear solver\n  set Type = direct\nend\n"
        "subsection Output\n  set Output folder = %s\n"
        "  set Probe points = %s\n  set Write fields = false\n"
        "  set Timer summary = false\nend\n"
        % (dim, geometry, degree, g, scheme, end, dt, mass, folder, probes))
    out = run(folder + ".prm", ranks)
    return out, table(folder, "statistics.csv"), table(folder, "probes.csv")


def free_fall_elements(dim):
    """Every element (Q1, Q2, P1, P2) in DIM dimensions, lumped and
    consistent: the body falls rigidly (no strain energy) and exactly as
    the scheme's discrete free fall."""
    g, dt = 9.81, 0.01
    cases = [(dim, simplex, degree, mass, "backward euler")
             for simplex in (False, True)
             for degree in (1, 2) for mass in ("lumped", "consistent")]
    cases += [(dim, True, 2, "lumped", "ida")]
    if dim == 2:
        cases += [(2, False, 2, "consistent", "ida")]
    for dim, simplex, degree, mass, scheme in cases:
        label = "%dD %s%d %s, %s:" % (dim, "P" if simplex else "Q", degree,
                                      mass, scheme)
        folder = "fall_%d%s%d_%s_%s" % (dim, "p" if simplex else "q", degree,
                                        mass, scheme.split()[0])
        out, stats, probes = falling_body(folder, dim, simplex, degree, mass,
                                          scheme)
        strain = max(r["elastic_energy"] for r in stats)
        kinetic = stats[-1]["kinetic_energy"]
        z = "u_" + "xyz"[dim - 1]
        if scheme == "ida":
            exact = [-0.5 * g * r["time"] ** 2 for r in probes]
            bound = 1e-6
        else:
            exact = [-0.5 * g * r["time"] * (r["time"] + dt) for r in probes]
            bound = 1e-12
        error = max(abs(r[z] - e) for r, e in zip(probes, exact))
        check(strain < 1e-12 * kinetic and error < bound,
              "%s strain energy %.1e J (kinetic %.3e J), max |u - u_exact| "
              "%.1e" % (label, strain, kinetic, error))
        if scheme == "ida":
            balance = abs(stats[-1]["energy_balance_error"])
            check(balance < 1e-5 * stats[-1]["external_work"],
                  "%s energy balance error %.1e J of the work %.3e J"
                  % (label, balance, stats[-1]["external_work"]))
    if dim == 2:
        # The triangles of the disc refined twice, on 1 and 2 ranks: the
        # refinement puts the new boundary vertices on the circle (the
        # manifold reaches the fully distributed mesh), so the body is
        # the regular 64-gon of area 32 sin(pi / 32) and its kinetic
        # energy after backward Euler's exact free fall is rho A (g t)^2
        # / 2 (refined on the coarse 16-gon's edges instead it was 2.4 %
        # lighter).
        area = 32 * math.sin(math.pi / 32)
        for ranks in (1, 2):
            folder = "fall_disc_%d" % ranks
            falling_body(folder, 2, True, 1, "lumped", "backward euler",
                         refinement=2, ranks=ranks)
            kinetic = table(folder, "statistics.csv")[-1]["kinetic_energy"]
            exact = 0.5 * 1000 * area * (g * 0.05) ** 2
            check(abs(kinetic - exact) <= 1e-10 * exact,
                  "2D P1 disc refined twice, %d rank(s): kinetic energy "
                  "%.12g J, rho A (g t)^2 / 2 of the 64-gon %.12g J"
                  % (ranks, kinetic, exact))


def clamped_square(folder, scheme, end, dt, right=None):
    """A square clamped at x = 0 under gravity (2 x 2 Q1 cells), its right
    side x = 1 prescribed to RIGHT if given; returns (statistics rows,
    probe rows at (1, 0.5))."""
    dirichlet = "  subsection Dirichlet 1\n    set Boundary ids = 0\n  end\n"
    if right:
        dirichlet += ("  subsection Dirichlet 2\n    set Boundary ids = 1\n"
                      "    set Displacement = %s\n  end\n" % right)
    open(folder + ".prm", "w").write(
        "set Dimension = 2\nsubsection Geometry\n  set Subdivisions = 2, 2\n"
        "end\nsubsection Material\n  set Young's modulus = 1000\n"
        "  set Density = 1\nend\n"
        "subsection Boundary conditions\n%send\n"
        "subsection Loading\n  set Gravity = 0, -1\nend\n"
        "subsection Time integration\n  set Scheme = %s\n"
        "  set End time = %s\n  set Time step = %s\nend\n"
        "subsection Linear solver\n  set Type = direct\nend\n"
        "subsection Output\n  set Output folder = %s\n"
        "  set Probe points = 1, 0.5\n  set Write fields = false\n"
        "  set Timer summary = false\nend\n"
        % (dirichlet, scheme, end, dt, folder))
    run(folder + ".prm")
    return table(folder, "statistics.csv"), table(folder, "probes.csv")


def time_axis():
    # 2T and T/400 (T = 0.4 pi) to 11 digits: 800 steps and 2e-11 s,
    # whose step alone never converged (exit 4).
    end, dt = "2.5132741229", "0.0031415926536"
    for scheme in ("backward euler", "ida"):
        stats, _ = clamped_square("axis_" + scheme.split()[0], scheme, end,
                                  dt)
        check(len(stats) == 801 and stats[-1]["time"] == float(end),
              "%s, End time %s, Time step %s: %d steps, the last at t = "
              "%.12g" % (scheme, end, dt, len(stats) - 1, stats[-1]["time"]))
    # End time not a multiple of Time step: the last step (IDA: report) is
    # shorter and ends at End time (IDA reported t = 0.3 before).
    for scheme in ("backward euler", "ida"):
        stats, _ = clamped_square("short_" + scheme.split()[0], scheme,
                                  "0.25", "0.1")
        check([r["time"] for r in stats] == [0, 0.1, 0.2, 0.25],
              "%s, End time 0.25, Time step 0.1: reported times %s"
              % (scheme, [r["time"] for r in stats]))
    # A prescribed displacement with no value at t < 0: its rate at t = 0
    # is a one-sided difference.
    for scheme in ("backward euler", "ida"):
        stats, probes = clamped_square("sqrt_" + scheme.split()[0], scheme,
                                       "0.1", "0.01", "0.1*t^1.5; 0")
        error = max(abs(r["u_x"] - 0.1 * r["time"] ** 1.5) for r in probes)
        check(len(stats) == 11 and error < 1e-8,
              "%s, Dirichlet 0.1*t^1.5 from t = 0: %d steps, max |u_x - "
              "0.1 t^1.5| at x = 1: %.1e" % (scheme, len(stats) - 1, error))


def crossing_times(rows, key):
    """Times where rows[key] changes sign, by linear interpolation."""
    times = []
    for a, b in zip(rows, rows[1:]):
        if a[key] > 0 >= b[key] or a[key] < 0 <= b[key]:
            s = a[key] / (a[key] - b[key])
            times.append(a["time"] + s * (b["time"] - a["time"]))
    return times


def bar_period():
    exact = 4 * 1.0 / math.sqrt(1e4 / 1.0)
    errors = []
    for n in (8, 16, 32):
        folder = "bar%d" % n
        run(prm("bar_vibration.prm", folder, Subdivisions="%d, 1, 1" % n))
        rows = table(folder, "probes.csv")
        crossings = [t for t in crossing_times(rows[1:], "u_x") if t > 1e-3]
        period = crossings[1]  # u_x = a sin(w t): zeros at T/2, T
        errors.append(abs(period - exact) / exact)
        print("      %2d elements: period %.8f s, exact %.8f s, relative "
              "error %.3e" % (n, period, exact, errors[-1]))
    check(errors[0] < 2.5e-3, "period error %.2e < 2.5e-3 with 8 elements"
          % errors[0])
    check(errors[1] < errors[0] / 3 and errors[2] < errors[1] / 3,
          "period error falls by more than 3x per refinement (%.2e, %.2e, "
          "%.2e)" % tuple(errors))


def energy():
    run(prm("bar_vibration.prm", "ida_energy"))
    rows = table("ida_energy", "statistics.csv")
    e0 = rows[0]["kinetic_energy"] + rows[0]["elastic_energy"]
    drift = max(abs(r["energy_balance_error"]) for r in rows) / e0
    check(drift < 1e-5, "IDA (rtol 1e-8): max |energy balance error| / E0 = "
          "%.2e < 1e-5" % drift)
    run(prm("bar_vibration.prm", "be_energy", Scheme="backward euler",
            Time_step="1e-3"))
    rows = table("be_energy", "statistics.csv")
    total = [r["kinetic_energy"] + r["elastic_energy"] for r in rows]
    rise = max(b - a for a, b in zip(total, total[1:]))
    check(rise <= 1e-12 * total[0], "backward Euler: the total energy never "
          "increases (largest step-to-step change %.2e, E0 = %.3e)"
          % (rise, total[0]))
    check(total[-1] < 0.9 * total[0], "backward Euler dissipates: E(end)/E0 "
          "= %.3f" % (total[-1] / total[0]))
    # A stiff clamped square under gravity vibrates faster than IDA
    # reports: the work of gravity, f . (u - u0) for a dead load, must be
    # positive and balance the energy (the trapezoid of f . v over aliased
    # reported velocities gave -2.5e-5 against 3.5e-7).
    open("gravity.prm", "w").write(
        "set Dimension = 2\nsubsection Material\n  set Density = 1\nend\n"
        "subsection Boundary conditions\n  subsection Dirichlet 1\n"
        "    set Boundary ids = 0\n  end\nend\n"
        "subsection Loading\n  set Gravity = 0, -1\nend\n"
        "subsection Time integration\n  set Scheme = ida\n  set End time = 0.1\n"
        "  set Time step = 0.01\nend\n"
        "subsection Output\n  set Output folder = ida_gravity\n"
        "  set Timer summary = false\n  set Write fields = false\nend\n")
    run("gravity.prm")
    rows = table("ida_gravity", "statistics.csv")
    last = rows[-1]
    check(all(r["external_work"] >= 0 for r in rows) and last["external_work"] > 0,
          "IDA under gravity: the work of gravity is positive (%.3e at the end)"
          % last["external_work"])
    check(abs(last["energy_balance_error"]) < 0.05 * last["external_work"],
          "IDA under gravity: |balance error| %.2e < 5 %% of the work"
          % abs(last["energy_balance_error"]))


def parallel():
    for name, scheme, bound in (("bar_vibration.prm", "ida", 1e-6),
                                ("scattered_relax_hex_3d.prm",
                                 "backward euler", 1e-10)):
        rows = []
        for ranks in (1, 2):
            folder = "%s_%d" % (name[:-4], ranks)
            run(prm(name, folder, Scheme=scheme), ranks)
            rows.append(table(folder, "probes.csv"))
        check(len(rows[0]) == len(rows[1]), "%s: %d and %d probe rows"
              % (name, len(rows[0]), len(rows[1])))
        difference = 0.
        for q in "uv":
            keys = [q + "_" + c for c in "xyz"]
            scale = max(abs(r[k]) for r in rows[0] for k in keys)
            difference = max(difference, max(abs(a[k] - b[k]) for a, b in
                                             zip(*rows) for k in keys) / scale)
        check(difference < bound, "%s (%s): 1 against 2 ranks, largest "
              "probe difference / amplitude %.2e < %.0e"
              % (name, scheme, difference, bound))


def restart():
    import signal
    import time
    for ranks in (1, 2):
        full, killed = "full_%d" % ranks, "killed_%d" % ranks
        run(prm("scattered_relax_hex_3d.prm", full, Checkpoint_interval=5),
            ranks)
        path = prm("scattered_relax_hex_3d.prm", killed, Checkpoint_interval=5)
        prefix, env = launcher(ranks)
        process = subprocess.Popen(prefix + [EXE, path], env=env,
                                   stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL,
                                   start_new_session=True)
        header = killed + ".partial/checkpoint/header.txt"
        while process.poll() is None and not os.path.exists(header):
            time.sleep(0.005)
        was_killed = process.poll() is None
        if was_killed:
            os.killpg(process.pid, signal.SIGKILL)
        process.wait()
        # Open MPI's ranks run in process groups of their own: killing
        # mpirun's group leaves them running to the end (which published
        # the folder the restart was to continue, or held its lock). Kill
        # every process of this run and wait until none is left.
        pattern = "%s %s$" % (re.escape(EXE), re.escape(path))
        subprocess.run(["pkill", "-KILL", "-f", pattern])
        while subprocess.run(["pgrep", "-f", pattern],
                             stdout=subprocess.DEVNULL).returncode == 0:
            time.sleep(0.01)
        check(was_killed, "%d rank(s): the run was killed after its first "
              "checkpoint" % ranks)
        folder = killed + ".partial" if was_killed else killed
        result = subprocess.run(prefix + [EXE, "--restart", folder, path],
                                env=env, capture_output=True, text=True)
        check(result.returncode == 0, "%d rank(s): --restart %s exits 0%s"
              % (ranks, folder, "" if result.returncode == 0 else
                 ": " + result.stderr[-500:]))
        if result.returncode != 0:
            continue
        a, b = table(full, "probes.csv"), table(killed, "probes.csv")
        difference = max(abs(x[k] - y[k]) for x, y in zip(a, b)
                         for k in x)
        check(len(a) == len(b) and difference < 1e-12, "%d rank(s): "
              "restarted and uninterrupted probes.csv agree (%d and %d rows,"
              " largest difference %.1e)" % (ranks, len(a), len(b),
                                              difference))
        a, b = table(full, "statistics.csv"), table(killed, "statistics.csv")
        difference = max(abs(x[k] - y[k]) / max(1., abs(x[k]))
                         for x, y in zip(a, b) for k in x
                         if k != "wall_seconds")
        check(len(a) == len(b) and difference < 1e-12, "%d rank(s): and so "
              "do the rows of statistics.csv (largest relative difference "
              "%.1e)" % (ranks, difference))
        # A finished run restarted from its published folder continues
        # there from its last checkpoint and ends as it did.
        before = table(full, "probes.csv")
        run_restart = subprocess.run(prefix + [EXE, "--restart", full,
                                               full + ".prm"],
                                     env=env, capture_output=True, text=True)
        after = table(full, "probes.csv") if run_restart.returncode == 0 \
            else []
        difference = max((abs(x[k] - y[k]) for x, y in zip(before, after)
                          for k in x), default=1.)
        check(run_restart.returncode == 0 and len(before) == len(after) and
              difference < 1e-12, "%d rank(s): --restart from the published "
              "folder continues in it and ends with the same probes (%d and "
              "%d rows, largest difference %.1e)"
              % (ranks, len(before), len(after), difference))

    # IDA restarts with a fresh history: the same solution to IDA's
    # tolerance, not bit for bit.
    run(prm("bar_vibration.prm", "ida_plain"))
    run(prm("bar_vibration.prm", "ida_restart", Checkpoint_interval=100))
    result = subprocess.run([EXE, "--restart", "ida_restart",
                             "ida_restart.prm"], capture_output=True, text=True)
    check(result.returncode == 0, "IDA: --restart from step 200 exits 0%s"
          % ("" if result.returncode == 0 else ": " + result.stderr[-300:]))
    a, b = table("ida_plain", "probes.csv"), table("ida_restart", "probes.csv")
    scale = max(abs(r["u_x"]) for r in a)
    difference = max(abs(x["u_x"] - y["u_x"]) for x, y in zip(a, b)) / scale
    check(len(a) == len(b) and difference < 1e-5, "IDA: restarted and "
          "uninterrupted tip displacement agree to %.1e of the amplitude "
          "(%d and %d rows)" % (difference, len(a), len(b)))


def rest_shape():
    reference = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]
    for mesh in ("hex", "tet"):
        for scheme in ("backward euler", "ida"):
            folder = "%s_%s" % (mesh, scheme.split()[0])
            out = run(prm("scattered_relax_%s_3d.prm" % mesh, folder,
                          Scheme=scheme))
            stats = table(folder, "statistics.csv")
            probes = table(folder, "probes.csv")
            last = [r for r in probes if r["step"] == probes[-1]["step"]]
            x = [[reference[int(r["probe"]) - 1][c] + r["u_" + "xyz"[c]]
                  for c in range(3)] for r in last]
            error = 0.
            for i in range(len(x)):
                for j in range(i):
                    d = math.dist(x[i], x[j])
                    d0 = math.dist(reference[i], reference[j])
                    error = max(error, abs(d - d0))
            label = "%s, %s:" % (mesh, scheme)
            check(stats[0]["inverted_cells"] > 0 and
                  stats[-1]["inverted_cells"] == 0,
                  "%s inverted cells %d -> %d" % (label,
                  stats[0]["inverted_cells"], stats[-1]["inverted_cells"]))
            check(stats[-1]["elastic_energy"] < 1e-6 *
                  stats[0]["elastic_energy"], "%s elastic energy %.3e -> "
                  "%.2e" % (label, stats[0]["elastic_energy"],
                            stats[-1]["elastic_energy"]))
            check(error < 1e-4, "%s largest error of the corner distances "
                  "%.2e" % (label, error))


def recurrence_radius(sequence):
    """The spectral radius of the linear recurrence of lowest order (2 or
    3) that SEQUENCE satisfies to 1e-8 (least squares): y[n+k] = c1
    y[n+k-1] + ... + ck y[n]. Returned as |ck|^(1/k), the geometric mean of
    the roots' moduli: insensitive to the splitting of a multiple root
    (generalized alpha's roots all tend to -rho_inf), and equal to the
    radius where all roots have the same modulus."""
    scale = max(abs(y) for y in sequence)
    y = [x / scale for x in sequence]
    for k in (2, 3):
        rows = [y[n:n + k][::-1] + [y[n + k]] for n in range(len(y) - k)]
        # The normal equations by Gaussian elimination with pivoting.
        a = [[sum(r[i] * r[j] for r in rows) for j in range(k + 1)]
             for i in range(k)]
        for i in range(k):
            p = max(range(i, k), key=lambda m: abs(a[m][i]))
            a[i], a[p] = a[p], a[i]
            for m in range(i + 1, k):
                f = a[m][i] / a[i][i]
                a[m] = [x - f * z for x, z in zip(a[m], a[i])]
        c = [0.] * k
        for i in reversed(range(k)):
            c[i] = (a[i][k] - sum(a[i][j] * c[j] for j in range(i + 1, k))) \
                / a[i][i]
        residual = math.sqrt(sum((sum(ci * r[i] for i, ci in enumerate(c)) -
                                  r[k]) ** 2 for r in rows))
        size = math.sqrt(sum(r[k] ** 2 for r in rows))
        if residual <= 1e-8 * size or k == 3:
            return abs(c[-1]) ** (1. / k), k


def second_order():
    beam_theory = 2 * math.pi / (1.8751 ** 2 * math.sqrt(1e6 * 0.01 / 12e3))
    alpha = "subsection Time integration\n  subsection Generalized alpha\n" \
        "    set Spectral radius at infinity = %s\n  end\nend\n"

    # (1) The first bending period under step refinement.
    periods = {}
    for scheme in ("newmark", "generalized alpha"):
        for n in (20, 40, 80, 160):
            folder = "beam_%s_%d" % (scheme.split()[0], n)
            path = prm("beam_bending.prm", folder, Scheme=scheme,
                       Time_step=repr(beam_theory / n))
            if scheme != "newmark":
                open(path, "a").write(alpha % "0.8")
            run(path)
            rows = table(folder, "probes.csv")
            crossings = [t for t in crossing_times(rows[1:], "u_y")
                         if t > 1e-6]
            periods[scheme, n] = crossings[1]
    p = periods
    semi = p["newmark", 160] - (p["newmark", 80] - p["newmark", 160]) / 3
    check(abs(semi - beam_theory) < 0.01 * beam_theory,
          "Newmark: the semi-discrete first bending period %.5f s against "
          "Euler-Bernoulli's %.5f s (%+.2f %%)"
          % (semi, beam_theory, 100 * (semi - beam_theory) / beam_theory))
    for n in (20, 40, 80, 160):
        x = math.pi * (beam_theory / n) / semi
        closed = semi * x / math.atan(x)
        check(abs(p["newmark", n] - closed) < 2e-4 * closed,
              "Newmark, %3d steps per period: period %.6f s, the "
              "trapezoidal rule's %.6f s (%+.1e)"
              % (n, p["newmark", n], closed,
                 (p["newmark", n] - closed) / closed))
    for scheme in ("newmark", "generalized alpha"):
        ratios = [(p[scheme, n] - p[scheme, 2 * n]) /
                  (p[scheme, 2 * n] - p[scheme, 4 * n]) for n in (20, 40)]
        check(all(3.5 < r < 4.5 for r in ratios),
              "%s: the period's error falls by %.2f and %.2f per halving "
              "of the step (second order: 4)" % (scheme, ratios[0],
                                                 ratios[1]))

    # (2) Energy over 10 periods of the axial bar (T = 0.04 s).
    for scheme in ("newmark", "generalized alpha"):
        folder = "bar_" + scheme.split()[0]
        run(prm("bar_vibration.prm", folder, Scheme=scheme, End_time="0.4",
                Time_step="1e-3"))
        rows = table(folder, "statistics.csv")
        total = [r["kinetic_energy"] + r["elastic_energy"] for r in rows]
        drift = max(abs(e - total[0]) for e in total) / total[0]
        balance = max(abs(r["energy_balance_error"]) for r in rows) / total[0]
        if scheme == "newmark":
            check(drift < 1e-6 and balance < 1e-6,
                  "Newmark, 10 periods of the bar at 40 steps per period: "
                  "max |E - E0| / E0 = %.1e, max |balance error| / E0 = "
                  "%.1e (< 1e-6)" % (drift, balance))
        else:
            check(total[-1] < total[0] * (1 - 1e-5),
                  "generalized alpha (rho_inf 0.8): E(end) / E0 = %.6f "
                  "(numerical dissipation)" % (total[-1] / total[0]))

    # (3) The amplification as omega dt -> infinity.
    tight = "subsection Nonlinear solver\n  set Absolute tolerance = " \
        "1e-13\n  set Relative tolerance = 1e-12\nend\n"
    for scheme, rho in (("generalized alpha", "0.5"),
                        ("generalized alpha", "0.8"),
                        ("generalized alpha", "1"), ("newmark", "1")):
        folder = "infinity_%s_%s" % (scheme.split()[0], rho)
        path = prm("bar_vibration.prm", folder, Scheme=scheme,
                   End_time="40", Time_step="4")
        if scheme != "newmark":
            open(path, "a").write(alpha % rho)
        open(path, "a").write(tight)
        run(path)
        rows = table(folder, "probes.csv")
        measured, order = recurrence_radius([r["v_x"] for r in rows[1:]])
        check(abs(measured - float(rho)) < 1e-3,
              "%s, rho_inf %s, dt = 100 periods: measured spectral radius "
              "%.5f (a recurrence of order %d)" % (scheme, rho, measured,
                                                   order))

    # (4) Restart identity: a run to step 30 with a checkpoint at step 20,
    # restarted there and continued to step 40, ends as an uninterrupted
    # run, bit for bit (the printed digits).
    for scheme in ("newmark", "generalized alpha"):
        name = scheme.split()[0]
        full, short = "full_" + name, "short_" + name
        run(prm("bar_vibration.prm", full, Scheme=scheme, End_time="0.04",
                Time_step="1e-3", Checkpoint_interval="20"))
        run(prm("bar_vibration.prm", short, Scheme=scheme, End_time="0.03",
                Time_step="1e-3", Checkpoint_interval="20"))
        path = prm("bar_vibration.prm", short, Scheme=scheme,
                   End_time="0.04", Time_step="1e-3",
                   Checkpoint_interval="20")
        result = subprocess.run([EXE, "--restart", short, path],
                                capture_output=True, text=True)
        check(result.returncode == 0, "%s: --restart at step 20 exits 0%s"
              % (scheme, "" if result.returncode == 0 else
                 ": " + result.stderr[-300:]))
        for name_csv in ("statistics.csv", "probes.csv"):
            a, b = [list(csv.DictReader(open(os.path.join(f, name_csv))))
                    for f in (full, short)]
            differing = sorted({k for x, y in zip(a, b) for k in x
                                if k != "wall_seconds" and x[k] != y[k]})
            check(len(a) == len(b) == 41 and not differing,
                  "%s: restarted and uninterrupted %s agree digit for "
                  "digit (%d and %d rows%s)"
                  % (scheme, name_csv, len(a), len(b),
                     "; differing: " + ", ".join(differing)
                     if differing else ""))

    # (5) Tetrahedra, 1 against 2 ranks.
    for scheme in ("newmark", "generalized alpha"):
        rows = []
        for ranks in (1, 2):
            folder = "tet_%s_%d" % (scheme.split()[0], ranks)
            path = prm("bar_vibration.prm", folder, Scheme=scheme,
                       End_time="0.02", Time_step="1e-3")
            text = open(path).read().replace(
                "subsection Geometry\n",
                "subsection Geometry\n  set Cell type = simplex\n", 1)
            open(path, "w").write(text)
            run(path, ranks)
            rows.append(table(folder, "probes.csv"))
        scale = max(abs(r["u_x"]) for r in rows[0])
        difference = max(abs(a["u_x"] - b["u_x"])
                         for a, b in zip(*rows)) / scale
        check(len(rows[0]) == len(rows[1]) == 21 and difference < 1e-10,
              "%s on tetrahedra: 1 against 2 ranks, tip displacement "
              "difference / amplitude %.1e" % (scheme, difference))

    # (6) A spinning free body keeps its linear momentum.
    for scheme in ("newmark", "generalized alpha"):
        folder = "momentum_" + scheme.split()[0]
        out = run(prm("momentum_free_body_tet_3d.prm", folder, Scheme=scheme))
        line = [l for l in out.splitlines() if l.startswith("linear momentum")]
        change = float(line[0].split("change since t = 0:")[1].strip(" )")) \
            if line else float("inf")
        check(change < 1e-10 * 100, "%s: a free tetrahedral body's linear "
              "momentum (|p| ~ 130) changes by %.1e" % (scheme, change))


{"free_fall": free_fall, "free_fall_2d": lambda: free_fall_elements(2),
 "free_fall_3d": lambda: free_fall_elements(3),
 "time_axis": time_axis, "bar_period": bar_period, "energy": energy,
 "parallel": parallel, "restart": restart, "rest_shape": rest_shape,
 "second_order": second_order}[sys.argv[3]]()
if failures:
    sys.exit("%d check(s) failed" % len(failures))
print("all checks passed")
