#!/usr/bin/python3
"""Draw the primary contour written by `invertible-elasticity --primary-contour`.

Usage: plot_primary_contour.py FOLDER [PROBES.csv[:LABEL] ...] [-o PNG]
(reads grid.csv and contour.csv of FOLDER, writes FOLDER/primary_contour.png
or PNG). Like Figs. 1, 2 and 8 of Stomakhin et al. 2012:
the downhill direction -grad Psi as arrows, the primary contour v.g = 0 in
yellow, the region that the sign convention excludes in gray, the inverted
region (J < 0) hatched in red, the rest state as a dot. Each PROBES.csv (a
simulation's probes.csv, 2D) adds the trajectory of every probe in sigma
space, one line per probe from the rest state (dot) to the last step
(cross), labelled LABEL in the legend.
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


def trajectories(path):
    """{probe: array of (sigma_1, sigma_2)} of a 2D probes.csv."""
    header, rows = read(path)
    if "sigma_1" not in header or "sigma_3" in header:
        sys.exit("%s: not the probes.csv of a 2D run with sigma columns" % path)
    probe, s1, s2 = (header.index(h) for h in ("probe", "sigma_1", "sigma_2"))
    out = {}
    for k in np.unique(rows[:, probe]):
        out[int(k)] = rows[rows[:, probe] == k][:, [s1, s2]]
    return out


def main(folder, probe_files=(), png=None):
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
    colors = ["tab:blue", "tab:green", "tab:purple", "tab:brown", "k"]
    for f, spec in enumerate(probe_files):
        path, _, label = spec.partition(":")
        for k, path_k in sorted(trajectories(path).items()):
            color = colors[f % len(colors)]
            ax.plot(path_k[:, 0], path_k[:, 1], color=color, linewidth=1.2,
                    marker=".", markersize=3, zorder=4,
                    label=(label or path) if k == 1 else None)
            ax.plot(path_k[-1, 0], path_k[-1, 1], "x", color=color, zorder=4)
    if probe_files:
        ax.legend(loc="upper right", fontsize=8)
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
    fig.savefig(png or folder + "/primary_contour.png", dpi=110)


if __name__ == "__main__":
    args = sys.argv[1:]
    png = None
    if "-o" in args:
        i = args.index("-o")
        if i + 1 >= len(args):
            sys.exit("usage: plot_primary_contour.py FOLDER [PROBES.csv[:LABEL] ...] [-o PNG]")
        png = args[i + 1]
        del args[i:i + 2]
    if len(args) < 1:
        sys.exit("usage: plot_primary_contour.py FOLDER [PROBES.csv[:LABEL] ...] [-o PNG]")
    try:
        main(args[0], args[1:], png)
    except (OSError, ValueError, IndexError) as e:
        sys.exit("plot_primary_contour.py: %s" % e)
