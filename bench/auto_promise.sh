#!/usr/bin/env bash
# "auto" keeps its promise on random scenes: runs build/bench/phongd_auto_promise_bench
# (tests/RandomScenes.h's generator, a fresh seed drawn from the clock) and writes
# its counts, over-prediction and auto's cost against the cheapest fixed setting
# into docs/error-budget.md between <!-- figures:auto-promise:begin --> and
# <!-- figures:auto-promise:end -->.
#   bench/auto_promise.sh [--cases 3000] [--cost-scenes 50] [--seed S]
# PHONGD_BENCH_QUICK=1: 60 cases, 3 cost scenes, to check the script end to end.
set -euo pipefail
cd "$(dirname "$0")/.."
cases=3000 costScenes=50 seed=""
while [ $# -gt 0 ]; do
  case "$1" in
    --cases) cases=$2; shift 2 ;;
    --cost-scenes) costScenes=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    *) echo "usage: $0 [--cases N] [--cost-scenes N] [--seed S]" >&2; exit 2 ;;
  esac
done
if [ "${PHONGD_BENCH_QUICK:-0}" = 1 ]; then cases=60 costScenes=3; fi
out=$(mktemp --suffix=.json)
trap 'rm -f "$out"' EXIT
start=$(date +%s)
build/bench/phongd_auto_promise_bench --cases "$cases" --cost-scenes "$costScenes" ${seed:+--seed "$seed"} > "$out"
seconds=$(( $(date +%s) - start ))
python3 - "$out" "$seconds" "$(git rev-parse --short HEAD)" <<'PY'
import json, re, sys
d = json.load(open(sys.argv[1]))
seconds, commit = int(sys.argv[2]), sys.argv[3]
o, c = d["over_prediction_promised"], d["cost"]
r = c["auto_over_cheapest_fixed"]
lines = [
    "`build/bench/%s` at %s, %s, %d s:" % (d["command"], commit, d["renderer"], seconds),
    "",
    "| random scenes | |",
    "|---|---:|",
    "| cases | %d |" % d["cases"],
    "| promised (no warning) | %d |" % d["promised"],
    "| **promised and measured over the budget** | **%d** |" % d["promised_and_over"],
    "| objects over their prediction in warned scenes | %d |" % d["objects_over_a_promise_in_warned_scenes"],
    "| \"cannot be met\" | %d |" % d["warned_cannot_be_met"],
    "| of those, measured within the budget (false alarms) | %d |" % d["false_cannot_be_met"],
    "| over-prediction (predicted ÷ measured, promised cases): median | %.1f× |" % o["median"],
    "| over-prediction: 90th percentile | %.1f× |" % o["p90"],
    "| planning: median, 90th percentile | %.3f ms, %.3f ms |" % (d["planning_ms"]["median"], d["planning_ms"]["p90"]),
    "| cost scenes (auto within its budget, some fixed setting too) | %d of %d |" % (r["count"], c["scenes"]),
    "| auto ÷ cheapest fixed setting: median, 90th percentile, max | %.2f×, %.2f×, %.2f× |" % (r["median"], r["p90"], r["max"]),
    "| cost scenes over 1.25× | %d |" % c["over_1_25x"],
]
if d["first_broken"]:
    lines += ["", "Promised and over:", ""] + ["- %s" % line for line in d["first_broken"]]
block = "\n".join(lines)
path = "docs/error-budget.md"
text = open(path).read()
pattern = re.compile(r"(<!-- figures:auto-promise:begin -->\n).*?(<!-- figures:auto-promise:end -->)", re.S)
if not pattern.search(text):
    sys.exit("%s has no figures:auto-promise block" % path)
open(path, "w").write(pattern.sub(lambda m: m.group(1) + block + "\n" + m.group(2), text))
print(block)
PY
