#!/usr/bin/env python3
"""Refuses a vector directory whose files do not match manifest.json (truncated or edited files).

check_manifest.py DIR: prints the vector count on success; exits 1 naming the first bad file."""
import hashlib
import json
import sys
from pathlib import Path


def main() -> int:
    d = Path(sys.argv[1])
    m = json.loads((d / "manifest.json").read_text())
    for name, want in m["files"].items():
        p = d / name
        if not p.exists():
            print(f"check_manifest: {p} missing", file=sys.stderr)
            return 1
        got = hashlib.sha256(p.read_bytes()).hexdigest()
        if got != want:
            print(f"check_manifest: {p} does not match manifest.json (sha256 {got}, manifest {want})",
                  file=sys.stderr)
            return 1
    print(m["vectors"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
