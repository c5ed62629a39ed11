"""The steps of a figures run, in the order they run. Each step is two small
functions:

    measure_NAME(ctx)           runs its commands, writing raw outputs into ctx.raw
                                (every command through ctx.run, which records it)
    collect_NAME(ctx, results)  reads those raw outputs into runs of the results file

and one line of STEPS at the end of this file. The render step (render.py) then
turns runs into the docs' text; a block whose runs are missing is left as it is.
Adding a figure: write the two functions, add its Step line, and, where it fills
a marked block, a function in render.py and a line of render.BLOCKS."""
import csv, json, math, os, re, shlex, subprocess, sys, time
from dataclasses import dataclass
from typing import Callable

from . import parse
from .server import Server

SCENE = "docs/textbook-sphere.json"
PHONGD = "build/phongd"
BENCH = "build/bench/"
MAX_MEMORY_SECONDS = 120  # the memory figure's requests are reached by time, never for longer than this


class StepFailed(RuntimeError):
    pass


def log(message):
    print(f"figures: {message}", file=sys.stderr, flush=True)


class Context:
    """What a step works with: the options, the raw folder, and the record of
    the commands run (raw/commands.json, so that a kept raw folder can be
    collected again with its commands)."""

    def __init__(self, options, raw):
        self.options = options
        self.raw = raw
        self.quick = options["quick"]
        self._manifest = os.path.join(raw, "commands.json")
        self.commands = {}
        if os.path.exists(self._manifest):
            with open(self._manifest) as f:
                self.commands = json.load(f)
        self.step_commands = []

    def path(self, name):
        return os.path.join(self.raw, name)

    def read(self, name):
        with open(self.path(name)) as f:
            return f.read()

    def note(self, key, command):
        """Records the command that made raw output KEY."""
        self.commands[key] = command
        self.step_commands.append(command)
        with open(self._manifest, "w") as f:
            json.dump(self.commands, f, indent=1, sort_keys=True)

    def command(self, key):
        return self.commands.get(key)

    def run(self, key, argv, env=None, stdout=None, stderr=None, check=True):
        """Runs argv from the repository root, its stdout into raw file STDOUT
        (a name) or the terminal's stderr, and records it under KEY."""
        env = {k: str(v) for k, v in (env or {}).items()}
        self.note(key, " ".join([*(f"{k}={shlex.quote(v)}" for k, v in env.items()), shlex.join(argv)]))
        out = open(self.path(stdout), "w") if stdout else sys.stderr
        err = open(self.path(stderr), "w") if stderr else None
        try:
            done = subprocess.run(argv, env=dict(os.environ, **env), stdout=out, stderr=err, stdin=subprocess.DEVNULL)
        finally:
            if stdout:
                out.close()
            if err:
                err.close()
        if check and done.returncode != 0:
            tail = self.read(stderr)[-3000:] if stderr else ""
            raise StepFailed(f"{shlex.join(argv)} exited with {done.returncode}\n{tail}")
        return done.returncode

    def bench(self, name, binary, *args, env=None, repetitions=1):
        """One Google Benchmark run as JSON (NAME.json; its stderr in NAME.log)."""
        self.run(name, [binary, *args, "--benchmark_format=json", "--benchmark_out_format=json",
                        f"--benchmark_out={self.path(name + '.json')}", f"--benchmark_repetitions={repetitions}",
                        "--benchmark_report_aggregates_only=true"],
                 env=env, stdout=name + ".stdout", stderr=name + ".log")

    def add_bench(self, results, step, name):
        entries = parse.benchmark_entries(self.read(name + ".json"))
        unit = entries[0].get("time_unit", "ns") if entries else "ns"
        results.add_run(step, name, self.command(name),
                        {"real_time": unit, "cpu_time": unit, "items_per_second": "1/s"}, entries=entries)

    def add_text(self, results, step, name, file):
        results.add_run(step, name, self.command(name), {}, text=self.read(file))


def write_scene(path, change):
    """The textbook sphere, changed by CHANGE(scene), written to PATH."""
    with open(SCENE) as f:
        scene = json.load(f)
    change(scene)
    with open(path, "w") as f:
        json.dump(scene, f)


