#!/usr/bin/python3
"""The incident and reflected first harmonics along a row of wave gauges.

    benchmarks/incidentWave.py CASE T0 T1 XMAX [H=0.04] [T=1.0]

At each gauge of postProcessing/gauges/0/surfaceHeight.dat, the mean and three harmonics of the
period T are fitted over [T0, T1] by least squares; the first harmonics Z(x) of the gauges at
x <= XMAX are then fitted by A_I exp(-ikx) + A_R exp(ikx), a linear wave going each way (the
least-squares form of Mansard & Funke 1980 at one frequency), with k from the dispersion relation
at the gauges' mean depth and, second line, with the k that fits best (within 10 % of it: the
amplitude dispersion of a steep wave makes it longer). Prints the incident height 2|A_I| against
the target H and the reflection coefficient |A_R / A_I|, then each gauge's first harmonic.
"""
import re
import sys

import numpy as np
from scipy.optimize import brentq

case, t0, t1, xmax = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
target = float(sys.argv[5]) if len(sys.argv) > 5 else 0.04
period = float(sys.argv[6]) if len(sys.argv) > 6 else 1.0
path = case + '/postProcessing/gauges/0/surfaceHeight.dat'
header = [line for line in open(path) if line.startswith('#')][-1]
x = np.array([float(v) for v in re.findall(r'x = ([-0-9.e]+) m', header)])
record = np.loadtxt(path, comments='#')
t = record[:, 0]
window = (t >= t0) & (t < t1)
w = 2 * np.pi / period
basis = [np.ones(window.sum())]
for n in (1, 2, 3):
    basis += [np.cos(n * w * t[window]), np.sin(n * w * t[window])]
basis = np.column_stack(basis)
fits = [np.linalg.lstsq(basis, record[window, c], rcond=None)[0] for c in range(1, record.shape[1])]
mean = np.array([f[0] for f in fits])
Z = np.array([f[1] - 1j * f[2] for f in fits])  # eta = Re(Z exp(i w t))
row = x <= xmax
depth = mean[row].mean()
k0 = brentq(lambda k: w * w - 9.81 * k * np.tanh(k * depth), 1e-3, 1e3)


def separate(k):
    A = np.column_stack([np.exp(-1j * k * x[row]), np.exp(1j * k * x[row])])
    a = np.linalg.lstsq(A, Z[row], rcond=None)[0]
    return a, np.linalg.norm(A @ a - Z[row])


ks = np.linspace(0.9 * k0, 1.1 * k0, 401)
kBest = ks[int(np.argmin([separate(k)[1] for k in ks]))]
print('mean depth at the %d gauges x <= %g m: %.4f m' % (row.sum(), xmax, depth))
for label, k in (('k by linear theory', k0), ('k fitted', kBest)):
    (incident, reflected), residual = separate(k)
    print('%-18s %.3f 1/m: incident H %.4f m (%+.1f %%), reflected %.4f m, R %.3f, residual %.4f m'
          % (label, k, 2 * abs(incident), 100 * (2 * abs(incident) / target - 1), 2 * abs(reflected),
             abs(reflected / incident), residual))
for xi, z, m in zip(x, Z, mean):
    print('  x %.2f m: H1 %.4f m (%+.1f %%), mean level %.4f m' % (xi, 2 * abs(z), 100 * (2 * abs(z) / target - 1), m))
