#!/usr/bin/env python3
"""Fits the GL cost model's constants (plan/GlCostConstants.h) on the frames
build/bench/phongd_cost_fit_bench measures: measured ≈ Σ constant × counted
work, each constant ≥ 0, least squares on log(estimate / measured), so that a
0.1 ms frame weighs as much as a 100 ms one and the estimate errs as often low
as high (a fit on the relative error settles low). Prints the constants, how far the estimate is
from each measured frame (before the fit: the constants in the header; after:
the fitted ones), and how often, of two frames of one scene whose times differ
by 1.5× or more, the estimate puts the dearer one first.

    bench/cost_fit.py frames.jsonl [--check more.jsonl] [--write]

--check evaluates the fitted constants on other frames (other seeds) as well;
--write rewrites the constants between the header's markers.
"""
import argparse
import json
import math
import os
import re
import statistics

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEADER = os.path.join(ROOT, "plan", "GlCostConstants.h")
# The header's constant for each counted work of GlWork (CostEstimate.h), in its order.
TERMS = [("frames", "kFrameNs"), ("pixels", "kPixelNs"), ("draws", "kDrawNs"), ("fragments", "kFragmentNs"),
         ("fragment_light_evaluations", "kFragmentLightNs"), ("triangle_light_evaluations", "kTriangleLightNs"),
         ("triangles", "kTriangleNs"),
         ("vertices", "kVertexNs"), ("vertex_light_evaluations", "kVertexLightNs")]


def read_frames(paths):
    frames = []
    for path in paths:
        with open(path) as f:
            frames += [json.loads(line) for line in f if line.strip()]
    return frames


def header_constants():
    text = open(HEADER).read()
    return [float(re.search(r"constexpr double %s = ([0-9.e+-]+);" % name, text).group(1)) for _, name in TERMS]


def predicted_ms(frame, constants):
    return frame["parts_ms"] + sum(c * frame["work"][term] for c, (term, _) in zip(constants, TERMS)) * 1e-6


def nnls(rows, targets, sweeps=20000):
    """min Σ (row·x − target)² over x ≥ 0, by coordinate descent on the normal
    equations, the columns scaled to unit norm first."""
    n = len(rows[0])
    scale = [max(sum(r[j] ** 2 for r in rows) ** 0.5, 1e-30) for j in range(n)]
    a = [[r[j] / scale[j] for j in range(n)] for r in rows]
    gram = [[sum(r[i] * r[j] for r in a) for j in range(n)] for i in range(n)]
    rhs = [sum(r[i] * t for r, t in zip(a, targets)) for i in range(n)]
    x = [0.0] * n
    for _ in range(sweeps):
        for j in range(n):
            if gram[j][j] <= 0.0:
                continue
            step = (sum(gram[j][k] * x[k] for k in range(n)) - rhs[j]) / gram[j][j]
            x[j] = max(0.0, x[j] - step)
    return [x[j] / scale[j] for j in range(n)]


def fit(frames, iterations=8):
    # First on the relative error (each row and its target divided by the
    # measured time), then Gauss-Newton steps on r = log(p / m): with rows
    # divided by the current estimate p, J·c = 1, so the step's target is 1 − r.
    rows, targets = [], []
    for f in frames:
        m = f["measured_ms"] * 1e6  # ns
        rows.append([f["work"][term] / m for term, _ in TERMS])
        targets.append((m - f["parts_ms"] * 1e6) / m)
    constants = nnls(rows, targets)
    for _ in range(iterations):
        rows, targets = [], []
        for f in frames:
            p, m = predicted_ms(f, constants) * 1e6, f["measured_ms"] * 1e6
            rows.append([f["work"][term] / p for term, _ in TERMS])
            targets.append(1.0 - math.log(p / m) - f["parts_ms"] * 1e6 / p)
        constants = nnls(rows, targets, sweeps=5000)
    return constants


def quantile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(q * (len(values) - 1) + 0.5))]


def report(label, frames, constants):
    ratios = [f["measured_ms"] / predicted_ms(f, constants) for f in frames]
    spread = [max(r, 1.0 / r) for r in ratios]
    # Pairs of frames of one scene (seed and size) whose times differ by 1.5× or more.
    by_scene = {}
    for f in frames:
        by_scene.setdefault((f["seed"], f["size"]), []).append(f)
    pairs = ranked = 0
    for group in by_scene.values():
        for i, a in enumerate(group):
            for b in group[i + 1:]:
                if max(a["measured_ms"], b["measured_ms"]) < 1.5 * min(a["measured_ms"], b["measured_ms"]):
                    continue
                pairs += 1
                ranked += (a["measured_ms"] > b["measured_ms"]) == (predicted_ms(a, constants) > predicted_ms(b, constants))
    print("%-34s frames %4d  measured/estimate median %.2f, p10 %.2f, p90 %.2f; off by 2x or more %4.1f %%; "
          "pairs apart by 1.5x ranked right %d of %d (%.1f %%)" % (
              label, len(frames), statistics.median(ratios), quantile(ratios, 0.1), quantile(ratios, 0.9),
              100.0 * sum(s >= 2.0 for s in spread) / len(spread), ranked, pairs, 100.0 * ranked / max(pairs, 1)))


def write_header(constants):
    text = open(HEADER).read()
    for c, (_, name) in zip(constants, TERMS):
        # Three significant digits, no exponent, the comment kept in its column.
        value = "constexpr double %s = %.10g;" % (name, float("%.3g" % c))
        text = re.sub(r"constexpr double %s = [0-9.e+-]+;\s*(//.*)" % name,
                      lambda m: value.ljust(43) + m.group(1), text)
    open(HEADER, "w").write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("frames", nargs="+")
    parser.add_argument("--check", nargs="*", default=[])
    parser.add_argument("--write", action="store_true")
    args = parser.parse_args()
    frames = read_frames(args.frames)
    before = header_constants()
    after = fit(frames)
    print("| work | ns, in the header | ns, fitted |\n|---|---|---|")
    for (term, name), b, a in zip(TERMS, before, after):
        print("| %s (`%s`) | %.3g | %.3g |" % (term.replace("_", " "), name, b, a))
    report("fitted frames, header constants", frames, before)
    report("fitted frames, fitted constants", frames, after)
    if args.check:
        check = read_frames(args.check)
        report("check frames, header constants", check, before)
        report("check frames, fitted constants", check, after)
    if args.write:
        write_header(after)
        print("wrote", os.path.relpath(HEADER, ROOT))


if __name__ == "__main__":
    main()
