#!/usr/bin/python3
"""The dam break of Zhou, De Kat & Buchner (1999) against the laboratory's records: the water height
at H1 and H2 and the pressure on the wall at P2.

    impact.py [CASE=.] [--pressure-tolerance F] [--height-tolerance F] [--end T] [--plot FILE]

The laboratory's clock does not start at the release: one offset, fitted where the front first
reaches 0.02 m at H2, puts its three records on the run's clock; the arrivals at H1 and P2 are then
compared. Pressures are 50-ms running means, since the laboratory's points scatter about the peaks:
the impact is the highest in the 0.3 s after the front reaches the wall, the plateau the mean over
the 0.5 s after that (4.25-4.75 s on the laboratory's clock), the fall-back peak the highest in the
0.35 s after it. The heights are compared at the laboratory's points from the front's arrival to the
end of its record (or of the run, or T s after the release): the mean difference over the mean
height. With tolerances it is a check (exit 1
if the impact or the plateau is not within F of the laboratory's, or the height error at a gauge is
larger than F). The plot (default CASE/impact.png) draws the three records.
"""
import argparse
import os
import sys
from pathlib import Path

import numpy as np

PROJECT = Path(os.environ.get("MPS_PROJECT_DIR", Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(PROJECT / "applications" / "utilities" / "mpsWaveAnalysis"))
from mpsWaveAnalysis import read_gauges  # noqa: E402

LABORATORY = PROJECT / "test" / "data" / "zhou1999"
GAUGES = {"H1": 2.725, "H2": 2.228}        # [m]
FRONT = 0.02                               # [m], the height that marks the front's arrival
WALL_ARRIVAL = 1500.0                      # [Pa], the pressure that marks it at P2 (noise < 0.9 kPa)
SMOOTHING = 0.05                           # [s], the running mean of the pressures
#: windows after the front reaches the wall [s]: the impact, the plateau, the fall-back peak
IMPACT, PLATEAU, FALL_BACK = (0.0, 0.3), (0.3, 0.8), (0.8, 1.15)


def laboratory(name):
    """Times and values of a laboratory record, in time order."""
    data = np.loadtxt(LABORATORY / f"{name}.csv", delimiter=",", skiprows=1)
    data = data[np.argsort(data[:, 0])]
    return data[:, 0], data[:, 1]


def run_record(case, file_name):
    """The first log called FILE_NAME under CASE/postProcessing."""
    logs = sorted(Path(case, "postProcessing").glob(f"*/*/{file_name}"))
    if not logs:
        sys.exit(f"impact.py: no {file_name} under {case}/postProcessing")
    return logs[0]


def first_crossing(t, y, level, after=-np.inf):
    """The first time after AFTER that y rises through LEVEL, interpolated; None if it never does."""
    above = (y >= level) & (t > after)
    if not above.any():
        return None
    i = int(np.argmax(above))
    if i == 0 or t[i - 1] <= after:
        return t[i]
    return t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1])


def running_mean(t, y, width):
    """Y on an even 1-ms grid over t, averaged over WIDTH: returns the grid and the means."""
    grid = np.arange(t[0], t[-1], 1e-3)
    values = np.interp(grid, t, y)
    n = max(1, int(round(width / 1e-3)))
    return grid, np.convolve(values, np.ones(n) / n, mode="same")


