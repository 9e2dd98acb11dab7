#!/usr/bin/python3
"""mpsWaveAnalysis on synthetic records of linear waves with known answers (a unit test, CTest).

    waveAnalysisCheck.py MPSWAVEANALYSIS WORK_DIR

A JONSWAP sea (Hm0 = 0.05 m, Tp = 1.2 s, gamma 3.3, in 0.2 m of water; 200 components on the bins of
[0.5, 3] fp, random phases) over exactly its repeat time (96 s), at gauges 1.0, 1.17, 1.4 and 3.0 m:
1. with a reflected sea of R = 0.4 from a wall at 5 m: the separation at the first three gauges finds
   R within 0.02 and the incident Hm0 within 3 % (over a band that holds the whole sea); each gauge's
   Hm0 is that of linear theory at its x (incident, reflected and their interference) within 1 %; Tp
   within half the smoothing width (the default: 7 bins, a tenth of fp; smoothing moves the peak of
   the skewed JONSWAP shape towards lower f);
2. without it: each gauge's Hm0 within 1 % of 0.05 m, and H1/3 by zero down-crossing within 10 % of
   Hm0 (a narrow-band sea: H1/3 is about 0.95 Hm0); and the same with every tenth row 0.3 steps late
   (interpolated onto the even grid): Hm0 within 1 %;
   the spectral periods Tm-1,0, Tm01 and Tm02 of each gauge within 0.5 % of the components' own
   moments over the same band, and the incident Tm-1,0 of the reflected sea within 1 %;
3. an overtopping record of three events (2, 5 and 1 l/m, the second spread over 0.3 s) beside the
   reflected sea: q, the number of events and the largest volume exactly, and q / sqrt(g Hm0^3) of
   the incident Hm0.
4. a restarted run's records (two time folders that overlap, under other names than `gauges` and
   `overtopping`): the same Hm0 as the record whole, and each event once.
Prints each check and PASS or FAIL; exits 1 on a failure.
"""
import math
import os
import re
import subprocess
import sys

import numpy as np

G, DEPTH, HM0, TP, GAMMA = 9.81, 0.2, 0.05, 1.2, 3.3
GAUGES = np.array([1.0, 1.17, 1.4, 3.0])
WALL = 5.0


def wave_number(f):
    omega2 = (2 * math.pi * f) ** 2
    k = max(omega2 / G, 2 * math.pi * f / math.sqrt(G * DEPTH))
    for _ in range(100):
        th = math.tanh(k * DEPTH)
        k -= (G * k * th - omega2) / (G * th + G * k * DEPTH * (1 - th * th))
    return k


def sea():
    fp = 1 / TP
    df = 2.5 * fp / 200
    f = df * np.arange(math.ceil(0.5 * fp / df - 1e-9), math.ceil(0.5 * fp / df - 1e-9) + 200)
    sigma = np.where(f <= fp, 0.07, 0.09)
    shape = f ** -5 * np.exp(-1.25 * (fp / f) ** 4) * GAMMA ** np.exp(-0.5 * ((f - fp) / (sigma * fp)) ** 2)
    density = shape * (HM0 / 4) ** 2 / (shape.sum() * df)
    amplitude = np.sqrt(2 * density * df)
    phase = np.random.default_rng(7).uniform(0, 2 * math.pi, len(f))
    return f, amplitude, phase, df


def write_record(path, reflection, jitter=0.0):
    """The gauges' record; with jitter, every tenth row written that many steps late (as a run
    writes at the first step past a write time)."""
    f, a, phase, df = sea()
    k = np.array([wave_number(v) for v in f])
    dt = 0.02
    t = dt * np.arange(int(round(1 / df / dt)))
    t[5::10] += jitter * dt
    columns = []
    for x in GAUGES:
        eta = np.zeros_like(t)
        for n in range(len(f)):
            w = 2 * math.pi * f[n]
            eta += a[n] * np.cos(w * t - k[n] * x + phase[n])
            eta += reflection * a[n] * np.cos(w * t + k[n] * x - 2 * k[n] * WALL + phase[n])
        columns.append(DEPTH + eta)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as out:
        out.write('# Free-surface height y [m] at the gauges (a synthetic record)\n')
        out.write('# Time [s]\t' + '\t'.join(f'y(x = {x:g} m) [m]' for x in GAUGES) + '\n')
        np.savetxt(out, np.column_stack([t] + columns), fmt='%.10g', delimiter='\t')
    # Each gauge's Hm0 by linear theory: the incident, the reflected and their interference
    expected = [4 * math.sqrt(np.sum(0.5 * a ** 2 * (1 + reflection ** 2
                                                       + 2 * reflection * np.cos(2 * k * (x - WALL))))) for x in GAUGES]
    return expected, df