def curl_render(ctx, key, scene, url, headers_file, max_time=10):
    ctx.run(key, ["curl", "-sf", "--max-time", str(max_time), "-X", "POST", "-H", "Content-Type: application/json",
                  "--data-binary", "@" + scene, "-o", "/dev/null", "-D", ctx.path(headers_file), url + "/v1/render"])


# ---------------------------------------------------------------- the frame
def measure_frame(ctx):
    for backend in ("egl", "osmesa"):
        # A fresh shader cache, so that first_frame_ms is a cold first frame.
        ctx.bench(f"bare-{backend}", BENCH + "phongd_bare_loop_bench", repetitions=ctx.options["repetitions"],
                  env={"PHONGD_BACKEND": backend, "MESA_SHADER_CACHE_DIR": ctx.path(f"cache-bare-{backend}")})
    ctx.bench("render", BENCH + "phongd_render_bench", repetitions=ctx.options["repetitions"])
    ctx.bench("specialisation", BENCH + "phongd_specialisation_bench", repetitions=ctx.options["repetitions"])


def collect_frame(ctx, results):
    for name in ("bare-egl", "bare-osmesa", "render", "specialisation"):
        ctx.add_bench(results, "frame", name)


# ---------------------------------------------------------------- HTTP
def _wrk(ctx, key, server, connections, seconds, out):
    ctx.run(key, ["wrk", "-t", str(1 if connections < 2 else 2), "-c", str(connections), "-d", f"{seconds}s",
                  "--timeout", "5s", "--latency", "-s", ctx.path("post.lua"), server.url + "/v1/render"], stdout=out)
    if parse.wrk_report(ctx.read(out))["rps"] is None:
        raise StepFailed(f"wrk gave no result:\n{ctx.read(out)}")


def measure_http(ctx):
    o = ctx.options
    with Server(PHONGD, log_path=ctx.path("server.log")) as server:
        log(f"phongd serve on 127.0.0.1:{server.port}")
        ctx.note("server", server.command)
        with open(ctx.path("info.json"), "w") as f:
            json.dump(server.get_json("/v1/info"), f)
        # The README's example: the first 12 requests of a fresh server, one at a time.
        for request in range(1, 13):
            curl_render(ctx, f"isolated-{request}", SCENE, server.url, f"isolated-{request}.headers")
        with open(SCENE) as f:
            body = json.dumps(f.read())
        with open(ctx.path("post.lua"), "w") as f:
            f.write(f'wrk.method = "POST"\nwrk.headers["Content-Type"] = "application/json"\nwrk.body = {body}\n')
        log(f"HTTP: {o['alternations']} alternation(s) of bare loop, worker loop and wrk at 1, 2, 8 connections, "
            f"{o['seconds']} s each")
        for a in range(1, o["alternations"] + 1):
            ctx.bench(f"alt-{a}-bare", BENCH + "phongd_bare_loop_bench", "--benchmark_filter=BM_BareFrame")
            ctx.bench(f"alt-{a}-worker", BENCH + "phongd_worker_bench")
            for c in (1, 2, 8):
                mark = server.log_offset()
                _wrk(ctx, f"alt-{a}-wrk-{c}", server, c, o["seconds"], f"alt-{a}-wrk-{c}.txt")
                # The server's own render times of these requests, from its log.
                with open(ctx.path(f"alt-{a}-log-{c}.jsonl"), "w") as f:
                    f.write(server.log_since(mark))
        # Resident memory across many more requests: the count is reached by
        # time, at the rate just measured with 2 connections.
        rate = parse.wrk_report(ctx.read("alt-1-wrk-2.txt"))["rps"]
        memory_seconds = min(MAX_MEMORY_SECONDS, max(2, math.ceil(o["requests"] / max(rate, 1.0))))
        log(f"memory: about {o['requests']} requests ({memory_seconds} s)")
        before = server.status_kib("VmRSS")
        _wrk(ctx, "memory-wrk", server, 2, memory_seconds, "memory-wrk.txt")
        after = server.status_kib("VmRSS")
        with open(ctx.path("memory.txt"), "w") as f:
            f.write(f"{before} {after}\n")


