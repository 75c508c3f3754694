#!/usr/bin/python3
"""Checks of contact with rigid obstacles (issue 19) against answers known in
advance.

Usage: check.py EXECUTABLE SOURCE_DIR CHECK

  resting     resting_block.prm: a block on a frictionless floor under
              gravity, static, on hexahedra (Q1), linear and quadratic
              tetrahedra (P1, P2: the barrier on P2 faces, whose vertices'
              lumped weights are positive only by HRZ lumping), P1 also on
              2 MPI ranks: the floor's total force on the block equals its
              weight rho g V (relative 1e-8, the solver's tolerance); it
              is vertical; the smallest gap lies in (0, d_hat) and within
              1 % of the closed form, the gap g = s d_hat at which the
              barrier's pressure -kappa b'(s) carries the bottom's pressure
              rho g H; the rollers carry no force; 2 ranks give the serial
              answer; a block that starts in the floor is refused on 2
              ranks with one message and exit status 1. The boundary
              fields of the output (contact_fields()): the gap at every
              node, the pressure of the barrier at each node's own gap,
              the active flag where it is positive, no friction traction;
              on hexahedra the pressures over the nodes' boundary areas add
              up to the weight; 2 ranks write the serial fields.
  thin_plate  thin_plate.prm: a block at 10 m/s against a plate 2 mm thick
              with steps of 10 cm of free flight (backward Euler): no
              bottom node ever reaches the plate's top although the free
              flight would carry the block through it in one step (the
              scheme's guess is clipped to the feasible step and the line
              search starts at it), the block stops within 2 d_hat of the
              plate, and the kinetic energy never exceeds its initial
              value (backward Euler dissipates in the collision).
  bounce      the same block against the floor at an angle (v = (3, -5)
              m/s): frictionless, the x momentum is kept to 1e-10; no
              step gains energy (kinetic + stored + barrier, the contact
              columns of statistics.csv); it touches, never crosses and
              comes off.
  indent      indent.prm: a rigid disc pressed 0.1 m into a block fixed at
              its bottom in 10 static steps of 1 cm (10 d_hat): no step is
              halved (the moving obstacle carries the nodes it touches into
              the step); the disc's force balances the support's reaction
              (1e-8); the smallest gap lies in (0, d_hat); the disc's work
              (trapezoid) matches the stored elastic and barrier energy
              within 1 %; with backward Euler the energy balance, which
              counts the moving obstacle's work, closes to 1 % of it.
  incline     incline.prm: a block on a floor under gravity tilted by 20
              degrees with lagged smoothed Coulomb friction: mu = 0 and
              0.2 < tan 20 slide with the steady acceleration g (sin 20 -
              mu cos 20) (0.2 %); mu = 0.5 sticks (u_x < 1 mm after 0.3 s,
              the creep below eps_v); the normal force is m g cos 20
              (1e-6); friction's work is dissipated and, sliding, the
              balance holds to backward Euler's own dissipation (5 % of
              the work); with Friction iterations = 4 (the lagging loop)
              mu = 0.2 slides with the same acceleration and the loop
              runs (friction_iterations > 0 in statistics.csv). The
              output's friction_traction at the nodes in contact is mu
              times contact_pressure against the slide (sliding), at most
              that (sticking), tangential, and zero elsewhere.
  squeeze     squeeze.prm: a soft disc of diameter 0.2 m falls through a
              slit 0.16 m wide (a 2D pipe), backward Euler with damping:
              no node ever reaches the walls, it squeezes through (cells
              folded at vertices on the way), comes out below and recovers
              its rest shape (stored energy below 1e-3 of its peak, no
              inverted cell).
  inexact     squeeze.prm with Nonlinear solver/Linear tolerance =
              eisenstat walker against the constant 1e-8: every
              iteration logs its forcing term (0.1 first, within [1e-8,
              0.1]); under 1.3 times the Newton iterations; the probes'
              paths within 1e-9 m while both runs take the same steps;
              it squeezes through, comes out and recovers as in squeeze.
              Fig. 10 on hexahedra to t = 0.01 s with a fresh AMG
              hierarchy for every tangent: under 0.6 times the CG
              iterations of the constant tolerance, at most 4 more Newton
              iterations, the same energy (1e-8).
  gear        resting_block.prm on a gear instead of the floor (12 teeth,
              its axis laid along x by the Axis entry, a tooth's tip line
              under the block's middle; 4 x 4 x 4 hexahedra so that nodes
              lie on it): the gear's vertical force is the weight
              (1e-8), its sideways force balances the y roller's (1e-6,
              the printed reaction's digits), the smallest gap lies in (0, d_hat), only nodes
              over the tip line touch (y = 0.5); with the axis left along
              z the gear would cut the block, which is refused.
  scenes      the paper's contact scenes (parameter_files/experiments/
              fig9_*, fig10_*, fig11_*) over their first steps, on
              tetrahedra and on hexahedra (4 hexahedra per tetrahedron of
              the same Gmsh script), serial and on 2 ranks: every run
              ends at its End time; the contact points are exactly the
              boundary's vertices (Euler's formula for the closed
              surfaces of Figs. 9 and 11); the ball scene touches the ground
              (with friction) within 0.1 s and 2 ranks give the serial
              contact energy, smallest gap and forces (1e-6).
  adaptive    indent.prm with a soft barrier (kappa = 1e3 Pa, E / 1000):
              its smallest gap falls below 1e-2 d_hat; with Adaptive
              barrier stiffness kappa follows the rule step by step (doubled
              for a step whose previous state's smallest gap was below 1e-2
              d_hat and below the one before; clamped at the maximum), the
              gap ends larger, the disc's force still balances the
              support's reaction (1e-8); a restart from the checkpoint of a
              step after a doubling continues the uninterrupted run (the
              checkpoint carries kappa); with backward Euler the energy
              balance closes to 1 % of the disc's work. A block clamped
              5e-6 m over a floor: kappa doubles once, and the barrier
              energy that adds at the unchanged state is booked as the
              step's work (1e-10, the digits of statistics.csv).
  sweep       strip.prm: a free strip 2 cm thick and a disc rising under
              it at 100 m/s, 10 cm per step (the disc's top passes the
              strip's top within the first step): the obstacles' sweep
              pushes the strip ahead of the disc, serial and on 2 ranks
              (the same probes, 1e-9 m), every row's smallest gap
              positive, its middle's bottom and top above the disc's top
              at every step; clamped at both ends (shorter, to 1 m of
              rise) the strip is stretched over the disc, never crossed;
              held by a Dirichlet bottom in the disc's way, the step is
              infeasible: exit 4 naming the point and the obstacle,
              FOLDER.partial left, no FOLDER.
  between     an obstacle smaller than the cells, between the contact
              points: strip.prm clamped, its cells 2 cm wide, under a disc
              of 3 cm radius at 100 m/s (before the check: exit 0, the
              disc above the strip at the end), serial and on 2 ranks,
              and plate.prm, a sphere of 3 cm under a clamped plate of
              10 cm cells that touches no node, on hexahedra and
              tetrahedra of degree 1 and 2: the obstacle's centre meets
              the contact surface, the steps halve and the run fails as
              infeasible (exit 4, one error line naming Contact/Obstacle
              1 and "passes between the contact points", FOLDER.partial
              left, no FOLDER), never a silent crossing. On the strip the
              rows kept end before the disc's centre reaches the strip's
              top.
  spin        indent.prm with the disc spinning at 100, 1e4 and 1e8 rad/s,
              frictionless: the resting disc's state (elastic energy to
              1e-10, reactions to 1e-8 of the load) in the same Newton
              iterations (only the surface's normal motion moves a node).
              With friction (mu = 0.3, the disc held at 2.5 cm depth and
              spinning at +-10 rad/s, the lagging loop to 1e-9): every
              node slides, so Coulomb's force along x equals mu times the
              barrier's vertical force (1e-6; t = n rotated by 90 degrees
              at every node), in the direction of the surface's motion.
  inside      inside.prm: a disc around an interior node of a square (no
              boundary point inside it) is refused naming the node; a
              smaller disc between the nodes, inside a cell, is refused
              as lying inside the body, serial and on 2 ranks (one line,
              exit 1); an obstacle whose centre runs away (-1e300 t^8) is
              refused at the step that reaches it, naming its Centre and
              the time, with the rows so far kept in FOLDER.partial.
  restart     the bounce with friction (mu = 0.3) and a checkpoint every
              step, stopped at t = 0.05 and continued with --restart to
              0.1: the probes and the contact columns are the
              uninterrupted run's.
"""
import math
import subprocess
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import check_tools  # noqa: E402
from check_tools import check, failures  # noqa: E402

