#!/usr/bin/env python3
"""The pictures of README.md and docs/, rendered by the code of this tree.

docs/images/pictures.json lists each picture rendered from a scene: the image
file, the scene, the backend, and optionally the shading that replaces the
scene's own or the error map of `phongd compare --heatmap`. This script
renders every entry with build/phongd and

  (default)  writes the pictures in place (bench/figures.sh runs it);
  --check    renders them to a temporary folder and compares each with the
             committed file, and so too the model pictures of docs/assets.md
             (bench/asset_pictures.sh --pictures-to) and the stability
             catalogue's pictures (bench/stability_catalogue.sh --pictures-to:
             each case's picture, its reference and its error map); fails,
             naming each one that differs, where the committed picture is not
             what the code renders (ctest's DocPicturesGLTest).

The catalogue's 22 cases are 66 pictures, three renders each, the reference's
among them: too slow for every suite run on two cores. So --check compares a
sample of its cases (--sample, 4 by default), drawn afresh each run from a
seed it prints (--seed reproduces a run's sample); --all compares every
picture (about a minute on two idle cores).

--check also fails for a file in docs/images/ that nothing regenerates: not in
the manifest, not a stability catalogue picture (bench/stability_catalogue.sh,
from tests/stability/catalogue.json), not a model picture of docs/assets.md
(bench/asset_pictures.sh), not a bench chart (bench/accuracy_charts.sh).

How exact, and why. On Mesa's llvmpipe the same code renders the same pixels
on one machine (the container test finds them identical); another build of
llvmpipe (LLVM version, vector width) may round a few pixels to the next
8-bit step. So a picture passes where no channel of any pixel differs by
more than one step (1/255) and at most 1 % of the pixels differ at all, and
where its PNG header and colour tags (gAMA, sRGB, cHRM, iCCP) are the same:
a picture without the gAMA tag shows brighter in a browser. A stale picture
misses by far more (a change of the planner moved 6 % of the sphere's pixels
by up to 0.76). An error map (`phongd compare --heatmap`) turns a one-step
difference of the picture into a step of its colour ramp, so an error map
passes where at most 1 % of its pixels differ, by any amount. Where the
renderer is not llvmpipe (a GPU's driver), the check is skipped (exit 77):
other drivers rasterise differently, and the committed pictures are
llvmpipe's.

  bench/doc_pictures.py [--check [--all | --sample N] [--seed S]] [--phongd PATH]
"""
import argparse
import json
import os
import random
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
MANIFEST = "docs/images/pictures.json"
SKIPPED = 77  # ctest's SKIP_RETURN_CODE for this test
# One 8-bit step and a little for float rounding, below two steps (0.0078).
MAX_CHANNEL_DIFFERENCE = 0.0040
MAX_PERCENT_DIFFERING = 1.0
STABILITY_SAMPLE = 4  # cases of the catalogue per --check run (three pictures each)
COLOUR_CHUNKS = ("IHDR", "gAMA", "sRGB", "cHRM", "iCCP")