def collect_http(ctx, results):
    with open(ctx.path("info.json")) as f:
        results.add_run("http", "info", ctx.command("server"), {}, info=json.load(f))
    isolated = [parse.response_headers(ctx.read(f"isolated-{n}.headers")) for n in range(1, 13)]
    results.add_run("http", "isolated", ctx.command("isolated-1"), {"server-timing": "ms"},
                    responses=[{"status": s, "fields": f} for s, f in isolated])
    for a in range(1, ctx.options["alternations"] + 1):
        ctx.add_bench(results, "http", f"alt-{a}-bare")
        ctx.add_bench(results, "http", f"alt-{a}-worker")
        for c in (1, 2, 8):
            name = f"alt-{a}-wrk-{c}"
            results.add_run("http", name, ctx.command(name), dict(parse.WRK_UNITS, render_ms="ms"),
                            **parse.wrk_report(ctx.read(name + ".txt")),
                            render_ms=parse.render_durations(ctx.read(f"alt-{a}-log-{c}.jsonl")))
    before, after = map(int, ctx.read("memory.txt").split())
    results.add_run("http", "memory", ctx.command("memory-wrk"), {"rss_before": "KiB", "rss_after": "KiB"},
                    rss_before=before, rss_after=after,
                    requests=parse.wrk_report(ctx.read("memory-wrk.txt"))["requests"])


# ---------------------------------------------------------------- the command line
# Mesa honours MESA_SHADER_CACHE_DIR: a fresh, empty folder per run is a first
# run after installation; one folder filled by an unmeasured run first is
# every later run.
def _time_render(ctx, kind, cache, scene, out):
    start = time.monotonic_ns()
    ctx.run(f"cli-{kind}", ["/usr/bin/time", "-f", "%M", "-o", ctx.path("time.out"), PHONGD, "render", scene,
                            "-o", ctx.path("x.png")], env={"MESA_SHADER_CACHE_DIR": cache})
    wall_us = (time.monotonic_ns() - start) // 1000
    out.write(f"{kind} {wall_us} {ctx.read('time.out').split()[-1]}\n")


def measure_cli(ctx):
    write_scene(ctx.path("large.json"), lambda s: s["image"].update({"width": 4096, "height": 4096}))
    warm = ctx.path("cache-warm")
    ctx.run("cli-fill", [PHONGD, "render", SCENE, "-o", ctx.path("x.png")], env={"MESA_SHADER_CACHE_DIR": warm})
    with open(ctx.path("cli.txt"), "w") as out:
        for run in range(1, ctx.options["cli_runs"] + 1):
            _time_render(ctx, "cold", ctx.path(f"cache-cold-{run}"), SCENE, out)
            _time_render(ctx, "warm", warm, SCENE, out)
        for _ in range(1 if ctx.quick else 3):
            _time_render(ctx, "large", warm, ctx.path("large.json"), out)
    cold = ctx.path("cache-cold-1")
    if not any(files for _, _, files in os.walk(cold)):
        message = "Mesa wrote nothing to MESA_SHADER_CACHE_DIR: the cold runs may have used a warm cache"
        with open(ctx.path("cache-warning.txt"), "w") as f:
            f.write(message + "\n")
        log("warning: " + message)


def collect_cli(ctx, results):
    runs = [[kind, int(wall), int(rss)] for kind, wall, rss in (l.split() for l in ctx.read("cli.txt").splitlines())]
    warning = ctx.read("cache-warning.txt").strip() if os.path.exists(ctx.path("cache-warning.txt")) else None
    results.add_run("cli", "cli", ctx.command("cli-warm"), {"wall": "µs", "max_rss": "KiB"},
                    runs=runs, fields=["kind", "wall", "max_rss"], cache_warning=warning)