EXE, SOURCE = sys.argv[1], sys.argv[2]


def prm(name, folder, **entries):
    return check_tools.make_prm(os.path.join(SOURCE, name), folder, **entries)


def barrier_derivative(s):
    return (1. - s) * (2. * math.log(s) - 1. / s + 1.)


def barrier_gap(pressure, kappa, d_hat):
    """The gap at which -kappa b'(g / d_hat) = pressure (bisection: -b' falls
    from +inf at 0 to 0 at 1)."""
    lo, hi = 1e-12, 1. - 1e-15
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if -kappa * barrier_derivative(mid) > pressure:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi) * d_hat


def contact_lines(out):
    m = re.search(r"contact: (\d+) \(boundary point, obstacle\) pairs "
                  r"within the activation distance, of (\d+) boundary "
                  r"points; smallest gap (\S+) m, barrier energy (\S+) J",
                  out)
    f = re.search(r"contact force of Obstacle 1 on the body: x (\S+) y (\S+)"
                  r"(?: z (\S+))?", out)
    force = [float(x) for x in f.groups() if x is not None]
    # Every component of every Dirichlet subsection's reaction, in order.
    reactions = [float(x)
                 for line in re.findall(r"reaction force on Dirichlet \d+:(.*)",
                                        out)
                 for x in re.findall(r"[xyz] (\S+)", line)]
    return int(m.group(1)), int(m.group(2)), float(m.group(3)), force, reactions


def resting():
    rho, g, H, V, kappa, d_hat = 1000., 9.81, 1., 1., 1e6, 1e-3
    weight = rho * g * V
    closed = barrier_gap(rho * g * H, kappa, d_hat)
    results, fields = {}, {}
    for name, cell, degree, ranks in (("hex", "tensor product", 1, 1),
                                      ("tet", "simplex", 1, 1),
                                      ("tet", "simplex", 1, 2),
                                      ("tetp2", "simplex", 2, 1)):
        folder = "%s_%d" % (name, ranks)
        path = prm("resting_block.prm", folder, Cell_type=cell,
                   Polynomial_degree=degree,
                   Write_fields="true" if degree == 1 else "false")
        out = check_tools.run(EXE, path, ranks)[1]
        active, points, gap, force, reactions = contact_lines(out)
        results[folder] = (gap, force)
        if degree == 1:
            fields[folder] = contact_fields(folder, name, ranks, kappa,
                                            d_hat, gap, active, weight)
        check(abs(force[-1] - weight) < 1e-8 * weight and
              max(abs(x) for x in force[:-1]) < 1e-8 * weight,
              "%s on %d rank(s): the floor's force (%s) N against the weight "
              "%.1f N" % (name if degree == 1 else "P2 tetrahedra", ranks,
                          ", ".join("%.10g" % x for x in force), weight))
        check(0. < gap < d_hat and abs(gap - closed) < 1e-2 * closed,
              "%s on %d rank(s): smallest gap %.6e m in (0, d_hat) and "
              "within 1 %% of the closed form %.6e m (%d of %d points active)"
              % (name, ranks, gap, closed, active, points))
        check(all(abs(r) < 1e-6 * weight for r in reactions),
              "%s on %d rank(s): the rollers carry %s N"
              % (name, ranks, ", ".join("%.1e" % r for r in reactions)))
    # A block that starts in the floor, on 2 ranks: one message naming the
    # obstacle and the point, exit status 1 (no hang: the check is
    # collective).
    status, out, err = check_tools.run(
        EXE, os.path.join(SOURCE, "bad_initial_penetration.prm"), 2,
        allowed=(1,))
    lines = [l for l in err.splitlines() if "error:" in l]
    check(status == 1 and len(lines) == 1 and
          "Contact/Obstacle 1: the node" in lines[0],
          "initial penetration on 2 ranks: exit %d, %s" % (status, lines))
    (g1, f1), (g2, f2) = results["tet_1"], results["tet_2"]
    check(abs(g1 - g2) < 1e-12 and abs(f1[-1] - f2[-1]) < 1e-8 * weight,
          "tetrahedra: 1 and 2 ranks agree (gaps %.12e, %.12e m)" % (g1, g2))
    one, two = fields["tet_1"], fields["tet_2"]
    check(one.keys() == two.keys() and
          all(abs(a - b) <= 1e-5 * max(1., abs(a))
              for x in one for a, b in zip(one[x], two[x])),
          "tetrahedra: the contact fields of 2 ranks are the serial ones at "
          "all %d nodes" % len(one))


def contact_fields(folder, name, ranks, kappa, d_hat, gap, active, weight):
    """The contact fields of the last output of a resting block on the
    floor z < 0 (ContactModel::output_fields()): contact_gap is z + u_z at
    every node, its smallest value the printed smallest gap; the pressure
    is kappa (-b'(g / d_hat)) of the node's own gap where g < d_hat,
    exactly there contact_active is 1 (as many nodes as printed active),
    elsewhere both are 0; no friction. On the hexahedra (3 x 3 x 3 cells of
    a unit cube) the pressures weighted by the nodes' shares of the
    boundary area (a quarter of every boundary face at the node) add up to
    the weight. Returns the fields by node (float32 in the file)."""
    stem = sorted(f for f in os.listdir(folder) if f.endswith(".pvtu"))[-1]
    points, f = check_tools.read_vtu(os.path.join(folder, stem))
    nodes = {}
    for i, x in enumerate(points):
        nodes[tuple(round(c, 5) for c in x)] = (
            f["contact_gap"][i][0], f["contact_pressure"][i][0],
            f["contact_active"][i][0]) + f["friction_traction"][i] + \
            f["displacement"][i] + (x[2],)
    bad = []
    for x, (g, p, a, fx, fy, fz, ux, uy, uz, z) in nodes.items():
        closed = -kappa * barrier_derivative(g / d_hat) if g < d_hat else 0.
        if not (abs(g - (z + uz)) < 2e-7 and abs(p - closed) < 1e-5 *
                max(closed, 1.) and a == (1. if g < d_hat else 0.) and
                fx == fy == fz == 0.):
            bad.append((x, g, p, a))
    n_active = sum(1 for v in nodes.values() if v[2] == 1.)
    smallest = min(v[0] for v in nodes.values())
    check(not bad and n_active == active and
          abs(smallest - gap) < 1e-6 * gap,
          "%s on %d rank(s): contact_gap = z + u_z, contact_pressure = "
          "kappa (-b'(g/d_hat)), contact_active at %d nodes (printed %d), "
          "smallest gap %.7e m (printed %.7e), no friction traction; "
          "%d nodes wrong%s" % (name, ranks, n_active, active, smallest, gap,
                                len(bad), ": %s" % bad[:3] if bad else ""))
    if name == "hex":
        def share(x):
            # Boundary faces at a node of the unit cube's 3 x 3 grid (z
            # shifted by 0.5 mm): per direction, 1 face across a side
            # plane the node lies on, 2 along one.
            on = [abs(c - lo) < 1e-5 or abs(c - lo - 1.) < 1e-5
                  for c, lo in zip(x, (0., 0., 5e-4))]
            faces = sum((1 if on[(d + 1) % 3] else 2) *
                        (1 if on[(d + 2) % 3] else 2)
                        for d in range(3) if on[d])
            return faces / 9. / 4.
        total = sum(share(x) * v[1] for x, v in nodes.items())
        check(abs(total - weight) < 1e-5 * weight,
              "hex: the pressure times each node's share of the boundary "
              "area adds up to %.6f N, the weight %.1f N" % (total, weight))
    return nodes


