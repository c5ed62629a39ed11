#!/usr/bin/env python3
"""Measures the error model of the planner against the reference.

For every scene of tests/budget/ it forces each method at a ladder of levels
(and each area light at a ladder of samples), runs `phongd compare`, and sets
each object's measured interior max error against the model's prediction.
It prints, per term of the model (form × method, and area lights), how many
cases were measured, the largest measured/predicted ratio and how many cases
the model under-predicted. The model is conservative where every ratio is
at most 1; docs/error-budget.md gives the table this script printed.

    bench/budget_calibration.py [--phongd build/phongd] [--markdown] [--jobs 2]
    bench/budget_calibration.py --fit   # the constants of plan/ErrorModel.cpp

--fit fits each constant of the model to the sweep: the largest ratio of
what is left of the measured error, after the terms fitted before it, to the
term's size with a unit constant, over the cases the term explains; times
the margin of 1.25. The chord is derived from the geometry, not fitted
(plan/ChordError.cpp); Gouraud's and flat shading's constants are fitted to
what the chord leaves. The planar cells' constants (gouraudPlanar,
flatPlanar) are derived from a cell's geometry, not fitted: --fit prints
them as they are, and says so.
"""
import argparse
import concurrent.futures
import copy
import glob
import json
import os
import re
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FORMS = {"sphere": "curved", "cylinder": "curved", "torus": "curved", "plane": "planar", "box": "planar", "mesh": "mesh"}
LEVELS = [8, 16, 32, 64, 128, 256]
SAMPLES = [4, 16, 64, 256]


def compare(phongd, scene):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(scene, f)
        path = f.name
    try:
        out = subprocess.run([phongd, "compare", path], capture_output=True, text=True, check=True).stdout
    finally:
        os.unlink(path)
    return json.loads(out)


def cases():
    for path in sorted(glob.glob(os.path.join(ROOT, "tests", "budget", "*.json"))):
        base = json.load(open(path))
        name = os.path.splitext(os.path.basename(path))[0]
        has_area = any(l.get("type") == "area" for l in base.get("lights", []))
        for method in ["flat", "gouraud", "phong"]:
            for level in LEVELS:
                scene = copy.deepcopy(base)
                scene.setdefault("render", {}).update({"shading": method, "tessellation": level})
                for light in scene.get("lights", []):
                    if light.get("type") == "area":
                        light["samples"] = 256
                yield name, base, scene, method, str(level)
        if has_area:
            for samples in SAMPLES:
                scene = copy.deepcopy(base)
                scene.setdefault("render", {}).update({"shading": "phong", "tessellation": 128})
                for light in scene["lights"]:
                    if light.get("type") == "area":
                        light["samples"] = samples
                yield name, base, scene, "area", "M=%d" % samples


MARGIN = 1.25
NOISE = 0.05 / 255  # float rounding: errors below it explain nothing


