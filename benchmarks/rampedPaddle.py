#!/usr/bin/python3
"""What linear theory says a gauge sees of the ramped piston of tutorials/waveFlume.

    benchmarks/rampedPaddle.py [RAMP=2.0] [X=2.42,3.03] [WINDOWS=5:8,7:10,7:12]

The paddle moves as the wave maker does (paddleSignal.C): X(t) = r(t) S/2 sin(w t), with
r = (1 - cos(pi t / RAMP)) / 2 up to RAMP and 1 after it, S the stroke that linear wave-maker
theory gives for H = 0.04 m, T = 1 s on h = 0.2 m. Each frequency of X(t) makes the progressive
wave of the piston's transfer function H/S(k h) (Dean & Dalrymple), which travels out with its own
wavenumber: eta(x, t) = sum over w of H/S(k(w) h) i X(w) exp(i (w t - k(w) x)), by FFT; the
evanescent modes of the near field are left out (they have decayed by 1 m). The records go into
a scratch case's postProcessing/gauges/0/surfaceHeight.dat, and build/test/waveHeight analyses
each gauge X and window (its firstHarmonic measure: the mean and three harmonics at the period
that fits best): the first harmonic H1 against H and the fitted period against T. What is off
here is the ramp's front, not the model: the windows a test should not use (doc/waves.md).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from scipy.optimize import brentq

g, h, H, T = 9.81, 0.2, 0.04, 1.0
ramp = float(sys.argv[1]) if len(sys.argv) > 1 else 2.0
gauges = [float(v) for v in (sys.argv[2] if len(sys.argv) > 2 else '2.42,3.03').split(',')]
windows = [tuple(float(v) for v in w.split(':')) for w in (sys.argv[3] if len(sys.argv) > 3 else '5:8,7:10,7:12').split(',')]


def wavenumber(w):
    return 0.0 if w <= 0 else brentq(lambda k: w * w - g * k * np.tanh(k * h), 1e-12, max(1e4, 2 * w * w / g))


def transfer(k):  # H/S of a piston
    return 2.0 if k * h > 20 else 2 * (np.cosh(2 * k * h) - 1) / (np.sinh(2 * k * h) + 2 * k * h)


w0 = 2 * np.pi / T
stroke = H / transfer(wavenumber(w0))
# 655 s of record: the paddle stops (the same ramp down) at 200 s, long before the record wraps
dt, n = 0.01, 2**16
t = np.arange(n) * dt
r = np.where(t < ramp, 0.5 * (1 - np.cos(np.pi * t / max(ramp, 1e-12))), 1.0)
r = np.where(t > 200, np.where(t < 200 + ramp, 0.5 * (1 + np.cos(np.pi * (t - 200) / max(ramp, 1e-12))), 0.0), r)
paddle = np.fft.rfft(r * 0.5 * stroke * np.sin(w0 * t))
w = 2 * np.pi * np.fft.rfftfreq(n, dt)
k = np.array([wavenumber(v) for v in w])
gain = np.array([transfer(v) if v > 0 else 0.0 for v in k])


checker = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'build', 'test', 'waveHeight')
if not os.access(checker, os.X_OK):
    sys.exit(f'rampedPaddle.py: {checker} is not built (./Allwmake)')
record = t <= max(b for _, b in windows) + 1.0
eta = [np.fft.irfft(paddle * gain * 1j * np.exp(-1j * k * x), n)[record] for x in gauges]
case = tempfile.mkdtemp(prefix='rampedPaddle')
os.makedirs(os.path.join(case, 'postProcessing', 'gauges', '0'))
with open(os.path.join(case, 'postProcessing', 'gauges', '0', 'surfaceHeight.dat'), 'w') as out:
    out.write('# Linear theory of the ramped piston (benchmarks/rampedPaddle.py)\n')
    out.write('# Time [s]\t' + '\t'.join(f'y(x = {x:g} m) [m]' for x in gauges) + '\n')
    for j, tj in enumerate(t[record]):
        out.write(f'{tj:.2f}\t' + '\t'.join(f'{h + e[j]:.9f}' for e in eta) + '\n')

print(f'ramp {ramp} s, stroke {stroke:.4f} m; linear theory, H = {H} m, T = {T} s, h = {h} m')
print('| gauge [m] | window [s] | H1 vs H | fitted period vs T |')
print('|---:|---:|---:|---:|')
for x in gauges:
    for a, b in windows:
        # The checker exits 1 when the figures are off its (here irrelevant) tolerances
        text = subprocess.run([checker, case, f'{x:g}', f'{a:g}', f'{b:g}', f'{H:g}', f'{T:g}', '1', '1', 'firstHarmonic'],
                              capture_output=True, text=True).stdout
        m = re.search(r'H1 \S+ m \((\S+) %\) at the period that fits best, \S+ s \((\S+) %\)', text)
        if not m:
            sys.exit(f'rampedPaddle.py: no figure from the checker at x = {x}:\n{text}')
        print(f'| {x} | [{a:g}, {b:g}] | {float(m.group(1)):+.2f} % | {float(m.group(2)):+.2f} % |')
shutil.rmtree(case)
