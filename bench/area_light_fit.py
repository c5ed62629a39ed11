#!/usr/bin/env python3
"""Fits the area-light term of plan/ErrorModel.cpp on the sweep of
build/bench/phongd_area_light_sweep (JSON lines: per object and sample count,
the sizes describeAreaLight gives and the measured interior max error).

The term is, per object and area light of M points,

    min(whole, c_d · diffuse · h · a^p_d / M^q + c_s · specular · k · g · a^p_s / M^q
               + c_h · specular · k · j / √M)

with a = 2·atan(spread / 2) the light's angular size at the object, g its
lobe_change (the most the smooth highlight can change across the light), k
its highlight_peak (the largest share of its height the highlight can reach
on the object: below 1 on a flat face or a cylinder that can't mirror the
light toward the eye), h
its diffuse_change (the same for the diffuse integrand) and j its
horizon_step (the highlight's step where the light can cross a point's
horizon, whose error falls as 1/√M at the slowest); none is fitted:
describeAreaLight derives them.

What is fitted is the points' own error: each frame against the same frame
drawn with the densest pattern the shaders hold (the sweep's "sampling"),
not against the reference, whose difference also holds Phong's own error at
level 128 (about 0.3/255 on a curved surface) and so hides the small
sampling errors of many points, the ones a tight budget is planned on. The
densest pattern errs too, by about (M/M_dense)^q of the frame's, so each
difference is divided by 1 − (M/M_dense)^q. The samples exponent q is the
median slope of log(error) against log(M) over the cases, each against
itself; the angle exponents come from a least-squares fit of
log(error · M^q) (diffuse-only cases for the diffuse part, then what it
leaves of the shiny cases without a step for the specular part; what both
leave of the cases with a step for the horizon part); each constant is then the
largest measured ÷ modelled ratio of its cases, times a margin of 1.25, so
that the term bounds every case of the sweep. Differences under 0.02/255
(float rounding) are left out.

It then checks the promise on the sweep itself: each object's whole
prediction (its own terms, Phong at level 128, plus the light's) against its
error measured against the reference.

    build/bench/phongd_area_light_sweep --scenes 1500 --seed 300000 > sweep.jsonl
    bench/area_light_fit.py sweep.jsonl [--check CD PD QD CS PS QS]   # --check: those constants against it
"""
import argparse
import json
import math

MARGIN = 1.25
FLOOR = 0.02 / 255.0


def angle(row):
    return 2.0 * math.atan(row["spread"] / 2.0)


def least_squares(rows, ys):
    """Solves the normal equations of rows · c ≈ ys (a handful of unknowns)."""
    n = len(rows[0])
    m = [[sum(r[i] * r[j] for r in rows) for j in range(n)] + [sum(r[i] * y for r, y in zip(rows, ys))] for i in range(n)]
    for i in range(n):
        p = max(range(i, n), key=lambda k: abs(m[k][i]))
        m[i], m[p] = m[p], m[i]
        for k in range(n):
            if k != i:
                f = m[k][i] / m[i][i]
                m[k] = [x - f * y for x, y in zip(m[k], m[i])]
    return [m[i][n] / m[i][i] for i in range(n)]


def part(size, row, p, q):
    return size * angle(row) ** p / row["samples"] ** q


def specular(row):
    return row["specular"] * row.get("highlight_peak", 1.0) * row.get("lobe_change", 1.0)


def horizon(row):
    return row["specular"] * row.get("highlight_peak", 1.0) * row.get("horizon_step", 0.0)


def horizon_part(row):
    return horizon(row) / math.sqrt(row["samples"])


STEP_FREE = 1e-3  # a horizon step under this share of the highlight counts as none


def diffuse(row):
    return row["diffuse"] * row.get("diffuse_change", 1.0)


