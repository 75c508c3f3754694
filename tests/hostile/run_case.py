#!/usr/bin/env python3
"""Runs one hostile-input case of cases.py and checks what the program did.

Usage: run_case.py [--exe EXE] [--mpiexec MPIEXEC] [--work DIR] [--keep] NAME...

Each case runs in a fresh temporary folder DIR/NAME.XXXXXX/run (DIR: the
ctest binary folder; default: $TMPDIR). Checked:
  1. the exit status;
  2. for a non-zero status: standard error (rank 0's; on 2 ranks the other
     rank's must be empty and the launcher's own lines are ignored) is
     exactly one non-empty line 'invertible-elasticity: error: ...' that
     matches the case's regex, without control characters; for status 0
     every standard error line is an 'invertible-elasticity: warning:'
     line;
  3. standard output has no nan/inf (or the case's own forbidden pattern)
     and matches the case's required pattern;
  4. every file and folder the case created before the run (an earlier
     results/, a user's results.old/, markers) is byte-identical after it
     (except what a successful run may replace); a failing run publishes
     no new folder (only NAME.partial / NAME.lock may appear); paths that
     must (not) exist;
  5. the run ends within the case's timeout (a hang is a failure).
The folder is removed when the case passes and kept when it fails.
Exit status 0: pass; 1: fail.
"""
import argparse
import hashlib
import os
import re
import resource
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cases  # noqa: E402

PROGRAM = "invertible-elasticity"


class Failure(Exception):
    pass


# ----------------------------------------------------------------------
def write_files(root, files):
    for path, content in files.items():
        full = os.path.join(root, path)
        os.makedirs(os.path.dirname(full) or root, exist_ok=True)
        if content == cases.DIR:
            os.makedirs(full, exist_ok=True)
        elif content == cases.FIFO:
            os.mkfifo(full)
        elif isinstance(content, tuple) and content[0] == "symlink":
            os.symlink(content[1], full)
        else:
            data = content.encode() if isinstance(content, str) else content
            with open(full, "wb") as f:
                f.write(data)


def crc64(data):
    """CRC-64 as the program computes it (ECMA-182 reflected, as in xz)."""
    crc = 0xFFFFFFFFFFFFFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0xC96C5795D7870F42 if crc & 1 else crc >> 1
    return crc ^ 0xFFFFFFFFFFFFFFFF


def apply_ops(root, ops):
    """The case's 'ops' after the pre-runs: edits of the files they left."""
    for op in ops:
        kind, path = op[0], os.path.join(root, op[1])
        if kind == "copy":
            shutil.copyfile(os.path.join(root, op[2]), path)
        elif kind == "move":
            os.rename(path, os.path.join(root, op[2]))
        elif kind == "remove":
            os.remove(path)
        elif kind == "flip":
            with open(path, "r+b") as f:
                f.seek(op[2], os.SEEK_SET if op[2] >= 0 else os.SEEK_END)
                byte = f.read(1)
                f.seek(-1, os.SEEK_CUR)
                f.write(bytes([byte[0] ^ 0x10]))
        elif kind == "keep_lines":
            with open(path, "rb") as f:
                lines = f.read().split(b"\n")
            with open(path, "wb") as f:
                f.write(b"\n".join(lines[:op[2]]) + (b"\n" if op[2] else b""))
        elif kind == "header_edit":
            # Replace (or with None drop) the line of a header key and
            # write a valid checksum again: what is then refused is the
            # content, not the checksum.
            with open(path) as f:
                lines = [l for l in f.read().split("\n") if l and not l.startswith("checksum ")]
            out = []
            for line in lines:
                if line.split(" ")[0] == op[2]:
                    if op[3] is not None:
                        out.append(op[2] + " " + op[3])
                else:
                    out.append(line)
            if not any(line.split(" ")[0] == op[2] for line in lines):
                # An edit of a key the header does not have would make the
                # case pass or fail for another reason.
                raise RuntimeError("header_edit: %s has no key '%s'" % (path, op[2]))
            text = "\n".join(out) + "\n"
            text += "checksum %016x\n" % crc64(text.encode())
            with open(path, "w") as f:
                f.write(text)
        else:
            raise ValueError("unknown op %s" % kind)


