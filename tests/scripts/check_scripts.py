#!/usr/bin/python3
"""Checks of the scripts in scripts/ (issue 16): their --help, their
command lines, a relative BUILD_DIR and output paths that ParameterHandler
would cut (a '#') or that hold spaces.

Usage: check_scripts.py BUILD_DIR CHECK

  help    every script's --help (and -h) exits with 0, prints its usage and
          names each of its options and environment variables, and builds,
          installs and creates nothing (it runs in an empty folder)
  options the figure scripts refuse an unknown option and a second folder
          with exit 2 and one line, creating no folder; the scene scripts
          (figure9-11, scene_balls, scene_pile, scene_coil) refuse a SCENE_MESHES word other than tet and hex
          and a SCENE_RANKS word that is no positive integer the same way,
          and a SCENE_CHECKPOINT that is no number of steps or a
          SCENE_RESUME other than 0 and 1, and SCENE_RESOLUTION=fine for
          a scene with no _fine parameter file
  study   scripts/robustness_study with BUILD_DIR relative to its working
          folder (no --exe) and OUTPUT_FOLDER 'out #1/with space': its one
          case finds its results (status 0 and a shape error: with the
          output path written into the case's parameter file, the '#' cut
          it and the results went elsewhere)
  scene   scripts/figure9 with a stand-in program: SCENE_CHECKPOINT=7
          puts Checkpoint interval = 7 into the run's parameter file;
          with SCENE_RESUME=1 a run whose VARIANT.partial/checkpoint exists
          is continued with --restart VARIANT.partial (both attempts' wall
          times kept); without it the .partial folder is removed first;
          SCENE_RESOLUTION=fine runs the _fine file as figure9_fine_*
  figure1 scripts/figure1 with a relative BUILD_DIR into 'fig #1 out':
          the three pictures (about 10 s)
  figure3 scripts/figure3 and figure7 with a relative BUILD_DIR pointing to
          a stand-in program that records each run's folder and parameter
          file: every run is in the output folder 'fig #3 out', and its
          parameter file names a mesh file that exists from there
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
from check_tools import check, failures  # noqa: E402

SCRIPTS = os.path.join(HERE, "..", "..", "scripts")
BUILD = os.path.abspath(sys.argv[1]) if len(sys.argv) == 3 else None


def script(name):
    return os.path.abspath(os.path.join(SCRIPTS, name))


def run(args, cwd, env=None, timeout=120):
    full = dict(os.environ)
    full.update(env or {})
    return subprocess.run(args, cwd=cwd, env=full, capture_output=True,
                          text=True, timeout=timeout)


def relative_build(cwd):
    return os.path.relpath(BUILD, cwd)


# Each script and what its --help must name.
FIGURE = ["OUTPUT_FOLDER", "--help", "BUILD_DIR"]
SCENE = FIGURE + ["SCENE_RANKS", "SCENE_MESHES", "SCENE_CHECKPOINT",
                  "SCENE_RESUME"]
HELP = {
    "setup": ["--help", "BUILD_DIR", "BUILD_TYPE"],
    "run": ["ARGUMENTS", "--help", "BUILD_DIR", "BUILD_TYPE", "MPI_RANKS"],
    "test": ["ctest", "--help", "BUILD_DIR", "BUILD_TYPE"],
    "figure1": FIGURE, "figure3": FIGURE, "figure6": FIGURE,
    "figure7": FIGURE, "figure9": SCENE, "figure10": SCENE,
    "figure11": SCENE, "scene_pile": SCENE, "scene_coil": SCENE,
    "scene_balls": SCENE,
    "make_doc_figures": ["--help", "BUILD_DIR"],
    "robustness_study": ["OUTPUT_FOLDER", "--variants", "--nu", "--starts",
                         "--meshes", "--dims", "--schemes", "--jobs",
                         "--timeout", "--keep", "--exe", "BUILD_DIR"],
    "plot_primary_contour.py": ["FOLDER", "PROBES.csv", "LABEL", "-o PNG"],
}


def help_check():
    listed = sorted(f for f in os.listdir(SCRIPTS)
                    if os.access(os.path.join(SCRIPTS, f), os.X_OK))
    check(listed == sorted(HELP), "every executable script is checked (%s)"
          % ", ".join(listed))
    for name, words in sorted(HELP.items()):
        for flag in ("--help", "-h"):
            with tempfile.TemporaryDirectory() as cwd:
                result = run([script(name), flag], cwd,
                             env={"BUILD_DIR": "no_such_build"}, timeout=30)
                text = result.stdout
                missing = [w for w in words if w not in text]
                check(result.returncode == 0 and re.search(r"(?i)usage", text)
                      and not missing and os.listdir(cwd) == [],
                      "%s %s: exit %d, usage printed, missing %s, created %s"
                      % (name, flag, result.returncode, missing, os.listdir(cwd)))
    # An option without its explanation: every option line of the argparse
    # help has text after the option.
    result = run([script("robustness_study"), "--help"], HERE)
    bare = re.findall(r"(?m)^  (--\w+(?: [A-Z]+)?)\s*$", result.stdout)
    check(not bare, "robustness_study --help explains every option (bare: %s)"
          % bare)


def options_check():
    for name in ("figure1", "figure3", "figure6", "figure7", "figure9",
                 "figure10", "figure11", "scene_pile", "scene_coil",
                 "scene_balls"):
        for args in (["--frobnicate"], ["a", "b"]):
            with tempfile.TemporaryDirectory() as cwd:
                result = run([script(name)] + args, cwd)
                lines = result.stderr.strip().splitlines()
                check(result.returncode == 2 and len(lines) == 1
                      and name in lines[0] and os.listdir(cwd) == [],
                      "%s %s: exit %d, %d line(s) %r, created %s"
                      % (name, " ".join(args), result.returncode, len(lines),
                         lines[:1], os.listdir(cwd)))
    scene_environment_check()


def scene_environment_check():
    # The scenes' SCENE_MESHES and SCENE_RANKS: a wrong word is refused
    # with one line naming it, exit status 2, before anything is created.
    for name in ("figure9", "figure10", "figure11", "scene_pile",
                 "scene_coil", "scene_balls"):
        for variable, value in (("SCENE_MESHES", "tet cube"),
                                ("SCENE_RANKS", "1 0"),
                                ("SCENE_RANKS", "two"),
                                ("SCENE_CHECKPOINT", "ten"),
                                ("SCENE_CHECKPOINT", "-5"),
                                ("SCENE_RESUME", "yes"),
                                ("SCENE_RESOLUTION", "high")) + (
                                    # No _fine variant of issue 31's scenes.
                                    (("SCENE_RESOLUTION", "fine"),)
                                    if name.startswith("scene_") else ()):
            with tempfile.TemporaryDirectory() as cwd:
                result = run([script(name), "out"], cwd,
                             env={variable: value})
                lines = result.stderr.strip().splitlines()
                check(result.returncode == 2 and len(lines) == 1
                      and variable in lines[0] and os.listdir(cwd) == [],
                      "%s with %s=%r: exit %d, %r, created %s"
                      % (name, variable, value, result.returncode,
                         lines[:1], os.listdir(cwd)))


def study_check():
    with tempfile.TemporaryDirectory() as cwd:
        output = "out #1/with space"
        result = run([script("robustness_study"), output, "--variants",
                      "neo_hookean+c2", "--dims", "2", "--meshes", "hex",
                      "--schemes", "static", "--nu", "0.3", "--starts",
                      "collapsed", "--jobs", "1"], cwd,
                     env={"BUILD_DIR": relative_build(cwd)})
        check(result.returncode == 0, "robustness_study exits with 0 (%d: %s)"
              % (result.returncode, result.stderr.strip()[-300:]))
        path = os.path.join(cwd, output, "study.csv")
        rows = open(path).read().splitlines() if os.path.exists(path) else []
        check(len(rows) == 2, "%s has one case (%d lines)" % (output, len(rows)))
        if len(rows) == 2:
            row = dict(zip(rows[0].split(","), rows[1].split(",")))
            check(row["status"] == "0" and row["shape_error"] != "",
                  "the case's results were found: status %s, shape error %r"
                  % (row["status"], row["shape_error"]))
        stray = [f for f in os.listdir(cwd) if f != "out #1"]
        check(not stray, "nothing written outside the output folder (%s)" % stray)


def figure1_check():
    with tempfile.TemporaryDirectory() as cwd:
        output = "fig #1 out"
        result = run([script("figure1"), output], cwd,
                     env={"BUILD_DIR": relative_build(cwd)}, timeout=300)
        check(result.returncode == 0, "figure1 exits with 0 (%d: %s)"
              % (result.returncode, result.stderr.strip()[-300:]))
        for model in ("corotated", "fixed_corotated", "neo_hookean_c2"):
            png = os.path.join(cwd, output, "fig1_%s.png" % model)
            check(os.path.getsize(png) > 0 if os.path.exists(png) else False,
                  "%s written" % png[len(cwd) + 1:])


STAND_IN = r'''#!/usr/bin/python3
import os, re, sys
log = os.environ["STAND_IN_LOG"]
prm = sys.argv[-1]
text = open(prm).read() if os.path.isfile(prm) else ""
# As ParameterHandler reads the value: cut at '#', stripped.
mesh = [m.split("#")[0].strip()
        for m in re.findall(r"(?m)^\s*set Mesh file\s*=(.*)$", text)]
ok = len(mesh) == 1 and os.path.isfile(mesh[0])
with open(log, "a") as f:
    f.write("%s|%s|%s\n" % (os.getcwd(), prm, "ok" if ok else "BAD"))
sys.exit(0 if ok else 1)
'''


def write_stand_in(cwd, folder, text):
    """CWD/FOLDER/invertible-elasticity, an executable with TEXT."""
    build = os.path.join(cwd, folder)
    os.makedirs(build)
    exe = os.path.join(build, "invertible-elasticity")
    with open(exe, "w") as f:
        f.write(text)
    os.chmod(exe, 0o755)


def figure3_check():
    with tempfile.TemporaryDirectory() as cwd:
        write_stand_in(cwd, "stand in build", STAND_IN)
        for name in ("figure3", "figure7"):
            log = os.path.join(cwd, name + ".log")
            output = "fig #3 out"
            # The plots fail without results: only the runs are checked.
            run([script(name), output], cwd,
                env={"BUILD_DIR": "stand in build", "STAND_IN_LOG": log})
            runs = [l.split("|") for l in open(log).read().splitlines()] \
                if os.path.exists(log) else []
            where = os.path.join(os.path.realpath(cwd), output)
            check(len(runs) == 3 and all(os.path.realpath(r[0]) == where and r[2] == "ok"
                                         for r in runs),
                  "%s: 3 runs in '%s', each naming an existing mesh file (%s)"
                  % (name, output, runs))


SCENE_STAND_IN = r'''#!/usr/bin/python3
import os, re, sys
prm = sys.argv[-1]
text = open(prm).read()
interval = re.findall(r"(?m)^\s*set Checkpoint interval\s*=(.*)$", text)
folder = re.findall(r"(?m)^\s*set Output folder\s*=(.*)$", text)[0].strip()
with open(os.environ["STAND_IN_LOG"], "a") as f:
    f.write("%s|%s|%s\n" % (" ".join(sys.argv[1:]), ",".join(
        i.strip() for i in interval), os.path.isdir(folder + ".partial")))
'''


def scene_check():
    """SCENE_CHECKPOINT and SCENE_RESUME of scripts/figure9 with a stand-in
    program that records its arguments, the parameter file's Checkpoint
    interval and whether the run's .partial folder exists."""
    with tempfile.TemporaryDirectory() as cwd:
        write_stand_in(cwd, "build", SCENE_STAND_IN)
        log = os.path.join(cwd, "runs.log")
        env = {"BUILD_DIR": "build", "STAND_IN_LOG": log,
               "SCENE_MESHES": "tet", "SCENE_RANKS": "1",
               "SCENE_CHECKPOINT": "7"}

        def runs():
            return [l.split("|") for l in open(log).read().splitlines()]

        variant = os.path.join(cwd, "out", "figure9_tet_np1")
        run([script("figure9"), "out"], cwd, env=env)
        first = runs()
        check(len(first) == 1 and first[0][0] == "figure9_tet_np1.prm" and
              first[0][1] == "7" and first[0][2] == "False",
              "SCENE_CHECKPOINT=7: one fresh run with Checkpoint interval = "
              "7 (%s)" % first)
        # A run killed after its checkpoint at step 14.
        os.makedirs(variant + ".partial/checkpoint")
        with open(variant + ".partial/checkpoint/header.txt", "w") as f:
            f.write("step 14\n")
        result = run([script("figure9"), "out"], cwd,
                     env=dict(env, SCENE_RESUME="1"))
        second = runs()[1:]
        times = open(variant + ".time").read().split()
        check(len(second) == 1 and second[0][0] ==
              "--restart figure9_tet_np1.partial figure9_tet_np1.prm" and
              second[0][2] == "True" and "resuming from step 14" in
              result.stdout and len(times) == 2,
              "SCENE_RESUME=1: continued with --restart from the .partial "
              "folder (%s), both attempts' times kept (%s)" % (second, times))
        run([script("figure9"), "out"], cwd, env=env)
        third = runs()[2:]
        check(len(third) == 1 and third[0][0] == "figure9_tet_np1.prm" and
              third[0][2] == "False" and
              len(open(variant + ".time").read().split()) == 1,
              "without SCENE_RESUME: the .partial folder removed, a fresh "
              "run (%s)" % third)
        run([script("figure9"), "out"], cwd,
            env=dict(env, SCENE_RESOLUTION="fine"))
        fourth = runs()[3:]
        fine = os.path.join(cwd, "out", "figure9_fine_tet_np1.prm")
        factor = re.findall(r"(?m)^\s*set Mesh size factor\s*=(.*)$",
                            open(fine).read()) if os.path.exists(fine) else []
        check(len(fourth) == 1 and fourth[0][0] == "figure9_fine_tet_np1.prm"
              and factor != [] and float(factor[0]) < 0.5,
              "SCENE_RESOLUTION=fine: the _fine file's run as "
              "figure9_fine_tet_np1 (%s), Mesh size factor %s"
              % (fourth, factor))


CHECKS = {"help": help_check, "options": options_check, "study": study_check,
          "figure1": figure1_check, "figure3": figure3_check,
          "scene": scene_check}
if len(sys.argv) != 3 or sys.argv[2] not in CHECKS:
    sys.exit(__doc__)
CHECKS[sys.argv[2]]()
sys.exit(1 if failures else 0)