def png_chunks(path):
    """The PNG chunks that say how to show the pixels: type -> data."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path} is not a PNG")
    chunks, at = {}, 8
    while at + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        if kind.decode("latin-1") in COLOUR_CHUNKS:
            chunks[kind.decode("latin-1")] = data[at + 8:at + 8 + length]
        at += 12 + length
    return chunks


def render(phongd, entry, out, work):
    """Renders one manifest entry to out; returns the renderer phongd named."""
    scene = os.path.join(ROOT, entry["scene"])
    if "shading" in entry:
        document = json.load(open(scene))
        document.setdefault("render", {})["shading"] = entry["shading"]
        scene = os.path.join(work, os.path.basename(entry["image"]) + ".json")
        json.dump(document, open(scene, "w"))
    backend = ["--backend", entry["backend"]]
    if entry.get("heatmap"):
        command = [phongd, "compare", scene, "--heatmap", out, *backend]
    else:
        command = [phongd, "render", scene, "-o", out, "-v", *backend]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"doc_pictures: {' '.join(command)} failed ({done.returncode}): {done.stderr.strip()}")
    return done.stderr


def differences(image, committed, fresh, heatmap):
    """What differs between a committed picture and a fresh one: a list of failures."""
    if not os.path.exists(committed):
        return [f"{image}: missing"]
    if not os.path.exists(fresh):
        return [f"{image}: its generator wrote nothing"]
    failures = []
    old, new = png_chunks(committed), png_chunks(fresh)
    for kind in COLOUR_CHUNKS:
        if old.get(kind) != new.get(kind):
            failures.append(f"{image}: its {kind} chunk differs from what phongd writes "
                            f"({old.get(kind, b'none')!r} against {new.get(kind, b'none')!r})")
    # idiff: at most MAX_PERCENT_DIFFERING % of the pixels over 0, none over
    # MAX_CHANNEL_DIFFERENCE (an error map: by any amount).
    hardfail = 1.0 if heatmap else MAX_CHANNEL_DIFFERENCE
    compared = subprocess.run(
        ["idiff", "-fail", "0", "-failpercent", str(MAX_PERCENT_DIFFERING), "-hardfail",
         str(hardfail), "-warn", "0", "-warnpercent", "100", committed, fresh],
        capture_output=True, text=True)
    if compared.returncode not in (0, 1):  # 0: pass, 1: warning; 2 and more: failure or error
        summary = [line.strip() for line in compared.stdout.splitlines() if "error" in line or "pixels" in line]
        failures.append(f"{image}: the pixels differ from what phongd renders: " + "; ".join(summary))
    return failures


def generated(command, what):
    """Runs a picture generator (bench/asset_pictures.sh, bench/stability_catalogue.sh)."""
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"doc_pictures: {' '.join(command)} ({what}) failed ({done.returncode}): {done.stderr.strip()[-2000:]}")


def unregenerated():
    """Files in docs/images/ that no script regenerates."""
    listed = {p["image"] for p in json.load(open(os.path.join(ROOT, MANIFEST)))["pictures"]}
    catalogue = json.load(open(os.path.join(ROOT, "tests/stability/catalogue.json")))
    for case in catalogue["cases"]:
        for suffix in ("", "-reference", "-error"):
            listed.add(f"docs/images/stability/{case['id']}{suffix}.png")
    # The model pictures of docs/assets.md: one `picture NAME ...` line each in
    # bench/asset_pictures.sh, which renders them from assimp-testmodels' files.
    for line in open(os.path.join(ROOT, "bench/asset_pictures.sh")):
        if line.startswith("picture "):
            listed.add(f"docs/images/asset-{line.split()[1]}.png")
    bench_scenes = open(os.path.join(ROOT, "bench/accuracy_charts.sh")).read()
    orphans = []
    for folder, _, files in os.walk(os.path.join(ROOT, "docs/images")):
        for name in files:
            path = os.path.relpath(os.path.join(folder, name), ROOT)
            if path == MANIFEST or path in listed:
                continue
            if name.startswith("bench-") and name.endswith(".svg") and "bench-$name.svg" in bench_scenes:
                continue
            orphans.append(path)
    return sorted(orphans)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true", help="compare with the committed pictures; write nothing")
    parser.add_argument("--phongd", default=os.path.join(ROOT, "build/phongd"), help="the phongd binary (build/phongd)")
    parser.add_argument("--all", action="store_true", help="with --check: every stability picture, not a sample")
    parser.add_argument("--sample", type=int, default=STABILITY_SAMPLE,
                        help=f"with --check: stability cases compared ({STABILITY_SAMPLE})")
    parser.add_argument("--seed", type=int, help="with --check: the seed of the stability sample (default: the time)")
    args = parser.parse_args()
    phongd = os.path.abspath(args.phongd)
    entries = json.load(open(os.path.join(ROOT, MANIFEST)))["pictures"]

    with tempfile.TemporaryDirectory(prefix="phongd-pictures.") as work:
        if not args.check:
            for entry in entries:
                render(phongd, entry, os.path.join(ROOT, entry["image"]), work)
                print(f"doc_pictures: {entry['image']}")
            return 0

        failures = [f"{path}: no script regenerates it (add it to {MANIFEST})" for path in unregenerated()]
        checked = 0

        def check(image, fresh, heatmap=False):
            nonlocal checked
            found = differences(image, os.path.join(ROOT, image), fresh, heatmap)
            failures.extend(found)
            checked += 1
            if not found:
                print(f"doc_pictures: {image}: as rendered")

        for entry in entries:
            fresh = os.path.join(work, os.path.basename(entry["image"]))
            said = render(phongd, entry, fresh, work)
            if not entry.get("heatmap") and "llvmpipe" not in said:
                print(f"doc_pictures: the renderer is not llvmpipe ({said.strip().splitlines()[0]}): "
                      "the committed pictures are llvmpipe's, nothing to compare", file=sys.stderr)
                return SKIPPED
            check(entry["image"], fresh, entry.get("heatmap", False))

        # The model pictures of docs/assets.md, every one.
        assets = os.path.join(work, "assets")
        generated(["bench/asset_pictures.sh", phongd, "--pictures-to", assets], "the model pictures")
        for line in open(os.path.join(ROOT, "bench/asset_pictures.sh")):
            if line.startswith("picture "):
                name = f"asset-{line.split()[1]}.png"
                check(f"docs/images/{name}", os.path.join(assets, name))

        # The stability catalogue's pictures: a sample of its cases, or all.
        cases = [case["id"] for case in json.load(open(os.path.join(ROOT, "tests/stability/catalogue.json")))["cases"]]
        seed = args.seed if args.seed is not None else int(time.time())
        if not args.all:
            cases = sorted(random.Random(seed).sample(cases, min(args.sample, len(cases))))
            print(f"doc_pictures: stability cases {', '.join(cases)} (--seed {seed} --sample {args.sample}; "
                  "--all for every one)")
        stability = os.path.join(work, "stability")
        if cases:
            generated(["bench/stability_catalogue.sh", "--pictures-to", stability, "--cases", ",".join(cases),
                       "--phongd", phongd], "the stability pictures")
        for case in cases:
            for suffix in ("", "-reference", "-error"):
                name = f"{case}{suffix}.png"
                check(f"docs/images/stability/{name}", os.path.join(stability, name), heatmap=suffix == "-error")
    if failures:
        for failure in failures:
            print(f"doc_pictures: FAIL: {failure}", file=sys.stderr)
        print("doc_pictures: regenerate them (bench/doc_pictures.py for the manifest's, bench/asset_pictures.sh, "
              "bench/stability_catalogue.sh) and look at them", file=sys.stderr)
        return 1
    print(f"doc_pictures: {checked} pictures as the code renders them; every file in docs/images/ has a generator")
    return 0


if __name__ == "__main__":
    sys.exit(main())