def samples_exponent(rows):
    """The median over (scene, object) of the slope of log(sampling) against
    log(M): each case against itself, so that the floor, which keeps more of
    the large errors at large M, does not flatten the slope."""
    by_case = {}
    for r in rows:
        if r["sampling"] > FLOOR:
            by_case.setdefault((r["seed"], r["object"]), []).append((math.log(r["samples"]), math.log(r["sampling"])))
    slopes = []
    for points in by_case.values():
        if len(points) < 4:
            continue
        mx = sum(x for x, _ in points) / len(points)
        my = sum(y for _, y in points) / len(points)
        slopes.append(sum((x - mx) * (y - my) for x, y in points) / sum((x - mx) ** 2 for x, _ in points))
    slopes.sort()
    return round(-slopes[len(slopes) // 2], 2)


def with_targets(rows, q):
    """Each row's points' error: its difference from the densest pattern,
    less what that pattern errs by at the same law."""
    for r in rows:
        r["measured_sampling"] = r["sampling"] / (1.0 - (r["samples"] / r["densest_samples"]) ** q)
    return [r for r in rows if r["sampling"] > FLOOR]


def fit(all_rows):
    q = samples_exponent(all_rows)
    rows = with_targets(all_rows, q)
    diffuse_only = [r for r in rows if r["specular"] <= 0.0]
    c = least_squares([[1.0, math.log(angle(r))] for r in diffuse_only],
                      [math.log(r["measured_sampling"] * r["samples"] ** q / diffuse(r)) for r in diffuse_only])
    p_d = round(c[1], 2)
    c_d = MARGIN * max(r["measured_sampling"] / part(diffuse(r), r, p_d, q) for r in diffuse_only)
    shiny = [r for r in rows if r["specular"] > 0.0 and r.get("horizon_step", 0.0) <= STEP_FREE]
    left = [(r, r["measured_sampling"] - part(diffuse(r), r, p_d, q) * c_d / MARGIN) for r in shiny]
    central = [(r, x) for r, x in left if x > FLOOR]
    c = least_squares([[1.0, math.log(angle(r))] for r, _ in central],
                      [math.log(x * r["samples"] ** q / specular(r)) for r, x in central])
    p_s = round(c[1], 2)
    c_s = MARGIN * max(max(x, 0.0) / part(specular(r), r, p_s, q) for r, x in left)
    stepped = [r for r in rows if r["specular"] > 0.0 and r.get("horizon_step", 0.0) > STEP_FREE]
    smooth = {"diffuse": (c_d / MARGIN, p_d, q), "specular": (c_s / MARGIN, p_s, q), "horizon": 0.0}
    c_h = MARGIN * max(max(r["measured_sampling"] - predict(smooth, r), 0.0) / horizon_part(r) for r in stepped)
    return {"diffuse": (c_d, p_d, q), "specular": (c_s, p_s, q), "horizon": c_h}


def predict(model, row):
    c_d, p_d, q_d = model["diffuse"]
    c_s, p_s, q_s = model["specular"]
    return min(row["whole"], c_d * part(diffuse(row), row, p_d, q_d) + c_s * part(specular(row), row, p_s, q_s) +
               model["horizon"] * horizon_part(row))


def quantile(values, q):
    values = sorted(values)
    return values[int(q * (len(values) - 1))]


def report(model, all_rows):
    rows = with_targets(all_rows, model["diffuse"][2])
    ratios = [r["measured_sampling"] / predict(model, r) for r in rows]
    over = [predict(model, r) / r["measured_sampling"] for r in rows]
    print("sampling: %d cases, worst measured ÷ predicted %.2f, under-predicted %d, over-prediction median %.2f× p90 %.2f×"
          % (len(rows), max(ratios), sum(x > 1.0 for x in ratios), quantile(over, 0.5), quantile(over, 0.9)))
    # The promise on the sweep: the object's whole prediction against the reference.
    whole = [(r, r["method_error"] + predict(model, r)) for r in all_rows]
    broken = [(r, p) for r, p in whole if r["measured"] > p]
    print("against the reference: %d cases, worst measured ÷ predicted %.2f, under-predicted %d"
          % (len(whole), max(r["measured"] / p for r, p in whole), len(broken)))
    for r, p in broken[:10]:
        print("  seed %d /objects/%d %s M=%d: predicted %.3g/255, measured %.3g/255"
              % (r["seed"], r["object"], r["kind"], r["samples"], p * 255.0, r["measured"] * 255.0))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep")
    parser.add_argument("--check", nargs=7, type=float, metavar=("CD", "PD", "QD", "CS", "PS", "QS", "CH"),
                        help="report these constants against the sweep instead of fitting")
    args = parser.parse_args()
    all_rows = [json.loads(line) for line in open(args.sweep) if line.startswith("{")]
    if args.check:
        cd, pd, qd, cs, ps, qs, ch = args.check
        model = {"diffuse": (cd, pd, qd), "specular": (cs, ps, qs), "horizon": ch}
    else:
        model = fit(all_rows)
        for name in ("diffuse", "specular"):
            c, p, q = model[name]
            print("%s: constant %.4g, angle^%.2f, M^-%.2f" % (name, c, p, q))
        print("horizon: constant %.4g, M^-0.5" % model["horizon"])
    report(model, all_rows)


if __name__ == "__main__":
    main()
