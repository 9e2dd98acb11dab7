#!/usr/bin/python3
"""Wave analysis of a case's wave gauges: sea-state statistics per gauge, spectra, and the incident
and reflected waves.

    mpsWaveAnalysis [CASE=. | -case CASE] [-start T0] [-end T1] [-gauges FILE] [-reflection X,X[,X...]]
                    [-depth H] [-band FMIN,FMAX] [-smooth N] [-target FILE] [-output DIR]
                    [-overtopping [FILE]] [-gap G] [-freeboard RC]

Reads the surface heights of the case's waveGauges function object, whatever its name (FILE, a
file or a folder postProcessing/NAME; default the one postProcessing/NAME/TIME/surfaceHeight.dat
record of the case, the time folders of a restarted run joined, each taking over from its first
time; the gauges' x from its header) over [T0, T1)
(default: all of it; a whole number of wave periods, or of the sea's repeat time, keeps the spectral
lines in their bins), each gauge about its mean level over the window, and writes to DIR (default
CASE/postProcessing/waveAnalysis):

  waveStatistics.dat, .png  per gauge: the mean level, Hm0 = 4 sqrt(m0) (m0 the variance of the
                            surface), Tp (the peak of the spectrum smoothed over N bins; default
                            the odd number of bins nearest a tenth of the raw peak frequency),
                            and by zero down-crossing the number of waves, H1/3 (the mean of the
                            highest third), Hmax and the mean period Tz, and the spectral periods
                            Tm-1,0 = m-1/m0 (EurOtop's), Tm01 = m0/m1 and Tm02 = sqrt(m0/m2) over the
                            band (below); the PNG draws them along x
  spectra.png               the spectrum of each gauge (the periodogram smoothed over N bins), with
                            the target spectrum drawn over it: FILE of rows `f S` [Hz] [m^2/Hz]
                            (default CASE/postProcessing/waveMaker/targetSpectrum.dat, which the
                            solver writes for an irregular sea), when there is one
  reflection.dat, .png      with -reflection (two or more gauges, by their x): the incident and the
                            reflected wave by the least squares of Mansard & Funke (1980), at each
                            frequency of the band B_p = A_I exp(-i k x_p) + A_R exp(i k x_p) over the
                            gauges p, k from linear dispersion in depth H (default: the gauges'
                            mean level, the bed being at y = 0 in the tutorials); frequencies where
                            the gauges cannot tell the two apart (the least-squares matrix's
                            condition number over 10, e.g. two gauges half a wavelength apart) are
                            left out. Hm0 of each, R = sqrt(m0_R / m0_I) and the incident Tm-1,0,
                            over the band (default [0.5, 2] fp, fp from the first of these gauges,
                            or of all gauges without -reflection; -band in Hz)

  overtopping.dat           with -overtopping: the overtopping function object's volume (FILE,
                            default the case's one overtopping.dat record, found and joined as the
                            gauges' are) over the
                            window: the mean discharge q [m^2/s, l/s per m], the overtopping events
                            (volume counted with no gap of G s or more, default half the first
                            gauge's Tz: about one a wave) with their volumes, the largest; and
                            against the sea, Hm0 the incident one with -reflection (else the first
                            gauge's): q / sqrt(g Hm0^3), and with -freeboard Rc / Hm0 (EurOtop's
                            dimensionless discharge and freeboard); Tm-1,0 of the same sea, EurOtop's
                            Lm-1,0 = g Tm-1,0^2 / (2 pi) and the steepness s_m-1,0 = Hm0 / Lm-1,0

It prints the tables too. numpy's FFT; matplotlib for the figures.
"""
import argparse
import math
import os
import re
import sys

import numpy as np

G = 9.81


def read_table(path, what):
    """The rows of numbers of a function object's file, or the error that says which row is not."""
    try:
        return np.loadtxt(path, comments='#', ndmin=2)
    except OSError as error:
        sys.exit(f'mpsWaveAnalysis: cannot read the {what} file {path}: {error.strerror or error}')
    except ValueError as error:
        sys.exit(f'mpsWaveAnalysis: {path}: expected rows of numbers, one column per field of its header '
                 f'({error}; rows counted from 0 after the comments)')


