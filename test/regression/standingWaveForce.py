#!/usr/bin/python3
"""The force of a standing wave on the end wall of its tank against linear theory:

    standingWaveForce.py CASE TOLERANCE

CASE is a tank of benchmarks/standingWave.sh (1.2 m long, h = 0.2 m, one wavelength: k = 2 pi / 1.2,
its wave gauges and the forces function object `wallForce` on the wall at x = 1.2 m). Over periods
1 to 6 the surface's cos(k x) mode (the gauges' least-squares projection on it) and the wall's Fx are
each fitted with a constant and the first harmonic at the linear period. By linear theory the
dynamic pressure on the wall, rho g a cosh(k (y + h)) / cosh(k h) cos(omega t), integrates to a force
of amplitude rho g a tanh(k h) / k for a mode of amplitude a. PASS when the fitted force amplitude
over the fitted mode's is within TOLERANCE (a fraction) of rho g tanh(k h) / k. The mean force is
printed against rho g h^2 / 2, not held to it: the surface particles carry p = 0 half a spacing
under the surface, which takes about l0 / h of it away (5 % at h = 20 l0).
"""
import math
import os
import re
import sys

import numpy as np

RHO, G, H, LENGTH = 1000.0, 9.81, 0.2, 1.2
case, tolerance = sys.argv[1], float(sys.argv[2])
k = 2 * math.pi / LENGTH
omega = math.sqrt(G * k * math.tanh(k * H))
period = 2 * math.pi / omega


def table(name, file):
    path = os.path.join(case, 'postProcessing', name, '0', file)
    if not os.path.exists(path):
        sys.exit(f'FAIL: no {path}')
    return path, np.loadtxt(path, comments='#', ndmin=2)


def first_harmonic(t, y):
    """Mean and amplitude of the least-squares fit c0 + c1 cos(omega t) + c2 sin(omega t)"""
    basis = np.column_stack([np.ones_like(t), np.cos(omega * t), np.sin(omega * t)])
    c, *_ = np.linalg.lstsq(basis, y, rcond=None)
    return c[0], math.hypot(c[1], c[2])


path, gauges = table('gauges', 'surfaceHeight.dat')
with open(path) as f:
    xs = np.array([float(x) for x in re.findall(r'x = ([-+0-9.eE]+) m', ''.join(l for l in f if l.startswith('#')))])
_, force = table('wallForce', 'forces.dat')
t0, t1 = period, 6 * period
g = gauges[(gauges[:, 0] >= t0) & (gauges[:, 0] <= t1)]
f = force[(force[:, 0] >= t0) & (force[:, 0] <= t1)]
shape = np.cos(k * xs)
mode = (g[:, 1:] - g[:, 1:].mean(axis=0)) @ shape / (shape @ shape)
_, a = first_harmonic(g[:, 0], mode)
mean, amplitude = first_harmonic(f[:, 0], f[:, 1])
ratio = amplitude / a
theory = RHO * G * math.tanh(k * H) / k
still = RHO * G * H * H / 2
ok = abs(ratio / theory - 1) <= tolerance
print(f'over [{t0:.3f}, {t1:.3f}] s: mode a = {1000 * a:.2f} mm, wall force amplitude {amplitude:.2f} N/m, '
      f'{ratio:.1f} N/m per m of mode against rho g tanh(kh) / k = {theory:.1f} ({100 * (ratio / theory - 1):+.1f} %); '
      f'mean force {mean:.2f} N/m against rho g h^2 / 2 = {still:.2f} ({100 * (mean / still - 1):+.1f} %)')
print(f'{"PASS" if ok else "FAIL"} (standingWaveForce, within {100 * tolerance:g} %)')
sys.exit(0 if ok else 1)