def snapshot(root):
    """{relative path: sha256 of a file, 'dir' or 'fifo'}."""
    result = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for d in dirnames:
            result[os.path.relpath(os.path.join(dirpath, d), root)] = "dir"
        for f in filenames:
            full = os.path.join(dirpath, f)
            rel = os.path.relpath(full, root)
            mode = os.lstat(full).st_mode
            if stat.S_ISREG(mode):
                with open(full, "rb") as fh:
                    result[rel] = hashlib.sha256(fh.read()).hexdigest()
            else:
                result[rel] = "special"
    return result


# ----------------------------------------------------------------------
class Runner:
    def __init__(self, exe, mpiexec, folder):
        self.exe, self.mpiexec, self.folder = exe, mpiexec, folder
        self.run_dir = os.path.join(folder, "run")
        self.log_dir = os.path.join(folder, "log")
        os.makedirs(self.run_dir)
        os.makedirs(self.log_dir)
        self.counter = 0
        self.tmpdir = tempfile.mkdtemp(prefix="hostile.")

    def environment(self, c, ranks, tag):
        env = dict(os.environ)
        env.update(c.get("env", {}))
        if ranks > 1:
            env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                       OMPI_MCA_rmaps_base_oversubscribe="1")
        else:
            # No orted for a serial (singleton) run: faster, and needed
            # under RLIMIT_FSIZE (PMIx's shared-memory files). Isolated
            # singletons all use the session folder .../jf.0, so each case
            # gets its own TMPDIR (short: Open MPI puts sockets there).
            env.setdefault("OMPI_MCA_ess_singleton_isolated", "1")
            if "TMPDIR" not in c.get("env", {}):
                env["TMPDIR"] = os.path.join(self.tmpdir, tag)
                os.makedirs(env["TMPDIR"])
        return env

    def command(self, args, ranks, tag):
        if ranks > 1:
            out = os.path.join(self.log_dir, "mpi-" + tag)
            return [self.mpiexec, "-n", str(ranks), "--output-filename", out,
                    self.exe] + args, out
        return [self.exe] + args, None

    def start(self, c, args, ranks=1, stdin=None, stdout_to=None, fsize=None):
        """Starts the program; returns (Popen, files, mpi folder)."""
        self.counter += 1
        tag = str(self.counter)
        cmd, mpi_out = self.command(args, ranks, tag)
        out_path = stdout_to or os.path.join(self.log_dir, tag + ".stdout")
        err_path = os.path.join(self.log_dir, tag + ".stderr")
        stdout = open(out_path, "wb")
        stderr = open(err_path, "wb")
        stdin_file = None
        if stdin is None:
            stdin_file = open(os.devnull, "rb")
        elif stdin == cases.DIR:
            os.makedirs(os.path.join(self.log_dir, "stdin-dir"), exist_ok=True)
            stdin_file = os.open(os.path.join(self.log_dir, "stdin-dir"),
                                 os.O_RDONLY | os.O_DIRECTORY)
        else:
            path = os.path.join(self.log_dir, tag + ".stdin")
            with open(path, "wb") as f:
                f.write(stdin.encode() if isinstance(stdin, str) else stdin)
            stdin_file = open(path, "rb")

        def preexec():
            if fsize is not None:
                signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
                resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
            # A safety net against a run that allocates without bound.
            resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))

        p = subprocess.Popen(cmd, cwd=self.run_dir, stdin=stdin_file, stdout=stdout,
                             stderr=stderr, env=self.environment(c, ranks, tag),
                             preexec_fn=preexec, start_new_session=True)
        if isinstance(stdin_file, int):
            os.close(stdin_file)
        else:
            stdin_file.close()
        stdout.close()
        stderr.close()
        p.paths = (None if stdout_to else out_path, err_path, mpi_out)
        p.command = cmd
        return p

    @staticmethod
    def kill(p, sig=signal.SIGKILL):
        try:
            os.killpg(p.pid, sig)  # the process group of our own child
        except ProcessLookupError:
            pass

    def finish(self, p, timeout):
        """Waits; returns (status, stdout, stderr lines of rank 0, other
        ranks' stderr, launcher stderr, elapsed); Failure on a hang."""
        start = time.time()
        try:
            p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.kill(p)
            p.wait()
            raise Failure("hang: no exit within %g s (killed): %s"
                          % (timeout, " ".join(p.command)))
        return self.collect(p, time.time() - start)

    @staticmethod
    def collect(p, elapsed=0.0):
        out_path, err_path, mpi_out = p.paths

        def read(path):
            try:
                with open(path, "rb") as f:
                    return f.read()
            except OSError:
                return b""
        stdout = read(out_path) if out_path else b""
        stderr = read(err_path)
        launcher, others = b"", b""
        if mpi_out:
            launcher = stderr
            rank_dirs = {}
            for dirpath, dirnames, filenames in os.walk(mpi_out):
                m = re.search(r"rank\.(\d+)$", dirpath)
                if m:
                    rank_dirs[int(m.group(1))] = dirpath
            stderr = read(os.path.join(rank_dirs.get(0, "/nonexistent"), "stderr"))
            if out_path:
                stdout = read(os.path.join(rank_dirs.get(0, "/nonexistent"), "stdout"))
            for r, d in rank_dirs.items():
                if r != 0:
                    others += read(os.path.join(d, "stderr"))
        return p.returncode, stdout, stderr, others, launcher, elapsed


