#!/usr/bin/env bash
# The speed-versus-accuracy charts of docs/accuracy.md and the CSVs beside
# them, regenerated at the current commit with `phongd bench`:
#   docs/bench/NAME.csv            one row per run (docs/accuracy.md lists the columns)
#   docs/images/bench-NAME.svg     the chart
#   docs/accuracy.md               the block <!-- figures:bench-fronts:begin/end -->:
#                                  each scene's Pareto front and the planner's choices,
#                                  read from the CSVs
# for four scenes: the textbook sphere, a shiny thin torus, a plane under a
# spot light, an area light over a plane. EGL (llvmpipe where there is no GPU).
#
#   bench/accuracy_charts.sh [--quick] [--no-build]
#
#   --quick     two levels, two sample counts, one timed frame: checks the script
#               end to end; not figures to publish (the block says so)
#   --no-build  use build/ as it is
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
build=1
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --no-build) build=0 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "accuracy_charts.sh: unknown option $1 (--help lists them)" >&2; exit 2 ;;
  esac
  shift
done

levels=4,8,16,32,64,128
samples=1,4,16,64,256
budgets=0.5/255,2/255,8/255
repeat=7
if [ "$quick" -eq 1 ]; then levels=4,32; samples=1,16; repeat=1; fi

if [ "$build" -eq 1 ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build build -j2 > /dev/null
fi
command -v gnuplot > /dev/null || { echo "accuracy_charts.sh: needs gnuplot (scripts/setup.sh installs it)" >&2; exit 1; }

scenes=(docs/textbook-sphere.json tests/budget/thin_torus.json tests/budget/plane_spot.json
        tests/budget/area_rect_plane.json)
mkdir -p docs/bench docs/images
start=$(date +%s)
for file in "${scenes[@]}"; do
  name=$(basename "$file" .json)  # the CSV's scene column
  build/phongd bench "$file" --backend egl --levels "$levels" --samples "$samples" --budgets "$budgets" \
      --repeat "$repeat" --csv "docs/bench/$name.csv" --chart "docs/images/bench-$name.svg"
done
seconds=$(( $(date +%s) - start ))
echo "accuracy_charts.sh: the sweep took ${seconds} s" >&2

python3 - "$quick" "$seconds" "$repeat" "${scenes[@]}" <<'PY'
import csv, sys
quick, seconds, repeat = sys.argv[1] == "1", int(sys.argv[2]), sys.argv[3]
entries = [(source.rsplit("/", 1)[-1][:-len(".json")], source) for source in sys.argv[4:]]
out = []
if quick:
    out.append("<!-- bench/accuracy_charts.sh --quick: a smoke run, not figures to publish -->")
first = None
for name, source in entries:
    rows = list(csv.DictReader(open(f"docs/bench/{name}.csv")))
    if not rows:
        continue
    first = first or rows[0]
    out.append(f"### {name}\n")
    out.append(f"`{source}`. [CSV](bench/{name}.csv), every run.\n")
    out.append(f"![{name}: render time against interior max error](images/bench-{name}.svg)\n")
    front = sorted((r for r in rows if r["pareto"] == "1"), key=lambda r: float(r["render_ms"]))
    out.append("The Pareto front, fastest first:\n")
    out.append("| method | level | samples | triangles | render ms | interior max |")
    out.append("|---|---|---|---|---|---|")
    def drew(r):  # an "auto" row: what the planner chose, from its plan
        return r["plan"].split("objects=")[-1].split(";")[0]
    def error(value):
        return "%.3g/255" % (255 * float(value))
    for r in front:
        auto = r["method"] == "auto"
        out.append("| %s | %s | %s | %s | %.2f | %s |" % ("auto, " + r["budget"] if auto else r["method"],
                   drew(r) if auto else r["level"], r["samples"] or "–", r["triangles"], float(r["render_ms"]),
                   error(r["interior_max"])))
    out.append("\nThe planner (`\"auto\"`) for each budget:\n")
    out.append("| budget | drew | render ms | interior max | predicted | on the front |")
    out.append("|---|---|---|---|---|---|")
    for r in rows:
        if r["method"] != "auto":
            continue
        area = r["plan"].split("area=")[1] if "area=" in r["plan"] else ""
        out.append("| %s | %s | %.2f | %s | %s | %s |" % (r["budget"], drew(r) + (", area samples " + area if area else ""),
                   float(r["render_ms"]), error(r["interior_max"]), error(r["predicted_max"]),
                   "yes" if r["pareto"] == "1" else "no"))
    out.append("")
if first:
    out.append(f"Measured at commit {first['commit']} on {first['gl_renderer']} ({first['backend']}), "
               f"render time the median of {repeat} frames; the whole sweep took {seconds} s "
               f"(`bench/accuracy_charts.sh`).")
text = open("docs/accuracy.md").read()
begin, end = "<!-- figures:bench-fronts:begin -->", "<!-- figures:bench-fronts:end -->"
if text.count(begin) != 1 or text.count(end) != 1:
    sys.exit("accuracy_charts.sh: docs/accuracy.md has no single bench-fronts block")
head, rest = text.split(begin)
_, tail = rest.split(end)
open("docs/accuracy.md", "w").write(head + begin + "\n" + "\n".join(out).rstrip("\n") + "\n" + end + tail)
PY
echo "accuracy_charts.sh: wrote docs/bench/*.csv, docs/images/bench-*.svg, docs/accuracy.md (bench-fronts)" >&2
