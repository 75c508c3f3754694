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
    in keys stand for spaces; each entry must occur once; a value of None
    removes the entry's line) and Output folder = FOLDER, written to
    FOLDER.prm; returns that path."""
    text = open(path).read()
    for key, value in entries.items():
        key = key.replace("_", " ")
        if value is None:
            text, n = re.subn(r"(?m)^\s*set %s\s*=.*\n" % re.escape(key),
                              "", text)
        else:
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


def read_vtu(path):
    """The points and point data of a VTU file written by deal.II (binary
    DataArrays, zlib-compressed, base64; or ascii), and of each piece of a
    .pvtu. Returns (points, fields): points a list of coordinate triples,
    fields a dict name -> list of per-point tuples."""
    import base64
    import struct
    import zlib
    folder = os.path.dirname(path)
    text = open(path).read()
    if path.endswith(".pvtu"):
        points, fields = [], {}
        for piece in re.findall(r'<Piece Source="([^"]+)"', text):
            p, f = read_vtu(os.path.join(folder, piece))
            points += p
            for name, values in f.items():
                fields.setdefault(name, []).extend(values)
        return points, fields
    kinds = {"Float32": "f", "Float64": "d", "Int32": "i", "Int64": "q",
             "UInt8": "B"}

    def decode(attributes, body):
        kind = kinds[re.search(r'type="(\w+)"', attributes).group(1)]
        n = int((re.search(r'NumberOfComponents="(\d+)"', attributes) or
                 re.match(r"()", "")).group(1) or 1)
        if 'format="ascii"' in attributes:
            values = [float(x) for x in body.split()]
        else:
            body = "".join(body.split())
            blocks = struct.unpack("<I", base64.b64decode(body[:8])[:4])[0]
            header = 4 * (3 + blocks)
            length = (header + 2) // 3 * 4
            sizes = struct.unpack("<%dI" % (3 + blocks),
                                  base64.b64decode(body[:length])[:header])
            data = base64.b64decode(body[length:])
            raw, start = b"", 0
            for size in sizes[3:]:
                raw += zlib.decompress(data[start:start + size])
                start += size
            count = len(raw) // struct.calcsize(kind)
            values = struct.unpack("<%d%s" % (count, kind), raw)
        return [tuple(values[i:i + n]) for i in range(0, len(values), n)]

    arrays = re.findall(r"<DataArray([^>]*)>(.*?)</DataArray>", text, re.S)
    points = decode(*arrays[0])
    point_data = text.split("<PointData", 1)
    fields = {}
    if len(point_data) == 2:
        block = point_data[1].split("</PointData>", 1)[0]
        for attributes, body in re.findall(
                r"<DataArray([^>]*)>(.*?)</DataArray>", block, re.S):
            name = re.search(r'Name="([^"]+)"', attributes).group(1)
            fields[name] = decode(attributes, body)
    return points, fields
