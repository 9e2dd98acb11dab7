#!/usr/bin/python3
"""The crest of a solitary wave along a row of gauges: its height at each gauge and its celerity.

    solitaryCrest.py [CASE=.] [--H H --h h] [--from X0=1] [--to X1=5] [--height-tolerance F]
                     [--celerity-tolerance F]

CASE is a run with a `waveGauges` function object; H and h [m] the wave height and still depth
the wave maker was asked for (default: waveHeight and waterDepth of CASE/constant/waveProperties). At every sample time the crest is the height A and position xc of
the solitary profile A sech^2((x - xc) / b) fitted by least squares to the gauges within 0.8/kappa
of the highest (kappa = sqrt(3H/4h^3)), over the level each gauge read at the start; the crest
height at a station is the mean of A while xc is within 0.25 m of it (stations every 0.5 m from
X0 to X1). Fitted over a dense row of gauges (the tutorial's: every 0.05 m) and over time, it
averages the particle noise (about 2 mm on a gauge) that a single gauge's highest sample keeps.
The celerity is the slope of xc against time over [X0, X1].

With tolerances it is a check (exit 1 if not met): the crest at every gauge of (X0, X1] within F
of the crest at X0 (the loss counts from the first gauge past the paddle's near field), and the
celerity within F of sqrt(g (h + H)).
"""
import argparse
import math
import os
import re
import sys
from pathlib import Path

import numpy as np

# The gauges' log as mpsWaveAnalysis reads it
sys.path.insert(0, str(Path(os.environ.get("MPS_PROJECT_DIR", Path(__file__).resolve().parents[2]))
                       / "applications" / "utilities" / "mpsWaveAnalysis"))
from mpsWaveAnalysis import read_gauges  # noqa: E402

G = 9.81


def gauge_record(case):
    """Gauge positions, times and surface heights of the waveGauges log of CASE (found by its file
    name, whatever the function object is called)."""
    for log in sorted(Path(case, "postProcessing").glob("*/*/surfaceHeight.dat")):
        times, positions, heights = read_gauges(log)
        return positions, times, heights
    sys.exit(f"solitaryCrest.py: no waveGauges record (surfaceHeight.dat) under {case}/postProcessing")


