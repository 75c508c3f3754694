"""Meshes of several boxes for the self-contact checks, as Gmsh 2.2 files.

blocks(path, dim, boxes, simplex=False): each box is (lower, upper, cells,
material id); the boxes become disconnected bodies of one mesh. Boundary
ids (physical lines in 2D, surfaces in 3D): 1 on the face z = lower (y in
2D) of the first box, 4 on the face z = upper (y in 2D) of the last box,
2 on every box's face x = lower, 3 on every box's face y = lower (3D); 0
elsewhere (deal.II's default).
"""

import itertools


def blocks(path, dim, boxes, simplex=False):
    nodes = []
    elements = []  # (type, physical, node list)
    for body, (lower, upper, cells, material) in enumerate(boxes):
        n = cells
        base = len(nodes)
        ranges = [range(n[i] + 1) for i in range(dim)]
        index = {}
        for ijk in itertools.product(*reversed(ranges)):
            ijk = tuple(reversed(ijk))
            x = [lower[i] + (upper[i] - lower[i]) * ijk[i] / n[i]
                 for i in range(dim)]
            index[ijk] = len(nodes) + 1
            nodes.append(x + [0.0] * (3 - dim))

        def node(*ijk):
            return index[tuple(ijk)]

        if dim == 2:
            for i, j in itertools.product(range(n[0]), range(n[1])):
                q = [node(i, j), node(i + 1, j), node(i + 1, j + 1),
                     node(i, j + 1)]
                if simplex:
                    elements.append((2, material, [q[0], q[1], q[2]]))
                    elements.append((2, material, [q[0], q[2], q[3]]))
                else:
                    elements.append((3, material, q))
            for i in range(n[0]):
                if body == 0:
                    elements.append((1, 1, [node(i, 0), node(i + 1, 0)]))
                if body == len(boxes) - 1:
                    elements.append((1, 4, [node(i, n[1]),
                                            node(i + 1, n[1])]))
            for j in range(n[1]):
                elements.append((1, 2, [node(0, j), node(0, j + 1)]))
        else:
            for i, j, k in itertools.product(range(n[0]), range(n[1]),
                                             range(n[2])):
                h = [node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                     node(i, j + 1, k), node(i, j, k + 1),
                     node(i + 1, j, k + 1), node(i + 1, j + 1, k + 1),
                     node(i, j + 1, k + 1)]
                if simplex:
                    # Six tetrahedra around the diagonal h0 h6 (Kuhn):
                    # conforming between neighbours.
                    for path_ in ([1, 2], [1, 5], [3, 2], [3, 7], [4, 5],
                                  [4, 7]):
                        elements.append(
                            (4, material, [h[0], h[path_[0]], h[path_[1]],
                                           h[6]]))
                else:
                    elements.append((5, material, h))

            def face(a, b, c, d, tag):
                if simplex:
                    # The Kuhn split's face diagonals run from the face's
                    # lowest (i, j, k) corner to its highest.
                    elements.append((2, tag, [a, b, c]))
                    elements.append((2, tag, [a, c, d]))
                else:
                    elements.append((3, tag, [a, b, c, d]))

            if body == 0:
                for i, j in itertools.product(range(n[0]), range(n[1])):
                    face(node(i, j, 0), node(i + 1, j, 0),
                         node(i + 1, j + 1, 0), node(i, j + 1, 0), 1)
            if body == len(boxes) - 1:
                for i, j in itertools.product(range(n[0]), range(n[1])):
                    face(node(i, j, n[2]), node(i + 1, j, n[2]),
                         node(i + 1, j + 1, n[2]), node(i, j + 1, n[2]), 4)
            for j, k in itertools.product(range(n[1]), range(n[2])):
                face(node(0, j, k), node(0, j + 1, k), node(0, j + 1, k + 1),
                     node(0, j, k + 1), 2)
            for i, k in itertools.product(range(n[0]), range(n[2])):
                face(node(i, 0, k), node(i + 1, 0, k), node(i + 1, 0, k + 1),
                     node(i, 0, k + 1), 3)
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n")
        f.write("%d\n" % len(nodes))
        for k, x in enumerate(nodes):
            f.write("%d %.17g %.17g %.17g\n" % (k + 1, x[0], x[1], x[2]))
        f.write("$EndNodes\n$Elements\n%d\n" % len(elements))
        for k, (t, tag, ns) in enumerate(elements):
            f.write("%d %d 2 %d %d %s\n" % (k + 1, t, tag, tag,
                                          " ".join(map(str, ns))))
        f.write("$EndElements\n")
