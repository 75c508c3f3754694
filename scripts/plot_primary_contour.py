#!/usr/bin/python3
"""Draw the primary contour written by `invertible-elasticity --primary-contour`.

Usage: plot_primary_contour.py FOLDER [PROBES.csv[:LABEL] ...] [-o PNG]

Reads grid.csv and contour.csv of FOLDER and writes FOLDER/primary_contour.png
(or PNG), like Figs. 1, 2 and 8 of Stomakhin et al. 2012: the downhill
direction -grad Psi as arrows, the primary contour v.g = 0 in yellow, the
region that the sign convention excludes in gray, the inverted region (J < 0)
hatched in red, the rest state as a dot. Each PROBES.csv (a simulation's
probes.csv, 2D) adds the trajectory of every probe in sigma space, one line
per probe from the rest state (dot) to the last step (cross), labelled LABEL
in the legend.
"""
import argparse
import csv
import os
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
    header, grid = read(os.path.join(folder, "grid.csv"))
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
    _, contour = read(os.path.join(folder, "contour.csv"))
    if len(contour):
        for s in np.unique(contour[:, 0]):
            seg = contour[contour[:, 0] == s]
            ax.plot(seg[:, dim - 1], seg[:, dim], color="gold", linewidth=2)
    colors = ["tab:blue", "tab:green", "tab:purple", "tab:brown", "k"]
    for f, (path, label) in enumerate(probe_files):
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
    fig.savefig(png or os.path.join(folder, "primary_contour.png"), dpi=110)


def probe_file_and_label(spec):
    """PROBES.csv[:LABEL]: a SPEC that names an existing file is a file
    (its name may hold a ':'); else split at the first ':' whose left part
    is a file, else at the first ':'."""
    if os.path.isfile(spec):
        return spec, ""
    for i, c in enumerate(spec):
        if c == ":" and os.path.isfile(spec[:i]):
            return spec[:i], spec[i + 1:]
    path, _, label = spec.partition(":")
    return path, label


if __name__ == "__main__":
    parser = argparse.ArgumentParser(
        prog="plot_primary_contour.py",
        description="\n\n".join(__doc__.split("\n\n")[::2]),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("folder", metavar="FOLDER",
                        help="the Primary contour/Output folder of a "
                        "--primary-contour run (holds grid.csv and "
                        "contour.csv)")
    parser.add_argument("probes", metavar="PROBES.csv[:LABEL]", nargs="*",
                        help="the probes.csv of a 2D simulation, drawn as "
                        "one sigma trajectory per probe; LABEL names it in "
                        "the legend (default: the file name)")
    parser.add_argument("-o", dest="png", metavar="PNG",
                        help="the picture to write (default: "
                        "FOLDER/primary_contour.png)")
    a = parser.parse_args()
    try:
        main(a.folder, [probe_file_and_label(s) for s in a.probes], a.png)
    except (OSError, ValueError, IndexError) as e:
        sys.exit("plot_primary_contour.py: %s" % e)
