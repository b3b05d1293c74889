#!/usr/bin/python3
"""Compare two golden trees (scripts/golden.sh): every CSV, JSON, TOML, gnuplot script and
text file must be byte-identical, except the JSON keys that record wall-clock time or the
build's revision, and the trees' own paths. Prints each difference; exits 1 if there is any."""
import json, pathlib, re, sys

VOLATILE = re.compile(r"wall|elapsed|timings|revision|version|git")

def scrub(v):
    if isinstance(v, dict):
        return {k: scrub(x) for k, x in v.items() if not VOLATILE.search(k)}
    if isinstance(v, list):
        return [scrub(x) for x in v]
    return v

def main(a, b):
    a, b = pathlib.Path(a), pathlib.Path(b)
    kinds = {".csv", ".json", ".toml", ".gp", ".txt", ".dat"}
    fa = {p.relative_to(a) for p in a.rglob("*") if p.suffix in kinds}
    fb = {p.relative_to(b) for p in b.rglob("*") if p.suffix in kinds}
    bad = 0
    for p in sorted(fa - fb):
        print(f"only in {a}: {p}"); bad += 1
    for p in sorted(fb - fa):
        print(f"only in {b}: {p}"); bad += 1
    same = 0
    for p in sorted(fa & fb):
        # the trees' own paths appear in provenance fields; they are not results
        x = (a / p).read_bytes().replace(bytes(a.resolve()), b"ROOT")
        y = (b / p).read_bytes().replace(bytes(b.resolve()), b"ROOT")
        if p.suffix == ".json":
            try:
                x, y = scrub(json.loads(x)), scrub(json.loads(y))
            except ValueError:
                pass
        if x != y:
            print(f"differs: {p}"); bad += 1
        else:
            same += 1
    print(f"{same} identical, {bad} different or missing")
    return 1 if bad else 0

if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