def profile_fit(x, eta, width):
    """Height and position of a crest in eta(x): A sech^2((x - xc) / b) fitted by least squares
    (Gauss-Newton on A, xc, b) over the points within `width` of the highest; None if the fit
    does not settle near the highest point."""
    k = int(np.nanargmax(eta))
    window = (np.abs(x - x[k]) <= width) & np.isfinite(eta)
    if window.sum() < 5:
        return None
    xs, ys = x[window], eta[window]
    A, xc, b = eta[k], x[k], width / 2.0
    for _ in range(30):
        z = (xs - xc) / b
        s2 = 1.0 / np.cosh(np.clip(z, -30, 30)) ** 2
        dz = -2.0 * A * s2 * np.tanh(z)  # d(A sech^2 z)/dz
        J = np.c_[s2, -dz / b, -dz * z / b]
        step = np.linalg.lstsq(J, ys - A * s2, rcond=None)[0]
        A, xc, b = A + step[0], xc + step[1], min(max(b + step[2], 0.1 * width), 3.0 * width)
        if abs(step[1]) < 1e-7 and abs(step[0]) < 1e-9:
            break
    if not (abs(xc - x[k]) < width and 0.5 * eta[k] < A < 1.5 * eta[k]):
        return None
    return A, xc


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--H", type=float)
    ap.add_argument("--h", type=float)
    ap.add_argument("--from", dest="x0", type=float, default=1.0)
    ap.add_argument("--to", dest="x1", type=float, default=5.0)
    ap.add_argument("--height-tolerance", type=float)
    ap.add_argument("--celerity-tolerance", type=float)
    args = ap.parse_args()
    if args.H is None or args.h is None:
        text = Path(args.case, "constant", "waveProperties").read_text()
        for name, key in (("H", "waveHeight"), ("h", "waterDepth")):
            if getattr(args, name) is None:
                found = re.search(rf"^\s*{key}:\s*([-0-9.eE+]+)", text, re.M)
                if not found:
                    sys.exit(f"solitaryCrest.py: no {key} in {args.case}/constant/waveProperties; give --{name}")
                setattr(args, name, float(found.group(1)))

    x, t, y = gauge_record(args.case)
    kappa = math.sqrt(3.0 * args.H / (4.0 * args.h**3))
    c0 = math.sqrt(G * (args.h + args.H))
    width = 0.8 / kappa
    still = np.nanmean(y[t <= t[0] + 0.1], axis=0)

    # The crest at every sample time whose fitting window lies within the row of gauges
    crests = []
    for ti, row in zip(t, y - still):
        if not np.any(np.isfinite(row)) or np.nanmax(row) < args.H / 3.0:
            continue
        k = int(np.nanargmax(row))
        if x[k] - width < x[0] or x[k] + width > x[-1]:
            continue
        fit = profile_fit(x, row, width)
        if fit is not None:
            crests.append((ti, fit[1], fit[0]))
    if not crests:
        sys.exit(f"solitaryCrest.py: no crest of at least H/3 = {args.H / 3:g} m inside the gauges of {args.case}")
    crests = np.array(crests)
    tc, xc, Ac = crests.T

    spacing = 0.5
    stations = np.arange(args.x0, args.x1 + 1e-9, spacing)
    heights = []
    for X in stations:
        near = np.abs(xc - X) < spacing / 2.0
        heights.append((Ac[near].mean(), Ac[near].std() / math.sqrt(near.sum())) if near.sum() >= 3 else None)
    if heights[0] is None or sum(h is not None for h in heights) < 2:
        sys.exit(f"solitaryCrest.py: the crest did not pass [{args.x0}, {args.x1}] m inside the gauges of {args.case}")
    reference = heights[0][0]

    print(f"solitary wave H = {args.H} m in h = {args.h} m (H/h = {args.H / args.h:.3f}), "
          f"{len(x)} gauges over [{x[0]:g}, {x[-1]:g}] m: the crest fitted in space at each sample")
    print(f"{'x [m]':>7} {'(x-x0)/h':>9} {'crest [m]':>10} {'+-':>7} {'H/h':>7} {'vs x0':>8}")
    worst, last = 0.0, None
    for X, hc in zip(stations, heights):
        if hc is None:
            print(f"{X:7.2f} {(X - args.x0) / args.h:9.1f}   (the crest was not fitted there)")
            continue
        change = hc[0] / reference - 1.0
        worst, last = max(worst, abs(change)), (X, hc[0], change)
        print(f"{X:7.2f} {(X - args.x0) / args.h:9.1f} {hc[0]:10.4f} {hc[1]:7.4f} {hc[0] / args.h:7.3f} "
              f"{100 * change:+7.1f}%")
    inside = (xc >= args.x0) & (xc <= args.x1)
    celerity = np.polyfit(tc[inside], xc[inside], 1)[0]
    dc = celerity / c0 - 1.0
    print(f"crest at x = {last[0]:g} m, {(last[0] - args.x0) / args.h:.1f} depths past x0 = {args.x0:g} m: "
          f"{last[1]:.4f} m, {100 * last[2]:+.1f} %; largest change over the row {100 * worst:.1f} %")
    print(f"celerity {celerity:.4f} m/s over [{args.x0:g}, {args.x1:g}] m; sqrt(g (h + H)) = {c0:.4f} m/s "
          f"({100 * dc:+.2f} %)")

    ok = True
    if args.height_tolerance is not None:
        met = worst <= args.height_tolerance
        ok &= met
        print(f"crest height within {100 * args.height_tolerance:g} % of the crest at x0: "
              f"{'PASS' if met else 'FAIL'} ({100 * worst:.1f} %)")
    if args.celerity_tolerance is not None:
        met = abs(dc) <= args.celerity_tolerance
        ok &= met
        print(f"celerity within {100 * args.celerity_tolerance:g} % of sqrt(g (h + H)): "
              f"{'PASS' if met else 'FAIL'} ({100 * dc:+.2f} %)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
