#!/usr/bin/env python3
"""A graded hexahedral quarter block for a Hertz indentation (issue 30's
linear-solver benchmark, doc/benchmarks.md): the cube [0, L]^2 x [-L, 0]
with n cells along each axis whose sizes grow geometrically from H0 at
x = 0, y = 0 and z = 0 (the contact point at the origin of the top face),
so that the cells along the axes are long in one direction and thin in
the others (aspect ratios up to L q^(n-1) / H0). Written as a Gmsh 2.2
ASCII file with physical tags: boundary ids 0 (x = 0), 1 (x = L),
2 (y = 0), 3 (y = L), 4 (z = -L), 5 (z = 0), material id 1.

Usage: graded_block.py N L H0 FILE.msh
  e.g. graded_block.py 32 1.0 0.0005 graded32.msh (107 811 DoFs of Q1,
  aspect ratio 344)."""
import sys
def graded(n, length, h0):
    # geometric sizes h0 q^i, i < n, summing to length: q by bisection
    lo, hi = 1.0 + 1e-12, 3.0
    for _ in range(200):
        q = 0.5 * (lo + hi)
        s = h0 * (q**n - 1) / (q - 1)
        if s > length: hi = q
        else: lo = q
    x = [0.0]
    for i in range(n):
        x.append(x[-1] + h0 * q**i)
    x[-1] = length
    return x, q
if len(sys.argv) != 5:
    sys.exit(__doc__)
n = int(sys.argv[1]); L = float(sys.argv[2]); h0 = float(sys.argv[3]); out = sys.argv[4]
if n < 1 or not 0 < h0 * n < L:
    sys.exit("graded_block.py: need N >= 1 and 0 < N H0 < L")
xs, q = graded(n, L, h0)
zs = [-z for z in reversed(xs)]   # fine at z = 0
N = n + 1
def node(i, j, k): return 1 + i + N * (j + N * k)
lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", str(N**3)]
for k in range(N):
    for j in range(N):
        for i in range(N):
            lines.append("%d %.17g %.17g %.17g" % (node(i, j, k), xs[i], xs[j], zs[k]))
lines.append("$EndNodes")
els = []
for k in range(n):
    for j in range(n):
        for i in range(n):
            v = [node(i,j,k), node(i+1,j,k), node(i+1,j+1,k), node(i,j+1,k),
                 node(i,j,k+1), node(i+1,j,k+1), node(i+1,j+1,k+1), node(i,j+1,k+1)]
            els.append((5, 1, v))
for a in range(n):
    for b in range(n):
        els.append((3, 0, [node(0,a,b), node(0,a+1,b), node(0,a+1,b+1), node(0,a,b+1)]))
        els.append((3, 1, [node(n,a,b), node(n,a+1,b), node(n,a+1,b+1), node(n,a,b+1)]))
        els.append((3, 2, [node(a,0,b), node(a+1,0,b), node(a+1,0,b+1), node(a,0,b+1)]))
        els.append((3, 3, [node(a,n,b), node(a+1,n,b), node(a+1,n,b+1), node(a,n,b+1)]))
        els.append((3, 4, [node(a,b,0), node(a+1,b,0), node(a+1,b+1,0), node(a,b+1,0)]))
        els.append((3, 5, [node(a,b,n), node(a+1,b,n), node(a+1,b+1,n), node(a,b+1,n)]))
lines += ["$Elements", str(len(els))]
for e, (t, tag, v) in enumerate(els, 1):
    lines.append("%d %d 2 %d %d %s" % (e, t, tag, tag, " ".join(map(str, v))))
lines.append("$EndElements")
open(out, "w").write("\n".join(lines) + "\n")
print("q = %.4f, smallest %.3g, largest %.3g, aspect %.0f, nodes %d, dofs %d" % (q, h0, xs[-1]-xs[-2], (xs[-1]-xs[-2])/h0, N**3, 3*N**3))
