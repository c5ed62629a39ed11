#!/usr/bin/env python3
"""Fits the area-light term of plan/ErrorModel.cpp on the sweep of
build/bench/phongd_area_light_sweep (JSON lines: per object and sample count,
the sizes describeAreaLight gives and the measured interior max error).

The term is, per object and area light of M points,

    min(whole, c_d · diffuse · h · a^p_d / M^q_d + c_s · specular · g · a^p_s / M^q_s)

with a = 2·atan(spread / 2) the light's angular size at the object, g
its lobe_change (the most the highlight can change across the light, 1 where
the horizon may cross it) and h its diffuse_change (the same for the diffuse
integrand); neither is fitted: describeAreaLight derives them. The
samples exponent is the median slope of log(error) against log(M) over the
cases, each against itself; the angle exponents come from a least-squares
fit of log(error · M^q) (diffuse-only cases for the diffuse part, then what
it leaves of the shiny cases for the specular part); each constant is then the largest measured ÷ modelled ratio
of its cases, times a margin of 1.25, so that the term bounds every case of
the sweep. Cases under 0.3/255 (0.05/255 for the slopes) are left out: Phong shading's own error at
level 128 is of that size.

    build/bench/phongd_area_light_sweep --scenes 300 --seed 200000 > sweep.jsonl
    bench/area_light_fit.py sweep.jsonl [--check]   # --check: the constants in ErrorModel.cpp against it
"""
import argparse
import json
import math

MARGIN = 1.25
FLOOR = 0.3 / 255.0
SLOPE_FLOOR = 0.05 / 255.0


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
    return row["specular"] * row.get("lobe_change", 1.0)


def diffuse(row):
    return row["diffuse"] * row.get("diffuse_change", 1.0)


def samples_exponent(rows):
    """The median over (scene, object) of the slope of log(error) against
    log(M): each case against itself, so that the floor, which keeps more of
    the large errors at large M, does not flatten the slope."""
    by_case = {}
    for r in rows:
        if r["measured"] > SLOPE_FLOOR:
            by_case.setdefault((r["seed"], r["object"]), []).append((math.log(r["samples"]), math.log(r["measured"])))
    slopes = []
    for points in by_case.values():
        if len(points) < 4:
            continue
        mx = sum(x for x, _ in points) / len(points)
        my = sum(y for _, y in points) / len(points)
        slopes.append(sum((x - mx) * (y - my) for x, y in points) / sum((x - mx) ** 2 for x, _ in points))
    slopes.sort()
    return round(-slopes[len(slopes) // 2], 2)


def fit(rows, all_rows):
    q = samples_exponent(all_rows)
    diffuse_only = [r for r in rows if r["specular"] <= 0.0]
    c = least_squares([[1.0, math.log(angle(r))] for r in diffuse_only],
                      [math.log(r["measured"] * r["samples"] ** q / diffuse(r)) for r in diffuse_only])
    p_d = round(c[1], 2)
    c_d = MARGIN * max(r["measured"] / part(diffuse(r), r, p_d, q) for r in diffuse_only)
    shiny = [r for r in rows if r["specular"] > 0.0]
    left = [(r, r["measured"] - part(diffuse(r), r, p_d, q) * c_d / MARGIN) for r in shiny]
    central = [(r, x) for r, x in left if x > FLOOR]
    c = least_squares([[1.0, math.log(angle(r))] for r, _ in central],
                      [math.log(x * r["samples"] ** q / specular(r)) for r, x in central])
    p_s = round(c[1], 2)
    c_s = MARGIN * max(max(x, 0.0) / part(specular(r), r, p_s, q) for r, x in left)
    return {"diffuse": (c_d, p_d, q), "specular": (c_s, p_s, q)}


def predict(model, row):
    c_d, p_d, q_d = model["diffuse"]
    c_s, p_s, q_s = model["specular"]
    return min(row["whole"], c_d * part(diffuse(row), row, p_d, q_d) + c_s * part(specular(row), row, p_s, q_s))


def report(model, rows, label):
    ratios = sorted(r["measured"] / predict(model, r) for r in rows)
    over = sorted(predict(model, r) / r["measured"] for r in rows)
    print("%s: %d cases, worst measured ÷ predicted %.2f, under-predicted %d, over-prediction median %.2f× p90 %.2f×"
          % (label, len(rows), ratios[-1], sum(x > 1.0 for x in ratios), over[len(over) // 2], over[int(0.9 * (len(over) - 1))]))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep")
    parser.add_argument("--check", nargs=6, type=float, metavar=("CD", "PD", "QD", "CS", "PS", "QS"),
                        help="report these constants against the sweep instead of fitting")
    args = parser.parse_args()
    all_rows = [json.loads(line) for line in open(args.sweep) if line.startswith("{")]
    rows = [r for r in all_rows if r["measured"] > FLOOR]
    if args.check:
        cd, pd, qd, cs, ps, qs = args.check
        model = {"diffuse": (cd, pd, qd), "specular": (cs, ps, qs)}
    else:
        model = fit(rows, all_rows)
        for name, (c, p, q) in model.items():
            print("%s: constant %.4g, angle^%.2f, M^-%.2f" % (name, c, p, q))
    report(model, rows, "sweep")
    old = sorted(r["measured"] / r["predicted"] for r in rows)
    print("the sweep's own predictions (the model it ran with): worst measured ÷ predicted %.2f, under-predicted %d"
          % (old[-1], sum(x > 1.0 for x in old)))


if __name__ == "__main__":
    main()