def read_gauges(path):
    """Times, the gauges' x and their heights (one column per gauge) of a surfaceHeight.dat."""
    try:
        with open(path) as f:
            header = [line for line in f if line.startswith('#')]
    except OSError as error:
        sys.exit(f'mpsWaveAnalysis: cannot read the gauges file {path}: {error.strerror}')
    xs = None
    for line in header:
        found = re.findall(r'x = ([-+0-9.eE]+) m', line)
        if found:
            xs = np.array([float(x) for x in found])
    if xs is None:
        sys.exit(f'mpsWaveAnalysis: {path}: no gauge positions "y(x = ... m)" in its header')
    data = read_table(path, 'gauges')
    if data.shape[1] != len(xs) + 1:
        sys.exit(f'mpsWaveAnalysis: {path}: {data.shape[1] - 1} columns of heights for {len(xs)} gauges')
    return data[:, 0], xs, data[:, 1:]


def record_files(case, source, file_name, what, option):
    """The files of one function object's record, one per time folder in time order: the files of
    SOURCE when it is a file or a folder (postProcessing/NAME), else of the case's one function
    object that writes `file_name` (its type's file: surfaceHeight.dat for waveGauges,
    overtopping.dat for overtopping), whatever its name."""
    def time_folders(folder):
        names = []
        for entry in os.listdir(folder):
            try:
                float(entry)
            except ValueError:
                continue
            if os.path.isfile(os.path.join(folder, entry, file_name)):
                names.append(entry)
        return [os.path.join(folder, entry, file_name) for entry in sorted(names, key=float)]

    if source and not os.path.isdir(source):
        return [source]
    if source:
        files = time_folders(source)
        if not files:
            sys.exit(f'mpsWaveAnalysis: {source}: no time folder with a {file_name}')
        return files
    base = os.path.join(case, 'postProcessing')
    found = {}
    if os.path.isdir(base):
        for name in sorted(os.listdir(base)):
            if os.path.isdir(os.path.join(base, name)):
                files = time_folders(os.path.join(base, name))
                if files:
                    found[name] = files
    if not found:
        sys.exit(f'mpsWaveAnalysis: no {what} record in {base} (postProcessing/NAME/TIME/{file_name}); '
                 f'give it with {option} FILE')
    if len(found) > 1:
        sys.exit(f'mpsWaveAnalysis: {len(found)} {what} records in {base}: {", ".join(found)}; choose one with '
                 f'{option} {os.path.join(base, next(iter(found)))}')
    return next(iter(found.values()))


def joined(parts):
    """The rows (time first) of a record's time folders as one: a restart's folder takes over from its
    first time, so the rows of the folders before it from that time on are dropped."""
    kept = []
    for k, rows in enumerate(parts):
        if k + 1 < len(parts) and len(parts[k + 1]):
            rows = rows[rows[:, 0] < parts[k + 1][0, 0] - 1e-9]
        kept.append(rows)
    return np.vstack(kept)


def read_gauges_record(files):
    """Times, the gauges' x and their heights of a waveGauges record (its time folders joined)."""
    parts, xs = [], None
    for path in files:
        t, x, heights = read_gauges(path)
        if xs is not None and (len(x) != len(xs) or np.any(np.abs(x - xs) > 1e-9)):
            sys.exit(f'mpsWaveAnalysis: {path}: other gauges than {files[0]} has; expected the time folders of one '
                     'record')
        xs = x
        parts.append(np.column_stack([t, heights]))
    data = joined(parts)
    return data[:, 0], xs, data[:, 1:]