# ----------------------------------------------------------------------
def show(data, limit=3000):
    text = data.decode("utf-8", "backslashreplace")
    if len(text) > limit:
        text = text[:limit] + "\n[... %d more characters]" % (len(text) - limit)
    return text


def check_streams(c, status, stdout, stderr, others, problems):
    allowed = c["status"] if isinstance(c["status"], tuple) else (c["status"],)
    if status not in allowed:
        problems.append("exit status: expected %s, got %d"
                        % (" or ".join(map(str, allowed)), status))
    lines = [l for l in stderr.split(b"\n") if l.strip()]
    text_lines = [l.decode("utf-8", "backslashreplace") for l in lines]
    if status != 0:
        if len(lines) != 1:
            problems.append("stderr: expected exactly one non-empty line, got %d"
                            % len(lines))
        if lines:
            first = text_lines[0]
            if not first.startswith(PROGRAM + ": error: "):
                problems.append("stderr: the line does not start with '%s: error: '"
                                % PROGRAM)
            if re.search(rb"[\x00-\x08\x0b-\x1f\x7f]", lines[0]):
                problems.append("stderr: the line holds control characters")
            if c["error"] and not any(re.search(c["error"], l) for l in text_lines[:1]):
                problems.append("stderr: the line does not match /%s/" % c["error"])
        else:
            problems.append("stderr: no error line")
        other_lines = [l for l in others.split(b"\n") if l.strip()]
        if other_lines:
            problems.append("stderr of the other ranks: %d line(s), expected none "
                            "(one error line in all, from rank 0)" % len(other_lines))
    else:
        for l in text_lines:
            if not l.startswith(PROGRAM + ": warning: "):
                problems.append("stderr of a successful run: a line that is not a "
                                "warning: %r" % l[:200])
                break
        if c["error"] and 0 in (c["status"] if isinstance(c["status"], tuple) else (c["status"],)):
            both = stdout.decode("utf-8", "replace") + "\n" + stderr.decode("utf-8", "replace")
            if not re.search(c["error"], both):
                problems.append("stdout + stderr do not match /%s/" % c["error"])
    text = stdout.decode("utf-8", "replace")
    if c["stdout_forbid"] and c["stdout_to"] is None:
        m = re.search(c["stdout_forbid"], text)
        if m:
            line = text[text.rfind("\n", 0, m.start()) + 1:].split("\n")[0]
            problems.append("stdout matches the forbidden /%s/: %r"
                            % (c["stdout_forbid"], line[:200]))
    if c["stdout_require"] and not re.search(c["stdout_require"], text, re.M):
        problems.append("stdout does not match /%s/" % c["stdout_require"])


