#!/usr/bin/python3
"""How much of the piston's stroke the water takes up.

    benchmarks/paddleFlux.py CASE T0 T1 [DEPTH=0.2] [T=1.0]

From the particle files written in [T0, T1] (every 0.05 s or closer), the first harmonic at the
period T of: the paddle's velocity U (the mean of the wall region `paddle`); the depth-integrated
flux Q(s) = l0 sum u_x over the fluid particles within l0/2 of the section s m in front of the
paddle face; and the mean u_x of the fluid within 1.5 l0 of the face in 5 cm bands of height.
Linear wave-maker theory has Q = DEPTH U at the face and Q = c H/2 = (c H/S / (DEPTH w)) DEPTH U
far from it (c the phase speed, H/S the piston transfer), which the script prints beside them.
"""
import os
import sys

import numpy as np
import vtk
from scipy.optimize import brentq
from vtk.util.numpy_support import vtk_to_numpy

case, t0, t1 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
depth = float(sys.argv[4]) if len(sys.argv) > 4 else 0.2
period = float(sys.argv[5]) if len(sys.argv) > 5 else 1.0
w = 2 * np.pi / period
sections = [0.05, 0.1, 0.2, 0.3, 0.5]
bands = np.arange(0.0, depth + 0.05, 0.05)
times = sorted((float(d), d) for d in os.listdir(case)
               if d.replace('.', '', 1).isdigit() and os.path.exists(os.path.join(case, d, 'particles.vtp')))
times = [(t, d) for t, d in times if t0 - 1e-9 <= t <= t1 + 1e-9]
t, U, Q, nearFace = [], [], [], []
for time, directory in times:
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(case, directory, 'particles.vtp'))
    reader.Update()
    data = reader.GetOutput()
    x = vtk_to_numpy(data.GetPoints().GetData())
    fields = data.GetPointData()
    kind = vtk_to_numpy(fields.GetArray('type'))
    region = vtk_to_numpy(fields.GetArray('region'))
    u = vtk_to_numpy(fields.GetArray('velocity'))[:, 0]
    names = data.GetFieldData().GetAbstractArray('regionNames')
    l0 = data.GetFieldData().GetArray('particleSpacing').GetValue(0)
    paddle = region == [k for k in range(names.GetNumberOfValues()) if names.GetValue(k) == 'paddle'][0]
    face = x[paddle & (kind == 1), 0].max()
    fluid = kind == 0
    t.append(time)
    U.append(u[paddle].mean())
    Q.append([l0 * u[fluid & (np.abs(x[:, 0] - face - s) < l0 / 2)].sum() for s in sections])
    near = fluid & (x[:, 0] - face < 1.5 * l0)
    nearFace.append([u[near & (x[:, 1] >= b) & (x[:, 1] < b + 0.05)].mean()
                     if np.any(near & (x[:, 1] >= b) & (x[:, 1] < b + 0.05)) else 0.0 for b in bands])
t, U, Q, nearFace = np.array(t), np.array(U), np.array(Q), np.array(nearFace)
basis = np.column_stack([np.ones(len(t)), np.cos(w * t), np.sin(w * t)])


def harmonic(y):
    c = np.linalg.lstsq(basis, y, rcond=None)[0]
    return np.hypot(c[1], c[2]), np.arctan2(-c[2], c[1])


k = brentq(lambda k: w * w - 9.81 * k * np.tanh(k * depth), 1e-3, 1e3)
kh = k * depth
transfer = 2 * (np.cosh(2 * kh) - 1) / (np.sinh(2 * kh) + 2 * kh)
farField = (w / k) * transfer / (depth * w)
amplitude, phase = harmonic(U)
print('%d particle files in [%g, %g] s; paddle velocity %.5f m/s (half stroke %.5f m)'
      % (len(t), t0, t1, amplitude, amplitude / w))
print('linear theory at depth %g m: Q = %.4f x depth U far from the paddle (c H/S / (depth w))' % (depth, farField))
for k_, s in enumerate(sections):
    a, p = harmonic(Q[:, k_])
    print('  flux %.2f m from the face: %.4f x depth U (phase %+.3f rad)' % (s, a / (depth * amplitude), p - phase))
for k_, b in enumerate(bands):
    a, p = harmonic(nearFace[:, k_])
    print('  u of the fluid next to the face, y in [%.2f, %.2f) m: %.4f x U (phase %+.3f rad)' % (b, b + 0.05, a / amplitude, p - phase))
