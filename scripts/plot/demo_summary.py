#!/usr/bin/env python3
"""The demo's summary: one table (error against the truth per method and arithmetic, what the fixed-point
chip adds against its float golden, RTL co-simulation mismatches and speed) and PNG plots per run:

  <run>/demo_tracks.png   estimated tracks against the truth, x-y view, in the frame evaluate used
  <run>/demo_error.png    position error against the truth over time, per track

Usage: /usr/bin/python3 scripts/plot/demo_summary.py DEMO_DIR RUN [RUN ...]
Each RUN is a run directory under DEMO_DIR with report.json (`wcefuse evaluate`), the tracks it names,
truth.csv, and cosim.txt (the output of `wcefuse cosim`).
"""
import bisect
import csv
import json
import math
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline='') as f:
        return list(csv.DictReader(f))


def xyz(row, prefix=''):
    return tuple(float(row[prefix + c + '_mm']) for c in 'xyz')


def cosim_figures(path):
    """samples, mismatches, samples/s from `wcefuse cosim` output (None when missing)."""
    if not os.path.exists(path):
        return None
    got = {}
    for line in open(path):
        key, _, value = line.partition('  ')
        got[key.strip()] = value.split()
    return int(got['samples compared'][0]), int(got['mismatches'][0]), float(got['simulation speed'][0])


def added_error(a_rows, b_rows):
    """Mean and max distance (mm) between two tracks with the same rows."""
    d = [math.dist(xyz(a), xyz(b)) for a, b in zip(a_rows, b_rows)]
    return (sum(d) / len(d), max(d)) if d else (float('nan'), float('nan'))


def error_over_time(track, truth, frame):
    """(t, error mm) of a track against the truth sample nearest in time, in the evaluated frame."""
    t_truth = [float(r['t_s']) for r in truth]
    out = []
    for r in track:
        t = float(r['t_s'])
        k = min(bisect.bisect_left(t_truth, t), len(t_truth) - 1)
        if k > 0 and abs(t_truth[k - 1] - t) < abs(t_truth[k] - t):
            k -= 1
        out.append((t, math.dist(xyz(r), xyz(truth[k], frame + '_'))))
    return out


def summarize(demo_dir, run):
    run_dir = os.path.join(demo_dir, run)
    report = json.load(open(os.path.join(run_dir, 'report.json')))
    truth = read_csv(os.path.join(run_dir, 'truth.csv'))
    tracks = {(t['method'], t['arith']): t for t in report['tracks']}
    rows = []
    fig_t, ax_t = plt.subplots(figsize=(6, 5))
    fig_e, ax_e = plt.subplots(figsize=(8, 4))
    frames = {t['frame'] for t in tracks.values()}
    for frame in sorted(frames):
        ax_t.plot([xyz(r, frame + '_')[0] for r in truth], [xyz(r, frame + '_')[1] for r in truth], 'k-', lw=2.5,
                  alpha=0.35, label=f'truth ({frame} frame)')
    for (method, arith), t in sorted(tracks.items()):
        rows_t = read_csv(t['file'])
        frame = t['frame']
        err = t['error_' + frame]
        added = ''
        if arith in ('fixed', 'rtl') and (method, 'float') in tracks:
            mean, mx = added_error(rows_t, read_csv(tracks[(method, 'float')]['file']))
            added = f'{mean:.2e} / {mx:.2e}'
        rows.append((run, f'{method}/{arith}', frame, err['mean_mm'], err['max_mm'], t['drift_percent'],
                     t['heading_error']['mean_deg'], added))
        style = dict(lw=1.0, ls={'fixed': '--', 'rtl': ':'}.get(arith, '-'))
        ax_t.plot([xyz(r)[0] for r in rows_t], [xyz(r)[1] for r in rows_t], label=f'{method}/{arith}', **style)
        e = error_over_time(rows_t, truth, frame)
        ax_e.plot([p[0] for p in e], [p[1] for p in e], label=f'{method}/{arith}', **style)
    ax_t.set(xlabel='x, mm', ylabel='y, mm', title=f'{run}: tracks against the truth')
    ax_t.axis('equal')
    ax_t.legend(fontsize=7)
    fig_t.tight_layout()
    fig_t.savefig(os.path.join(run_dir, 'demo_tracks.png'), dpi=110)
    ax_e.set(xlabel='t, s', ylabel='position error, mm', title=f'{run}: error against the truth over time')
    ax_e.legend(fontsize=7)
    fig_e.tight_layout()
    fig_e.savefig(os.path.join(run_dir, 'demo_error.png'), dpi=110)
    plt.close('all')
    return rows, cosim_figures(os.path.join(run_dir, 'cosim.txt'))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    demo_dir, runs = sys.argv[1], sys.argv[2:]
    print(f"{'run':11} {'method/arith':20} {'frame':6} {'mean mm':>8} {'max mm':>8} {'drift %':>8} {'hdg deg':>8}  "
          f"{'chip - float mean / max mm':>28}")
    cosims = []
    for run in runs:
        rows, cosim = summarize(demo_dir, run)
        for r in rows:
            print(f'{r[0]:11} {r[1]:20} {r[2]:6} {r[3]:8.2f} {r[4]:8.2f} {r[5]:8.2f} {r[6]:8.2f}  {r[7]:>28}')
        cosims.append((run, cosim))
    print('(track files carry 1e-4 mm: docs/precision.md gives the exact added error of every scenario)\n')
    for run, c in cosims:
        if c:
            print(f'RTL vs model on {run}: {c[0]} samples, {c[1]} mismatches, {c[2]:.0f} samples/s')
    print('\nplots: ' + ', '.join(os.path.join(demo_dir, r, p) for r in runs for p in ('demo_tracks.png',
                                                                                          'demo_error.png')))


if __name__ == '__main__':
    main()
