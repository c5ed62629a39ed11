#!/usr/bin/env bash
# The generated parts of docs/stability.md, from tests/stability/catalogue.json:
#   the block <!-- figures:stability-table:begin/end -->   every case's runs: method,
#         backend, interior mean and max error against the reference, the bound,
#         what phongd does
#   a block <!-- figures:stability-ID:begin/end --> per case, in its section: its runs
#         (with what "auto" drew and any warning) and its pictures
#   docs/images/stability/ID.png, ID-reference.png, ID-error.png   the case's first run
#         rendered, the reference, and the first run's error map against it (`phongd
#         compare --heatmap`: black none, red 2.7/255, yellow 5.3/255, white 8/255 and more)
# The errors are the ones the test measures: it runs build/tests/phongd_stability_tests
# (the catalogue's harness, tests/StabilityGLTest.cpp) and reads what each test
# records (--gtest_output=json), so the table is what CI asserts against. A case
# whose block is missing is reported and skipped.
#
#   bench/stability_catalogue.sh [--no-build] [--pictures-to DIR [--cases ID,…]] [--phongd PATH]
#
#   --no-build         use build/ as it is
#   --pictures-to DIR  only the pictures, written to DIR, not docs/: no build, no
#                      harness, no table (bench/doc_pictures.py --check compares them)
#   --cases ID,…       with --pictures-to: only these cases' pictures
#   --phongd PATH      the phongd that renders the pictures (build/phongd)
set -euo pipefail
cd "$(dirname "$0")/.."

build=1 pictures=docs/images/stability phongd=build/phongd only_pictures=0 cases=""
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) build=0 ;;
    --pictures-to) pictures=${2:?--pictures-to needs a folder}; only_pictures=1 build=0; shift ;;
    --phongd) phongd=${2:?--phongd needs a path}; shift ;;
    --cases) cases=${2:?--cases needs case ids}; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "stability_catalogue.sh: unknown option $1 (--help lists them)" >&2; exit 2 ;;
  esac
  shift
done