failures = 0


def check(name, value, target, tolerance):
    global failures
    ok = abs(value - target) <= tolerance
    failures += not ok
    print(f'{"PASS" if ok else "FAIL"}: {name} {value:.5g}, expected {target:.5g} +- {tolerance:.3g}')


def analyse(tool, case, extra):
    out = subprocess.run([tool, case] + extra, capture_output=True, text=True)
    if out.returncode != 0:
        print(out.stdout, out.stderr)
        sys.exit(f'FAIL: mpsWaveAnalysis exited with {out.returncode}')
    print(out.stdout)
    rows = np.loadtxt(os.path.join(case, 'postProcessing', 'waveAnalysis', 'waveStatistics.dat'), comments='#')
    return out.stdout, rows


def main():
    tool, work = sys.argv[1], sys.argv[2]
    case = os.path.join(work, 'reflected')
    expected, df = write_record(os.path.join(case, 'postProcessing', 'gauges', '0', 'surfaceHeight.dat'), 0.4)
    text, rows = analyse(tool, case, ['-reflection', '1.0,1.17,1.4', '-band', '0.4,2.6'])
    found = re.search(r'Hm0_I = ([0-9.]+) m, Hm0_R = ([0-9.]+) m, R = ([0-9.]+)', text)
    if not found:
        sys.exit('FAIL: no reflection line in the output')
    check('R', float(found.group(3)), 0.4, 0.02)
    check('incident Hm0 [m]', float(found.group(1)), HM0, 0.03 * HM0)
    for row, value in zip(rows, expected):
        check(f'Hm0 at x = {row[0]:g} m [m]', row[2], value, 0.01 * value)
    check('peak frequency [Hz]', 1 / rows[0, 3], 1 / TP, 3.5 * df * 1.001)
    # The incident sea's spectral periods over the band against the components' own moments
    f, a, _, _ = sea()
    inside = (f >= 0.4) & (f <= 2.6)
    m = {n: np.sum(f[inside] ** n * 0.5 * a[inside] ** 2) for n in (-1, 0, 1, 2)}
    tm10 = m[-1] / m[0]
    incident = re.search(r'Tm-1,0_I = ([0-9.]+) s', text)
    check('incident Tm-1,0 [s]', float(incident.group(1)) if incident else math.nan, tm10, 0.01 * tm10)
    for name in ('waveStatistics.png', 'spectra.png', 'reflection.png'):
        present = os.path.exists(os.path.join(case, 'postProcessing', 'waveAnalysis', name))
        check(f'{name} written', float(present), 1.0, 0.0)

    # Overtopping: three events, rows every 0.01 s as the function object writes them
    t = 0.01 * np.arange(9600)
    volume = 0.002 * (t >= 10.0) + 0.005 * np.clip((t - 20.0) / 0.3, 0.0, 1.0) + 0.001 * (t >= 30.0)
    volume = np.round(volume / 1e-4) * 1e-4  # whole particles of l0^2 = 1e-4 m^2
    path = os.path.join(case, 'postProcessing', 'overtopping', '0', 'overtopping.dat')
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as out:
        out.write('# a synthetic record\n# Time [s]\trate [m^2/s]\tvolume [m^2]\tparticles [-]\n')
        np.savetxt(out, np.column_stack([t, np.zeros_like(t), volume, volume / 1e-4]), fmt='%.10g', delimiter='\t')
    text, _ = analyse(tool, case, ['-reflection', '1.0,1.17,1.4', '-band', '0.4,2.6', '-overtopping', '-gap', '1'])
    found = re.search(r'q = ([0-9.e+-]+) m\^2/s .*; ([0-9]+) events .* the largest ([0-9.e+-]+) m\^2', text)
    if not found:
        sys.exit('FAIL: no overtopping line in the output')
    q = float(found.group(1))
    check('q [m^2/s]', q, 0.008 / 95.99, 1e-4 * 0.008 / 95.99)
    check('overtopping events', float(found.group(2)), 3.0, 0.0)
    check('largest event [m^2]', float(found.group(3)), 0.005, 1e-9)
    dimensionless = re.search(r'q / sqrt\(g Hm0\^3\) = ([0-9.e+-]+)', text)
    check('q / sqrt(g Hm0^3)', float(dimensionless.group(1)), q / math.sqrt(G * HM0 ** 3), 1e-3 * q / math.sqrt(G * HM0 ** 3))

    case = os.path.join(work, 'incident')
    write_record(os.path.join(case, 'postProcessing', 'gauges', '0', 'surfaceHeight.dat'), 0.0)
    _, rows = analyse(tool, case, [])
    f, a, _, _ = sea()
    fp = 1 / rows[0, 3]
    inside = (f >= 0.5 * fp) & (f <= 2 * fp)
    m = {n: np.sum(f[inside] ** n * 0.5 * a[inside] ** 2) for n in (-1, 0, 1, 2)}
    for row in rows:
        check(f'Hm0 at x = {row[0]:g} m [m]', row[2], HM0, 0.01 * HM0)
        check(f'H1/3 / Hm0 at x = {row[0]:g} m', row[5] / row[2], 0.95, 0.095)
        # Over the default band, [0.5, 2] fp: the components' moments on the same bins
        for column, name, value in ((8, 'Tm-1,0', m[-1] / m[0]), (9, 'Tm01', m[0] / m[1]),
                                    (10, 'Tm02', math.sqrt(m[0] / m[2]))):
            check(f'{name} at x = {row[0]:g} m [s]', row[column], value, 0.005 * value)
    case = os.path.join(work, 'offGrid')
    write_record(os.path.join(case, 'postProcessing', 'gauges', '0', 'surfaceHeight.dat'), 0.0, jitter=0.3)
    _, rows = analyse(tool, case, [])
    for row in rows:
        check(f'Hm0 at x = {row[0]:g} m, rows off the grid [m]', row[2], HM0, 0.01 * HM0)
    # A restarted run: the record in two time folders, the first running on 5 s past the second's
    # start (the restart took over from its time at 50 s), under a name that is not `gauges`, and the
    # overtopping record likewise: analysed whole, as the single record is
    whole = os.path.join(work, 'incident', 'postProcessing', 'gauges', '0', 'surfaceHeight.dat')
    lines = open(whole).readlines()
    header = [l for l in lines if l.startswith('#')]
    data = np.loadtxt(whole, comments='#')
    case = os.path.join(work, 'restarted')
    for folder, rows in (('0', data[data[:, 0] < 55.0]), ('50', data[data[:, 0] >= 50.0 - 1e-9])):
        path = os.path.join(case, 'postProcessing', 'seaGauges', folder, 'surfaceHeight.dat')
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w') as out:
            out.writelines(header)
            np.savetxt(out, rows, fmt='%.10g', delimiter='\t')
    t = 0.01 * np.arange(9600)
    volume = 0.002 * (t >= 10.0) + 0.003 * (t >= 60.0)
    for folder, keep in (('0', t < 55.0), ('50', t >= 50.0 - 1e-9)):
        path = os.path.join(case, 'postProcessing', 'overtopped', folder, 'overtopping.dat')
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w') as out:
            out.write('# Time [s]\trate [m^2/s]\tvolume [m^2]\tparticles [-]\n')
            np.savetxt(out, np.column_stack([t[keep], 0 * t[keep], volume[keep], volume[keep] / 1e-4]), fmt='%.10g',
                       delimiter='\t')
    text, joined_rows = analyse(tool, case, ['-overtopping', '-gap', '1'])
    _, whole_rows = analyse(tool, os.path.join(work, 'incident'), [])
    for row, reference in zip(joined_rows, whole_rows):
        check(f'Hm0 at x = {row[0]:g} m, two time folders [m]', row[2], reference[2], 1e-9)
    events = re.search(r'; ([0-9]+) events', text)
    check('overtopping events, two time folders', float(events.group(1)) if events else math.nan, 2.0, 0.0)

    # A gauge dry at the start (NaN, as a gauge on a dry bed reads) is left out and named; the
    # others keep their sea state
    case = os.path.join(work, 'dryGauge')
    path = os.path.join(case, 'postProcessing', 'gauges', '0', 'surfaceHeight.dat')
    write_record(path, 0.0)
    with open(path) as f:
        lines = f.readlines()
    header, data = [l for l in lines if l.startswith('#')], np.loadtxt(path, comments='#')
    data[:50, 2] = np.nan
    with open(path, 'w') as out:
        out.writelines(header)
        np.savetxt(out, data, fmt='%.10g', delimiter='\t')
    out = subprocess.run([tool, case], capture_output=True, text=True)
    check('exit status with a dry gauge', float(out.returncode), 0.0, 0.0)
    named = f'the gauge at x = {GAUGES[1]:g} m is dry at 50 of' in out.stderr
    check('the dry gauge named', float(named), 1.0, 0.0)
    rows = np.loadtxt(os.path.join(case, 'postProcessing', 'waveAnalysis', 'waveStatistics.dat'), comments='#')
    check('gauges analysed', float(len(rows)), float(len(GAUGES) - 1), 0.0)
    print('PASS (waveAnalysis)' if failures == 0 else f'FAIL: {failures} checks')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