def thin_plate():
    plate_top, d_hat, v0, dt = 0.001, 1e-3, 10., 0.01
    out = check_tools.run(EXE, prm("thin_plate.prm", "plate"))[1]
    probes = check_tools.table("plate", "probes.csv")
    stats = check_tools.table("plate", "statistics.csv")
    bottom = [0.05 + r["u_y"] for r in probes]
    check(v0 * dt > 0.05 + plate_top,
          "free flight would carry the block %.2f m per step, through the "
          "plate" % (v0 * dt))
    check(min(bottom) > plate_top,
          "no bottom probe reaches the plate's top (lowest %.6f m above %.3f)"
          % (min(bottom), plate_top))
    check(min(bottom) < plate_top + 2. * d_hat,
          "the block stops at the plate (lowest bottom %.2e m above it)"
          % (min(bottom) - plate_top))
    kinetic = [r["kinetic_energy"] for r in stats]
    check(max(kinetic[1:]) < kinetic[0],
          "the kinetic energy never exceeds its initial %.1f J (largest "
          "after the start %.1f J)" % (kinetic[0], max(kinetic[1:])))
    active, points, gap, force, reactions = contact_lines(out)
    check(gap > 0., "every contact point clear at the end (smallest gap "
          "%.3e m)" % gap)


def bounce():
    """thin_plate.prm against the floor y < 0 at an angle: frictionless, so
    no force along x (the x momentum is kept to round-off), and backward
    Euler never gains energy (kinetic + stored + barrier at most the
    initial kinetic energy at every step)."""
    out = check_tools.run(EXE, prm("thin_plate.prm", "bounce",
                                   Shape="half-space", Half_sizes=None, Velocity="3; -5",
                                   End_time="0.1"))[1]
    stats = check_tools.table("bounce", "statistics.csv")
    probes = check_tools.table("bounce", "probes.csv")
    m = re.search(r"linear momentum: x (\S+) y (\S+)", out)
    px = float(m.group(1))
    mass = 1000. * 0.2 * 0.2
    check(abs(px - 3. * mass) < 1e-10 * 3. * mass,
          "the x momentum is kept: %.12e against %.12e" % (px, 3. * mass))
    total = [r["kinetic_energy"] + r["elastic_energy"] + r["contact_energy"]
             for r in stats]
    check(all(e <= total[0] * (1. + 1e-12) for e in total),
          "no step gains energy (largest total %.6e J, initial %.6e J)"
          % (max(total), total[0]))
    bottom = min(0.05 + r["u_y"] for r in probes)
    vy = stats[-1]
    check(bottom > 0. and max(r["active_contacts"] for r in stats) > 0,
          "the block touched the floor (lowest bottom %.2e m, at most %d "
          "points active) and never crossed it"
          % (bottom, max(r["active_contacts"] for r in stats)))
    # It bounced: the bottom probe moves up at the end.
    check(probes[-1]["v_y"] > 0., "it comes off the floor (v_y = %.3f m/s "
          "at the end)" % probes[-1]["v_y"])


def restart():
    """The bounce with friction (mu = 0.3) stopped at t = 0.05 (a
    checkpoint every step) and continued with --restart to 0.1 gives the
    uninterrupted run's probes: the lagged friction state is a function of
    the step's start, which the checkpoint holds."""
    check_tools.run(EXE, prm("thin_plate.prm", "whole", Shape="half-space", Half_sizes=None,
                             Velocity="3; -5", End_time="0.1",
                             Friction_coefficient="0.3"))
    path = prm("thin_plate.prm", "half", Shape="half-space", Half_sizes=None,
               Velocity="3; -5", End_time="0.05", Friction_coefficient="0.3")
    text = open(path).read().replace(
        "subsection Output\n", "subsection Output\n  set Checkpoint interval = 1\n", 1)
    open(path, "w").write(text)
    check_tools.run(EXE, path)
    # The folder at t = 0.05, for the restart with a smaller step below
    # (the copies of an earlier run of this check removed first).
    for old in ("half_at_005", "smaller", "smaller.partial"):
        shutil.rmtree(old, ignore_errors=True)
    shutil.copytree("half", "half_at_005")
    open(path, "w").write(text.replace("set End time  = 0.05",
                                       "set End time  = 0.1"))
    result = subprocess.run([EXE, "--restart", "half", path],
                            capture_output=True, text=True)
    check(result.returncode == 0, "--restart half exits 0%s"
          % ("" if result.returncode == 0 else ": " + result.stderr[-400:]))
    a = check_tools.table("whole", "probes.csv")
    b = check_tools.table("half", "probes.csv")
    difference = max(abs(x[k] - y[k]) for x, y in zip(a, b) for k in x)
    check(len(a) == len(b) and difference < 1e-12,
          "restarted and uninterrupted probes agree (%d and %d rows, largest "
          "difference %.1e)" % (len(a), len(b), difference))
    sa = check_tools.table("whole", "statistics.csv")
    sb = check_tools.table("half", "statistics.csv")
    gaps = max(abs(x["min_gap"] - y["min_gap"]) for x, y in zip(sa, sb))
    check(len(sa) == len(sb) and gaps < 1e-15,
          "and their contact columns (largest min_gap difference %.1e)" % gaps)
    # The 2D defaults spelled out (Centre = 0; 0 and Axis = 0, 1 are what
    # the declared 0; 0; 0 and 0, 0, 1 mean in 2D), and a Time step halved: the same problem, continued on a time
    # axis that starts anew at the checkpoint's time.
    spelled = text.replace("set End time  = 0.05", "set End time  = 0.1").replace(
        "set Time step = 0.01", "set Time step = 0.005").replace(
        "    set Shape      = half-space\n",
        "    set Shape      = half-space\n    set Centre = 0; 0\n"
        "    set Axis = 0, 1\n").replace(
        "set Output folder = half", "set Output folder = smaller")
    assert "set Centre = 0; 0" in spelled and "Time step = 0.005" in spelled
    open("smaller.prm", "w").write(spelled)
    # Its checkpoint of t = 0.05 (step 5), as the killed run left it.
    shutil.copytree("half_at_005", "smaller.partial")
    result = subprocess.run([EXE, "--restart", "smaller.partial",
                             "smaller.prm"], capture_output=True, text=True)
    rows = check_tools.table("smaller", "statistics.csv") \
        if result.returncode == 0 else []
    times = [r["time"] for r in rows if r["time"] > 0.05 + 1e-12]
    expected = [0.05 + 0.005 * k for k in range(1, 11)]
    check(result.returncode == 0 and "the time axis starts anew at t = "
          "5.000e-02" in result.stdout and len(times) == 10 and
          max(abs(a - b) for a, b in zip(times, expected)) < 1e-15,
          "--restart with the 2D defaults spelled out and Time step = 0.005: "
          "exit %d, %d steps after t = 0.05 at 0.05 + k 0.005 (%s)%s"
          % (result.returncode, len(times), ", ".join("%.4g" % t for t in times),
             "" if result.returncode == 0 else ": " + result.stderr[-300:]))


