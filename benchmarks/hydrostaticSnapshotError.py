#!/usr/bin/python3
"""The pressure error of single snapshots of a tank at rest (tutorials/hydrostatic), where the
time-averaged pressure (build/test/hydrostaticPressure) hides the noise: per written time, over
the fluid particles that are not free surface,

    L2 = |p - rho g (y_s - y)| / |rho g (y_s - y)|,

y_s the level fitted by least squares (the mean of p/(rho g) + y), so that the figure is the
scatter about a hydrostatic field and not its level (doc/waves.md).

    benchmarks/hydrostaticSnapshotError.py CASE TIME... [-rho 1000] [-g 9.81]
Needs the project's bin/ on PATH (mpsParticlesToCsv); numpy.
"""
import argparse, os, subprocess, tempfile
import numpy as np

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument('case')
parser.add_argument('times', nargs='+')
parser.add_argument('-rho', type=float, default=1000.0)
parser.add_argument('-g', type=float, default=9.81)
args = parser.parse_args()

errors = []
with tempfile.TemporaryDirectory() as tmp:
    for t in args.times:
        csv = os.path.join(tmp, t + '.csv')
        subprocess.run(['mpsParticlesToCsv', '-case', args.case, '-time', t, '-output', csv], check=True,
                       stdout=subprocess.DEVNULL)
        d = np.genfromtxt(csv, delimiter=',', names=True)
        m = (d['type'] == 0) & (d['freeSurface'] == 0)
        y, p = d['y'][m], d['pressure'][m]
        rg = args.rho * args.g
        reference = rg * (np.mean(p / rg + y) - y)
        errors.append(np.linalg.norm(p - reference) / np.linalg.norm(reference))
        print('time %s: L2 %.3f over %d particles' % (t, errors[-1], m.sum()))
print('mean L2 over %d snapshots: %.3f (range %.3f to %.3f)' % (len(errors), np.mean(errors), min(errors), max(errors)))
