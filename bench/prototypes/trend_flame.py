#!/usr/bin/python3
"""Prototype of the `trend` temperature method (issue 14, part 4), as implemented in
server/core/src/trend_interpolation.cpp: the plain method (pile) with a flame zone over the fire,
built from the metadata and capped by the thermocouples:

  T(p) = max(plain(p), T0 + a * F(p))   where a * F(p) > 0, else plain(p)

F: McCaffrey's centreline excess against s / Q^0.4 along a flame axis that rises from the burner's
downstream edge, tilted by Thomas's correlation (cos theta = 0.7 u*^-0.49, u* = u / (g m'' D / rho)^(1/3),
m'' = Q / (dHc A)), Gaussian across the axis (half-width 0.5 Lx cos theta + 0.5 Lz + 0.1 s) and, upstream of
its origin, along it (same half-width), the burner's
width across the tunnel, less 10 K (so that it is exactly zero outside its zone). a = min(1, min over
sensors in the zone of (v - T0) / F): the flame never exceeds a thermocouple it covers, so the field
still equals the measurements there.

Run: /usr/bin/python3 bench/prototypes/trend_flame.py  (FDS lattice RMS against SciPy TPS, Memorial
leave-one-pile-out). Also tried (docs/science.md): a fitted layer trend (ceiling decay, back-layer, tanh
profile) with pile residuals (worse: 0.78 x TPS), the flame added to pile residuals instead of max (0.85 x).
"""
import numpy as np
from base import pile, tps, rms

G, RHO0, F_MIN = 9.81, 1.2, 10.0

def mccaffrey(s_star):
    s = np.maximum(s_star, 1e-12)  # each branch where it is the smallest: continuous
    return np.minimum(852.0, np.minimum(66.5 / s, 22.3 * s ** (-5.0 / 3.0)))

def tilt(c):
    if c['u'] == 0: return 0.0
    A = c['Lx'] * c['Ly']; D = np.sqrt(4 * A / np.pi); m = c['Q'] / (c['dHc'] * A)
    us = abs(c['u']) / np.cbrt(G * m * D / RHO0)
    return np.arccos(min(1.0, 0.7 * us ** -0.49))

def flame(p, c):
    d = -1.0 if c['u'] < 0 else 1.0; th = tilt(c); sn, cs = np.sin(th), np.cos(th)
    rx = d * (p[:, 0] - (c['xf'] + d * c['Lx'] / 2)); rz = p[:, 2] - c['zf']
    s = rx * sn + rz * cs; n = np.abs(rx * cs - rz * sn); sp = 0.1 * np.maximum(s, 0)
    bn = 0.5 * c['Lx'] * cs + 0.5 * c['Lz'] + sp
    ey = np.maximum(0, np.abs(p[:, 1] - c['yf']) - 0.5 * c['Ly']) / (0.25 * c['Ly'] + sp)
    up = np.minimum(s, 0) / bn  # upstream of the origin: Gaussian along the axis too (continuous)
    f = mccaffrey(np.maximum(s, 0) / c['Q'] ** 0.4) * np.exp(-(n / bn) ** 2 - ey ** 2 - up ** 2)
    return np.maximum(0.0, f - F_MIN)

def trend(ps, v, q, c, plain=pile):
    Fs, Fq = flame(ps, c), flame(q, c)
    zone = Fs > 0
    a = min(1.0, np.min((v[zone] - c['T0']) / Fs[zone])) if zone.any() else 1.0
    bg = plain(ps, v, q)
    if a <= 0: return bg, 0.0
    return np.where(Fq > 0, np.maximum(bg, c['T0'] + a * Fq), bg), a

FDS = dict(xf=3.0, yf=0.0, zf=0.0, Lx=0.171429, Ly=0.133333, Lz=0.03, Q=15.0, u=0.5, T0=20.0, dHc=12400.0)
MEM = dict(xf=616.65, yf=0.0, zf=0.0, Lx=15.3, Ly=3.6, Lz=0.6, Q=1e5, u=2.2, T0=11.1, dHc=12400.0)

if __name__ == '__main__':
    from fdsload import load as fload
    from memload import load as mload, at
    t, ps, vs, pt, vt = fload(); rt, rp, rs = [], [], []
    for T in (30, 60, 120):
        i = np.argmin(abs(t - T)); a, amp = trend(ps, vs[i], pt, FDS)
        rt.append(rms(a, vt[i])); rp.append(rms(pile(ps, vs[i], pt), vt[i])); rs.append(rms(tps(ps, vs[i], pt), vt[i]))
        print('FDS t=%3d  trend %.2f (a %.2f)  pile %.2f  scipy-tps %.2f' % (T, rt[-1], amp, rp[-1], rs[-1]))
    print('FDS mean   trend %.2f  tps %.2f  ratio %.3f (tilt %.1f deg)' % (np.mean(rt), np.mean(rs), np.mean(rt) / np.mean(rs), np.degrees(tilt(FDS))))
    t, P, V = mload(); se = sp = n = 0
    for T in (300, 600, 900, 1200):
        v = at(t, V, T)
        for x in np.unique(P[:, 0]):
            m = np.abs(P[:, 0] - x) < 0.5
            a, _ = trend(P[~m], v[~m], P[m], MEM)
            se += ((a - v[m]) ** 2).sum(); sp += ((pile(P[~m], v[~m], P[m]) - v[m]) ** 2).sum(); n += m.sum()
    print('Memorial leave-one-pile-out RMS: trend %.2f  pile %.2f  (%d sensors)' % (np.sqrt(se / n), np.sqrt(sp / n), n))