def indent():
    """indent.prm: a disc moved 1 cm per static step into a block fixed at
    its bottom."""
    out = check_tools.run(EXE, prm("indent.prm", "indent"))[1]
    stats = check_tools.table("indent", "statistics.csv")
    steps = [r["dt"] for r in stats[1:]]
    check(len(steps) == 10 and all(abs(dt - 0.1) < 1e-12 for dt in steps),
          "10 steps of 0.1, none halved (the predictor carries the touching "
          "nodes with the disc; without it the steps were 1/16 of that)")
    active, points, gap, force, reactions = contact_lines(out)
    check(abs(force[1] + reactions[1]) < 1e-8 * abs(force[1]) and
          abs(force[0]) < 1e-8 * abs(force[1]),
          "equilibrium: the disc's force %.10e N against the support's "
          "reaction %.10e N" % (force[1], reactions[1]))
    check(0. < gap < 1e-3 and active >= 3,
          "smallest gap %.3e m in (0, d_hat), %d points active" % (gap, active))
    # The work of the disc (trapezoid over the steps; the force of the
    # unsolved initial state is left out: it starts at 0) against the
    # energy stored at the end, elastic and barrier: the contact forces are
    # the gradient of that energy.
    work = 0.5 * 0.01 * (0. - stats[1]["contact_force_1_y"])
    for a, b in zip(stats[1:], stats[2:]):
        work += 0.5 * 0.01 * -(a["contact_force_1_y"] + b["contact_force_1_y"])
    stored = stats[-1]["elastic_energy"] + stats[-1]["contact_energy"]
    check(abs(work - stored) < 1e-2 * stored,
          "the disc's work %.2f J against the stored energy %.2f J"
          % (work, stored))
    # The same with inertia (backward Euler), the disc starting 1.5 d_hat
    # away: the energy balance counts the disc's work on the body (its
    # force times the displacement of its material point at each node,
    # trapezoidal rule) against the stored, barrier and kinetic energy.
    out = check_tools.run(EXE, prm("indent.prm", "indent_be",
                                   Scheme="backward euler",
                                   Centre="0.5; 1.5015 - 0.1*t"))[1]
    m = re.search(r"work of loads and boundaries (\S+), dissipated by "
                  r"damping (\S+), balance error (\S+)", out)
    work, error = float(m.group(1)), float(m.group(3))
    check(work > 1000. and abs(error) < 1e-2 * work,
          "backward Euler: the disc's work %.2f J, balance error %.3f J"
          % (work, error))
    # A motion that is not finite from t = 0.25 on, on 2 ranks (one of
    # which may hold no contact point): one message, exit status 1.
    status, out, err = check_tools.run(
        EXE, os.path.join(SOURCE, "bad_motion_not_finite.prm"), 2,
        allowed=(1,))
    lines = [l for l in err.splitlines() if "error:" in l]
    check(status == 1 and len(lines) == 1 and
          "Contact/Obstacle 1: the motion is not finite at t = 0.3" in lines[0],
          "a motion not finite from t = 0.25 on 2 ranks: exit %d, %s"
          % (status, lines))


def adaptive_prm(folder, adaptive, maximum="0", scheme="static",
                 centre="0.5; 1.5005 - 0.1*t", end="1", checkpoint=False):
    """indent.prm with kappa = 1e3 Pa and the entries of Adaptive barrier
    stiffness."""
    path = prm("indent.prm", folder, Scheme=scheme, Centre=centre,
               End_time=end)
    text = open(path).read().replace(
        "  set Activation distance = 1e-3\n",
        "  set Activation distance = 1e-3\n  set Barrier stiffness = 1e3\n"
        "  set Adaptive barrier stiffness = %s\n"
        "  set Maximum barrier stiffness = %s\n" % (adaptive, maximum), 1)
    if checkpoint:
        text = text.replace("subsection Output\n",
                            "subsection Output\n  set Checkpoint interval = 1\n", 1)
    open(path, "w").write(text)
    return path


def frozen_prm(folder):
    """A 2D block clamped on all sides 5e-6 m over a floor (d_hat = 1e-3,
    kappa 1e3 Pa, adaptive), three static steps."""
    text = ("set Dimension = 2\n"
            "subsection Geometry\n  set Generator = box\n"
            "  set Lower corner = 0, 0\n  set Upper corner = 1, 1\n"
            "  set Subdivisions = 2, 2\nend\n"
            "subsection Material\n  set Young's modulus = 1e6\nend\n"
            "subsection Boundary conditions\n  subsection Dirichlet 1\n"
            "    set Boundary ids = 0, 1, 2, 3\n  end\nend\n"
            "subsection Contact\n  set Number of obstacles = 1\n"
            "  set Activation distance = 1e-3\n  set Barrier stiffness = 1e3\n"
            "  set Adaptive barrier stiffness = true\n"
            "  subsection Obstacle 1\n    set Centre = 0; -5e-6\n  end\nend\n"
            "subsection Time integration\n  set Scheme = static\n"
            "  set End time = 0.3\n  set Time step = 0.1\nend\n"
            "subsection Output\n  set Output folder = %s\n"
            "  set Write fields = false\n  set Timer summary = false\nend\n"
            % folder)
    open(folder + ".prm", "w").write(text)
    return folder + ".prm"


def adaptive():
    """Adaptive barrier stiffness on the indentation with a soft barrier."""
    d_hat, fraction = 1e-3, 1e-2
    check_tools.run(EXE, adaptive_prm("fixed", "false"))
    fixed = check_tools.table("fixed", "statistics.csv")
    check(fixed[-1]["min_gap"] < fraction * d_hat and
          all(r["barrier_stiffness"] == 1e3 for r in fixed),
          "kappa fixed at 1e3 Pa: the smallest gap ends at %.3e m, below "
          "1e-2 d_hat" % fixed[-1]["min_gap"])

    def follows_rule(stats, maximum):
        """kappa of row i from the gaps of rows i - 1 and i - 2."""
        kappa, before, ok = 1e3, float("inf"), True
        for previous, row in zip(stats, stats[1:]):
            gap = previous["min_gap"]
            if gap < fraction * d_hat and gap < before:
                kappa = min(2 * kappa, maximum)
            before = gap
            ok = ok and row["barrier_stiffness"] == kappa
        return ok, kappa

    out = check_tools.run(EXE, adaptive_prm("adaptive", "true"))[1]
    stats = check_tools.table("adaptive", "statistics.csv")
    ok, kappa = follows_rule(stats, 1e7)
    check(ok and kappa > 1e3,
          "adaptive: kappa follows the rule step by step, %s Pa at the end"
          % [r["barrier_stiffness"] for r in stats[1:]][-1])
    check(stats[-1]["min_gap"] > fixed[-1]["min_gap"],
          "adaptive: the smallest gap ends at %.3e m, above the fixed "
          "kappa's %.3e m" % (stats[-1]["min_gap"], fixed[-1]["min_gap"]))
    active, points, gap, force, reactions = contact_lines(out)
    check(abs(force[1] + reactions[1]) < 1e-8 * abs(force[1]),
          "adaptive: the disc's force %.10e N against the support's "
          "reaction %.10e N (the final report at the last step's kappa)"
          % (force[1], reactions[1]))
    check_tools.run(EXE, adaptive_prm("clamped", "true", maximum="1500"))
    clamped = check_tools.table("clamped", "statistics.csv")
    ok, kappa = follows_rule(clamped, 1500.)
    check(ok and kappa == 1500.,
          "Maximum barrier stiffness = 1500: kappa clamped there (%s)"
          % sorted(set(r["barrier_stiffness"] for r in clamped)))

    # The checkpoint of step 6 (after the doubling before step 5) and a
    # restart to the end.
    path = adaptive_prm("half", "true", end="0.6", checkpoint=True)
    check_tools.run(EXE, path)
    text = open(path).read().replace("set End time  = 0.6",
                                     "set End time  = 1", 1)
    open(path, "w").write(text)
    result = subprocess.run([EXE, "--restart", "half", path],
                            capture_output=True, text=True)
    check(result.returncode == 0, "--restart half exits 0%s"
          % ("" if result.returncode == 0 else ": " + result.stderr[-400:]))
    half = check_tools.table("half", "statistics.csv")
    worst = max(abs(x[k] - y[k]) / max(abs(x[k]), 1e-300)
                for x, y in zip(stats, half)
                for k in ("min_gap", "barrier_stiffness", "contact_energy",
                          "external_work", "contact_force_1_y"))
    same_kappa = all(x["barrier_stiffness"] == y["barrier_stiffness"]
                     for x, y in zip(stats, half))
    # (The restart builds its AMG hierarchy afresh: its solves differ
    # within the solver's tolerance.)
    check(len(half) == len(stats) and same_kappa and worst < 1e-9,
          "the restart from step 6 continues the uninterrupted run: the same "
          "kappa in every row, %d and %d rows, largest relative difference "
          "%.1e" % (len(half), len(stats), worst))

    # A clamped block 5 micrometres over a floor (s = 5e-3): kappa doubles
    # once, before step 1 (the gap never shrinks after), and the barrier
    # energy it adds at the unchanged state is the work of the step.
    check_tools.run(EXE, frozen_prm("frozen"))
    frozen = check_tools.table("frozen", "statistics.csv")
    b0 = frozen[0]["contact_energy"]
    check([r["barrier_stiffness"] for r in frozen] == [1e3, 2e3, 2e3, 2e3] and
          abs(frozen[1]["contact_energy"] - 2 * b0) < 1e-10 * b0 and
          abs(frozen[1]["external_work"] - b0) < 1e-10 * b0 and
          abs(frozen[-1]["external_work"] - b0) < 1e-10 * b0,
          "a frozen state: kappa %s, barrier energy %.6e J then %.6e J, the "
          "work booked %.6e J" % ([r["barrier_stiffness"] for r in frozen], b0,
                                  frozen[1]["contact_energy"],
                                  frozen[-1]["external_work"]))

    # Backward Euler, the disc from 1.5 d_hat away.
    out = check_tools.run(EXE, adaptive_prm(
        "adaptive_be", "true", scheme="backward euler",
        centre="0.5; 1.5015 - 0.1*t"))[1]
    stats = check_tools.table("adaptive_be", "statistics.csv")
    ok, kappa = follows_rule(stats, 1e7)
    m = re.search(r"work of loads and boundaries (\S+), dissipated by "
                  r"damping (\S+), balance error (\S+)", out)
    work, error = float(m.group(1)), float(m.group(3))
    check(ok and kappa > 1e3 and abs(error) < 1e-2 * work,
          "backward Euler, adaptive (kappa %g Pa at the end): the disc's "
          "work %.2f J, balance error %.3f J" % (kappa, work, error))


