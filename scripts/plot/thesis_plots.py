#!/usr/bin/env python3
"""Plots of `wcefuse bench thesis` (written next to docs/results.md), after the thesis's figures:

  thesis_fig6_5_tracks.png      estimated tracks against truth (Fig 6.5), x-y view per track
  thesis_fig6_4_stationary.png  position error over time at rest (Fig 6.4)
  thesis_table6_1_speed.png     mean error against speed (Table 6.1)
  thesis_fig6_1_alpha.png       mean error against a fixed alpha, and the dynamic ranges (Fig 6.1-6.3)
  thesis_fig4_4_method1.png     Method 1 distance error on lines and peristalsis against the thesis (Fig 4.4, 4.7)

Usage: /usr/bin/python3 scripts/plot/thesis_plots.py BENCH_DIR [OUT_DIR]
BENCH_DIR holds what the bench wrote: track_<experiment>.csv (t_s, truth_x_mm.., <method>_x_mm..),
speed.csv (speed_mm_s, method, mean_mm, ci95_mm), alpha.csv (label, alpha_min, alpha_max, mean_mm, ci95_mm)
and method1.csv (experiment, thesis_pct, mean_pct, ci95_pct); the intervals are over the bench's seeds.
"""
import csv
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

METHOD_STYLE = {
    'magnetic': dict(color='tab:orange', lw=0.8),
    'magnetofuse': dict(color='tab:green', lw=1.4),
    'odometry-mag': dict(color='tab:blue', lw=1.0),
    'odometry-imu': dict(color='tab:purple', lw=1.0),
}

# Thesis Table 6.1: speed (cm/s) -> (magnetic, MagnetOFuse) mean error, mm.
THESIS_TABLE_6_1 = {0.5: (3.8, 1.2), 1: (4.8, 1.2), 2: (5.2, 1.5), 3: (5.5, 2.5), 4: (5.5, 2.7), 5: (5.5, 3.4),
                    6: (5.5, 3.5), 7: (5.5, 3.5)}


def ci(rows, key):
    """The 95 % half-widths of a column (0 where the bench had one seed)."""
    out = []
    for r in rows:
        v = r.get(key, '')
        out.append(float(v) if v not in ('', 'nan', None) else 0.0)
    return out


def read_csv(path):
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    return rows


def bench_rows(bench, name):
    """The rows of the bench's CSV `name`, or None when the bench did not write it."""
    path = os.path.join(bench, name)
    return read_csv(path) if os.path.exists(path) else None


def column(rows, key):
    return [float(r[key]) if r[key] not in ('', 'nan') else float('nan') for r in rows]


def methods_in(rows):
    return [k[:-5] for k in rows[0] if k.endswith('_x_mm') and not k.startswith('truth')]


