#!/usr/bin/python3
"""The run-up of the NOAA/NCTR tsunami benchmark 3 (case A or C) against the laboratory's, and the
wave's height along the flume.

    runUp.py [CASE=.] [--tolerance F] [--height-tolerance F]

CASE is a run of this tutorial; the laboratory case is the one of its paddle file
(constant/waveProperties). The run-up R is the highest elevation of the `runUp` log (the highest
water on the wall that belongs to the body of water) less the still-water level, against the
laboratory's R read on the wall (A: 0.0274 m, C: 0.2743 m). The crest at each gauge is its highest
surface height less the level it read at the start, as H/d; on the flat part (the gauges to
15.04 m) it is held against the laboratory's measured H/d (A: 0.039, C: 0.696). With tolerances it
is a check (exit 1 if R, or the crest at a gauge of the flat part, is not within F of the
laboratory's).
"""
import argparse
import os
import re
import sys
from pathlib import Path

import numpy as np

# The gauges' log as mpsWaveAnalysis reads it
sys.path.insert(0, str(Path(os.environ.get("MPS_PROJECT_DIR", Path(__file__).resolve().parents[2]))
                       / "applications" / "utilities" / "mpsWaveAnalysis"))
from mpsWaveAnalysis import read_gauges  # noqa: E402

DEPTH = 0.218          # d [m], still water on the flat bed
FLAT_END = 15.04       # [m], the toe of the slopes
#: the laboratory's measured H/d and run-up R [m]
LABORATORY = {"A": (0.039, 0.0274), "C": (0.696, 0.2743)}


def laboratory_case(case):
    """A or C, from the paddle file named in CASE/constant/waveProperties."""
    text = Path(case, "constant", "waveProperties").read_text()
    found = re.search(r"paddleMotion([AC])\.dat", text)
    if not found:
        sys.exit(f"runUp.py: {case}/constant/waveProperties names no paddleMotionA.dat or paddleMotionC.dat")
    return found.group(1)


def runup_record(case):
    """The rows (time, y, x) of the runUp log under CASE/postProcessing."""
    for log in sorted(Path(case, "postProcessing").glob("*/*/runUp.dat")):
        return np.loadtxt(log, comments="#", ndmin=2)
    sys.exit(f"runUp.py: no runUp.dat under {case}/postProcessing")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("case", nargs="?", default=".")
    parser.add_argument("--tolerance", type=float, help="R within this fraction of the laboratory's")
    parser.add_argument("--height-tolerance", type=float,
                        help="the crest H/d on the flat part within this fraction of the laboratory's")
    args = parser.parse_args()
    lab = laboratory_case(args.case)
    lab_height, lab_runup = LABORATORY[lab]
    failed = []

    logs = sorted(Path(args.case, "postProcessing").glob("*/*/surfaceHeight.dat"))
    if not logs:
        sys.exit(f"runUp.py: no surfaceHeight.dat under {args.case}/postProcessing")
    times, positions, heights = read_gauges(logs[0])
    print(f"case {lab}, still water d = {DEPTH} m; the laboratory measured H/d = {lab_height}")
    print("   x [m]   crest H/d   at t [s]   vs the laboratory's")
    for k, x in enumerate(positions):
        eta = heights[:, k] - heights[0, k]
        if not np.isfinite(eta).any():
            print(f"{x:8.2f}         dry")
            continue
        i = int(np.nanargmax(eta))
        height = eta[i] / DEPTH
        if x <= FLAT_END:
            error = height / lab_height - 1.0
            print(f"{x:8.2f}   {height:9.3f}   {times[i]:8.3f}   {100 * error:+6.1f} %")
            if args.height_tolerance is not None and abs(error) > args.height_tolerance:
                failed.append(f"the crest at {x} m is {100 * error:+.1f} % from the laboratory's H/d")
        else:
            print(f"{x:8.2f}   {height:9.3f}   {times[i]:8.3f}")

    runup = runup_record(args.case)
    wet = np.isfinite(runup[:, 1])
    if not wet.any():
        sys.exit("runUp.py: no water reached the wall")
    i = int(np.nanargmax(runup[:, 1]))
    R = runup[i, 1] - DEPTH
    error = R / lab_runup - 1.0
    print(f"run-up R = {R:.4f} m (R/d = {R / DEPTH:.3f}) at t = {runup[i, 0]:.3f} s; "
          f"the laboratory's {lab_runup} m (R/d = {lab_runup / DEPTH:.3f}): {100 * error:+.1f} %")
    if args.tolerance is not None and abs(error) > args.tolerance:
        failed.append(f"the run-up is {100 * error:+.1f} % from the laboratory's")
    for message in failed:
        print(f"runUp.py: {message}: not within the tolerance")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