def check_tree(c, root, before, status, problems, allow_new=()):
    after = snapshot(root)
    replaced = tuple(c["replaced"]) if status == 0 else ()
    for path, digest in sorted(before.items()):
        top = path.split(os.sep)[0]
        if top in replaced:
            continue
        if path not in after:
            problems.append("a file of the user's is gone: %s" % path)
        elif after[path] != digest:
            problems.append("a file of the user's changed: %s" % path)
    tops_before = {p.split(os.sep)[0] for p in before}
    new_tops = sorted({p.split(os.sep)[0] for p in after} - tops_before)
    if status != 0:
        published = [t for t in new_tops if t not in allow_new
                     and not re.search(r"\.(partial|lock)$", t)]
        if published:
            problems.append("a failing run left new top-level entries: %s"
                            % ", ".join(published))
    for path in c["absent"]:
        if os.path.lexists(os.path.join(root, path)):
            problems.append("must not exist after the run: %s" % path)
    for path in c["present"]:
        if not os.path.exists(os.path.join(root, path)):
            problems.append("must exist after the run: %s" % path)
    for path, pattern in c["forbid_in_files"].items():
        full = os.path.join(root, path)
        if os.path.isfile(full):
            with open(full, "rb") as f:
                m = re.search(pattern, f.read().decode("utf-8", "replace"))
            if m:
                problems.append("%s matches the forbidden /%s/" % (path, pattern))


def check_statistics(path, problems, what):
    """statistics.csv of a completed run: a header and consecutive steps
    with the same number of fields."""
    try:
        rows = open(path).read().splitlines()
    except OSError as e:
        problems.append("%s: cannot read %s: %s" % (what, path, e))
        return
    if not rows or not rows[0].startswith("step,"):
        problems.append("%s: %s has no header" % (what, path))
        return
    n = len(rows[0].split(","))
    steps = []
    for r in rows[1:]:
        fields = r.split(",")
        if len(fields) != n:
            problems.append("%s: %s has a row of %d fields (header: %d): %r"
                            % (what, path, len(fields), n, r[:100]))
            return
        steps.append(int(fields[0]))
    if steps != list(range(len(steps))):
        problems.append("%s: %s: the steps are not 0, 1, 2, ... (%s ...)"
                        % (what, path, steps[:5]))


# ----------------------------------------------------------------------
def run_case(c, exe, mpiexec, work, keep):
    os.makedirs(work, exist_ok=True)
    folder = tempfile.mkdtemp(prefix=c["name"] + ".", dir=work)
    runner = Runner(exe, mpiexec, folder)
    root = runner.run_dir
    problems = []
    report = {}
    try:
        files = dict(c["files"])
        if c["prm"] is not None:
            files["case.prm"] = c["prm"]
        write_files(root, files)
        for entry in c["pre_runs"]:
            args, expected = entry[0], entry[1]
            p = runner.start(c, args, ranks=entry[2] if len(entry) > 2 else 1)
            st, out, err, _, _, _ = runner.finish(p, 30)
            if st != expected:
                raise Failure("pre-run %s: exit status %d, expected %d:\n%s"
                              % (args, st, expected, show(err, 600)))
        apply_ops(root, c["ops"])
        write_files(root, c["after_pre"])
        before = snapshot(root)

        if c["special"] == "lock":
            status, stdout, stderr, others = run_lock(c, runner, problems)
        elif c["special"] == "stale_lock":
            status, stdout, stderr, others = run_stale_lock(c, runner)
            before = snapshot(root)  # the killed run's folder is not the user's
        else:
            p = runner.start(c, c["args"], ranks=c["ranks"], stdin=c["stdin"],
                             stdout_to=c["stdout_to"], fsize=c["fsize"])
            status, stdout, stderr, others, launcher, elapsed = runner.finish(p, c["timeout"])
            report["elapsed"] = elapsed
        report.update(status=status, stdout=stdout, stderr=stderr, others=others)
        check_streams(c, status, stdout, stderr, others, problems)
        # In a lock case the first (long) run publishes results/.
        check_tree(c, root, before, status, problems,
                   allow_new=("results",) if c["special"] == "lock" else ())
    except Failure as e:
        problems.append(str(e))

    shutil.rmtree(runner.tmpdir, ignore_errors=True)
    print("case %s: %s" % (c["name"], c["doc"]))
    if c["needs"]:
        print("  needs: %s" % c["needs"])
    print("  command: %s %s (ranks %d)" % (PROGRAM, " ".join(repr(a) if (not a or " " in a) else a
                                                       for a in c["args"]), c["ranks"]))
    if problems:
        allowed = c["status"] if isinstance(c["status"], tuple) else (c["status"],)
        print("FAIL")
        for pr in problems:
            print("  - " + pr)
        print("  expected: exit status %s; stderr: one line '%s: error: ...' matching /%s/"
              % (" or ".join(map(str, allowed)), PROGRAM, c["error"]))
        if "status" in report:
            print("  actual:   exit status %d" % report["status"])
            print("  --- actual stderr (rank 0) ---")
            print(show(report["stderr"]).rstrip())
            if report["others"].strip():
                print("  --- actual stderr (other ranks) ---")
                print(show(report["others"]).rstrip())
            print("  --- actual stdout (first 1500 characters) ---")
            print(show(report["stdout"], 1500).rstrip())
        print("  (kept %s)" % folder)
        return False
    print("PASS%s" % (" (%.1f s)" % report["elapsed"] if "elapsed" in report else ""))
    if not keep:
        shutil.rmtree(folder, ignore_errors=True)
    return True