def fit(todo, results):
    cases = []
    for (name, base, scene, method, setting), result in zip(todo, results):
        for entry in result["plan"]["objects"]:
            if not entry["visible"] or entry.get("measured_error") is None or method == "area":
                continue
            form = FORMS[base["objects"][entry["object"]]["type"]]
            s = entry["model_sizes"]
            left = entry["measured_error"] - s["fixed"] - entry["predicted_area_light_error"]
            cases.append(dict(form=form, shape=base["objects"][entry["object"]]["type"], method=method, left=left, **s))

    def worst(selected, numerator, size):
        ratios = [numerator(c) / c[size] for c in selected if c[size] > 0 and numerator(c) > NOISE]
        return max(ratios, default=0.0) * MARGIN

    constants = {}
    def pair(name, selected, prefix, before):
        matte = [c for c in selected if c[prefix + "_specular"] == 0]
        d = worst(matte, lambda c: c["left"] - before(c), prefix + "_diffuse")
        s = worst([c for c in selected if c[prefix + "_specular"] > 0],
                  lambda c: c["left"] - before(c) - d * c[prefix + "_diffuse"], prefix + "_specular")
        constants[name] = (d, s)
        return d, s

    # The chord is derived, not fitted (plan/ChordError.cpp): its sizes are
    # the bound itself, calibrated or not.
    cd, cs = 1.0, 1.0
    print("chord: derived from the geometry (plan/ChordError.cpp), not fitted")
    chord = lambda c: c["chord_diffuse"] + c["chord_specular"]
    pair("gouraud", [c for c in cases if c["form"] == "curved" and c["method"] == "gouraud"], "method", chord)
    pair("flatSlope", [c for c in cases if c["form"] == "curved" and c["method"] == "flat"], "method", chord)
    for name, (d, s) in constants.items():
        print("TermConstants %s{%.4g, %.4g};" % (name, d, s))
    # A planar cell's bounds follow from its shape (plan/ErrorModel.cpp says
    # how): h²/4 per vertex, √5/3 of h flat. A fit would give the sweep's
    # envelope, which random floors break; they are printed as the model has them.
    source = open(os.path.join(ROOT, "plan", "ErrorModel.cpp")).read()
    for name in ("gouraudPlanar", "flatPlanar"):
        found = re.search(r"TermConstants %s\{[^}]*\};" % name, source)
        print("%s  // derived from a cell's geometry, not fitted" % (found.group(0) if found else name + ": not found"))

    # The area lights' constant, as a factor on the one the sweep ran with:
    # what the object's fitted terms leave of the measured error, over the
    # area light's predicted part (Phong shading at level 128, so it dominates).
    gd, gs = constants["gouraud"]
    ratios = []
    for (name, base, scene, method, setting), result in zip(todo, results):
        if method != "area":
            continue
        for entry in result["plan"]["objects"]:
            if not entry["visible"] or entry.get("measured_error") is None or entry["predicted_area_light_error"] <= 0:
                continue
            s = entry["model_sizes"]
            objectPart = cd * s["chord_diffuse"] + cs * s["chord_specular"] + s["fixed"]
            ratios.append((entry["measured_error"] - objectPart) / entry["predicted_area_light_error"])
    print("areaLight: multiply the sweep's constant by %.3g" % (max(ratios, default=0.0) * MARGIN))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--phongd", default=os.path.join(ROOT, "build", "phongd"))
    parser.add_argument("--markdown", action="store_true")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--verbose", action="store_true")
    parser.add_argument("--fit", action="store_true")
    parser.add_argument("--cache", help="keep the measurements in this JSON file, and reuse them when it exists")
    args = parser.parse_args()

    todo = list(cases())
    if args.cache and os.path.exists(args.cache):
        results = json.load(open(args.cache))
    else:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            results = list(pool.map(lambda c: compare(args.phongd, c[2]), todo))
        if args.cache:
            json.dump(results, open(args.cache, "w"))

    terms = {}
    rows = []
    for (name, base, scene, method, setting), result in zip(todo, results):
        for entry in result["plan"]["objects"]:
            measured = entry.get("measured_error")
            if not entry["visible"] or measured is None:
                continue
            form = FORMS[base["objects"][entry["object"]]["type"]]
            term = "area lights" if method == "area" else "%s %s" % (form, method)
            predicted = entry["predicted_error"]
            # Float rounding (NOISE) is within any prediction, 0 included.
            ratio = 0.0 if measured <= NOISE else measured / predicted if predicted > 0 else float("inf")
            t = terms.setdefault(term, {"cases": 0, "worst": 0.0, "under": 0, "at": ""})
            t["cases"] += 1
            if ratio > t["worst"]:
                t["worst"], t["at"] = ratio, "%s/%d %s" % (name, entry["object"], setting)
            t["under"] += ratio > 1.0
            rows.append((name, entry["object"], method, setting, predicted * 255, measured * 255, ratio))
            if args.verbose:
                print("%-18s obj %d %-8s %-6s predicted %8.3f/255 measured %8.3f/255 ratio %.3f" % rows[-1])

    if args.fit:
        fit(todo, results)
        return
    if args.markdown:
        print("| term | cases | worst measured ÷ predicted | at | under-predicted |")
        print("|---|---:|---:|---|---:|")
        for term in sorted(terms):
            t = terms[term]
            print("| %s | %d | %.2f | %s | %d |" % (term, t["cases"], t["worst"], t["at"], t["under"]))
    else:
        for term in sorted(terms):
            t = terms[term]
            print("%-16s cases %3d  worst ratio %.3f (%s)  under-predicted %d" % (term, t["cases"], t["worst"], t["at"], t["under"]))


if __name__ == "__main__":
    main()
