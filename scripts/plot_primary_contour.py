#!/usr/bin/python3
"""Draw the primary contour written by `invertible-elasticity --primary-contour`.

Usage: plot_primary_contour.py FOLDER   (reads grid.csv and contour.csv there,
writes primary_contour.png). Like Figs. 1, 2 and 8 of Stomakhin et al. 2012:
the downhill direction -grad Psi as arrows, the primary contour v.g = 0 in
yellow, the region that the sign convention excludes in gray, the inverted
region (J < 0) hatched in red, the rest state as a dot.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def main(folder):
    header, grid = read(folder + "/grid.csv")
    dim = sum(1 for h in header if h.startswith("sigma_"))
    n = int(round(np.sqrt(len(grid))))
    # The plotted plane: the last two stretches (3D: sigma_1 is fixed).
    x = grid[:, dim - 2].reshape(n, n)
    y = grid[:, dim - 1].reshape(n, n)
    gx = grid[:, 2 * dim - 2].reshape(n, n)
    gy = grid[:, 2 * dim - 1].reshape(n, n)
    valid = grid[:, 3 * dim + 1].reshape(n, n)
    inverted = grid[:, 3 * dim + 2].reshape(n, n)

    fig, ax = plt.subplots(figsize=(6.4, 6.0))
    ax.contourf(x, y, 1 - valid, levels=[0.5, 1.5], colors=["0.8"])
    ax.contourf(x, y, inverted, levels=[0.5, 1.5], colors="none",
                hatches=["//"])
    ax.contour(x, y, inverted, levels=[0.5], colors=["tab:red"],
               linewidths=0.6)
    step = max(1, n // 25)
    norm = np.hypot(gx, gy)
    norm[norm == 0] = 1
    ax.quiver(x[::step, ::step], y[::step, ::step],
              (-gx / norm)[::step, ::step], (-gy / norm)[::step, ::step],
              color="tab:orange", angles="xy", scale=40, width=0.003)
    _, contour = read(folder + "/contour.csv")
    if len(contour):
        for s in np.unique(contour[:, 0]):
            seg = contour[contour[:, 0] == s]
            ax.plot(seg[:, dim - 1], seg[:, dim], color="gold", linewidth=2)
    ax.plot([1], [1], "o", color="yellow", markeredgecolor="k", zorder=5)
    ax.axhline(0, color="k", linewidth=0.5)
    ax.axvline(0, color="k", linewidth=0.5)
    names = ["sigma_1", "sigma_2", "sigma_3"]
    ax.set_xlabel(r"$\sigma_%d$" % (dim - 1))
    ax.set_ylabel(r"$\sigma_%d$" % dim)
    title = "primary contour (yellow), -grad Psi (arrows)"
    if dim == 3:
        title += ", slice $\\sigma_1$ = %g" % grid[0, 0]
    ax.set_title(title, fontsize=10)
    ax.set_aspect("equal")
    ax.set_xlim(x.min(), x.max())
    ax.set_ylim(y.min(), y.max())
    del names
    fig.tight_layout()
    fig.savefig(folder + "/primary_contour.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_primary_contour.py FOLDER")
    main(sys.argv[1])