# ---------------------------------------------------------------- start-up and a new variant
# What the warm-up buys and costs: a fresh server's time to /v1/ready, and its
# first request of a scene whose programs are not among the six it warms (a
# spot light), with Mesa's shader cache cold (fresh, empty) and warm.
def measure_startup(ctx):
    spot = ctx.path("spot.json")
    write_scene(spot, lambda s: s.update(lights=[{"type": "spot", "position": [2, 2, 2], "direction": [-1, -1, -1],
                                                   "cutoff": 25}]))
    with open(ctx.path("startup.txt"), "w") as out:
        for run in range(1, (1 if ctx.quick else 3) + 1):
            for kind in ("cold", "warm"):
                env = {"MESA_SHADER_CACHE_DIR": ctx.path("cache-serve-warm" if kind == "warm"
                                                         else f"cache-serve-cold-{run}")}
                if kind == "warm" and run == 1:
                    # Fill the warm cache: one unmeasured start and spot-light request.
                    with Server(PHONGD, env=env, log_path=ctx.path("startup.log")) as server:
                        curl_render(ctx, "startup-fill", spot, server.url, "startup-fill.headers")
                began = time.monotonic_ns()
                with Server(PHONGD, env=env, log_path=ctx.path("startup.log")) as server:
                    ready_ms = (time.monotonic_ns() - began) // 1_000_000
                    ctx.note("startup", f"MESA_SHADER_CACHE_DIR=… {server.command}, then one POST of {spot}")
                    curl_render(ctx, "startup-request", spot, server.url, "startup-1.headers")
                first = parse.render_duration(parse.response_headers(ctx.read("startup-1.headers"))[1])
                out.write(f"{kind} {ready_ms} {first}\n")


def collect_startup(ctx, results):
    runs = [[kind, float(ready), float(first)] for kind, ready, first in
            (l.split() for l in ctx.read("startup.txt").splitlines())]
    results.add_run("startup", "startup", ctx.command("startup"), {"ready": "ms", "first_render": "ms"},
                    runs=runs, fields=["kind", "ready", "first_render"])


# ---------------------------------------------------------------- workers × llvmpipe threads
def thread_counts(cores):
    return sorted({0, 1, int(cores)})


def measure_workers(ctx):
    for threads in thread_counts(ctx.options["cores"]):
        for backend in ("egl", "osmesa"):
            ctx.bench(f"workers-{threads}-{backend}", BENCH + "phongd_worker_bench",
                      repetitions=ctx.options["worker_repetitions"],
                      env={"LP_NUM_THREADS": threads, "PHONGD_BACKEND": backend})


def collect_workers(ctx, results):
    for threads in thread_counts(ctx.options["cores"]):
        for backend in ("egl", "osmesa"):
            ctx.add_bench(results, "workers", f"workers-{threads}-{backend}")


# ---------------------------------------------------------------- scripts that print a table
# In a quick run they measure less (PHONGD_BENCH_QUICK): the point is that they still run.
def _quick_env(ctx):
    return {"PHONGD_BENCH_QUICK": 1 if ctx.quick else 0}


def measure_reference_times(ctx):
    ctx.run("reference-times", ["bench/reference_times.sh", "egl"], env=_quick_env(ctx), stdout="reference-times.txt")


def collect_reference_times(ctx, results):
    ctx.add_text(results, "reference-times", "reference-times", "reference-times.txt")


def measure_area_lights(ctx):
    ctx.run("area-light-samples", ["bench/area_light_samples.sh", "egl"], env=_quick_env(ctx),
            stdout="area-light-samples.txt")


def collect_area_lights(ctx, results):
    ctx.add_text(results, "area-lights", "area-light-samples", "area-light-samples.txt")


def measure_budget(ctx):
    ctx.run("budget-calibration", ["bench/budget_calibration.py", "--markdown", "--cache",
                                   ctx.path("budget-calibration.json")], stdout="budget-calibration.txt")
    ctx.run("budget-cost", [BENCH + "phongd_budget_bench", "--repeats", str(1 if ctx.quick else 7)],
            env={"PHONGD_BACKEND": "egl"}, stdout="budget-cost.txt")