def window(t, y, start, end, path):
    """The rows within [start, end) on an even grid: returns t, y and dt. Rows a run wrote at the
    first step past each write time (writeControl runTime, the step shortened) lie off the grid by
    up to a step: they are interpolated onto it, linearly, and the tool says so."""
    keep = (t >= start - 1e-9) & (t < end - 1e-9)
    t, y = t[keep], y[keep]
    if len(t) < 16:
        sys.exit(f'mpsWaveAnalysis: {path}: {len(t)} rows in [{start}, {end}) s; at least 16 are needed')
    steps = np.diff(t)
    dt = float(np.median(steps))
    if np.max(np.abs(steps - dt)) > 1e-6 * dt + 1e-9:
        if np.min(steps) <= 0.0 or np.max(steps) > 3.0 * dt:
            worst = int(np.argmax(np.abs(steps - dt)))
            sys.exit(f'mpsWaveAnalysis: {path}: a step of {steps[worst]:g} s at t = {t[worst]:g} s against the '
                     f'usual {dt:g} s: write the gauges with writeControl runTime')
        grid = t[0] + dt * np.arange(int(math.floor((t[-1] - t[0]) / dt + 1e-9)) + 1)
        print(f'mpsWaveAnalysis: {path}: rows off the even grid of {dt:g} s by up to '
              f'{np.max(np.abs(steps - dt)):.3g} s; interpolated onto it', file=sys.stderr)
        y = np.column_stack([np.interp(grid, t, column) for column in y.T])
        t = grid
    return t, y, dt


def spectrum(eta, dt):
    """One-sided periodogram S(f) [m^2/Hz] at f = n / (N dt), n >= 1, and the FFT coefficients."""
    n = len(eta)
    coefficients = np.fft.rfft(eta)
    f = np.fft.rfftfreq(n, dt)
    density = 2.0 * np.abs(coefficients) ** 2 * dt / n
    if n % 2 == 0:
        density[-1] /= 2.0  # the Nyquist bin is its own mirror
    return f[1:], density[1:], coefficients[1:]


def smoothed(density, bins):
    """The spectrum averaged over `bins` neighbouring bins (a band average)."""
    if bins <= 1:
        return density
    return np.convolve(density, np.ones(bins) / bins, mode='same')


def zero_down_crossing(t, eta):
    """Heights and periods of the waves between successive zero down-crossings."""
    down = np.nonzero((eta[:-1] >= 0.0) & (eta[1:] < 0.0))[0]
    times = t[down] + (t[down + 1] - t[down]) * eta[down] / (eta[down] - eta[down + 1])
    heights = np.array([eta[a:b + 1].max() - eta[a:b + 1].min() for a, b in zip(down[:-1], down[1:])])
    return heights, np.diff(times)


def smoothing_bins(f, density, bins):
    """`bins`, or by default the odd number of bins nearest a tenth of the raw peak frequency."""
    if bins:
        return bins
    width = 0.1 * f[int(np.argmax(density))] / (f[1] - f[0]) if len(f) > 1 else 1.0
    return max(1, 2 * int(round((width - 1.0) / 2.0)) + 1)