def pressure_figures(t, p, wall_time):
    """The impact peak, the plateau and the fall-back peak of a pressure record [Pa]."""
    grid, mean = running_mean(t, p, SMOOTHING)
    s = grid - wall_time

    def inside(window):
        keep = (s >= window[0]) & (s < window[1])
        if not keep.any():
            sys.exit("impact.py: the pressure record ends before the fall-back; run to endTime 4")
        return mean[keep]

    return inside(IMPACT).max(), inside(PLATEAU).mean(), inside(FALL_BACK).max()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("case", nargs="?", default=".")
    parser.add_argument("--pressure-tolerance", type=float,
                        help="the impact and the plateau within this fraction of the laboratory's")
    parser.add_argument("--height-tolerance", type=float,
                        help="the mean height error at H1 and H2 within this fraction of the mean height")
    parser.add_argument("--end", type=float, help="compare the heights up to this time after the release [s]")
    parser.add_argument("--plot", help="the figure (default CASE/impact.png)")
    args = parser.parse_args()
    failed = []

    times, xs, heights = read_gauges(run_record(args.case, "surfaceHeight.dat"))
    heights = np.nan_to_num(heights, nan=0.0)  # no water at a gauge: a dry bed
    column = {name: int(np.argmin(np.abs(xs - x))) for name, x in GAUGES.items()}
    for name, x in GAUGES.items():
        if abs(xs[column[name]] - x) > 1e-6:
            sys.exit(f"impact.py: the run has no gauge at {name}, x = {x} m")
    pressure_log = np.loadtxt(run_record(args.case, "p.dat"), comments="#", ndmin=2)
    p_time, p_run = pressure_log[:, 0], np.nan_to_num(pressure_log[:, 1], nan=0.0)

    lab = {name: laboratory(name.lower()) for name in ("H1", "H2", "P2")}
    arrival_lab = first_crossing(*lab["H2"], FRONT)
    arrival_run = first_crossing(times, heights[:, column["H2"]], FRONT)
    if arrival_run is None:
        sys.exit("impact.py: the front never reached H2")
    offset = arrival_lab - arrival_run
    print(f"clock offset {offset:.3f} s (the laboratory's time less the run's), "
          f"fitted at the front's arrival at H2: {arrival_run:.3f} s after the release")

    print("arrival      run [s]   laboratory [s]   difference [ms]")
    h1_run = first_crossing(times, heights[:, column["H1"]], FRONT)
    h1_lab = first_crossing(*lab["H1"], FRONT) - offset
    wall_run = first_crossing(p_time, p_run, WALL_ARRIVAL)
    wall_lab = first_crossing(*lab["P2"], WALL_ARRIVAL, after=4.0) - offset  # noise before 4.0 s
    for name, run, measured in (("H1", h1_run, h1_lab), ("P2", wall_run, wall_lab)):
        if run is None:
            sys.exit(f"impact.py: the front never reached {name}")
        print(f"{name:10s} {run:9.3f} {measured:16.3f} {1e3 * (run - measured):+17.0f}")

    print("pressure at P2      run [Pa]   laboratory [Pa]   difference")
    run_p = pressure_figures(p_time, p_run, wall_run)
    lab_p = pressure_figures(lab["P2"][0] - offset, lab["P2"][1], wall_lab)
    for k, what in enumerate(("impact peak", "plateau", "fall-back peak")):
        error = run_p[k] / lab_p[k] - 1.0
        print(f"{what:16s} {run_p[k]:11.0f} {lab_p[k]:17.0f} {100 * error:+11.1f} %")
        if k < 2 and args.pressure_tolerance is not None and abs(error) > args.pressure_tolerance:
            failed.append(f"the {what} at P2 is {100 * error:+.1f} % from the laboratory's")

    print("height      mean error / mean height   highest: run [m]   laboratory [m]")
    for name in GAUGES:
        t_lab, h_lab = lab[name]
        t_lab = t_lab - offset
        end = times[-1] if args.end is None else min(args.end, times[-1])
        keep = (t_lab >= arrival_run) & (t_lab <= end)
        h_run = np.interp(t_lab[keep], times, heights[:, column[name]])
        error = np.mean(np.abs(h_run - h_lab[keep])) / np.mean(h_lab[keep])
        print(f"{name:10s} {100 * error:19.1f} % {heights[:, column[name]].max():20.3f} {h_lab.max():16.3f}")
        if args.height_tolerance is not None and error > args.height_tolerance:
            failed.append(f"the height at {name} is {100 * error:.1f} % from the laboratory's on average")

    plot(args, times, heights, column, p_time, p_run, lab, offset)
    for message in failed:
        print(f"impact.py: {message}: not within the tolerance")
    return 1 if failed else 0


def plot(args, times, heights, column, p_time, p_run, lab, offset):
    """The three records, the run's against the laboratory's on the run's clock."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for axis, name in zip(axes[:2], GAUGES):
        axis.plot(times, heights[:, column[name]], label="mpsOvertoppingFoam")
        axis.plot(lab[name][0] - offset, lab[name][1], "k.", markersize=3, label="Zhou et al. (1999)")
        axis.set_ylabel(f"h at {name} [m]")
    grid, mean = running_mean(p_time, p_run, SMOOTHING)
    axes[2].plot(p_time, p_run / 1e3, color="0.8", linewidth=0.5, label="run, every step")
    axes[2].plot(grid, mean / 1e3, label="run, 50-ms mean")
    axes[2].plot(lab["P2"][0] - offset, lab["P2"][1] / 1e3, "k.", markersize=3, label="laboratory")
    axes[2].set_ylabel("p at P2 [kPa]")
    axes[2].set_xlabel("t after the release [s]")
    axes[0].legend()
    axes[2].legend()
    axes[2].set_xlim(0, times[-1])
    figure.tight_layout()
    figure.savefig(args.plot or Path(args.case, "impact.png"), dpi=120)


if __name__ == "__main__":
    sys.exit(main())