def collect_budget(ctx, results):
    ctx.add_text(results, "budget", "budget-calibration", "budget-calibration.txt")
    ctx.add_text(results, "budget", "budget-cost", "budget-cost.txt")


def measure_mesh_file(ctx):
    ctx.run("mesh-file", [BENCH + "phongd_mesh_file_bench", "--repeats", str(1 if ctx.quick else 11),
                          "--backend", "egl"], stdout="mesh-file.txt")


def collect_mesh_file(ctx, results):
    ctx.add_text(results, "mesh-file", "mesh-file", "mesh-file.txt")


def measure_mesh_parse(ctx):
    ctx.run("mesh-parse", [BENCH + "phongd_mesh_parse_bench", "--repeats", str(1 if ctx.quick else 11)],
            stdout="mesh-parse.txt")


def collect_mesh_parse(ctx, results):
    ctx.add_text(results, "mesh-parse", "mesh-parse", "mesh-parse.txt")


def measure_mesh_path(ctx):
    quick = ["--alternations", "1", "--requests", "3"] if ctx.quick else []
    ctx.run("mesh-path-speed", ["bench/mesh_path_speed.py", *quick], stdout="mesh-path-speed.txt")


def collect_mesh_path(ctx, results):
    ctx.add_text(results, "mesh-path", "mesh-path-speed", "mesh-path-speed.txt")


def measure_worst_requests(ctx):
    quick = ["--only", "obj-face-256000", "stacked-200000"] if ctx.quick else []
    ctx.run("worst-requests", ["python3", "bench/worst_requests.py", *quick], stdout="worst-requests.txt")


def collect_worst_requests(ctx, results):
    ctx.add_text(results, "worst-requests", "worst-requests", "worst-requests.txt")


def measure_memory_soak(ctx):
    # Its exit status is its verdict (1: not flat), a figure like the others: recorded, not a failure of the step.
    status = ctx.run("memory-soak", ["python3", "bench/memory_soak.py", "--seconds", "20" if ctx.quick else "600"],
                     stdout="memory-soak.txt", check=False)
    with open(ctx.path("memory-soak.status"), "w") as f:
        f.write(f"{status}\n")


def collect_memory_soak(ctx, results):
    results.add_run("memory-soak", "memory-soak", ctx.command("memory-soak"), {"RSS": "MiB"},
                    text=ctx.read("memory-soak.txt"), flat=int(ctx.read("memory-soak.status")) == 0)


# ---------------------------------------------------------------- the reference through a BVH
# A 101,760-triangle inline UV sphere (level 160 of the tessellation's layout,
# no normals given) in the textbook's place.
def _inline_mesh(scene):
    stacks, slices = 160, 320
    positions, indices = [], []
    for j in range(stacks + 1):
        theta = math.pi * j / stacks
        for i in range(slices + 1):
            phi = 2 * math.pi * i / slices
            positions += [math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)]
    stride = slices + 1
    for j in range(stacks):
        for i in range(slices):
            a = j * stride + i
            below = a + stride
            if j != 0:
                indices += [a, below, a + 1]
            if j != stacks - 1:
                indices += [a + 1, below, below + 1]
    material = scene["objects"][0]["material"]
    scene["objects"] = [{"type": "mesh", "positions": [round(p, 6) for p in positions], "indices": indices,
                         "material": material}]
    scene["render"] = {"shading": "reference", "reference_samples": 1}


def measure_inline_mesh(ctx):
    with open(SCENE) as f:
        scene = json.load(f)
    _inline_mesh(scene)
    with open(ctx.path("inline-mesh.json"), "w") as f:
        json.dump(scene, f, separators=(",", ":"))
    with open(ctx.path("inline-mesh.txt"), "w") as out:
        for _ in range(1 if ctx.quick else 3):
            start = time.monotonic_ns()
            ctx.run("inline-mesh", [PHONGD, "render", ctx.path("inline-mesh.json"), "-o", ctx.path("x.png"), "-v"],
                    env={"MESA_SHADER_CACHE_DIR": ctx.path("cache-warm")}, stderr="inline-mesh.log")
            wall_us = (time.monotonic_ns() - start) // 1000
            draw = re.search(r".*draw ([0-9.]*) ms", ctx.read("inline-mesh.log"))  # phongd -v's "draw N ms"
            out.write(f"{wall_us} {draw.group(1) if draw else ''}\n")


