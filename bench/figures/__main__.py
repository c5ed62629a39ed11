"""Regenerates every figure of README.md and docs/*.md at the current commit,
in ONE run, each speed beside the baseline measured in that same run: the bare
hand-written GL loop of bench/BareLoopBench.cpp. Figures taken on different
days, loads or commits are not comparable; ratios within one run are.

    python3 -m bench.figures [OPTIONS]            measure, then render (bench/figures.sh does this)
    python3 -m bench.figures measure [OPTIONS]    measure only: write the results file
    python3 -m bench.figures render [RESULTS]     rewrite the docs from a results file
    python3 -m bench.figures collect RAW          a results file again from a kept raw folder (--keep)
    python3 -m bench.figures steps                list the steps
    python3 -m bench.figures compare BEFORE AFTER every figure the docs hold at two git revisions, side by side

Measuring writes a results file (--results, default build/figures/results.json):
every run with its command and units, the commit, the machine (CPU model, cores,
load average before and after) and the date. Rendering reads that file alone and
writes docs/speed.md whole and the marked blocks of README.md and docs/
(bench/README.md lists them); a block whose step did not run is left as it is.
The steps that run scripts writing docs/ themselves (accuracy, stability,
pictures, assets) write them while measuring, unless --no-write.

Load goes to 127.0.0.1 only, on a port the kernel picks; every wrk run is
bounded in time; every server is stopped on exit, whatever happens."""
import argparse, datetime, os, shutil, subprocess, sys, tempfile, time

from . import blocks as doc_blocks
from . import compare
from . import render
from .results import Results
from .server import Server
from .steps import BY_NAME, PHONGD, STEPS, Context, StepFailed, log

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BINARIES = ["build/phongd", "build/bench/phongd_bare_loop_bench", "build/bench/phongd_render_bench",
            "build/bench/phongd_worker_bench", "build/bench/phongd_specialisation_bench",
            "build/bench/phongd_budget_bench", "build/bench/phongd_mesh_file_bench"]


def positive(text):
    if not text.isdigit() or int(text) < 1:
        raise argparse.ArgumentTypeError(f"not a positive whole number: {text}")
    return int(text)


def wrk_seconds(text):
    value = positive(text)
    if value > 60:  # a typo must not load the machine for an hour
        raise argparse.ArgumentTypeError(f"{value}: at most 60 s per wrk run")
    return value


def step_list(text):
    names = [n for n in text.split(",") if n]
    unknown = [n for n in names if n not in BY_NAME]
    if unknown:
        raise argparse.ArgumentTypeError(f"no step {', '.join(unknown)} (the steps: {', '.join(BY_NAME)})")
    return names


def measuring_options(parser):
    parser.add_argument("--quick", action="store_true",
                        help="a smoke run: 1 alternation, 2 s per wrk run, 1 repetition, few requests; "
                             "its output says it is one")
    parser.add_argument("--seconds", type=wrk_seconds, help="length of each wrk run (default 10)")
    parser.add_argument("--alternations", type=positive, help="bare loop / HTTP alternations (default 3)")
    parser.add_argument("--requests", type=positive,
                        help="requests between the two memory readings (default 10000; at most 120 s of them)")
    parser.add_argument("--repetitions", type=positive, help="benchmark repetitions, the median is reported (default 5)")
    parser.add_argument("--no-build", action="store_true", help="measure build/ as it is")
    parser.add_argument("--only", type=step_list, help="only these steps, e.g. --only frame,budget")
    parser.add_argument("--skip", type=step_list, default=[], help="all the default steps but these")
    parser.add_argument("--no-containers", action="store_true", help="skip the steps that need podman")
    parser.add_argument("--keep", action="store_true", help="keep the raw outputs and say where")
    parser.add_argument("--results", default="build/figures/results.json", help="the results file to write")


def writing_options(parser):
    parser.add_argument("--no-write", action="store_true",
                        help="print docs/speed.md, write no file of docs/ (and skip the steps that write docs/)")


def options_of(args):
    quick = args.quick
    return {"quick": quick,
            "seconds": args.seconds or (2 if quick else 10),
            "alternations": args.alternations or (1 if quick else 3),
            "requests": args.requests or (100 if quick else 10000),
            "repetitions": args.repetitions or (1 if quick else 5),
            "worker_repetitions": args.repetitions or (1 if quick else 3),
            "cli_runs": 3 if quick else 5,
            "write": not args.no_write,
            "cores": len(os.sched_getaffinity(0))}


def selected_steps(args):
    if args.only:
        chosen = [s for s in STEPS if s.name in args.only]
    else:
        chosen = [s for s in STEPS if s.default]
    return [s for s in chosen if s.name not in args.skip and not (args.no_containers and s.containers)]


def git(*args):
    return subprocess.run(["git", *args], cwd=ROOT, check=True, capture_output=True, text=True).stdout


