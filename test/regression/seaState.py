#!/usr/bin/python3
"""The sea a run made, from mpsWaveAnalysis's tables (the case's Allrun writes them), against the
paddle's target:

    seaState.py CASE X HM0 TOLERANCE [incident]

PASS when Hm0 at the gauge at X [m] and the incident Hm0 of the reflection analysis are both within
TOLERANCE (a fraction) of HM0 [m]; prints both, with Tp and R. With `incident`, only the incident
Hm0 is held to it (in front of a reflecting structure a gauge sees the reflected sea too).
"""
import os
import re
import sys

import numpy as np

case, x, target, tolerance = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
incident_only = sys.argv[5:] == ['incident']
analysis = os.path.join(case, 'postProcessing', 'waveAnalysis')
rows = np.loadtxt(os.path.join(analysis, 'waveStatistics.dat'), comments='#', ndmin=2)
row = rows[np.argmin(np.abs(rows[:, 0] - x))]
if abs(row[0] - x) > 1e-6:
    sys.exit(f'FAIL: no gauge at x = {x:g} m in {analysis}/waveStatistics.dat')
with open(os.path.join(analysis, 'reflection.dat')) as f:
    found = re.search(r'Hm0_I = ([0-9.]+) m, Hm0_R = ([0-9.]+) m, R = ([0-9.]+)', f.read())
if not found:
    sys.exit(f'FAIL: no reflection analysis in {analysis}/reflection.dat')
incident, R = float(found.group(1)), float(found.group(3))
ok = True
for name, value in ((f'Hm0 at x = {x:g} m', row[2]), ('incident Hm0', incident)):
    error = value / target - 1
    if not (incident_only and name != 'incident Hm0'):
        ok &= abs(error) <= tolerance
    print(f'{name}: {value:.5f} m ({100 * error:+.1f} % of the target {target:g} m)')
print(f'Tp at x = {x:g} m: {row[3]:.3f} s; H1/3 {row[5]:.5f} m, Hmax {row[6]:.5f} m over {int(row[4])} waves; R = {R:.3f}')
print(f'{"PASS" if ok else "FAIL"} (seaState, within {100 * tolerance:g} %)')
sys.exit(0 if ok else 1)
