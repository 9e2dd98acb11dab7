#!/usr/bin/python3
"""The harmonics of a regular wave at each gauge of a case: a least-squares fit of
c + sum_n a_n cos(n w t) + b_n sin(n w t), n = 1..3, w = 2 pi / T, over [t0, t1] to
postProcessing/gauges/0/surfaceHeight.dat. Prints per gauge the heights H_n = 2 |(a_n, b_n)| and
the rms of what the fit leaves (noise, and waves at other periods). H_1 is the height of the wave
the paddle makes at its period; a zero up-crossing height over a few waves also holds the
harmonics and the noise, and differs from it by up to 20 % in the flume (doc/waves.md).

    benchmarks/waveHarmonics.py CASE T0 T1 PERIOD [TARGET_HEIGHT]
Needs numpy.
"""
import sys
import numpy as np

if len(sys.argv) not in (5, 6):
    sys.exit(__doc__)
case, t0, t1, period = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
target = float(sys.argv[5]) if len(sys.argv) == 6 else None
path = case + '/postProcessing/gauges/0/surfaceHeight.dat'
data = np.loadtxt(path, comments='#')
with open(path) as f:
    header = [line for line in f if line.startswith('#')][-1].lstrip('#').split('\t')
t = data[:, 0]
window = (t >= t0) & (t <= t1)
if window.sum() < 10:
    sys.exit(f'waveHarmonics: fewer than 10 samples of {path} in [{t0}, {t1}] s')
w = 2 * np.pi / period
columns = [np.ones(window.sum())]
for n in (1, 2, 3):
    columns += [np.cos(n * w * t[window]), np.sin(n * w * t[window])]
A = np.column_stack(columns)
print(f'# {path}, [{t0}, {t1}] s, T = {period} s' + (f', target H = {target} m' if target else ''))
print('# gauge\tH1 [m]\t' + ('H1 vs target\t' if target else '') + 'H2 [m]\tH3 [m]\trms of the rest [m]\tmean level [m]')
for k in range(1, data.shape[1]):
    c = np.linalg.lstsq(A, data[window, k], rcond=None)[0]
    rest = data[window, k] - A @ c
    H = [2 * np.hypot(c[2 * n - 1], c[2 * n]) for n in (1, 2, 3)]
    name = header[k].strip() if k < len(header) else str(k)
    vs = f'{100 * (H[0] / target - 1):+.1f} %\t' if target else ''
    print(f'{name}\t{H[0]:.4f}\t{vs}{H[1]:.4f}\t{H[2]:.4f}\t{rest.std():.4f}\t{c[0]:.4f}')
