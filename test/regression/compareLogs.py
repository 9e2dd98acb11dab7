#!/usr/bin/env python3
"""Two function-object logs (columns of numbers, '#' comments) row by row: every column of every
row within TOLERANCE of the first log's, relative to that column's largest magnitude; NaN where the
first has NaN. Exit 1 otherwise.
    compareLogs.py A.dat B.dat TOLERANCE"""
import math
import sys


def rows(path):
    return [[float(v) for v in line.split()] for line in open(path) if line.strip() and not line.startswith('#')]


a, b, tolerance = rows(sys.argv[1]), rows(sys.argv[2]), float(sys.argv[3])
name = '/'.join(sys.argv[1].split('/')[-3:])
if len(a) != len(b) or not a:
    sys.exit(f"FAIL {name}: {len(a)} rows in the first, {len(b)} in the second")
worst = 0.0
for column in range(len(a[0])):
    scale = max((abs(r[column]) for r in a if not math.isnan(r[column])), default=0.0) or 1.0
    for ra, rb in zip(a, b):
        if math.isnan(ra[column]) != math.isnan(rb[column]):
            sys.exit(f"FAIL {name}: NaN in one log only at time {ra[0]}")
        if not math.isnan(ra[column]):
            worst = max(worst, abs(ra[column] - rb[column]) / scale)
print(f"{name}: {len(a)} rows, largest relative difference {worst:.3g} (tolerance {tolerance})")
if worst > tolerance:
    sys.exit(f"FAIL {name}")