if [ "$build" -eq 1 ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build build -j2 --target phongd phongd_stability_tests > /dev/null
fi

raw=$(mktemp -d)
trap 'rm -rf "$raw"' EXIT
start=$(date +%s)

# The harness: every case × run × backend, as CI runs it (a failing bound is
# reported in the table, not hidden: the script carries on).
if [ "$only_pictures" -eq 0 ]; then
  build/tests/phongd_stability_tests --gtest_filter='Catalogue/*' --gtest_output="json:$raw/results.json" \
      > "$raw/tests.log" 2>&1 || echo "stability_catalogue.sh: some runs are over their bound (see the table)" >&2
fi

# The pictures: each case's first run, rendered and compared.
mkdir -p "$pictures"
python3 - "$raw" "$cases" <<'PY'
import json, sys
raw, only = sys.argv[1], set(filter(None, sys.argv[2].split(",")))
catalogue = json.load(open("tests/stability/catalogue.json"))
unknown = only - {case["id"] for case in catalogue["cases"]}
if unknown:
    sys.exit(f"stability_catalogue.sh: no case {', '.join(sorted(unknown))} in tests/stability/catalogue.json")
with open(f"{raw}/pictures.txt", "w") as listing:
    for case in catalogue["cases"]:
        if only and case["id"] not in only:
            continue
        scene = json.load(open(f"tests/stability/{case['scene']}"))
        run = case["runs"][0]
        for pointer, value in run.get("set", {}).items():  # JSON Pointer -> value, as the harness
            keys = [k.replace("~1", "/").replace("~0", "~") for k in pointer.split("/")[1:]]
            node = scene
            for k in keys[:-1]:
                node = node[int(k)] if isinstance(node, list) else node.setdefault(k, {})
            node[int(keys[-1]) if isinstance(node, list) else keys[-1]] = value
        scene.setdefault("render", {})["shading"] = run.get("shading", "auto")
        scene["render"]["tessellation"] = run.get("tessellation", "auto")
        scene["image"]["format"] = "png"
        scene["image"].pop("encoding", None)
        path = f"{raw}/{case['id']}.json"
        json.dump(scene, open(path, "w"))
        scene["render"]["shading"] = "reference"
        json.dump(scene, open(f"{raw}/{case['id']}-reference.json", "w"))
        listing.write(f"{case['id']} {path}\n")
PY
while read -r id scene; do
  "$phongd" render "$scene" -o "$pictures/$id.png"
  "$phongd" render "${scene%.json}-reference.json" -o "$pictures/$id-reference.png"
  "$phongd" compare "$scene" --heatmap "$pictures/$id-error.png" > /dev/null
done < "$raw/pictures.txt"
seconds=$(( $(date +%s) - start ))
[ "$only_pictures" -eq 0 ] || exit 0

python3 - "$raw" "$seconds" "$(git rev-parse --short HEAD)" <<'PY'
import json, sys
raw, seconds, commit = sys.argv[1], int(sys.argv[2]), sys.argv[3]
catalogue = json.load(open("tests/stability/catalogue.json"))

# gtest's JSON report: per test, the properties RecordProperty wrote.
measured, failed = {}, set()
for suite in json.load(open(f"{raw}/results.json"))["testsuites"]:
    for test in suite["testsuite"]:
        name = test["name"].split("/")[-1]  # Catalogue/StabilityGLTest.X/<id with _>
        measured[name] = test
        if test.get("failures"):
            failed.add(name)

def steps(value):
    return "–" if value is None else "%.2f/255" % (255 * float(value))

def label(run):
    text = run.get("shading", "auto")
    if "tessellation" in run:
        text += f" at level {run['tessellation']}"
    for pointer, value in run.get("set", {}).items():
        text += f", `{pointer}` {json.dumps(value)}"
    return text

def rows(case, with_plan):
    test = measured.get(case["id"].replace("-", "_"), {})
    out = []
    for index, run in enumerate(case["runs"]):
        for backend in ("egl", "osmesa"):
            key = f"run{index}_{backend}"
            mean, worst = test.get(key + "_mean"), test.get(key + "_max")
            over = mean is not None and (float(mean) > run["bound"]["interior_mean"] or
                                         float(worst) > run["bound"]["interior_max"])
            cells = [label(run), backend, steps(mean), steps(worst),
                     "%s / %s" % (steps(run["bound"]["interior_mean"]), steps(run["bound"]["interior_max"])) +
                     (" **over**" if over else "")]
            if with_plan:
                cells.insert(4, steps(test.get(key + "_all_max")))
                plan = test.get(key + "_plan", "")
                drew = plan.split("objects=")[-1] if plan else "–"
                warning = test.get(key + "_warning", "")
                cells += [drew.replace("; ", ", "), warning if warning else "–"]
            out.append("| " + " | ".join(cells) + " |")
    return out

summary = ["| case | kind | method | backend | interior mean | interior max | bound (mean / max) | phongd |",
           "|---|---|---|---|---|---|---|---|"]
blocks = {}
for case in catalogue["cases"]:
    test = measured.get(case["id"].replace("-", "_"), {})
    for index, row in enumerate(rows(case, False)):
        run, backend = case["runs"][index // 2], ("egl", "osmesa")[index % 2]
        does = case["phongd_does"]
        if run.get("shading", "auto") == "auto":  # what the planner drew instead
            does += " (drew %s)" % test.get(f"run{index // 2}_{backend}_plan", "").split("objects=")[-1].replace("; ", ", ")
        summary.append(f"| [{case['id']}](#{case['id']}) | {case['kind']} | " + row[2:-2] + f" | {does} |")
    block = ["| run | backend | interior mean | interior max | all-pixel max | bound (mean / max) | drew | warning |",
             "|---|---|---|---|---|---|---|---|"]
    block += rows(case, True)
    first = label(case["runs"][0])
    alt = first.replace("`", "")
    block += ["", f"![{case['id']}: {alt}](images/stability/{case['id']}.png) "
                  f"![{case['id']}: the reference](images/stability/{case['id']}-reference.png) "
                  f"![{case['id']}: {alt}, error against the reference](images/stability/{case['id']}-error.png)",
              "", f"Left to right: {first}; the reference; the error between them, over every pixel (black none, "
                  "red 2.7/255, yellow 5.3/255, white 8/255 and more)."]
    blocks[f"stability-{case['id']}"] = block
summary += ["", f"Measured at commit {commit} by `bench/stability_catalogue.sh` ({seconds} s): the errors the "
                "harness (`tests/StabilityGLTest.cpp`) measures, in 8-bit steps of linear intensity."]
blocks["stability-table"] = summary

text = open("docs/stability.md").read()
for name, lines in blocks.items():
    begin, end = f"<!-- figures:{name}:begin -->", f"<!-- figures:{name}:end -->"
    if text.count(begin) != 1 or text.count(end) != 1:
        print(f"stability_catalogue.sh: docs/stability.md has no single {name} block; skipped", file=sys.stderr)
        continue
    head, rest = text.split(begin)
    _, tail = rest.split(end)
    text = head + begin + "\n" + "\n".join(lines) + "\n" + end + tail
open("docs/stability.md", "w").write(text)
PY
echo "stability_catalogue.sh: wrote docs/stability.md (its generated blocks) and docs/images/stability/ in ${seconds} s" >&2