def collect_inline_mesh(ctx, results):
    runs = [list(map(float, l.split())) for l in ctx.read("inline-mesh.txt").splitlines() if len(l.split()) == 2]
    results.add_run("inline-mesh", "inline-mesh", ctx.command("inline-mesh"), {"wall": "µs", "draw": "ms"},
                    runs=runs, fields=["wall", "draw"], json_bytes=os.path.getsize(ctx.path("inline-mesh.json")))


# ---------------------------------------------------------------- scripts that write docs/ themselves
def measure_accuracy(ctx):
    ctx.run("accuracy", ["bench/accuracy_charts.sh", "--no-build", *(["--quick"] if ctx.quick else [])])


def collect_accuracy(ctx, results):
    # The textbook sphere's Pareto front, from the CSV bench/accuracy_charts.sh wrote.
    path = "docs/bench/textbook-sphere.csv"
    if os.path.exists(path):
        with open(path) as f:
            rows = [r for r in csv.DictReader(f) if r["pareto"] == "1"]
        results.add_run("accuracy", "accuracy-front", ctx.command("accuracy"), {"render_ms": "ms",
                        "interior_max": "fraction of 1"}, rows=rows)


def measure_stability(ctx):
    ctx.run("stability", ["bench/stability_catalogue.sh", "--no-build"])


def measure_auto_promise(ctx):
    env = {"PHONGD_BENCH_QUICK": "1"} if ctx.quick else {}
    ctx.run("auto-promise", ["bench/auto_promise.sh", "--cases", "3000", "--cost-scenes", "30"], env=env)


def measure_pictures(ctx):
    ctx.run("pictures", ["python3", "bench/doc_pictures.py"])


def measure_assets(ctx):
    ctx.run("asset-corpus", ["bench/asset_corpus.sh"])
    ctx.run("asset-pictures", ["bench/asset_pictures.sh"])


def collect_nothing(ctx, results):
    """The step wrote its docs itself: the results keep its commands and time only."""


# ---------------------------------------------------------------- containers (podman)
def measure_containers(ctx):
    # A failure of one leaves its block as it was; the other is run all the same.
    failover = ctx.run("containers-failover", ["docker/test/compose_failover.sh", str(ctx.options["seconds"])],
                       stdout="failover.txt", stderr="failover.err", check=False)
    images = ctx.run("containers-images", ["docker/test/image_sizes.sh"], stdout="image-sizes.txt",
                     stderr="image-sizes.err", check=False)
    for name, status in (("failover.txt", failover), ("image-sizes.txt", images)):
        if status != 0:
            os.rename(ctx.path(name), ctx.path(name + ".failed"))
    if failover or images:
        raise StepFailed("docker/test/compose_failover.sh or image_sizes.sh failed (see the raw folder)")


def collect_containers(ctx, results):
    if os.path.exists(ctx.path("failover.txt")):
        # Its output as it prints it, less the expected errors of the replica killed.
        with open(ctx.path("failover.txt")) as f:
            text = "".join(l for l in f if "level=error" not in l)
        results.add_run("containers", "containers-failover", ctx.command("containers-failover"), {}, text=text)
    if os.path.exists(ctx.path("image-sizes.txt")):
        ctx.add_text(results, "containers", "containers-images", "image-sizes.txt")


# ---------------------------------------------------------------- numerical fixes against the build before them
def measure_numeric(ctx):
    baseline = os.environ["PHONGD_BASELINE"]
    ctx.run("numeric-before-after", ["bench/numeric_errors.sh", baseline], stdout="numeric-errors.txt")
    ctx.run("numeric-cost", ["bench/depth_cost.sh", baseline], env=_quick_env(ctx), stdout="depth-cost.txt")


