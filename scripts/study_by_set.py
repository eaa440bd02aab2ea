#!/usr/bin/env python3
"""Runs a sweep manifest one formats set at a time, so that whatever stops it leaves whole sets done.

`wcefuse sweep` builds every set's program first, then runs the jobs; a session that ends half-way
leaves built programs (which do not outlive the machine) and few finished sets. This script runs the sets
in turn, each as `wcefuse sweep MANIFEST --sets SET` into the same OUT: first `--build-only` (the set's
program), then its points and its sign-off. The next set's build overlaps the running set's jobs: two sets
at most at once, and one build at a time (the builds share one tree, OUT/builds/tree). A point's id and a
sign-off's id do not depend on the other sets of a manifest (docs/sweep.md, "Points"), so what a set leaves
counts for the whole manifest. Once every set is done, one last `wcefuse sweep MANIFEST --sets ALL` (nothing
left to run) writes the table of all of them into OUT/sweep.csv and OUT/sweep.json.

  /usr/bin/python3 scripts/study_by_set.py study/precision.toml -o OUT [--jobs 2] [--sets a,b,...]

Run from the repository root (scenario names resolve under golden/scenarios of the working directory);
WCEFUSE names the program (default build/bin/wcefuse); STUDY_POLL_S the seconds between looks at the
running sets (default 5). docs/sweep.md, "Running it across sessions".
"""
import argparse
import os
import pathlib
import subprocess
import sys
import time
import tomllib

POLL_S = float(os.environ.get("STUDY_POLL_S", "5"))  # seconds between looks at the running sweeps
MAX_RUNNING = 2  # sets whose jobs run at once: a set's sign-off holds one core for most of its run


def manifest_sets(path):
    """The manifest's formats axis, in its order (the sets' meaning is wcefuse's to read, not this script's)."""
    try:
        sweep = tomllib.loads(path.read_text()).get("sweep", {})
    except (OSError, tomllib.TOMLDecodeError) as e:
        raise SystemExit(f"study_by_set: {path}: {e}")
    return list(sweep.get("formats", ["chip"]))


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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("manifest")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--jobs", type=int, default=2, help="point jobs at once within one set (wcefuse sweep --jobs)")
    ap.add_argument("--sets", help="comma-separated formats sets, in this order (default: the manifest's)")
    a = ap.parse_args()
    order = a.sets.split(",") if a.sets else manifest_sets(pathlib.Path(a.manifest))
    wcefuse = os.environ.get("WCEFUSE", "build/bin/wcefuse")
    sweep = [wcefuse, "sweep", a.manifest, "-o", a.output]
    failed = []
    running = []  # (set name, process)
    for k, name in enumerate(order, 1):
        while len(running) >= MAX_RUNNING:
            reap(running, failed)
            time.sleep(POLL_S)
        print(f"study_by_set: set {k}/{len(order)} '{name}'", flush=True)
        if subprocess.run(sweep + ["--sets", name, "--build-only"]).returncode != 0:
            print(f"study_by_set: formats set '{name}' failed to build; its log is above", flush=True)
            failed.append(name)
            continue
        running.append((name, subprocess.Popen(sweep + ["--sets", name, "--jobs", str(a.jobs)])))
    while running:
        reap(running, failed)
        time.sleep(POLL_S)
    if failed:
        sys.exit(f"study_by_set: {len(failed)} set(s) failed: {', '.join(failed)}")
    sys.exit(subprocess.run(sweep + ["--sets", ",".join(order)]).returncode)


if __name__ == "__main__":
    main()