def incline():
    """incline.prm: a block on a floor with friction under gravity tilted
    by 20 degrees, backward Euler."""
    theta, g, dt, mass = math.radians(20.), 9.81, 0.01, 1000. * 0.2 * 0.2
    for mu, lagging in ((0., 1), (0.2, 1), (0.5, 1), (0.2, 4)):
        folder = "mu_%g_%d" % (mu, lagging)
        out = check_tools.run(EXE, prm("incline.prm", folder,
                                       Friction_coefficient=mu,
                                       Friction_iterations=lagging,
                                       Write_fields="true"))[1]
        friction_field(folder, mu, math.tan(theta))
        if lagging > 1:
            stats = check_tools.table(folder, "statistics.csv")
            loops = sum(r["friction_iterations"] for r in stats)
            check(loops >= len(stats) - 1,
                  "mu = %g with the lagging loop: %d lag updates in %d steps"
                  % (mu, loops, len(stats) - 1))
        probes = check_tools.table(folder, "probes.csv")
        active, points, gap, force, reactions = contact_lines(out)
        weight = mass * g * math.cos(theta)
        check(abs(force[1] - weight) < 1e-6 * weight and
              abs(force[0]) < 1e-6 * weight,
              "mu = %g: the floor's normal force %.8f N against m g cos 20 = "
              "%.8f N, no tangential barrier force" % (mu, force[1], weight))
        if mu < math.tan(theta):
            # The steady acceleration over the last 10 steps (the first
            # ones carry the block's elastic transient).
            a = (probes[-1]["v_x"] - probes[-11]["v_x"]) / (10 * dt)
            closed = g * (math.sin(theta) - mu * math.cos(theta))
            check(abs(a - closed) < 2e-3 * closed,
                  "mu = %g < tan 20: slides with a = %.5f m/s^2 against g "
                  "(sin 20 - mu cos 20) = %.5f" % (mu, a, closed))
        else:
            ux, vx = probes[-1]["u_x"], probes[-1]["v_x"]
            check(abs(ux) < 1e-3 and abs(vx) < 1e-3,
                  "mu = %g > tan 20: sticks (u_x = %.2e m after 0.3 s, v_x "
                  "= %.2e m/s below eps_v = 1e-3: the smoothed creep)"
                  % (mu, ux, vx))
        m = re.search(r"work of loads and boundaries (\S+), dissipated by "
                      r"damping (\S+)(?:, dissipated by friction (\S+))?, "
                      r"balance error (\S+)", out)
        work, damping, error = (float(m.group(i)) for i in (1, 2, 4))
        dissipated = float(m.group(3)) if m.group(3) else 0.
        # Friction's dissipation is its own line and column, the sum of
        # the steps' friction work; damping's stays zero.
        stats = check_tools.table(folder, "statistics.csv")
        column = stats[-1]["friction_dissipation"]
        summed = sum(r["friction_work"] for r in stats)
        check(damping == 0. and (m.group(3) is not None) == (mu > 0.) and
              abs(column - dissipated) <= 1e-6 * abs(dissipated) and
              abs(summed - column) <= 1e-9 * max(column, 1e-300) + 1e-12,
              "mu = %g: dissipated by friction %.6e J (the column "
              "friction_dissipation %.6e J, the steps' friction_work summed "
              "%.6e J), by damping %g J" % (mu, dissipated, column, summed,
                                             damping))
        # Backward Euler's own dissipation of a uniformly accelerated
        # body, m a^2 dt^2 n / 2 (0.68 J frictionless), is the balance
        # error left.
        sliding = mu < math.tan(theta)
        check((dissipated > 0.) == (mu > 0.) and
              (not sliding or abs(error) < 0.05 * work),
              "mu = %g: friction's work %.4f J is dissipated, balance error "
              "%.4f J of %.4f J%s" % (mu, dissipated, error, work,
                                      "" if sliding else " (sticking: the "
                                      "elastic transient's)"))


def friction_field(folder, mu, tan_theta):
    """The friction traction at the last output of the incline (the floor
    y < 0, sliding down along +x): at every node in contact, sliding, it
    is mu times the contact pressure against the slide (1 %: the pressure
    lagged from the step's start), sticking at most that; tangential
    (y component 0); zero off contact and without friction."""
    stem = sorted(f for f in os.listdir(folder) if f.endswith(".pvtu"))[-1]
    points, f = check_tools.read_vtu(os.path.join(folder, stem))
    bad, n = [], 0
    for i in range(len(points)):
        p, (fx, fy, _) = f["contact_pressure"][i][0], f["friction_traction"][i]
        if p == 0.:
            if fx != 0. or fy != 0.:
                bad.append((points[i], p, fx, fy))
            continue
        n += 1
        ok = fy == 0. and fx <= 0. and (
            abs(-fx - mu * p) < 1e-2 * mu * p if mu < tan_theta else
            -fx <= mu * p * (1. + 1e-2))
        if not ok and mu > 0.:
            bad.append((points[i], p, fx, fy))
        elif mu == 0. and fx != 0.:
            bad.append((points[i], p, fx, fy))
    check(n > 0 and not bad,
          "mu = %g: the friction traction at %d patch nodes in contact is "
          "%s mu times the pressure, against the slide, tangential; "
          "%d wrong%s" % (mu, n, "exactly" if mu < tan_theta else "at most",
                          len(bad), ": %s" % bad[:3] if bad else ""))


def squeeze():
    """squeeze.prm: a disc through a slit narrower than itself."""
    check_tools.run(EXE, prm("squeeze.prm", "squeeze"))
    squeeze_checks(check_tools.table("squeeze", "statistics.csv"),
                   check_tools.table("squeeze", "probes.csv"), "")