def collect_numeric(ctx, results):
    ctx.add_text(results, "numeric", "numeric-before-after", "numeric-errors.txt")
    ctx.add_text(results, "numeric", "numeric-cost", "depth-cost.txt")


# ---------------------------------------------------------------- the list
def _has(program):
    return lambda: None if any(os.access(os.path.join(d, program), os.X_OK)
                               for d in os.environ.get("PATH", "").split(os.pathsep)) else f"no {program}"


@dataclass
class Step:
    name: str
    what: str
    measure: Callable
    collect: Callable
    writes_docs: bool = False      # writes docs/ itself: skipped by --no-write
    containers: bool = False       # needs podman: skipped by --no-containers
    default: bool = True           # run unless --only names other steps
    unavailable: Callable = lambda: None  # a reason it cannot run here, or None


STEPS = [
    Step("frame", "bare loop (EGL, OSMesa), phongd_render_bench, phongd_specialisation_bench", measure_frame,
         collect_frame),
    Step("http", "phongd serve + wrk at 1, 2, 8 connections, alternated with the bare loop; memory", measure_http,
         collect_http, unavailable=_has("wrk")),
    Step("cli", "phongd render: whole process, shader cache cold and warm", measure_cli, collect_cli),
    Step("startup", "phongd serve start-up, a variant not warmed", measure_startup, collect_startup),
    Step("workers", "phongd_worker_bench: workers × LP_NUM_THREADS, EGL and OSMesa", measure_workers,
         collect_workers),
    Step("reference-times", "bench/reference_times.sh egl", measure_reference_times, collect_reference_times),
    Step("accuracy", "bench/accuracy_charts.sh: charts and CSVs of docs/accuracy.md", measure_accuracy,
         collect_accuracy, writes_docs=True),
    Step("stability", "bench/stability_catalogue.sh: docs/stability.md's table and pictures", measure_stability,
         collect_nothing, writes_docs=True),
    Step("pictures", "bench/doc_pictures.py: every other picture of README.md and docs/", measure_pictures,
         collect_nothing, writes_docs=True),
    Step("assets", "bench/asset_corpus.sh, bench/asset_pictures.sh: docs/assets.md", measure_assets,
         collect_nothing, writes_docs=True),
    Step("area-lights", "bench/area_light_samples.sh egl", measure_area_lights, collect_area_lights),
    Step("budget", "bench/budget_calibration.py, phongd_budget_bench", measure_budget, collect_budget),
    Step("auto-promise", "bench/auto_promise.sh: auto on 3000 fresh random scenes: docs/error-budget.md",
         measure_auto_promise, collect_nothing, writes_docs=True),
    Step("mesh-file", "phongd_mesh_file_bench: a mesh inline, as .glb, .gltf and OBJ", measure_mesh_file,
         collect_mesh_file),
    Step("mesh-path", "bench/mesh_path_speed.py: primitive, inline, .glb, uploaded, served", measure_mesh_path,
         collect_mesh_path),
    Step("mesh-parse", "phongd_mesh_parse_bench: a mesh read as inline JSON and as a .glb, and planned: CPU time",
         measure_mesh_parse, collect_mesh_parse),
    Step("inline-mesh", "the reference through its BVH: a 101,760-triangle inline mesh", measure_inline_mesh,
         collect_inline_mesh),
    Step("worst-requests", "bench/worst_requests.py: docs/hardening.md's table", measure_worst_requests,
         collect_worst_requests),
    Step("containers", "docker/test/compose_failover.sh, image_sizes.sh: docs/containers.md", measure_containers,
         collect_containers, containers=True, unavailable=_has("podman-compose")),
    Step("numeric", "bench/numeric_errors.sh, depth_cost.sh against PHONGD_BASELINE: docs/stability.md",
         measure_numeric, collect_numeric,
         unavailable=lambda: None if os.environ.get("PHONGD_BASELINE") else "PHONGD_BASELINE not set"),
    Step("memory-soak", "bench/memory_soak.py: resident memory under a varied mix (10 min; only with --only)",
         measure_memory_soak, collect_memory_soak, default=False),
]

BY_NAME = {s.name: s for s in STEPS}
