#!/usr/bin/python3
"""The mean of a forces function object's record against an expected force:

    wallForce.py CASE NAME T0 T1 FX TOLERANCE [M]

PASS when the mean Fx over [T0, T1] s of CASE/postProcessing/NAME/<first time>/forces.dat is within
TOLERANCE (a fraction) of FX [N/m] (and, given M [N m/m], the mean moment within the same fraction
of M); prints the means, the standard deviation of Fx and the mean Fy.
"""
import os
import sys

import numpy as np

case, name, t0, t1, fx, tolerance = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:7])
moment = float(sys.argv[7]) if len(sys.argv) > 7 else None
base = os.path.join(case, 'postProcessing', name)
if not os.path.isdir(base):
    sys.exit(f'FAIL: no {base}: the case has no forces function object called {name!r}')
start = sorted(os.listdir(base), key=float)[0]
data = np.loadtxt(os.path.join(base, start, 'forces.dat'), comments='#', ndmin=2)
window = data[(data[:, 0] >= t0) & (data[:, 0] <= t1)]
if len(window) < 2:
    sys.exit(f'FAIL: fewer than two rows of {base}/{start}/forces.dat in [{t0:g}, {t1:g}] s')
Fx, Fy, M = window[:, 1].mean(), window[:, 2].mean(), window[:, 3].mean()
ok = abs(Fx / fx - 1) <= tolerance
print(f'Fx over [{t0:g}, {t1:g}] s: mean {Fx:.2f} N/m ({100 * (Fx / fx - 1):+.1f} % of {fx:g}), '
      f'standard deviation {window[:, 1].std():.2f} N/m; Fy mean {Fy:.2f} N/m')
if moment is not None:
    ok &= abs(M / moment - 1) <= tolerance
    print(f'M: mean {M:.3f} N m/m ({100 * (M / moment - 1):+.1f} % of {moment:g})')
print(f'{"PASS" if ok else "FAIL"} (wallForce, within {100 * tolerance:g} %)')
sys.exit(0 if ok else 1)