def squeeze_checks(stats, probes, label):
    """The squeeze's checks on its statistics and probes."""
    peak = max(r["elastic_energy"] for r in stats)
    folded = max(r["inverted_at_vertices"] for r in stats)
    check(min(r["min_gap"] for r in stats) > 0.,
          label + "no node ever reaches the walls (smallest gap over the run %.2e m)"
          % min(r["min_gap"] for r in stats))
    check(peak > 10. and max(r["active_contacts"] for r in stats) > 0,
          label + "it squeezes through the slit 0.16 m wide (diameter 0.2 m): peak "
          "stored energy %.1f J, up to %d cells folded at a vertex"
          % (peak, folded))
    top = [r for r in probes if r["probe"] == 2][-1]
    check(0.1 + top["u_y"] < -0.25,
          label + "it comes out below the slit (its top at y = %.3f m, the slit's "
          "bottom at -0.25 m)" % (0.1 + top["u_y"]))
    last = stats[-1]
    check(last["elastic_energy"] < 1e-3 * peak and
          last["inverted_cells"] == 0 and last["inverted_at_vertices"] == 0,
          label + "and recovers its rest shape: stored energy %.2e J (peak %.1f J), "
          "no cell inverted at a quadrature point or vertex"
          % (last["elastic_energy"], peak))


def inexact():
    """The inexact Newton against the constant tolerance: squeeze.prm, and
    the first steps of Fig. 10 on hexahedra."""
    # CG, not the default's KLU for this small tangent: the inexact Newton
    # only changes iterative solves.
    cg = "subsection Linear solver\n  set Type = cg\nend\n"
    open(prm("squeeze.prm", "constant"), "a").write(cg)
    check_tools.run(EXE, "constant.prm")
    path = prm("squeeze.prm", "inexact")
    open(path, "a").write(cg + "subsection Nonlinear solver\n"
                          "  set Linear tolerance = eisenstat walker\n"
                          "  set Iteration log = true\nend\n")
    out = check_tools.run(EXE, path)[1]
    fixed = check_tools.table("constant", "statistics.csv")
    loose = check_tools.table("inexact", "statistics.csv")
    etas = [float(e) for e in re.findall(r"  eta (\S+)", out)]
    newton = [sum(r["newton_iterations"] for r in t) for t in (fixed, loose)]
    # (Iterations of failed attempts, before a step is halved, are logged
    # but not counted in statistics.csv.)
    check(len(etas) >= newton[1] and etas[0] == 0.1 and
          all(1e-8 <= e <= 0.1 for e in etas) and min(etas) < 1e-3,
          "eisenstat walker: a forcing term in every iteration's log line "
          "(%d lines, %d iterations of accepted steps), 0.1 first, within "
          "[1e-8, 0.1] (smallest %.1e)" % (len(etas), newton[1], min(etas)))
    check(abs(loose[-1]["time"] - fixed[-1]["time"]) < 1e-12 and
          newton[1] < 1.3 * newton[0],
          "the squeeze to t = %g s in %d steps (constant: %d), %d Newton "
          "iterations against %d" % (loose[-1]["time"], len(loose),
                                     len(fixed), newton[1], newton[0]))
    # The same trajectory while the two runs take the same steps (each
    # step converged to the same nonlinear tolerance); a step halved in one
    # run and not the other shifts the time grid by half a step.
    same = 0
    while (same < min(len(fixed), len(loose)) and
           abs(fixed[same]["time"] - loose[same]["time"]) < 1e-12):
        same += 1
    probes = [check_tools.table(f, "probes.csv") for f in ("constant",
                                                          "inexact")]
    worst = max(abs(a[k] - b[k]) for a, b in zip(*probes)
                if a["step"] < same for k in ("u_x", "u_y"))
    check(same >= 50 and worst < 1e-9,
          "the same path over the first %d steps (to t = %g s, in the "
          "slit): probe displacements within %.1e m"
          % (same, fixed[same - 1]["time"], worst))
    squeeze_checks(loose, probes[1], "eisenstat walker: ")

    # CG iterations: the 2D squeeze's AMG solves in one iteration; Fig. 10
    # on hexahedra (20349 DoFs) over its first 4 steps, a fresh hierarchy
    # for every tangent so that the counts measure the forcing terms alone.
    experiments = os.path.join(SOURCE, "..", "..", "parameter_files",
                               "experiments")
    shutil.copy(os.path.join(experiments, "fig10_character.geo"),
                "fig10_character.geo")
    totals = {}
    for forcing in ("constant", "eisenstat walker"):
        folder = "fig10_" + forcing.split()[0]
        path = check_tools.make_prm(
            os.path.join(experiments,
                         "fig10_gears_character_neo_hookean_c2.prm"), folder,
            Mesh_file="fig10_character.geo",
            Script_cell_type="tensor product", End_time=0.01,
            Output_interval=1000, Linear_tolerance=forcing)
        open(path, "a").write("subsection Linear solver\n"
                              "  set Reuse preconditioner = false\nend\n")
        check_tools.run(EXE, path)
        totals[forcing] = check_tools.table(folder, "statistics.csv")
    fixed, loose = totals["constant"], totals["eisenstat walker"]
    linear = [sum(r["linear_iterations"] for r in t) for t in (fixed, loose)]
    newton = [sum(r["newton_iterations"] for r in t) for t in (fixed, loose)]
    energy = [t[-1]["elastic_energy"] + t[-1]["kinetic_energy"]
              for t in (fixed, loose)]
    check(linear[1] < 0.6 * linear[0] and newton[1] <= newton[0] + 4 and
          abs(energy[1] - energy[0]) < 1e-8 * abs(energy[0]),
          "Fig. 10 on hexahedra to t = 0.01 s: %d CG iterations against %d, "
          "%d Newton iterations against %d, the same energy (%.10e J, "
          "%.10e J)" % (linear[1], linear[0], newton[1], newton[0],
                        energy[1], energy[0]))


def gear():
    rho, g, V, d_hat = 1000., 9.81, 1., 1e-3
    weight = rho * g * V
    base = open(os.path.join(SOURCE, "resting_block.prm")).read()
    gear_text = """subsection Contact
  set Number of obstacles = 1
  set Activation distance = 1e-3
  subsection Obstacle 1
    set Shape        = gear
    set Radius       = 0.5
    set Tooth height = 0.05
    set Teeth        = 12
    set Half length  = 2
    set Axis         = %s
    # The frame's first axis points down: the tip at a = pi is on top.
    set Centre       = 0.5; 0.5; -0.55
  end
end
"""
    results = []
    for axis, allowed in (("1, 0, 0", (0,)), ("0, 0, 1", (1,))):
        text = base.replace("""subsection Contact
  set Number of obstacles = 1
  set Activation distance = 1e-3
end
""", gear_text % axis).replace("Subdivisions = 3, 3, 3",
                                "Subdivisions = 4, 4, 4")
        folder = "gear_" + axis.replace(", ", "")
        text = text.replace("subsection Output\n", "subsection Output\n"
                            "  set Output folder = %s\n" % folder)
        open(folder + ".prm", "w").write(text)
        results.append(check_tools.run(EXE, folder + ".prm", 1,
                                       allowed=allowed))
    out = results[0][1]
    active, points, gap, force, reactions = contact_lines(out)
    # The curved tooth tip (radius 3.9 cm) under nodes that Poisson's
    # expansion moved off its crest pushes sideways too: the y roller
    # balances that part.
    check(abs(force[2] - weight) < 1e-8 * weight and
          abs(force[0]) < 1e-8 * weight and
          abs(force[1] + reactions[1]) < 1e-6 * weight,
          "on the gear: its force (%s) N against the weight %.1f N, its y "
          "part balanced by the y roller's %.6g N"
          % (", ".join("%.10g" % x for x in force), weight, reactions[1]))
    check(0. < gap < d_hat and 0 < active <= 5 * 5,
          "on the gear: smallest gap %.6e m in (0, d_hat), %d points touch"
          % (gap, active))
    status, out, err = results[1]
    check(status == 1 and "Contact/Obstacle 1: the node" in err,
          "the gear with its axis along z cuts the block: refused, exit %d"
          % status)


