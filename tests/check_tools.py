"""Helpers of the tests' check.py scripts (tests/dynamics, tests/experiments):
parameter files with entries replaced, runs of the program, CSV tables."""
import csv
import os
import re
import shutil
import subprocess

# The failed checks of this run (check() appends; the script exits non-zero
# if there are any).
failures = []


def check(condition, message):
    print(("ok    " if condition else "FAIL  ") + message)
    if not condition:
        failures.append(message)


def make_prm(path, folder, **entries):
    """The parameter file PATH with the given entries replaced (underscores
    in keys stand for spaces; each entry must occur once) and Output folder
    = FOLDER, written to FOLDER.prm; returns that path."""
    text = open(path).read()
    for key, value in entries.items():
        key = key.replace("_", " ")
        text, n = re.subn(r"(?m)^(\s*set %s\s*=).*$" % re.escape(key),
                          r"\g<1> %s" % value, text)
        assert n == 1, "%s: entry %s found %d times" % (path, key, n)
    text, n = re.subn(r"(?m)^(\s*set Output folder\s*=).*$",
                      r"\g<1> %s" % folder, text)
    if n == 0:
        text = text.replace("subsection Output\n",
                            "subsection Output\n  set Output folder = %s\n"
                            % folder, 1)
    out = folder + ".prm"
    open(out, "w").write(text)
    return out


def launcher(ranks):
    if ranks == 1:
        return [], dict(os.environ)
    env = dict(os.environ)
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    return [shutil.which("mpiexec") or "mpiexec", "-n", str(ranks)], env


def run(exe, path, ranks=1, allowed=(0,)):
    """Run EXE on PATH; stop the check unless the exit status is allowed.
    Returns (status, stdout, stderr)."""
    prefix, env = launcher(ranks)
    result = subprocess.run(prefix + [exe, path], capture_output=True,
                            text=True, env=env)
    if result.returncode not in allowed:
        print(result.stdout[-3000:], result.stderr[-3000:])
        raise SystemExit("%s: exit status %d" % (path, result.returncode))
    return result.returncode, result.stdout, result.stderr


def table(folder, name):
    with open(os.path.join(folder, name)) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
