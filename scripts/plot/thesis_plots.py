#!/usr/bin/env python3
"""Plots of `wcefuse bench thesis` (written next to docs/results.md), after the thesis's figures:

  thesis_fig6_5_tracks.png      estimated tracks against truth (Fig 6.5), x-y view per track
  thesis_fig6_4_stationary.png  position error over time at rest (Fig 6.4)
  thesis_table6_1_speed.png     mean error against speed (Table 6.1)
  thesis_fig6_1_alpha.png       mean error against a fixed alpha, and the dynamic ranges (Fig 6.1-6.3)

Usage: /usr/bin/python3 scripts/plot/thesis_plots.py BENCH_DIR [OUT_DIR]
BENCH_DIR holds what the bench wrote: track_<experiment>.csv (t_s, truth_x_mm.., <method>_x_mm..),
speed.csv (speed_mm_s, method, mean_mm) and alpha.csv (label, alpha_min, alpha_max, mean_mm).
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
}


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
        pts = sorted((float(r['speed_mm_s']), float(r['mean_mm'])) for r in rows if r['method'] == m)
        ax.plot([p[0] / 10 for p in pts], [p[1] for p in pts], 'o-', label=m, **METHOD_STYLE.get(m, {}))
    ax.plot([0.5, 7], [3.8, 5.5], 'x:', color='tab:orange', alpha=0.6, label='thesis magnetic (ends)')
    ax.plot([0.5, 7], [1.2, 3.5], 'x:', color='tab:green', alpha=0.6, label='thesis MagnetOFuse (ends)')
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
    axes[0].semilogx([float(r['alpha_min']) for r in fixed], [float(r['mean_mm']) for r in fixed], 'o-')
    label_axes(axes[0], 'fixed alpha', 'mean error (mm)', 'Fixed alpha (cf. Fig 6.1)')
    axes[1].bar([r['label'] for r in dyn], [float(r['mean_mm']) for r in dyn])
    axes[1].set_ylabel('mean error (mm)')
    axes[1].set_title('Dynamic alpha ranges (cf. Fig 6.2-6.3)')
    axes[1].tick_params(axis='x', labelrotation=30, labelsize=8)
    save(fig, out, 'thesis_fig6_1_alpha.png')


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
    return 0


if __name__ == '__main__':
    sys.exit(main())
