#!/usr/bin/env python3
"""What render.verify "full" would cost "auto" on the error-budget catalogue
(tests/budget/*.json, at the default max_error): for each scene, one
`phongd compare` run times the planned frame (median of --repeat draws) and
the reference that verifying it needs, in the same command, and prints the
ratio. Verifying costs at least the reference on top of the frame (and a
frame more per escalation), so the ratio says what verifying by default
would multiply a frame's cost by.

    bench/verify_cost.py [--repeat N] [--markdown]
"""
import argparse
import glob
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--markdown", action="store_true")
    args = parser.parse_args()
    rows = []
    for path in sorted(glob.glob(os.path.join(ROOT, "tests/budget/*.json"))):
        run = subprocess.run([os.path.join(ROOT, "build/phongd"), "compare", path, "--repeat", str(args.repeat)],
                             capture_output=True, text=True, check=True)
        answer = json.loads(run.stdout)
        frame, reference = answer["time_ms"]["method"], answer["time_ms"]["reference"]
        rows.append((os.path.basename(path), frame, reference, answer["interior"]["max_error"] * 255,
                     answer["plan"].get("max_error", 0) * 255))
    ratios = [r[2] / r[1] for r in rows]
    if args.markdown:
        print("| scene | frame ms | reference ms | reference ÷ frame | measured interior max | max_error |")
        print("|---|---:|---:|---:|---:|---:|")
        for (name, frame, reference, measured, budget), ratio in zip(rows, ratios):
            print(f"| {name} | {frame:.2f} | {reference:.1f} | {ratio:.0f}× | {measured:.2f}/255 | {budget:.1f}/255 |")
        print(f"\nreference ÷ frame: smallest {min(ratios):.0f}×, median {statistics.median(ratios):.0f}×, "
              f"largest {max(ratios):.0f}×")
    else:
        for (name, frame, reference, measured, budget), ratio in zip(rows, ratios):
            print(name, frame, reference, ratio, measured, budget)
    return 0


if __name__ == "__main__":
    sys.exit(main())
