#!/usr/bin/env python3
"""Baseline for the host magnetic solver: scipy.optimize.least_squares(method='lm') on the same
residuals (thesis eq 5.5-5.9, all sensor pairs, compact form r_i = sqrt(N) (d_i - mean d), whose squared
norm equals the sum over the 36 pairs) and the same data as tests/bench/bench_magnetic.cpp.

Input: the CSV the benchmark writes (one problem per row): sensor count N, then N sensor positions (m),
N measured fields (T), the start pose (x y z hx hy hz, m and unit), B_T (T m^3), the true pose.
Output: one JSON line with the median time per fix (us), mean/worst position error and convergence.

Usage: /usr/bin/python3 scripts/baseline_scipy_lm.py PROBLEMS.csv [--pairs] [--repeat K]
  --pairs   use the 3*N(N-1)/2 explicit pair residuals instead (same cost, the thesis's literal form)
"""
import argparse
import json
import sys
import time

import numpy as np
from scipy.optimize import least_squares


def tangent_basis(h):
    a = np.array([1.0, 0, 0]) if abs(h[0]) < 0.6 else (np.array([0, 1.0, 0]) if abs(h[1]) < 0.6 else np.array([0, 0, 1.0]))
    e1 = np.cross(h, a)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(h, e1)


class Problem:
    """Residuals of one fix with the unit moment parameterized around h0: h = normalize(h0 + u e1 + v e2)."""

    def __init__(self, sensors, meas, h0, bt, pairs):
        self.s = sensors
        self.n = len(sensors)
        self.bt = bt
        self.h0 = h0
        self.e1, self.e2 = tangent_basis(h0)
        self.pairs = pairs
        if pairs:
            self.i, self.j = np.triu_indices(self.n, 1)
            self.dm = (meas[self.i] - meas[self.j]).ravel()
        else:
            self.mc = meas - meas.mean(axis=0)

    def pose(self, x):
        w = self.h0 + x[3] * self.e1 + x[4] * self.e2
        return x[:3], w / np.linalg.norm(w), w

    def field(self, a, h):
        P = self.s - a
        r2 = np.einsum('ij,ij->i', P, P)
        inv_r = 1.0 / np.sqrt(r2)
        inv_r3 = inv_r ** 3
        inv_r5 = inv_r3 * inv_r * inv_r
        hp = P @ h
        B = self.bt * (3.0 * (hp * inv_r5)[:, None] * P - inv_r3[:, None] * h[None, :])
        return B, P, hp, inv_r3, inv_r5, inv_r * inv_r

    def residual(self, x):
        a, h, _ = self.pose(x)
        B = self.field(a, h)[0]
        if self.pairs:
            return self.dm - (B[self.i] - B[self.j]).ravel()
        return np.sqrt(self.n) * (self.mc - (B - B.mean(axis=0))).ravel()

    def jacobian(self, x):
        a, h, w = self.pose(x)
        B, P, hp, inv_r3, inv_r5, inv_r2 = self.field(a, h)
        I = np.eye(3)
        # dB/dP (eq 5.3 differentiated), dB/da = -dB/dP, dB/dh
        dBdP = self.bt * (3.0 * inv_r5[:, None, None] * (P[:, :, None] * h[None, None, :] + h[None, :, None] * P[:, None, :]
                                                          + hp[:, None, None] * I)
                          - 15.0 * (hp * inv_r5 * inv_r2)[:, None, None] * P[:, :, None] * P[:, None, :])
        dBdh = self.bt * (3.0 * inv_r5[:, None, None] * P[:, :, None] * P[:, None, :] - inv_r3[:, None, None] * I)
        nw = np.linalg.norm(w)
        dh_duv = ((I - np.outer(h, h)) / nw) @ np.stack([self.e1, self.e2], axis=1)
        Jf = np.concatenate([-dBdP, dBdh @ dh_duv], axis=2)  # N x 3 x 5
        if self.pairs:
            return -(Jf[self.i] - Jf[self.j]).reshape(-1, 5)
        return -np.sqrt(self.n) * (Jf - Jf.mean(axis=0)).reshape(-1, 5)


def load(path):
    rows = np.loadtxt(path, delimiter=',', ndmin=2)
    out = []
    for r in rows:
        n = int(r[0])
        k = 1
        sensors = r[k:k + 3 * n].reshape(n, 3); k += 3 * n
        meas = r[k:k + 3 * n].reshape(n, 3); k += 3 * n
        start = r[k:k + 6]; k += 6
        bt = r[k]; k += 1
        truth = r[k:k + 6]
        out.append((sensors, meas, start, bt, truth))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('problems')
    ap.add_argument('--pairs', action='store_true')
    ap.add_argument('--repeat', type=int, default=1)
    args = ap.parse_args()
    problems = load(args.problems)
    times, errs, ok = [], [], 0
    for _ in range(args.repeat):
        for sensors, meas, start, bt, truth in problems:
            h0 = start[3:] / np.linalg.norm(start[3:])
            t0 = time.perf_counter()
            p = Problem(sensors, meas, h0, bt, args.pairs)
            res = least_squares(p.residual, np.concatenate([start[:3], [0.0, 0.0]]), jac=p.jacobian, method='lm',
                                xtol=1e-12, ftol=1e-12, gtol=1e-12)
            times.append(time.perf_counter() - t0)
            a, h, _ = p.pose(res.x)
            errs.append(np.linalg.norm(a - truth[:3]))
            ok += res.success
    times = np.array(times)
    print(json.dumps({
        'solver': 'scipy.optimize.least_squares(method=lm), analytic Jacobian',
        'residuals': 'explicit pairs' if args.pairs else 'compact all-pairs',
        'fixes': len(times),
        'median_us': float(np.median(times) * 1e6),
        'mean_us': float(np.mean(times) * 1e6),
        'mean_pos_err_m': float(np.mean(errs)),
        'worst_pos_err_m': float(np.max(errs)),
        'converged': int(ok),
    }))
    return 0


if __name__ == '__main__':
    sys.exit(main())
