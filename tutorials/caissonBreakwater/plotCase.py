#!/usr/bin/python3
"""Figures of the caisson-breakwater tutorial, into figures/:

    plotCase.py [START END]       (the analysis window [s], shaded; default 6 30)

    flume.png        the particles at t = 0, with the gauges, the pressure probes and the crest
    overtopping.png  the surface at the first gauge and on the berm, and the cumulative overtopping
    snapshot.png     the structure at the written time nearest the largest overtopping event
"""
import os
import sys

import subprocess

import matplotlib
import numpy as np
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def particles(time):
    """Positions and types of the particles written at `time` (a time directory's name), by way of
    mpsParticlesToCsv"""
    csv = os.path.join(time, "particles.csv")
    if not os.path.exists(csv):
        subprocess.run(["mpsParticlesToCsv", "-case", ".", "-time", time], check=True, stdout=subprocess.DEVNULL)
    with open(csv) as f:
        names = f.readline().strip().split(",")
    rows = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    return rows[:, [names.index("x"), names.index("y")]], rows[:, names.index("type")].astype(int)


def table(name, file):
    """The rows of a function object's table (first start time)."""
    base = os.path.join("postProcessing", name)
    start = sorted(os.listdir(base), key=float)[0]
    return np.loadtxt(os.path.join(base, start, file), comments="#", ndmin=2)


def draw(ax, x, kind, size):
    for k, colour in ((2, "0.6"), (1, "0.25"), (0, "#4292c6")):
        m = kind == k
        ax.scatter(x[m, 0], x[m, 1], s=size, c=colour, linewidths=0)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def main():
    start, end = (float(sys.argv[1]), float(sys.argv[2])) if len(sys.argv) == 3 else (6.0, 30.0)
    os.makedirs("figures", exist_ok=True)
    with open("system/controlDict") as f:
        functions = yaml.safe_load(f)["functions"]
    gauges = functions["gauges"]["x"]
    crest = functions["overtopping"]["crest"]
    probes = np.array(functions["caissonPressure"]["points"])

    x, kind = particles("0")
    fig, ax = plt.subplots(figsize=(11, 2.8))
    draw(ax, x, kind, 0.6)
    for g in gauges:
        ax.axvline(g, color="#e6550d", lw=0.8)
    ax.plot(*crest, "v", color="k", ms=6, label="overtopping crest")
    ax.plot(probes[:, 0], probes[:, 1], "o", color="#31a354", ms=3, label="pressure probes")
    ax.plot([], [], color="#e6550d", lw=0.8, label="wave gauges")
    ax.legend(loc="upper center", fontsize=8, ncol=3)
    ax.set_title("tutorials/caissonBreakwater at t = 0: %d particles" % len(kind), fontsize=9)
    fig.tight_layout()
    fig.savefig("figures/flume.png", dpi=120)

    surface = table("gauges", "surfaceHeight.dat")
    over = table("overtopping", "overtopping.dat")
    fig, (level, volume) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for column, g in ((1, gauges[0]), (len(gauges), gauges[-1])):
        level.plot(surface[:, 0], surface[:, column], lw=0.7, label="x = %g m" % g)
    level.set_ylabel("surface y [m]")
    level.legend(loc="upper left", fontsize=8)
    volume.plot(over[:, 0], 1e3 * over[:, 2], lw=1.2)
    volume.set_ylabel("cumulative overtopping [l/m]")
    volume.set_xlabel("t [s]")
    for ax in (level, volume):
        ax.axvspan(start, end, color="0.9", zorder=0)
        ax.grid(alpha=0.3)
    volume.text(start, volume.get_ylim()[1] * 0.9, "  analysis window", fontsize=8, va="top")
    fig.tight_layout()
    fig.savefig("figures/overtopping.png", dpi=120)

    # The written time nearest the steepest rise of the counted volume
    rate = np.gradient(over[:, 2], over[:, 0])
    peak = over[np.argmax(rate), 0]
    times = [d for d in os.listdir(".") if os.path.exists(os.path.join(d, "particles.vtp"))]
    nearest = min(times, key=lambda d: abs(float(d) - peak))
    x, kind = particles(nearest)
    fig, ax = plt.subplots(figsize=(8, 3.6))
    draw(ax, x, kind, 4)
    ax.plot(*crest, "v", color="k", ms=6)
    ax.set_xlim(3.0, 4.65)
    ax.set_ylim(0.0, 0.5)
    ax.set_title("t = %s s (the largest overtopping rate at %.2f s)" % (nearest, peak), fontsize=9)
    fig.tight_layout()
    fig.savefig("figures/snapshot.png", dpi=120)


if __name__ == "__main__":
    main()
