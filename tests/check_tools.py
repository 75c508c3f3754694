"""Helpers of the tests' check.py scripts (tests/dynamics, tests/experiments):
parameter files with entries replaced, runs of the program, CSV tables."""
import csv
import math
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


def read_vtu(path, cells=None):
    """The points and point data of a VTU file written by deal.II (binary
    DataArrays, zlib-compressed, base64; or ascii), and of each piece of a
    .pvtu. Returns (points, fields): points a list of coordinate triples,
    fields a dict name -> list of per-point tuples. With a list @p cells,
    each cell's (VTK type, point indices into points) is appended to it."""
    import base64
    import struct
    import zlib
    folder = os.path.dirname(path)
    text = open(path).read()
    if path.endswith(".pvtu"):
        points, fields = [], {}
        for piece in re.findall(r'<Piece Source="([^"]+)"', text):
            mine = [] if cells is not None else None
            p, f = read_vtu(os.path.join(folder, piece), mine)
            if cells is not None:
                cells.extend((kind, [len(points) + i for i in ids])
                             for kind, ids in mine)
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
    if cells is not None:
        named = {re.search(r'Name="([^"]+)"', a).group(1): (a, b)
                 for a, b in arrays if 'Name="' in a}
        connectivity = [int(v[0]) for v in decode(*named["connectivity"])]
        offsets = [int(v[0]) for v in decode(*named["offsets"])]
        types = [int(v[0]) for v in decode(*named["types"])]
        start = 0
        for kind, end in zip(types, offsets):
            cells.append((kind, connectivity[start:end]))
            start = end
    point_data = text.split("<PointData", 1)
    fields = {}
    if len(point_data) == 2:
        block = point_data[1].split("</PointData>", 1)[0]
        for attributes, body in re.findall(
                r"<DataArray([^>]*)>(.*?)</DataArray>", block, re.S):
            name = re.search(r'Name="([^"]+)"', attributes).group(1)
            fields[name] = decode(attributes, body)
    return points, fields


def surface_crossings(pvtu, obstacles=None):
    """The pairs of boundary triangles that cross at the state of the .pvtu
    @p pvtu (the mesh's points moved by its "displacement" field), and
    of those against the triangles of @p obstacles (an _obstacles.vtu):
    an edge of one through the other, pairs that share a vertex left out.
    Tetrahedra (VTK 10) and triangles (5) of the body; hexahedra (12) and
    quadrilaterals (9) as two triangles a face (a hexahedron's faces along
    the diagonal the program's collision surface takes). The points of the cells'
    patches are merged where their reference coordinates are equal (to
    1e-9). Returns (crossing pairs, boundary triangles)."""
    cells = []
    points, fields = read_vtu(pvtu, cells)
    index, merged = {}, []
    for p in points:
        key = tuple(round(c, 9) for c in p)
        merged.append(index.setdefault(key, len(index)))
    x = [None] * len(index)
    u = fields["displacement"]
    for i, p in enumerate(points):
        x[merged[i]] = tuple(p[c] + (u[i][c] if c < len(u[i]) else 0.)
                             for c in range(3))
    faces = {}
    tet = ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3))
    # Each face from the corner whose two coordinates along it are the
    # cell's lower ones, so that a, c of (a, b, c), (a, c, d) below is the
    # diagonal the program's collision surface takes (deal.II's face
    # vertices 0 and 3, ContactSurface's face_facets): a warped (twisted)
    # quadrilateral split along the other one is another surface, whose
    # triangles can cross where the program's are apart.
    hexa = ((0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5),
            (3, 7, 6, 2), (0, 4, 7, 3))
    for kind, ids in cells:
        v = [merged[i] for i in ids]
        if kind == 10:
            for f in tet:
                key = tuple(sorted(v[i] for i in f))
                faces[key] = faces.get(key, 0) + 1
        elif kind == 12:
            for f in hexa:
                key = tuple(sorted(v[i] for i in f))
                faces.setdefault(key, [0, [v[i] for i in f]])[0] += 1
    triangles = []
    for key, count in faces.items():
        if isinstance(count, list):
            if count[0] == 1:
                a, b, c, d = count[1]
                triangles += [(a, b, c), (a, c, d)]
        elif count == 1:
            triangles.append(key)
    n_body = len(triangles)
    if obstacles is not None:
        text = open(obstacles).read()
        arrays = re.findall(r"<DataArray([^>]*)>(.*?)</DataArray>", text,
                            re.S)
        coordinates = [float(v) for v in arrays[0][1].split()]
        connectivity = [int(v) for v in arrays[1][1].split()]
        first = len(x)
        for i in range(0, len(coordinates), 3):
            x.append(tuple(coordinates[i:i + 3]))
        for i in range(0, len(connectivity), 3):
            triangles.append(tuple(first + v for v in connectivity[i:i + 3]))

    def sub(a, b):
        return (a[0] - b[0], a[1] - b[1], a[2] - b[2])

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0])

    def dot(a, b):
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]

    def segment_through(p, q, t):
        a, b, c = x[t[0]], x[t[1]], x[t[2]]
        n = cross(sub(b, a), sub(c, a))
        dp, dq = dot(n, sub(p, a)), dot(n, sub(q, a))
        if dp * dq > 0 or dp == dq:
            return False
        s = dp / (dp - dq)
        y = tuple(p[i] + s * (q[i] - p[i]) for i in range(3))
        for e0, e1 in ((a, b), (b, c), (c, a)):
            if dot(cross(sub(e1, e0), sub(y, e0)), n) < 0:
                return False
        return True

    # A uniform grid of boxes of the mean edge length.
    lengths = [math.dist(x[t[0]], x[t[1]]) for t in triangles[:n_body]]
    h = max(sum(lengths) / max(len(lengths), 1), 1e-12)
    grid = {}
    boxes = []
    for k, t in enumerate(triangles):
        lo = [min(x[v][c] for v in t) for c in range(3)]
        hi = [max(x[v][c] for v in t) for c in range(3)]
        boxes.append((lo, hi))
        for i in range(int(math.floor(lo[0] / h)), int(math.floor(hi[0] / h)) + 1):
            for j in range(int(math.floor(lo[1] / h)),
                           int(math.floor(hi[1] / h)) + 1):
                for m in range(int(math.floor(lo[2] / h)),
                               int(math.floor(hi[2] / h)) + 1):
                    grid.setdefault((i, j, m), []).append(k)
    seen, crossing = set(), 0
    for members in grid.values():
        for ia in range(len(members)):
            for ib in range(ia + 1, len(members)):
                a, b = members[ia], members[ib]
                if a >= n_body and b >= n_body:
                    continue
                key = (min(a, b), max(a, b))
                if key in seen:
                    continue
                seen.add(key)
                ta, tb = triangles[a], triangles[b]
                if set(ta) & set(tb):
                    continue
                (la, ha), (lb, hb) = boxes[a], boxes[b]
                if any(ha[c] < lb[c] or hb[c] < la[c] for c in range(3)):
                    continue
                if any(segment_through(x[ta[i]], x[ta[(i + 1) % 3]], tb)
                       for i in range(3)) or \
                   any(segment_through(x[tb[i]], x[tb[(i + 1) % 3]], ta)
                       for i in range(3)):
                    crossing += 1
    return crossing, n_body