def scenes():
    experiments = os.path.join(SOURCE, "..", "..", "parameter_files",
                               "experiments")
    for geo in ("fig7_character.geo", "fig10_character.geo", "fig11_fish.geo"):
        shutil.copy(os.path.join(experiments, geo), geo)
    summaries, counts = {}, {}
    for name, geo, end in (
            ("fig9_ball_character_neo_hookean_c1", "fig7_character.geo", 0.1),
            ("fig10_gears_character_neo_hookean_c2", "fig10_character.geo",
             0.01),
            ("fig11_fish_tube_neo_hookean_c1", "fig11_fish.geo", 0.006)):
        for cells, ranks in (("simplex", 1), ("simplex", 2),
                             ("tensor product", 1)):
            folder = "%s_%s_%d" % (name[:5], cells[0], ranks)
            path = check_tools.make_prm(
                os.path.join(experiments, name + ".prm"), folder,
                Mesh_file=geo, Script_cell_type=cells, End_time=end,
                Output_interval=1000)
            status, out, err = check_tools.run(EXE, path, ranks)
            stats = check_tools.table(folder, "statistics.csv")
            cells_line = re.search(r"mesh: (\d+) ", out)
            # Every boundary vertex is a contact point, and only those: the
            # closed surfaces have genus 0, so V = F/2 + 2 for triangles
            # and V = F + 2 for quadrilaterals (Euler). Counting a
            # tetrahedron's vertex opposite a boundary face too (whose
            # shape function vanishes on it) gave 317 of 305 points on the
            # character.
            info = subprocess.run([EXE, "--mesh-info", path],
                                  capture_output=True, text=True).stdout
            faces = sum(int(n) for n in re.findall(
                r"\d+: (\d+)", re.search(r"boundary faces per boundary id:(.*)",
                                          info).group(1)))
            points = int(re.search(r"contact: (\d+) boundary points,",
                                   out).group(1))
            expected = faces // 2 + 2 if cells == "simplex" else faces + 2
            # Fig. 10's handle top (id 1) is no contact surface: the
            # vertices inside it are left out.
            handle = name.startswith("fig10")
            check(points < expected if handle else points == expected,
                  "%s on %s, %d rank(s): %d contact points, %s the %d "
                  "vertices of its %d boundary faces"
                  % (name.split("_")[0], cells, ranks, points,
                     "fewer than (the handle's top excluded)" if handle
                     else "all", expected, faces))
            check(abs(stats[-1]["time"] - end) < 1e-12,
                  "%s on %s, %d rank(s): %s cells, %d steps to t = %g s"
                  % (name.split("_")[0], "tetrahedra" if cells == "simplex" else
                     "hexahedra", ranks, cells_line.group(1),
                     stats[-1]["step"], stats[-1]["time"]))
            summaries[(name, cells, ranks)] = stats[-1]
            counts[(name, cells)] = int(cells_line.group(1))
        check(counts[(name, "tensor product")] == 4 * counts[(name, "simplex")],
              "%s: the hexahedral mesh has 4 cells per tetrahedron (%d, %d)"
              % (name.split("_")[0], counts[(name, "tensor product")],
                 counts[(name, "simplex")]))
    # The higher-resolution variants (*_fine.prm, issue 30): the same
    # scenes at about ten times the tetrahedra, run for one step here.
    for name, geo, step in (
            ("fig9_ball_character_neo_hookean_c1", "fig7_character.geo", 5e-3),
            ("fig10_gears_character_neo_hookean_c2", "fig10_character.geo",
             2.5e-3),
            ("fig11_fish_tube_neo_hookean_c1", "fig11_fish.geo", 1.5e-3)):
        folder = "%s_fine" % name.split("_")[0]
        path = check_tools.make_prm(
            os.path.join(experiments, name + "_fine.prm"), folder,
            Mesh_file=geo, End_time=step, Output_interval=1000)
        status, out, err = check_tools.run(EXE, path, 1)
        cells_line = re.search(r"mesh: (\d+) ", out)
        fine = int(cells_line.group(1)) if cells_line else 0
        coarse = counts[(name, "simplex")]
        check(status == 0 and 7 * coarse <= fine <= 14 * coarse,
              "%s_fine.prm: exit %d, %d tetrahedra, %.1f times the quick "
              "variant's %d" % (name.split("_")[0], status, fine,
                                fine / coarse, coarse))
    ball = "fig9_ball_character_neo_hookean_c1"
    one, two = summaries[(ball, "simplex", 1)], summaries[(ball, "simplex", 2)]
    check(one["active_contacts"] > 0 and one["friction_work"] > 0.,
          "the ball scene stands on the ground by t = 0.1 s: %d points "
          "active, friction works %.3e J in the last step"
          % (one["active_contacts"], one["friction_work"]))
    keys = ["contact_energy", "min_gap", "contact_force_1_z",
            "kinetic_energy", "elastic_energy"]
    worst = max(abs(one[k] - two[k]) / max(abs(one[k]), 1e-300) for k in keys)
    check(worst < 1e-6,
          "the ball scene on 2 ranks gives the serial contact energy, gap, "
          "force and energies (largest relative difference %.1e)" % worst)


def sweep():
    radius, speed, dt = 0.2, 100., 1e-3
    top0 = -0.25 + radius
    check(top0 + speed * dt > 0.02,
          "free flight: the disc's top passes the strip's top (0.02 m) "
          "within the first step (%.3f m)" % (top0 + speed * dt))
    probes = {}
    for ranks in (1, 2):
        folder = "strip_%d" % ranks
        check_tools.run(EXE, prm("strip.prm", folder), ranks)
        stats = check_tools.table(folder, "statistics.csv")
        rows = check_tools.table(folder, "probes.csv")
        probes[ranks] = rows
        check(min(r["min_gap"] for r in stats) > 0.,
              "the free strip on %d rank(s): every row's smallest gap is "
              "positive (smallest %.3e m)"
              % (ranks, min(r["min_gap"] for r in stats)))
        worst = min((0.02 * (r["probe"] - 1) + r["u_y"]) -
                    (top0 + speed * r["time"])
                    for r in rows if r["probe"] <= 2 and r["time"] > 0)
        check(worst > 0.,
              "the free strip on %d rank(s): its middle (bottom and top) "
              "stays above the disc's top at every step (by %.3e m at "
              "least): pushed ahead, not crossed" % (ranks, worst))
    difference = max(abs(a["u_y"] - b["u_y"])
                     for a, b in zip(probes[1], probes[2]))
    check(len(probes[1]) == len(probes[2]) and difference < 1e-9,
          "2 ranks give the serial strip (probes within %.1e m)" % difference)
    # Clamped at both ends: passing is impossible, the strip stretches.
    clamped = prm("strip.prm", "clamped", Lower_corner="-0.2, 0",
                  Upper_corner="0.2, 0.02", Subdivisions="20, 1",
                  Radius="0.1", Centre="0; -0.15 + 100*t",
                  End_time="0.01",
                  Probe_points="0, 0; 0, 0.02; -0.2, 0.01; 0.2, 0.01")
    text = open(clamped).read() + ("subsection Boundary conditions\n"
                                   "  subsection Dirichlet 1\n"
                                   "    set Boundary ids = 0, 1\n"
                                   "  end\nend\n")
    open(clamped, "w").write(text)
    check_tools.run(EXE, clamped)
    stats = check_tools.table("clamped", "statistics.csv")
    rows = check_tools.table("clamped", "probes.csv")
    middle = [r for r in rows if r["probe"] == 1][-1]
    disc_top = -0.05 + 100. * middle["time"]
    check(min(r["min_gap"] for r in stats) > 0. and middle["u_y"] > disc_top
          and abs(middle["time"] - 0.01) < 1e-12,
          "the clamped strip is stretched over the disc (its middle at "
          "%.4f m above the disc's top at %.4f m after 1 m of rise), never "
          "crossed" % (middle["u_y"], disc_top))
    # Held at its bottom in the disc's way: infeasible, exit 4.
    held = prm("strip.prm", "held", Lower_corner="-0.2, 0",
               Upper_corner="0.2, 0.02", Subdivisions="20, 1",
               Radius="0.1", Centre="0; -0.15 + 100*t", End_time="0.01",
               Probe_points="0, 0")
    open(held, "a").write("subsection Boundary conditions\n"
                          "  subsection Dirichlet 1\n"
                          "    set Boundary ids = 2\n  end\nend\n")
    status, out, err = check_tools.run(EXE, held, allowed=(4,))
    lines = [l for l in err.splitlines() if "error:" in l]
    check(status == 4 and len(lines) == 1 and
          "held by a Dirichlet boundary, meets Contact/Obstacle 1" in lines[0]
          and os.path.isdir("held.partial") and not os.path.exists("held"),
          "held in the disc's way: exit %d, %s, held.partial left"
          % (status, lines))


