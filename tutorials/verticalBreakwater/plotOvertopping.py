#!/usr/bin/python3
"""Figures of the vertical-breakwater tutorial (after Fig. 6 of Gotoh, Ikari, Yagi & Sakai).

    plotOvertopping.py [--snapshots T...] -- VARIANT...

Reads cases/<variant>/postProcessing/{gauges,overtopping,wallForce}/0/*.dat and the particle CSV
files cases/<variant>/<T>/particles.csv (mpsParticlesToCsv), and writes into figures/:
    waterLevelAndOvertopping.png   water level seaward of the wall, cumulative overtopping volume,
                                   the horizontal force of the water on the wall
    snapshots.png                  particles coloured by surface layer and spray at the chosen times
    summary.dat                    peak water level, overtopping volume, largest horizontal force
                                   on the wall, and the differences
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    "standard": "standard criterion, no surface tension",
    "surfaceTension": "auxiliary-cell-8 with surface tension",
}


def read_table(path):
    """Columns of a function-object .dat file, and the header line naming them."""
    header, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("# Time"):
                header = line[2:].rstrip("\n").split("\t")
            elif line.strip() and not line.startswith("#"):
                rows.append([float(v) for v in line.split()])
    return header, [list(c) for c in zip(*rows)]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--snapshots", nargs="*", default=[])
    parser.add_argument("variants", nargs="+")
    args = parser.parse_args()
    os.makedirs("figures", exist_ok=True)

    fig, (level_ax, volume_ax, force_ax) = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    summary = []
    for v in args.variants:
        base = os.path.join("cases", v, "postProcessing")
        header, gauges = read_table(os.path.join(base, "gauges", "0", "surfaceHeight.dat"))
        wall = len(header) - 1  # the last gauge stands just seaward of the wall
        _, over = read_table(os.path.join(base, "overtopping", "0", "overtopping.dat"))
        label = LABELS.get(v, v)
        level_ax.plot(gauges[0], gauges[wall], lw=1, label=label)
        volume_ax.plot(over[0], [1e3 * x for x in over[2]], lw=1.5, label=label)
        force_file = os.path.join(base, "wallForce", "0", "forces.dat")
        largest = float("nan")
        if os.path.exists(force_file):
            _, force = read_table(force_file)
            force_ax.plot(force[0], force[1], lw=0.8, label=label)
            largest = max(force[1])
        finite = [y for y in gauges[wall] if not math.isnan(y)]
        summary.append((v, header[wall], max(finite) if finite else float("nan"), over[2][-1], int(over[3][-1]),
                        largest))
    level_ax.set_ylabel("water level seaward of the wall, y [m]")
    level_ax.legend(loc="upper left", fontsize=8)
    level_ax.grid(alpha=0.3)
    volume_ax.set_ylabel("cumulative overtopping [L/m]")
    volume_ax.legend(loc="upper left", fontsize=8)
    volume_ax.grid(alpha=0.3)
    force_ax.set_xlabel("t [s]")
    force_ax.set_ylabel("horizontal force on the wall [N/m]")
    force_ax.legend(loc="upper left", fontsize=8)
    force_ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join("figures", "waterLevelAndOvertopping.png"), dpi=120)

    with open(os.path.join("figures", "summary.dat"), "w") as f:
        f.write("# variant\tgauge\tpeak water level [m]\tovertopping volume [m^2]\tparticles [-]"
                "\tlargest Fx on the wall [N/m]\n")
        for row in summary:
            f.write("%s\t%s\t%.4f\t%.6g\t%d\t%.1f\n" % row)
        if len(summary) == 2 and summary[0][3] > 0:
            f.write("# difference (%s - %s) / %s: peak level %+.1f %%, overtopping volume %+.1f %%\n" % (
                summary[1][0], summary[0][0], summary[0][0],
                100 * (summary[1][2] - summary[0][2]) / summary[0][2],
                100 * (summary[1][3] - summary[0][3]) / summary[0][3]))
            f.write("# one run a variant is one realisation: runs that differ only in round-off overtop\n"
                    "# 153 to 164 particles; over six a variant surface tension overtops 4.8 +- 1.6 % less\n"
                    "# (doc/waves.md, the breakwater's ensemble), and one pair alone can give either sign\n")
    print(open(os.path.join("figures", "summary.dat")).read(), end="")

    times = [t for t in args.snapshots
             if all(os.path.exists(os.path.join("cases", v, t, "particles.csv")) for v in args.variants)]
    if not times:
        return
    fig, axes = plt.subplots(len(times), len(args.variants), figsize=(5.5 * len(args.variants), 1.9 * len(times)),
                             squeeze=False)
    for row, t in enumerate(times):
        for col, v in enumerate(args.variants):
            ax = axes[row][col]
            with open(os.path.join("cases", v, t, "particles.csv")) as f:
                parts = list(csv.DictReader(f))
            layer = "surfaceLayer" if "surfaceLayer" in parts[0] else "freeSurface"
            groups = {"wall": [], "water": [], "surface": [], "spray": []}
            for p in parts:
                x, y = float(p["x"]), float(p["y"])
                if x < 1.7:
                    continue  # the wall region only
                if p["type"] != "0":
                    groups["wall"].append((x, y))
                elif p.get("spray") == "1":
                    groups["spray"].append((x, y))
                elif p[layer] == "1":
                    groups["surface"].append((x, y))
                else:
                    groups["water"].append((x, y))
            style = {"wall": "0.3", "water": "#9ecae1", "surface": "#08519c", "spray": "#e6550d"}
            for name, pts in groups.items():
                if pts:
                    ax.scatter(*zip(*pts), s=2.5, c=style[name], label=name, linewidths=0)
            ax.set_aspect("equal")
            ax.set_xlim(1.7, 3.1)
            ax.set_ylim(-0.05, 0.35)
            ax.set_title("%s, t = %s s (surface: %s)" % (v, t, "delta1" if layer == "surfaceLayer" else "delta0"),
                         fontsize=8)
            ax.tick_params(labelsize=7)
            if row == len(times) - 1:
                ax.set_xlabel("x [m]", fontsize=8)
            if col == 0:
                ax.set_ylabel("y [m]", fontsize=8)
    axes[0][0].legend(loc="upper left", fontsize=7, markerscale=4)
    fig.tight_layout()
    fig.savefig(os.path.join("figures", "snapshots.png"), dpi=120)


if __name__ == "__main__":
    main()