def label_axes(ax, xlabel, ylabel, title):
    """Axis labels, title and the light grid every plot here has."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)


def save(fig, out, name):
    """Writes the figure as out/name at the resolution of every plot here and frees it."""
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=120)
    plt.close(fig)


def plot_tracks(bench, out):
    files = sorted(f for f in os.listdir(bench) if f.startswith('track_tracks_3d') and f.endswith('.csv'))
    if not files:
        return
    fig, axes = plt.subplots(1, len(files), figsize=(4.2 * len(files), 4.2), squeeze=False)
    for ax, name in zip(axes[0], files):
        rows = bench_rows(bench, name)
        ax.plot(column(rows, 'truth_x_mm'), column(rows, 'truth_y_mm'), 'k--', lw=1.5, label='truth')
        for m in methods_in(rows):
            ax.plot(column(rows, m + '_x_mm'), column(rows, m + '_y_mm'), label=m, **METHOD_STYLE.get(m, {}))
        label_axes(ax, 'x (mm)', 'y (mm)', name[6:-4])
        ax.set_aspect('equal', adjustable='datalim')
    axes[0][0].legend(fontsize=8)
    fig.suptitle('Estimated tracks against truth (cf. thesis Fig 6.5)')
    save(fig, out, 'thesis_fig6_5_tracks.png')


def plot_stationary(bench, out):
    rows = bench_rows(bench, 'track_stationary_60s.csv')
    if rows is None:
        return
    t = column(rows, 't_s')
    fig, ax = plt.subplots(figsize=(7, 3.6))
    tx, ty, tz = column(rows, 'truth_x_mm'), column(rows, 'truth_y_mm'), column(rows, 'truth_z_mm')
    for m in methods_in(rows):
        x, y, z = column(rows, m + '_x_mm'), column(rows, m + '_y_mm'), column(rows, m + '_z_mm')
        err = [((a - d) ** 2 + (b - e) ** 2 + (c - f) ** 2) ** 0.5 for a, b, c, d, e, f in zip(x, y, z, tx, ty, tz)]
        ax.plot(t, err, label=m, **METHOD_STYLE.get(m, {}))
    label_axes(ax, 't (s)', 'position error (mm)', 'Capsule at rest for 60 s (cf. thesis Fig 6.4)')
    ax.legend()
    save(fig, out, 'thesis_fig6_4_stationary.png')


def plot_speed(bench, out):
    rows = bench_rows(bench, 'speed.csv')
    if rows is None:
        return
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for m in sorted({r['method'] for r in rows}):
        sel = sorted((r for r in rows if r['method'] == m), key=lambda r: float(r['speed_mm_s']))
        ax.errorbar([float(r['speed_mm_s']) / 10 for r in sel], column(sel, 'mean_mm'), yerr=ci(sel, 'ci95_mm'),
                    fmt='o-', capsize=2, label=m, **METHOD_STYLE.get(m, {}))
    v = sorted(THESIS_TABLE_6_1)
    ax.plot(v, [THESIS_TABLE_6_1[x][0] for x in v], 'x:', color='tab:orange', alpha=0.6, label='thesis magnetic')
    ax.plot(v, [THESIS_TABLE_6_1[x][1] for x in v], 'x:', color='tab:green', alpha=0.6, label='thesis MagnetOFuse')
    label_axes(ax, 'speed (cm/s)', 'mean error (mm)', 'Error against speed (cf. thesis Table 6.1)')
    ax.legend(fontsize=8)
    save(fig, out, 'thesis_table6_1_speed.png')


def plot_alpha(bench, out):
    rows = bench_rows(bench, 'alpha.csv')
    if rows is None:
        return
    fixed = [r for r in rows if r['alpha_min'] == r['alpha_max']]
    dyn = [r for r in rows if r['alpha_min'] != r['alpha_max']]
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    axes[0].errorbar([float(r['alpha_min']) for r in fixed], column(fixed, 'mean_mm'), yerr=ci(fixed, 'ci95_mm'),
                     fmt='o-', capsize=2)
    axes[0].set_xscale('log')
    label_axes(axes[0], 'fixed alpha', 'mean error (mm)', 'Fixed alpha (cf. Fig 6.1)')
    axes[1].bar([r['label'] for r in dyn], [float(r['mean_mm']) for r in dyn])
    axes[1].set_ylabel('mean error (mm)')
    axes[1].set_title('Dynamic alpha ranges (cf. Fig 6.2-6.3)')
    axes[1].tick_params(axis='x', labelrotation=30, labelsize=8)
    save(fig, out, 'thesis_fig6_1_alpha.png')


def plot_method1(bench, out):
    rows = bench_rows(bench, 'method1.csv')
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(6, 3.6))
    x = list(range(len(rows)))
    ax.bar([i - 0.2 for i in x], column(rows, 'thesis_pct'), width=0.4, color='0.7', label='thesis')
    ax.bar([i + 0.2 for i in x], column(rows, 'mean_pct'), width=0.4, yerr=ci(rows, 'ci95_pct'), capsize=3,
           color='tab:purple', label='odometry-imu (ours)')
    ax.set_xticks(x)
    ax.set_xticklabels([r['experiment'] for r in rows], rotation=20, fontsize=8)
    label_axes(ax, '', 'distance error (%)', 'Method 1 on the Method 1 capsule (cf. thesis Fig 4.4, 4.7)')
    ax.legend(fontsize=8)
    save(fig, out, 'thesis_fig4_4_method1.png')


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    bench = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else bench
    os.makedirs(out, exist_ok=True)
    plot_tracks(bench, out)
    plot_stationary(bench, out)
    plot_speed(bench, out)
    plot_alpha(bench, out)
    plot_method1(bench, out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