def between():
    def refused(path, folder, ranks=1):
        status, out, err = check_tools.run(EXE, path, ranks, allowed=(4,))
        lines = [l for l in err.splitlines() if "error:" in l]
        check(status == 4 and len(lines) == 1 and
              "Contact/Obstacle 1 passes between the contact points" in
              lines[0] and os.path.isdir(folder + ".partial") and
              not os.path.exists(folder),
              "%s on %d rank(s): exit %d, %s, %s.partial left" %
              (folder, ranks, status, lines, folder))

    for ranks in (1, 2):
        folder = "slip_%d" % ranks
        slip = prm("strip.prm", folder, Lower_corner="-0.2, 0",
                   Upper_corner="0.2, 0.02", Subdivisions="20, 1",
                   Radius="0.03", Centre="0; -0.035 + 100*t",
                   End_time="0.01", Probe_points="0, 0; 0, 0.02")
        open(slip, "a").write("subsection Boundary conditions\n"
                              "  subsection Dirichlet 1\n"
                              "    set Boundary ids = 0, 1\n  end\nend\n")
        refused(slip, folder, ranks)
        rows = check_tools.table(folder + ".partial", "probes.csv")
        top = [r for r in rows if r["probe"] == 2][-1]
        check(-0.035 + 100. * top["time"] < 0.02 + top["u_y"],
              "%s: the last state kept has the disc's centre (%.4f m) below "
              "the strip's top (%.4f m)"
              % (folder, -0.035 + 100. * top["time"], 0.02 + top["u_y"]))
    for cells in ("tensor product", "simplex"):
        for degree in ("1", "2"):
            folder = "plate_%s%s" % (cells[0], degree)
            refused(prm("plate.prm", folder, Cell_type=cells,
                        Polynomial_degree=degree), folder)


def with_entries(path, folder, after, lines):
    """PATH as FOLDER.prm with LINES inserted after the line holding AFTER
    and Output folder = FOLDER."""
    out = prm(path, folder)
    text = open(out).read()
    i = text.index(after)
    i = text.index("\n", i) + 1
    open(out, "w").write(text[:i] + "".join(l + "\n" for l in lines) +
                         text[i:])
    return out


def spin():
    results = {}
    for rate in ("0", "100", "1e4", "1e8"):
        folder = "spin_" + rate
        path = with_entries("indent.prm", folder, "set Centre",
                            ["    set Rotation angle = %s*t" % rate])
        out = check_tools.run(EXE, path)[1]
        energy = float(re.search(r"elastic energy = (\S+),", out).group(1))
        stats = check_tools.table(folder, "statistics.csv")
        reactions = contact_lines(out)[4]
        results[rate] = (energy, sum(r["newton_iterations"] for r in stats),
                         reactions)
    energy, newton, reactions = results["0"]
    for rate in ("100", "1e4", "1e8"):
        e, n, r = results[rate]
        check(abs(e - energy) < 1e-10 * energy and
              max(abs(a - b) for a, b in zip(r, reactions)) <
              1e-8 * abs(reactions[1]) and n <= newton + 2,
              "a frictionless disc spinning at %s rad/s: elastic energy "
              "%.10e J against %.10e J at rest, reactions (%s) against (%s), "
              "%d Newton iterations against %d"
              % (rate, e, energy, ", ".join("%.6g" % x for x in r),
                 ", ".join("%.6g" % x for x in reactions), n, newton))
    # Coulomb under a spinning disc: held at 2.5 cm depth from t = 0.5 s.
    mu = 0.3
    for sign in (1., -1.):
        folder = "coulomb_%+d" % sign
        path = with_entries("indent.prm", folder, "set Centre",
                            ["    set Rotation angle = %g*t" % (10. * sign),
                             "    set Friction coefficient = %g" % mu])
        text = open(path).read().replace(
            "1.5005 - 0.1*t", "1.5005 - 0.05*min(t, 0.5)").replace(
            "  set Number of obstacles = 1",
            "  set Number of obstacles = 1\n  set Friction iterations = 30\n"
            "  set Friction tolerance = 1e-9")
        open(path, "w").write(text)
        out = check_tools.run(EXE, path)[1]
        active, points, gap, force, reactions = contact_lines(out)
        # The body is at rest: support + barrier + friction = 0.
        friction = [-reactions[c] - force[c] for c in range(2)]
        expected = sign * mu * abs(force[1])
        check(abs(friction[0] - expected) < 1e-6 * abs(expected),
              "a disc spinning at %+g rad/s with mu = %g: friction's force "
              "along x %.9g N against mu |F_n| = %.9g N (%d nodes in "
              "contact)" % (10. * sign, mu, friction[0], expected, active))


def inside():
    status, out, err = check_tools.run(EXE, prm("inside.prm", "node"),
                                       allowed=(1,))
    check(status == 1 and "Contact/Obstacle 1: the node (0.5, 0.5) is inside "
          "the obstacle" in err,
          "a disc around an interior node: refused, exit %d: %s"
          % (status, err.strip()))
    for ranks in (1, 2):
        folder = "between_%d" % ranks
        status, out, err = check_tools.run(
            EXE, prm("inside.prm", folder, Radius="0.05",
                     Centre="0.375; 0.375"), ranks, allowed=(1,))
        lines = [l for l in err.splitlines() if "error:" in l]
        check(status == 1 and len(lines) == 1 and
              "Contact/Obstacle 1: lies inside the body at t = 0 (its point "
              "(0.375, 0.375) is inside a cell" in lines[0],
              "a disc between the nodes on %d rank(s): refused, exit %d: %s"
              % (ranks, status, lines))
    status, out, err = check_tools.run(
        EXE, prm("indent.prm", "runaway", Centre="0.5; 1.5005 - 1e300*t^8"),
        allowed=(1,))
    rows = check_tools.table("runaway.partial", "statistics.csv")
    check(status == 1 and "Contact/Obstacle 1/Centre: its sizes and centre "
          "(up to" in err and " at t = " in err and len(rows) >= 1 and
          not os.path.exists("runaway"),
          "an obstacle that runs away: exit %d, %s; %d row(s) kept in "
          "runaway.partial" % (status, err.strip(), len(rows)))


{"resting": resting, "gear": gear, "sweep": sweep, "spin": spin,
 "between": between,
 "inside": inside, "adaptive": adaptive, "scenes": scenes, "thin_plate": thin_plate, "bounce": bounce,
 "restart": restart, "indent": indent, "incline": incline,
 "squeeze": squeeze, "inexact": inexact}[sys.argv[3]]()
if failures:
    sys.exit(1)
