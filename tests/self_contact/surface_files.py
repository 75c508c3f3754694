"""Surface obstacles' files for the checks: STL (ASCII or binary) and Gmsh
MSH 2.2 curves of lines, written here."""
import struct


def box_triangles(lower, upper):
    """The 12 triangles of the box [lower, upper], outward normals."""
    x0, y0, z0 = lower
    x1, y1, z1 = upper
    p = [(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0),
         (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6),
             (1, 2, 6, 5), (0, 4, 7, 3)]
    triangles = []
    for a, b, c, d in quads:
        triangles.append((p[a], p[b], p[c]))
        triangles.append((p[a], p[c], p[d]))
    return triangles


def plate_triangles(lower, upper, z, n):
    """A square plate at height z over [lower, upper]^2 in n x n squares,
    each two triangles."""
    triangles = []
    for i in range(n):
        for j in range(n):
            xa = lower + (upper - lower) * i / n
            xb = lower + (upper - lower) * (i + 1) / n
            ya = lower + (upper - lower) * j / n
            yb = lower + (upper - lower) * (j + 1) / n
            triangles.append(((xa, ya, z), (xb, ya, z), (xb, yb, z)))
            triangles.append(((xa, ya, z), (xb, yb, z), (xa, yb, z)))
    return triangles


def write_stl(path, triangles, binary=False):
    if binary:
        with open(path, "wb") as f:
            f.write(b"solid written as binary".ljust(80, b" "))
            f.write(struct.pack("<I", len(triangles)))
            for t in triangles:
                f.write(struct.pack("<3f", 0., 0., 0.))
                for p in t:
                    f.write(struct.pack("<3f", *p))
                f.write(struct.pack("<H", 0))
        return
    with open(path, "w") as f:
        f.write("solid surface\n")
        for t in triangles:
            f.write(" facet normal 0 0 0\n  outer loop\n")
            for p in t:
                f.write("   vertex %.17g %.17g %.17g\n" % p)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid surface\n")


def write_lines(path, points):
    """A Gmsh MSH 2.2 file of the polyline through @p points (2D)."""
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n"
                % len(points))
        for i, p in enumerate(points):
            f.write("%d %.17g %.17g 0\n" % (i + 1, p[0], p[1]))
        f.write("$EndNodes\n$Elements\n%d\n" % (len(points) - 1))
        for i in range(len(points) - 1):
            f.write("%d 1 2 1 1 %d %d\n" % (i + 1, i + 1, i + 2))
        f.write("$EndElements\n")


def write_quad_plate(path, lower, upper, z, n):
    """A Gmsh MSH 2.2 surface of n x n quadrilaterals, the plate at height
    z over [lower, upper]^2 (3D)."""
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n"
                % ((n + 1) ** 2))
        for j in range(n + 1):
            for i in range(n + 1):
                f.write("%d %.17g %.17g %.17g\n"
                        % (j * (n + 1) + i + 1,
                           lower + (upper - lower) * i / n,
                           lower + (upper - lower) * j / n, z))
        f.write("$EndNodes\n$Elements\n%d\n" % (n * n))
        for j in range(n):
            for i in range(n):
                a = j * (n + 1) + i + 1
                f.write("%d 3 2 1 1 %d %d %d %d\n"
                        % (j * n + i + 1, a, a + 1, a + n + 2, a + n + 1))
        f.write("$EndElements\n")
