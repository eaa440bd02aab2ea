#!/usr/bin/python3
"""scripts/study_by_set.py against a stand-in wcefuse that logs its calls: every set is built (`--build-only`)
before its jobs run, one build at a time, at most two sets' jobs at once; a failing set does not stop the
others, is named, and no table is merged; a whole run ends with one merge over all its sets.
Usage: test_study_by_set.py OUT_DIR (run from the repository root)."""
import json
import pathlib
import subprocess
import sys

out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
log = out / "calls.jsonl"
fake = out / "wcefuse"
fake.write_text(f"""#!{sys.executable}
import json, sys, time
args = sys.argv[1:]
sets = args[args.index("--sets") + 1] if "--sets" in args else ""
kind = "build" if "--build-only" in args else ("merge" if "," in sets else "run")
t0 = time.monotonic()
time.sleep({{"build": 0.3, "run": 1.5, "merge": 0.0}}[kind])
with open({str(log)!r}, "a") as f:
    f.write(json.dumps({{"kind": kind, "sets": sets, "t0": t0, "t1": time.monotonic()}}) + "\\n")
sys.exit(1 if kind == "run" and sets == "bad" else 0)
""")
fake.chmod(0o755)
manifest = out / "m.toml"
manifest.write_text('[sweep]\nformats = ["chip", "a", "bad", "b"]\nscenarios = ["line_150mm"]\n')


def study(*extra):
    log.unlink(missing_ok=True)
    r = subprocess.run([sys.executable, "scripts/study_by_set.py", str(manifest), "-o", str(out / "o"), *extra],
                       env={"WCEFUSE": str(fake), "STUDY_POLL_S": "0.1", "PATH": "/usr/bin:/bin"}, capture_output=True, text=True)
    return r, [json.loads(line) for line in log.read_text().splitlines()]


def overlap(calls, t):
    return sum(1 for c in calls if c["t0"] <= t < c["t1"])


checks = {}
r, calls = study()
builds = [c for c in calls if c["kind"] == "build"]
runs = [c for c in calls if c["kind"] == "run"]
checks["failure named"] = r.returncode != 0 and "1 set(s) failed: bad" in r.stderr
checks["every set built once, then run"] = sorted(c["sets"] for c in builds) == ["a", "b", "bad", "chip"] and all(
    next(b for b in builds if b["sets"] == c["sets"])["t1"] <= c["t0"] for c in runs) and len(runs) == 4
checks["one build at a time"] = all(overlap(builds, b["t0"]) == 1 for b in builds)
checks["two sets at most"] = max(overlap(runs, c["t0"]) for c in runs) <= 2
checks["builds overlap jobs"] = any(overlap(runs, b["t0"]) > 0 for b in builds)
checks["no table after a failure"] = not any(c["kind"] == "merge" for c in calls)
r, calls = study("--sets", "chip,a,b")
checks["whole run merges its sets"] = r.returncode == 0 and calls[-1] == {**calls[-1], "kind": "merge", "sets": "chip,a,b"}
failed = [k for k, ok in checks.items() if not ok]
if failed:
    print(r.stdout, r.stderr, *calls, sep="\n")
    sys.exit(f"test_study_by_set: failed: {', '.join(failed)}")
print("test_study_by_set: ok")