def build():
    log("building build/ (-j2)")
    subprocess.run(["cmake", "-S", ".", "-B", "build", "-DCMAKE_BUILD_TYPE=Release"], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", "build", "-j2"], check=True, stdout=subprocess.DEVNULL)


# ---------------------------------------------------------------- measure
def measure(args):
    for tool in ("curl", "git", "/usr/bin/time"):
        if not shutil.which(tool):
            sys.exit(f"figures: needs {tool} (scripts/setup.sh installs it)")
    options = options_of(args)
    dirty = [l for l in git("status", "--porcelain").splitlines() if l]
    tree = "clean" if not dirty else f"dirty: {len(dirty)} paths differ from the commit"
    commit, short = git("rev-parse", "HEAD").strip(), git("rev-parse", "--short", "HEAD").strip()
    log(f"measuring commit {short} ({tree})")
    for line in dirty[:10]:
        log("  " + line)
    if not args.no_build:
        build()
    missing = [b for b in BINARIES if not os.access(b, os.X_OK)]
    if missing:
        sys.exit(f"figures: no {missing[0]}: build phongd first")

    raw = tempfile.mkdtemp(prefix="phongd-figures.")
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    results = Results.new(commit, short, tree, options, date)
    # The GL renderer and backend the blocks name, whichever steps run.
    with Server(PHONGD) as server:
        results.data["machine"]["phongd_info"] = server.get_json("/v1/info")
    ctx = Context(options, raw)
    started = time.monotonic()
    failed = []
    try:
        for step in selected_steps(args):
            why_not = step.unavailable()
            if why_not:
                log(f"{step.name}: skipped ({why_not})")
                continue
            if step.writes_docs and not options["write"]:
                log(f"{step.name}: skipped (it writes docs/ itself: --no-write)")
                step.collect(ctx, results)
                continue
            log(f"{step.name}: {step.what}")
            began = time.monotonic()
            ctx.step_commands = []
            try:
                step.measure(ctx)
                step.collect(ctx, results)
            except (StepFailed, OSError, ValueError, KeyError, RuntimeError) as error:
                # One step failing leaves its blocks as they were; the others go on.
                log(f"{step.name} FAILED: {error}")
                failed.append(step.name)
                continue
            results.add_step(step.name, time.monotonic() - began, ctx.step_commands)
            log(f"{step.name}: {time.monotonic() - began:.0f} s")
    finally:
        results.data["elapsed_s"] = int(time.monotonic() - started)
        results.data["machine"]["load_average_after"] = list(os.getloadavg())
        results.data["run"] = {"steps": [s.name for s in selected_steps(args)], "failed": failed}
        save_run(raw, results)
        if args.keep:
            log(f"raw outputs kept in {raw}")
        else:
            shutil.rmtree(raw, ignore_errors=True)
    results.save(args.results)
    log(f"measured commit {short} ({tree}) in {results['elapsed_s']} s; results in {args.results}")
    return results, failed


def save_run(raw, results):
    """What collect needs to read a kept raw folder again."""
    keep = {k: v for k, v in results.data.items() if k not in ("runs", "steps")}
    Results({**keep, "runs": {}, "steps": {}}).save(os.path.join(raw, "run.json"))


def collect(args):
    """A results file from a raw folder kept by --keep, without measuring."""
    base = Results.load(os.path.join(args.raw, "run.json"))
    results = Results({**base.data, "runs": {}, "steps": {}})
    ctx = Context(results.options, args.raw)
    for name in base.data.get("run", {}).get("steps", [s.name for s in STEPS if s.default]):
        step = BY_NAME[name]
        try:
            step.collect(ctx, results)
            results.add_step(name, 0.0, [])
        except FileNotFoundError as error:
            log(f"{name}: not collected ({error.filename} missing)")
    results.save(args.results)
    log(f"collected {args.raw} into {args.results}")
    return results


# ---------------------------------------------------------------- render
def write_docs(results, write):
    blocks, speed, skipped = render.texts(results)
    for what, why in skipped.items():
        log(f"{what}: not rewritten ({why})")
    if not write:
        if speed is not None:
            sys.stdout.write(speed)
        return
    if speed is not None:
        with open("docs/speed.md", "w") as f:
            f.write(speed)
        log("wrote docs/speed.md")
    for (path, tag), why in doc_blocks.write_blocks(blocks).items():
        log(f"rewrote {path}: {tag}" if why is None else f"{path}: {tag} skipped ({why})")
    if results.options["quick"]:
        log("a --quick run: commit none of what it wrote (git checkout -- README.md docs)")


def main(argv):
    os.chdir(ROOT)
    parser = argparse.ArgumentParser(prog="python3 -m bench.figures", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command")
    measure_parser = commands.add_parser("measure", help="measure only: write the results file")
    measuring_options(measure_parser)
    writing_options(measure_parser)
    render_parser = commands.add_parser("render", help="rewrite the docs from a results file")
    render_parser.add_argument("results", nargs="?", default="build/figures/results.json")
    writing_options(render_parser)
    collect_parser = commands.add_parser("collect", help="a results file again from a raw folder kept by --keep")
    collect_parser.add_argument("raw")
    collect_parser.add_argument("--results", default="build/figures/results.json")
    commands.add_parser("steps", help="list the steps")
    compare_parser = commands.add_parser("compare", help="every figure the docs hold at two git revisions, side by side",
                                         description=compare.__doc__,
                                         formatter_class=argparse.RawDescriptionHelpFormatter)
    compare_parser.add_argument("before")
    compare_parser.add_argument("after")
    compare_parser.add_argument("--changed-only", action="store_true",
                                help="print only the lines that differ, and only the blocks that hold one")
    measuring_options(parser)
    writing_options(parser)
    args = parser.parse_args(argv)

    if args.command == "steps":
        for step in STEPS:
            notes = [n for n, on in (("writes docs/", step.writes_docs), ("podman", step.containers),
                                     ("only with --only", not step.default)) if on]
            print(f"{step.name:16} {step.what}" + (f" [{'; '.join(notes)}]" if notes else ""))
        return 0
    if args.command == "compare":
        sys.stdout.write(compare.report(args.before, args.after, args.changed_only))
        return 0
    if args.command == "render":
        write_docs(Results.load(args.results), not args.no_write)
        return 0
    if args.command == "collect":
        collect(args)
        return 0
    results, failed = measure(args)
    if args.command is None:
        write_docs(results, not args.no_write)
    if failed:
        log(f"FAILED steps: {', '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
