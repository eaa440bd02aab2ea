#!/usr/bin/env python3
"""Runs a sweep manifest one formats set at a time, so that whatever stops it leaves whole sets done.

`wcefuse sweep` builds every set's program first, then runs the jobs; a session that ends half-way
leaves built programs (which do not outlive the machine) and few finished sets. This script gives each
set in turn its own manifest (OUT/manifests/SET.toml: the manifest's [sweep] table with `formats` = that
set, and only that set's [formats.SET] table) and runs `wcefuse sweep` on it into the same OUT: build the
set, run its points and its sign-off, next set (the next set's build overlaps this set's jobs: two sets at
most at once, one build at a time, since they share one build tree). A point's id and a sign-off's id do not depend on the other
sets of a manifest (docs/sweep.md, "Points"), so the finished files are the whole manifest's: a later
`wcefuse sweep MANIFEST -o OUT` runs only what is missing and merges the whole table.

  /usr/bin/python3 scripts/study_by_set.py study/precision.toml -o OUT [--jobs 2] [--sets a,b,...]

Run from the repository root (scenario names resolve under golden/scenarios of the working directory);
WCEFUSE names the program (default build/bin/wcefuse). `--sets a,b --write-manifest FILE` writes the
manifest of those sets only, for `wcefuse sweep FILE -o OUT` to merge the sets finished so far.
docs/sweep.md, "The study".
"""
import argparse
import os
import pathlib
import subprocess
import sys
import time
import tomllib


def toml_value(v):
    """One TOML value of the manifest's kinds: string, integer, boolean, array of those."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise SystemExit(f"study_by_set: cannot write a {type(v).__name__} value back to TOML")


def sets_manifest(sweep, names, tables):
    """The manifest text of some formats sets: the [sweep] table narrowed to them, and their own tables."""
    lines = ["# Written by scripts/study_by_set.py: formats sets of a study's manifest.", "[sweep]"]
    for key, value in sweep.items():
        lines.append(f"{key} = {toml_value(list(names) if key == 'formats' else value)}")
    for name in names:
        table = tables.get(name) or {}
        if isinstance(table, str):
            raise SystemExit(f"study_by_set: formats set '{name}' names a file; give it as inline tables")
        knobs = {k: v for k, v in table.items() if not isinstance(v, dict)}
        formats = {k: v for k, v in table.items() if isinstance(v, dict)}
        if knobs:
            lines.append(f"[formats.{name}]")
            lines += [f"{k} = {toml_value(v)}" for k, v in knobs.items()]
        for fmt_name, fields in formats.items():
            lines.append(f"[formats.{name}.{fmt_name}]")
            lines += [f"{k} = {toml_value(v)}" for k, v in fields.items()]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("manifest")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--sets", help="comma-separated formats sets, in this order (default: the manifest's)")
    ap.add_argument("--write-manifest", metavar="FILE",
                    help="only write the manifest of --sets to FILE (to merge the sets finished so far) and stop")
    a = ap.parse_args()
    path = pathlib.Path(a.manifest)
    try:
        manifest = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise SystemExit(f"{path}: {e}")
    sweep = manifest.get("sweep")
    if sweep is None or "formats" not in sweep:
        raise SystemExit(f"{path}: no [sweep] formats axis")
    tables = manifest.get("formats", {})
    order = a.sets.split(",") if a.sets else list(sweep["formats"])
    unknown = [s for s in order if s not in sweep["formats"]]
    if unknown:
        raise SystemExit(f"{path}: formats set(s) {', '.join(unknown)} not on the manifest's formats axis")
    if a.write_manifest:
        pathlib.Path(a.write_manifest).write_text(sets_manifest(sweep, order, tables))
        return
    out = pathlib.Path(a.output)
    (out / "manifests").mkdir(parents=True, exist_ok=True)
    wcefuse = os.environ.get("WCEFUSE", "build/bin/wcefuse")
    failed = []
    running = []  # (set name, process): at most two, and at most one of them still building
    for k, name in enumerate(order, 1):
        # The sweep builds a set in one shared tree (OUT/builds/tree), so the next set starts only once the
        # running ones are past their build; its build then overlaps their jobs.
        while len(running) >= 2 or any(building(p) for _, p in running):
            reap(running, failed)
            time.sleep(POLL_S)
        one = out / "manifests" / f"{name}.toml"
        one.write_text(sets_manifest(sweep, [name], tables))
        print(f"study_by_set: set {k}/{len(order)} '{name}'", flush=True)
        running.append((name, subprocess.Popen([wcefuse, "sweep", str(one), "-o", str(out), "--jobs", str(a.jobs)])))
        time.sleep(POLL_S)
    while running:
        reap(running, failed)
        time.sleep(POLL_S)
    if failed:
        sys.exit(f"study_by_set: {len(failed)} set(s) failed: {', '.join(failed)}")


POLL_S = 5  # seconds between looks at the running sweeps


def building(proc):
    """Whether a running sweep is still before its jobs: it has not started GNU parallel yet."""
    if proc.poll() is not None:
        return False
    for stat in pathlib.Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            if int(fields[1]) == proc.pid and b"parallel" in (stat.parent / "cmdline").read_bytes():
                return False
        except (OSError, IndexError, ValueError):
            continue  # a process that ended while it was read
    return True


def reap(running, failed):
    """Removes the finished sweeps from running, noting the failed ones (the next sets still run)."""
    for entry in list(running):
        name, proc = entry
        if proc.poll() is None:
            continue
        running.remove(entry)
        if proc.returncode != 0:
            print(f"study_by_set: formats set '{name}' failed (rc {proc.returncode}); its log is above", flush=True)
            failed.append(name)
        else:
            print(f"study_by_set: formats set '{name}' done", flush=True)

if __name__ == "__main__":
    main()