def wait_for(predicate, timeout, step=0.05):
    end = time.time() + timeout
    while time.time() < end:
        if predicate():
            return True
        time.sleep(step)
    return False


def rows(path):
    try:
        with open(path) as f:
            return sum(1 for _ in f)
    except OSError:
        return 0


def run_lock(c, runner, problems):
    """A long serial run into results/, then the case's run into the same
    folder while the first is running: the second is refused, the first
    completes with a consistent statistics.csv."""
    root = runner.run_dir
    first = runner.start(c, ["long.prm"])
    stats = os.path.join(root, "results.partial", "statistics.csv")
    if not wait_for(lambda: rows(stats) >= 3 or first.poll() is not None, 15):
        runner.kill(first)
        raise Failure("the first (long) run did not start writing results.partial")
    if first.poll() is not None:
        raise Failure("the first (long) run ended before the second started (status %d)"
                      % first.returncode)
    second = runner.start(c, c["args"], ranks=c["ranks"])
    try:
        status, stdout, stderr, others, _, _ = runner.finish(second, c["timeout"])
    except Failure:
        runner.kill(first)
        first.wait()
        raise
    still_running = first.poll() is None
    try:
        st1, out1, err1, _, _, _ = runner.finish(first, 40)
    except Failure as e:
        raise Failure("the first run: " + str(e))
    if not still_running:
        problems.append("the first run had ended (status %s) before the second did: "
                        "inconclusive, or the second run broke it" % first.returncode)
    if st1 != 0:
        problems.append("the first run: exit status %d, expected 0; stderr: %s"
                        % (st1, show(err1, 400)))
    else:
        check_statistics(os.path.join(root, "results", "statistics.csv"), problems,
                         "the first run")
    return status, stdout, stderr, others


def run_stale_lock(c, runner):
    """A long run killed by SIGKILL after a few steps, then the case's run
    into the same folder."""
    root = runner.run_dir
    first = runner.start(c, ["long.prm"])
    stats = os.path.join(root, "results.partial", "statistics.csv")
    ok = wait_for(lambda: rows(stats) >= 3 or first.poll() is not None, 15)
    runner.kill(first, signal.SIGKILL)
    first.wait()
    if not ok or first.returncode != -signal.SIGKILL:
        raise Failure("the first (long) run was not killed while running (status %s)"
                      % first.returncode)
    p = runner.start(c, c["args"], ranks=c["ranks"])
    status, stdout, stderr, others, _, _ = runner.finish(p, c["timeout"])
    return status, stdout, stderr, others


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--exe", default=os.path.join(HERE, "..", "..", "build", PROGRAM))
    parser.add_argument("--mpiexec", default=shutil.which("mpiexec") or "mpiexec")
    parser.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "hostile"))
    parser.add_argument("--keep", action="store_true", help="keep the folders of passing cases")
    parser.add_argument("names", nargs="+")
    a = parser.parse_args()
    exe = os.path.abspath(a.exe)
    names = [c["name"] for c in cases.CASES] if a.names == ["all"] else a.names
    ok = True
    for name in names:
        ok = run_case(cases.get(name), exe, a.mpiexec, os.path.abspath(a.work), a.keep) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