def statistics(t, eta, dt, bins):
    """The gauge's sea-state figures, and its smoothed spectrum (f, S)."""
    f, density, _ = spectrum(eta, dt)
    density = smoothed(density, smoothing_bins(f, density, bins))
    heights, periods = zero_down_crossing(t, eta)
    third = np.sort(heights)[::-1][:max(1, len(heights) // 3)] if len(heights) else np.array([math.nan])
    return {
        'Hm0': 4.0 * math.sqrt(np.mean(eta ** 2)),
        'Tp': 1.0 / f[int(np.argmax(density))],
        'waves': len(heights),
        'H1/3': float(np.mean(third)),
        'Hmax': float(heights.max()) if len(heights) else math.nan,
        'Tz': float(np.mean(periods)) if len(periods) else math.nan,
    }, (f, density)


def spectral_periods(f, density, band):
    """EurOtop's Tm-1,0 = m-1 / m0 and the mean periods Tm01 = m0 / m1, Tm02 = sqrt(m0 / m2) of a
    spectrum over the band [Hz] (its moments m_n = sum f^n S df over the band's bins)"""
    inside = (f >= band[0]) & (f <= band[1]) & (f > 0)
    if not inside.any():
        return {'Tm-1,0': math.nan, 'Tm01': math.nan, 'Tm02': math.nan}
    fb, sb = f[inside], density[inside]
    m = {n: float(np.sum(fb ** n * sb)) for n in (-1, 0, 1, 2)}
    return {'Tm-1,0': m[-1] / m[0], 'Tm01': m[0] / m[1], 'Tm02': math.sqrt(m[0] / m[2])}


def wave_number(f, depth):
    """k of linear dispersion (2 pi f)^2 = g k tanh(k h), by Newton from the deep-water value."""
    omega2 = (2.0 * math.pi * f) ** 2
    k = max(omega2 / G, 2.0 * math.pi * f / math.sqrt(G * depth))
    for _ in range(100):
        th = math.tanh(k * depth)
        step = (G * k * th - omega2) / (G * th + G * k * depth * (1.0 - th * th))
        k -= step
        if abs(step) < 1e-13 * k:
            break
    return k


def reflection(xs, etas, dt, depth, band):
    """Incident and reflected waves over the gauges at xs (Mansard & Funke 1980), per frequency of
    the band: f, S_I, S_R [m^2/Hz] and the frequencies left out."""
    n = etas.shape[1]
    coefficients = np.array([spectrum(eta, dt)[2] for eta in etas])
    f = np.fft.rfftfreq(n, dt)[1:]
    to_density = 2.0 * dt / n
    rows, left_out = [], []
    for b in np.nonzero((f >= band[0]) & (f <= band[1]))[0]:
        k = wave_number(f[b], depth)
        matrix = np.column_stack([np.exp(-1j * k * xs), np.exp(1j * k * xs)])
        if np.linalg.cond(matrix) > 10.0:
            left_out.append(f[b])
            continue
        (incident, reflected), *_ = np.linalg.lstsq(matrix, coefficients[:, b], rcond=None)
        rows.append((f[b], to_density * abs(incident) ** 2, to_density * abs(reflected) ** 2))
    return np.array(rows).reshape(-1, 3), left_out


def overtopping_events(files, path, start, end, gap):
    """The window's mean discharge and the events of an overtopping record (the overtopping.dat of
    each time folder, joined): (q, [(t0, t1, volume)])."""
    data = joined([read_table(f, 'overtopping') for f in files])
    if data.shape[1] < 3:
        sys.exit(f'mpsWaveAnalysis: {path}: {data.shape[1]} columns; expected those of the overtopping function '
                 'object (Time, the volume of the step, the cumulative volume, ...)')
    t, volume = data[:, 0], data[:, 2]
    keep = (t >= start - 1e-9) & (t < end - 1e-9)
    if keep.sum() < 2:
        sys.exit(f'mpsWaveAnalysis: {path}: fewer than two rows in [{start:g}, {end:g}) s')
    t, volume = t[keep], volume[keep]
    q = (volume[-1] - volume[0]) / (t[-1] - t[0])
    events = []
    for i in np.nonzero(np.diff(volume) > 0.0)[0]:
        added = volume[i + 1] - volume[i]
        if events and t[i + 1] - events[-1][1] < gap:
            events[-1] = (events[-1][0], t[i + 1], events[-1][2] + added)
        else:
            events.append((t[i + 1], t[i + 1], added))
    return q, t[0], t[-1], events


def read_target(path):
    if not path or not os.path.exists(path):
        return None
    target = np.loadtxt(path, comments='#', ndmin=2)
    return target[:, 0], target[:, 1]


def figures(output, xs, table, spectra, target, reflected):
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        print('mpsWaveAnalysis: no matplotlib (apt-get install python3-matplotlib): no figures', file=sys.stderr)
        return
    def finish(fig, ax, xlabel, ylabel, title, name, **legend):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(**legend)
        fig.tight_layout()
        fig.savefig(os.path.join(output, name), dpi=120)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    for key, style in (('Hm0', 'o-'), ('H1/3', 's--'), ('Hmax', '^:')):
        ax.plot(xs, [row[key] for row in table], style, label=key)
    finish(fig, ax, 'x [m]', 'wave height [m]', 'Wave heights along the flume', 'waveStatistics.png')

    fig, ax = plt.subplots(figsize=(7, 4))
    for x, (f, density) in zip(xs, spectra):
        ax.plot(f, density, lw=1, label=f'x = {x:g} m')
    top = max(float(np.max(density)) for _, density in spectra)
    if target is not None:
        ax.plot(target[0], target[1], 'k--', lw=2, label='target')
        top = max(top, float(np.max(target[1])))
    peak = max(float(f[np.argmax(density)]) for f, density in spectra)
    ax.set_xlim(0.0, 4.0 * peak)
    ax.set_ylim(0.0, 1.1 * top)
    finish(fig, ax, 'f [Hz]', 'S(f) [m$^2$/Hz]', 'Spectra at the gauges', 'spectra.png', fontsize=7)

    if reflected is not None:
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(reflected[:, 0], reflected[:, 1], label='incident')
        ax.plot(reflected[:, 0], reflected[:, 2], label='reflected')
        finish(fig, ax, 'f [Hz]', 'S(f) [m$^2$/Hz]', 'Incident and reflected spectra (Mansard & Funke 1980)',
               'reflection.png')


def numbers(parser, name, text, count=None):
    """The comma-separated numbers of an option, or its error."""
    try:
        values = [float(v) for v in text.split(',')]
    except ValueError:
        parser.error(f'argument {name}: expected comma-separated numbers, not {text!r}')
    if count is not None and len(values) != count:
        parser.error(f'argument {name}: expected {count} comma-separated numbers, not {text!r}')
    return values


def main(argv=None):
    parser = argparse.ArgumentParser(prog='mpsWaveAnalysis', description=__doc__.split('\n')[0])
    parser.add_argument('case', nargs='?', default='.')
    parser.add_argument('-case', dest='caseOption', help='the case directory, as the solver takes it')
    parser.add_argument('-start', type=float, default=-math.inf)
    parser.add_argument('-end', type=float, default=math.inf)
    parser.add_argument('-gauges')
    parser.add_argument('-reflection', help='x of two or more gauges, comma-separated [m]')
    parser.add_argument('-depth', type=float)
    parser.add_argument('-band', help='FMIN,FMAX [Hz] of the reflection analysis')
    parser.add_argument('-smooth', type=int, default=0, help='bins of the smoothed spectrum (default: auto)')
    parser.add_argument('-target')
    parser.add_argument('-output')
    parser.add_argument('-overtopping', nargs='?', const='', help='the overtopping file (default: the case\'s)')
    parser.add_argument('-gap', type=float, help='the quiet time that separates overtopping events [s]')
    parser.add_argument('-freeboard', type=float, help='Rc [m], for Rc / Hm0')
    args = parser.parse_args(argv)
    if args.caseOption:
        args.case = args.caseOption
    for name, value, ok, expected in (('-depth', args.depth, lambda v: v > 0, 'a depth > 0 [m]'),
                                      ('-gap', args.gap, lambda v: v > 0, 'a time > 0 [s]'),
                                      ('-smooth', args.smooth, lambda v: v >= 0, 'a number of bins >= 1 (0: auto)')):
        if value is not None and not (math.isfinite(value) and ok(value)):
            parser.error(f'argument {name}: {value:g} is not {expected}')

    files = record_files(args.case, args.gauges, 'surfaceHeight.dat', 'wave-gauge', '-gauges')
    path = files[0] if len(files) == 1 else f'{files[0]} and {len(files) - 1} later time folder(s)'
    t, xs, heights = read_gauges_record(files)
    t, heights, dt = window(t, heights, args.start, args.end, path)
    # A gauge dry at some sample (no water under it: NaN) has no sea state: left out, and said
    dry = ~np.isfinite(heights).all(axis=0)
    for k in np.flatnonzero(dry):
        times = t[~np.isfinite(heights[:, k])]
        print(f'mpsWaveAnalysis: the gauge at x = {xs[k]:g} m is dry at {len(times)} of {len(t)} samples in '
              f'[{t[0]:g}, {t[-1]:g}] s (from {times[0]:g} to {times[-1]:g} s): left out; a later -start may '
              'find it wet', file=sys.stderr)
    if dry.all():
        sys.exit(f'mpsWaveAnalysis: {path}: every gauge is dry at some sample in [{t[0]:g}, {t[-1]:g}] s; '
                 'expected gauges in the water (or a window, -start and -end, in which they are)')
    xs, heights = xs[~dry], heights[:, ~dry]
    output = args.output or os.path.join(args.case, 'postProcessing', 'waveAnalysis')
    try:
        os.makedirs(output, exist_ok=True)
    except OSError as error:
        sys.exit(f'mpsWaveAnalysis: cannot write the output directory {output}: {error.strerror or error}')
    means = heights.mean(axis=0)
    etas = (heights - means).T

    table, spectra = [], []
    for eta in etas:
        row, smoothed_spectrum = statistics(t, eta, dt, args.smooth)
        table.append(row)
        spectra.append(smoothed_spectrum)
    # The band of the spectral periods and of the reflection analysis: -band, else [0.5, 2] fp of the
    # first gauge analysed (the first of -reflection's, with it)
    wanted = numbers(parser, '-reflection', args.reflection) if args.reflection else []
    if args.band:
        band = numbers(parser, '-band', args.band, 2)
        if not 0 < band[0] < band[1]:
            parser.error(f'argument -band: expected FMIN,FMAX with 0 < FMIN < FMAX [Hz], not {args.band}')
    else:
        first = int(np.argmin(np.abs(xs - wanted[0]))) if wanted else 0
        fp = 1.0 / table[first]['Tp']
        band = [0.5 * fp, 2.0 * fp]
    for eta, row in zip(etas, table):
        f, density, _ = spectrum(eta, dt)
        row.update(spectral_periods(f, density, band))
    header = ('# x [m]\tmean level [m]\tHm0 [m]\tTp [s]\twaves\tH1/3 [m]\tHmax [m]\tTz [s]'
              '\tTm-1,0 [s]\tTm01 [s]\tTm02 [s]')
    lines = [f'# Wave statistics over [{t[0]:g}, {t[-1]:g}] s ({path}); the spectral periods over '
             f'[{band[0]:.4f}, {band[1]:.4f}] Hz', header]
    for x, mean, row in zip(xs, means, table):
        lines.append(f"{x:g}\t{mean:.6f}\t{row['Hm0']:.6f}\t{row['Tp']:.4f}\t{row['waves']}\t"
                     f"{row['H1/3']:.6f}\t{row['Hmax']:.6f}\t{row['Tz']:.4f}\t{row['Tm-1,0']:.4f}\t"
                     f"{row['Tm01']:.4f}\t{row['Tm02']:.4f}")
    with open(os.path.join(output, 'waveStatistics.dat'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))

    reflected = None
    if args.reflection:
        picks = []
        for x in wanted:
            nearest = int(np.argmin(np.abs(xs - x)))
            if abs(xs[nearest] - x) > 1e-6:
                sys.exit(f'mpsWaveAnalysis: no gauge at x = {x:g} m (the gauges: {", ".join("%g" % v for v in xs)})')
            picks.append(nearest)
        if len(set(picks)) < 2:
            sys.exit('mpsWaveAnalysis: -reflection needs two or more gauges')
        depth = args.depth if args.depth else float(np.mean(means[picks]))
        if not depth > 0:
            sys.exit(f'mpsWaveAnalysis: the gauges\' mean level, {depth:g} m, is no depth (the bed is not at y = 0?); '
                     'give it with -depth H')
        reflected, left_out = reflection(xs[picks], etas[picks], dt, depth, band)
        if len(reflected) == 0:
            sys.exit(f'mpsWaveAnalysis: no frequency of the band [{band[0]:g}, {band[1]:g}] Hz that the gauges '
                     'can separate')
        df = 1.0 / (len(t) * dt)
        m0_incident, m0_reflected = reflected[:, 1].sum() * df, reflected[:, 2].sum() * df
        tm10_incident = float(np.sum(reflected[:, 1] / reflected[:, 0]) * df / m0_incident)
        summary = (f'# Incident and reflected waves (Mansard & Funke 1980) at x = '
                   f'{", ".join("%g" % xs[p] for p in picks)} m, depth {depth:.4f} m, band '
                   f'[{band[0]:.4f}, {band[1]:.4f}] Hz ({len(left_out)} frequencies left out)\n'
                   f'# Hm0_I = {4 * math.sqrt(m0_incident):.6f} m, Hm0_R = {4 * math.sqrt(m0_reflected):.6f} m, '
                   f'R = {math.sqrt(m0_reflected / m0_incident):.4f}, Tm-1,0_I = {tm10_incident:.4f} s\n'
                   '# f [Hz]\tS_I [m^2/Hz]\tS_R [m^2/Hz]\n')
        with open(os.path.join(output, 'reflection.dat'), 'w') as f:
            f.write(summary)
            np.savetxt(f, reflected, fmt='%.6g', delimiter='\t')
        print(summary.rstrip('\n').split('\n# f')[0])

    if args.overtopping is not None:
        files = record_files(args.case, args.overtopping, 'overtopping.dat', 'overtopping', '-overtopping')
        path = files[0] if len(files) == 1 else f'{files[0]} and {len(files) - 1} later time folder(s)'
        # Half the first gauge's mean period (Tz, else Tp): a quiet gap that long ends an event
        periods = [table[0][key] for key in ('Tz', 'Tp') if math.isfinite(table[0][key])]
        gap = args.gap if args.gap else 0.5 * periods[0] if periods else None
        if gap is None:
            sys.exit(f'mpsWaveAnalysis: no waves at the first gauge (x = {xs[0]:g} m) over [{args.start:g}, '
                     f'{args.end:g}) s to take the overtopping events\' gap from; give it with -gap G [s]')
        q, first, last, events = overtopping_events(files, path, args.start, args.end, gap)
        hm0, tm10, source = ((4 * math.sqrt(m0_incident), tm10_incident, 'incident') if reflected is not None
                             else (table[0]['Hm0'], table[0]['Tm-1,0'], f'at x = {xs[0]:g} m'))
        wavelength = G * tm10 ** 2 / (2.0 * math.pi)  # EurOtop's deep-water Lm-1,0
        volumes = [v for _, _, v in events]
        summary = (f'# Overtopping over [{first:g}, {last:g}] s ({path}): q = {q:.6g} m^2/s = {1000 * q:.4g} l/s per m; '
                   f'{len(events)} events (separated by {gap:.3g} s or more), the largest '
                   f'{max(volumes) if volumes else 0.0:.6g} m^2 = {1000 * max(volumes) if volumes else 0.0:.4g} l/m\n'
                   f'# Hm0 = {hm0:.6f} m ({source}): q / sqrt(g Hm0^3) = {q / math.sqrt(G * hm0 ** 3):.4g}'
                   + (f', Rc / Hm0 = {args.freeboard / hm0:.4g}' if args.freeboard else '') + '\n'
                   f'# Tm-1,0 = {tm10:.4f} s ({source}): Lm-1,0 = g Tm-1,0^2 / (2 pi) = {wavelength:.4f} m, '
                   f's_m-1,0 = Hm0 / Lm-1,0 = {hm0 / wavelength:.4g}\n'
                   '# start [s]\tend [s]\tvolume [m^2]\n')
        with open(os.path.join(output, 'overtopping.dat'), 'w') as f:
            f.write(summary)
            for event in events:
                f.write('%.6g\t%.6g\t%.6g\n' % event)
        print(summary.rstrip('\n').rsplit('\n', 1)[0])

    target = read_target(args.target or os.path.join(args.case, 'postProcessing', 'waveMaker', 'targetSpectrum.dat'))
    figures(output, xs, table, spectra, target, reflected)
    return 0


if __name__ == '__main__':
    sys.exit(main())
