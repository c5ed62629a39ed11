"""The render step: a results file into the docs' text. It reads the results
and nothing else (no clock, no machine, no environment), so the same results
give the same docs, byte for byte.

    texts(results) -> ({(file, block): text}, speed_md or None, {what: why skipped})

A block is a function of the results; one whose runs are missing (its step
did not run) raises MissingRun and is skipped, the docs keeping what they had.
BLOCKS at the end lists each block with its file and marker."""
import re, statistics

from .results import MissingRun

QUICK_NOTE = "<!-- bench/figures.sh --quick: a smoke run, not figures to publish -->\n"


# ---------------------------------------------------------------- numbers
def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def ms(value, digits=2):
    return "–" if value is None else f"{value:.{digits}f} ms"


def ratio(a, b):
    return "–" if a is None or not b else f"{a / b:.2f}"


def grouped(n):
    return f"{int(round(n)):,}"


# ---------------------------------------------------------------- Google Benchmark entries
def bench_runs(entries, pattern):
    """The entries whose run_name matches pattern."""
    return [b for b in entries if re.search(pattern, b["run_name"])]


def bench_value(entries, pattern, field):
    """The median of field: the median aggregate when there are repetitions, else the one run."""
    runs = bench_runs(entries, pattern)
    medians = [b for b in runs if b.get("aggregate_name") == "median"]
    if medians:
        return medians[0].get(field)
    return median([b.get(field) for b in runs if b.get("run_type", "iteration") == "iteration"])


def bench_entries(entries, pattern):
    """One entry per matching benchmark, in run order: its median aggregate, or its one run."""
    chosen = {}
    for b in bench_runs(entries, pattern):
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        chosen.setdefault(b["run_name"], b)
    return list(chosen.values())


def bench_label(entries, pattern):
    runs = bench_runs(entries, pattern)
    return runs[0].get("label", "") if runs else ""


class Figures:
    """The results, with the lookups every block shares."""

    def __init__(self, results):
        self.results = results
        options = results.options
        self.quick = bool(options["quick"])
        self.seconds = options["seconds"]
        self.alternations = int(options["alternations"])
        self.repetitions = options["repetitions"]
        self.worker_repetitions = options["worker_repetitions"]
        self.cpus = int(results.machine["cores"])
        self.commit = results["commit_short"]
        self.stamp = f"`bench/figures.sh` at commit {self.commit} ({results['tree']})"
        self.mode = (f"**A `--quick` smoke run** ({self.alternations} alternation, {self.seconds} s per wrk run, "
                     f"{self.repetitions} repetition): it checks the script, its figures are not for quoting.\n\n"
                     if self.quick else "")

    def entries(self, run):
        return self.results.run(run)["entries"]

    def run(self, run):
        return self.results.run(run)

    def text(self, run):
        return self.results.run(run)["text"]

    @property
    def info(self):
        """phongd's /v1/info: the http step's, else the one read when measuring began."""
        if self.results.has("info") or "phongd_info" not in self.results.machine:
            return self.run("info")["info"]
        return self.results.machine["phongd_info"]

    @property
    def gl(self):
        return self.info.get("gl", {})


# ---------------------------------------------------------------- the frame
# BM_BareDrawReadback itself, not BM_BareDrawReadbackLights/N: with one
# repetition there is no median aggregate to pick first, and a bare prefix
# would take the median over all four benchmarks.
BARE_DRAW = r"^BM_BareDrawReadback(/|$)"


def frame(f):
    rows = {}
    for backend in ("egl", "osmesa"):
        bare = f.entries(f"bare-{backend}")
        rows[backend] = {
            "bare_draw": bench_value(bare, BARE_DRAW, "real_time"),
            "bare_draw_cpu": bench_value(bare, BARE_DRAW, "cpu_time"),
            "bare_frame_cpu": bench_value(bare, r"^BM_BareFrame/.*threads:1$", "cpu_time"),
            "bare_frame": bench_value(bare, r"^BM_BareFrame/.*threads:1$", "real_time"),
            "bare_rate_1": bench_value(bare, r"^BM_BareFrame/.*threads:1$", "items_per_second"),
            "bare_rate_2": bench_value(bare, r"^BM_BareFrame/.*threads:2$", "items_per_second"),
            "difference": bench_value(bare, BARE_DRAW, "max_diff_vs_phongd"),
            "differing": bench_value(bare, BARE_DRAW, "pixels_differing"),
            "triangles": bench_value(bare, BARE_DRAW, "triangles"),
            "level": bench_value(bare, BARE_DRAW, "tessellation_level"),
            "first_frame": bench_value(bare, BARE_DRAW, "first_frame_ms"),
        }
    render = f.entries("render")
    for backend, arg in (("egl", 0), ("osmesa", 1)):
        rows[backend]["draw"] = bench_value(render, rf"^BM_DrawReadback/{arg}(/|$)", "real_time")
        rows[backend]["readback"] = bench_value(render, rf"^BM_DrawReadback/{arg}(/|$)", "readback_ms")
        rows[backend]["draw_cpu"] = bench_value(render, rf"^BM_DrawReadback/{arg}(/|$)", "cpu_time")
        rows[backend]["frame"] = bench_value(render, rf"^BM_Frame/{arg}(/|$)", "real_time")
        rows[backend]["frame_cpu"] = bench_value(render, rf"^BM_Frame/{arg}(/|$)", "cpu_time")
    encode = bench_value(render, r"^BM_EncodePng(/|$)", "real_time")
    libpng = bench_value(render, r"^BM_EncodePngLibpngBaseline", "real_time")
    e, o = rows["egl"], rows["osmesa"]

    table = f"""| the textbook sphere, 512×512 | EGL | ÷ bare | OSMesa | ÷ bare |
|---|---|---|---|---|
| bare loop: draw + readback | {ms(e['bare_draw'])} (CPU {ms(e['bare_draw_cpu'])}) | 1 | {ms(o['bare_draw'])} (CPU {ms(o['bare_draw_cpu'])}) | 1 |
| phongd: draw + readback | {ms(e['draw'])} (readback {ms(e['readback'])}; CPU {ms(e['draw_cpu'])}) | {ratio(e['draw'], e['bare_draw'])} (CPU {ratio(e['draw_cpu'], e['bare_draw_cpu'])}) | {ms(o['draw'])} ({ms(o['readback'])}; CPU {ms(o['draw_cpu'])}) | {ratio(o['draw'], o['bare_draw'])} (CPU {ratio(o['draw_cpu'], o['bare_draw_cpu'])}) |
| bare loop: whole frame (+ plain libpng) | {ms(e['bare_frame'])} (CPU {ms(e['bare_frame_cpu'])}) | 1 | {ms(o['bare_frame'])} (CPU {ms(o['bare_frame_cpu'])}) | 1 |
| phongd: whole frame (+ its PNG writer) | {ms(e['frame'])} (CPU {ms(e['frame_cpu'])}) | {ratio(e['frame'], e['bare_frame'])}; {ratio(e['frame'], e['bare_draw'])} of the bare draw + readback | {ms(o['frame'])} (CPU {ms(o['frame_cpu'])}) | {ratio(o['frame'], o['bare_frame'])}; {ratio(o['frame'], o['bare_draw'])} |

Times are wall-clock, one thread drawing; CPU is the whole process's CPU time a frame, llvmpipe's
rasterizer threads included. PNG encode alone (RGB, Sub filter): phongd's writer (libdeflate level 2)
{ms(encode)}, plain libpng (zlib level 1) {ms(libpng)} ({ratio(encode, libpng)}×)."""

    method = (f"`build/bench/phongd_render_bench` beside `build/bench/phongd_bare_loop_bench` (the same frame by a "
              f"hand-written GL loop: one program, one framebuffer, glReadPixels, plain libpng), "
              f"median of {f.repetitions}, one thread. The bare frame is phongd's to within "
              f"{int(e['difference'] or 0)}/255 (EGL) and {int(o['difference'] or 0)}/255 (OSMesa), "
              f"{int(e['differing'] or 0)} and {int(o['differing'] or 0)} pixels differing; both draw the same "
              f"{grouped(e['triangles'] or 0)} triangles (level {int(e['level'] or 0)}).")
    return {"table": table, "method": method, "egl": e, "osmesa": o, "encode": encode, "libpng": libpng,
            "osmesa_renderer": bench_label(f.entries("bare-osmesa"), BARE_DRAW)}


# ---------------------------------------------------------------- HTTP
def http(f):
    alternation_rows = []
    for a in range(1, f.alternations + 1):
        bare, worker = f.entries(f"alt-{a}-bare"), f.entries(f"alt-{a}-worker")
        row = {"bare1": bench_value(bare, r"threads:1$", "items_per_second"),
               "bare2": bench_value(bare, r"threads:2$", "items_per_second"),
               "worker1": bench_value(worker, r"threads:1$", "items_per_second"),
               "worker2": bench_value(worker, r"threads:2$", "items_per_second")}
        for c in (1, 2, 8):
            result = dict(f.run(f"alt-{a}-wrk-{c}"))
            result["ratio"] = result["rps"] / row["bare1" if c == 1 else "bare2"] if result["rps"] else None
            result["render"] = result["render_ms"]
            row[c] = result
        alternation_rows.append(row)

    def alt_median(key, field=None):
        return median([(r[key][field] if field else r[key]) for r in alternation_rows])

    bad_answers = sum(r[c]["bad"] for r in alternation_rows for c in (1, 2, 8))
    table = f"""| | requests/s | p50 | p99 | ÷ bare loop |
|---|---|---|---|---|
| bare loop, 1 thread | {alt_median('bare1'):.1f} | | | |
| bare loop, 2 threads | {alt_median('bare2'):.1f} | | | |
| phongd worker loop (no HTTP), 1 worker | {alt_median('worker1'):.1f} | | | {ratio(alt_median('worker1'), alt_median('bare1'))} |
| phongd worker loop (no HTTP), 2 workers | {alt_median('worker2'):.1f} | | | {ratio(alt_median('worker2'), alt_median('bare2'))} |
"""
    for c in (1, 2, 8):
        table += (f"| {c} connection{'s' if c > 1 else ''} | {alt_median(c, 'rps'):.1f} | {ms(alt_median(c, 'p50'), 1)} | "
                  f"{ms(alt_median(c, 'p99'), 1)} | {alt_median(c, 'ratio'):.2f}{' (of 1 thread)' if c == 1 else ''} |\n")
    under_load = median([d for r in alternation_rows for d in r[2]["render"]])
    info, gl = f.info, f.gl
    method = (f"`phongd serve` on 127.0.0.1 ({info.get('workers')} workers, {gl.get('renderer', '?')} through "
              f"{info.get('backend', '?')}, the image cache off: `--cache-bytes 0`), wrk POSTing the textbook sphere "
              f"to `/v1/render` for {f.seconds} s per run; "
              f"{f.alternations} alternation{'s' if f.alternations > 1 else ''} of the bare loop "
              f"(`phongd_bare_loop_bench`, 1 thread for the 1-connection row, 2 for the others), phongd's worker loop "
              f"(`phongd_worker_bench`: render + encode, no HTTP) and wrk at 1, 2 and 8 connections; medians of the "
              f"alternations, the ratio being the median of each alternation's own ratio."
              + (f" **{bad_answers} requests failed.**" if bad_answers else ""))

    memory = f.run("memory")
    rss_before, rss_after = memory["rss_before"], memory["rss_after"]
    memory_line = (f"Resident memory of the server across {grouped(memory['requests'])} further requests: "
                   f"{grouped(rss_before)} KiB before, {grouped(rss_after)} KiB after "
                   f"({100.0 * (rss_after - rss_before) / rss_before:+.1f} %).")
    return {"table": table, "method": method, "under_load": under_load, "memory_line": memory_line}


def server_timing(f):
    """The README's Server-Timing example: the 12th request of a fresh server, and the isolated range."""
    responses = f.run("isolated")["responses"]
    status, fields = responses[11]["status"], responses[11]["fields"]
    isolated = []
    for response in responses[1:12]:
        m = re.search(r"render;dur=([0-9.]+)", response["fields"].get("server-timing", ""))
        if m:
            isolated.append(float(m.group(1)))
    under_load = http(f)["under_load"]
    text = f"""    {status}
    Content-Type: {fields.get('content-type', '')}
    Server-Timing: {fields.get('server-timing', '')}
    X-Request-Id: {fields.get('x-request-id', '')}

(the 12th request of a fresh server, one at a time: an isolated frame renders in
{min(isolated):.0f}–{max(isolated):.0f} ms here; back to back under load, in about {under_load:.0f} ms — see "Measured")"""
    return {"text": text, "isolated": isolated}


# ---------------------------------------------------------------- the command line
def cli(f):
    record = f.run("cli")
    runs = {}
    for kind, wall_us, rss_kib in record["runs"]:
        runs.setdefault(kind, []).append((int(wall_us) / 1000.0, int(rss_kib)))

    def row(kind):
        found = runs.get(kind, [])
        rss = [r for _, r in found]
        return ((f"{median([w for w, _ in found]):.0f} ms", f"{min(rss) / 1024:.0f}–{max(rss) / 1024:.0f} MB")
                if found else ("–", "–"))

    warning = f"\n\n**{record['cache_warning']}.**" if record.get("cache_warning") else ""
    table = f"""| `phongd render` | whole process, median of {len(runs.get('warm', []))} | peak resident memory |
|---|---|---|
| the textbook sphere, Mesa's shader cache warm | {row('warm')[0]} | {row('warm')[1]} |
| the textbook sphere, shader cache cold (fresh and empty) | {row('cold')[0]} | {row('cold')[1]} |
| the same scene at 4096×4096, cache warm | {row('large')[0]} (of {len(runs.get('large', []))}) | {row('large')[1]} |{warning}"""
    method = ("`build/phongd render docs/textbook-sphere.json -o x.png`, timed from outside (`date +%s%N`, "
              "peak RSS by `/usr/bin/time`), cold and warm runs alternated; cold: a fresh, empty "
              "`MESA_SHADER_CACHE_DIR` per run, as the first run after installation; warm: one filled beforehand. "
              "Most of the memory is Mesa and LLVM themselves (OpenImageIO is not loaded for a PNG).")
    return {"table": table, "method": method}


# ---------------------------------------------------------------- start-up
def startup(f):
    runs = {}
    for kind, ready, first in f.run("startup")["runs"]:
        runs.setdefault(kind, []).append((float(ready), float(first)))

    def row(kind):
        found = runs.get(kind, [])
        return [median([r[i] for r in found]) for i in range(2)] if found else [None] * 2

    table = "| Mesa's shader cache | start to `/v1/ready` | first spot-light request, render |\n|---|---|---|\n"
    for kind, label in (("cold", "cold (fresh, empty)"), ("warm", "warm")):
        ready, first = row(kind)
        table += f"| {label} | {ms(ready, 0)} | {ms(first, 1)} |\n"
    method = (f"`phongd serve` started afresh ({f.info.get('workers')} workers, each warming its six programs), "
              f"timed from launch to the first 200 of `/v1/ready`, then one POST of the textbook sphere lit by a spot "
              f"light instead (a variant no worker warms: the worker compiles it then), its `Server-Timing: render`; "
              f"median of {len(runs.get('warm', []))}, cold and warm alternated.")
    return {"table": table, "method": method}


# ---------------------------------------------------------------- workers × llvmpipe threads
def workers(f):
    table = "| workers × `LP_NUM_THREADS` | EGL | OSMesa |\n|---|---|---|\n"
    for count in (1, 2):
        for threads in sorted({0, 1, f.cpus}):
            values = []
            for backend in ("egl", "osmesa"):
                v = bench_value(f.entries(f"workers-{threads}-{backend}"), rf"threads:{count}$", "items_per_second")
                values.append("–" if v is None else f"{v:.0f}")
            note = (" (rasterize on the worker's thread)" if threads == 0 else
                    (" (the default)" if count == f.cpus and threads == f.cpus else ""))
            table += f"| {count} × {threads}{note} | {values[0]} | {values[1]} |\n"
    method = (f"`build/bench/phongd_worker_bench` (render + PNG encode of the textbook sphere, frames/s over all "
              f"workers, median of {f.worker_repetitions}), `LP_NUM_THREADS` and `PHONGD_BACKEND` set for each run.")
    return {"table": table, "method": method}


# ---------------------------------------------------------------- specialised programs, the cost of a light
def specialisation(f):
    special = f.entries("specialisation")
    bare_draw = frame(f)["egl"]["bare_draw"]
    table = ("| scene (draw + readback) | general program | specialised | general ÷ specialised | specialised ÷ bare |\n"
             "|---|---|---|---|---|\n")
    for b in bench_entries(special, r"^specialised/"):
        name = b["run_name"].split("/")[1]
        general = bench_value(special, rf"^general/{re.escape(name)}(/|$)", "real_time")
        specialised = b["real_time"]
        versus_bare = ratio(specialised, bare_draw) if name == "textbook" else ""
        table += (f"| {name.replace('_', ' ')} | {ms(general)} | {ms(specialised)} | {ratio(general, specialised)} | "
                  f"{versus_bare} |\n")
    method = (f"`build/bench/phongd_specialisation_bench` (the textbook sphere and variations of it, each "
              f"drawn with the programs specialised to it and with the general program, nothing culled; "
              f"`docs/programs.md` says what differs), {f.gl.get('renderer', '?')} through the default "
              f"backend, median of {f.repetitions}; the textbook row is also divided by the bare loop's "
              f"draw + readback (EGL) of the same run.")

    # The same ring of point lights on both sides (bench::ringOfPointLights).
    bare = f.entries("bare-egl")
    light_rows = {}
    for count in (1, 4, 16):
        light_rows[count] = (bench_value(bare, rf"^BM_BareDrawReadbackLights/{count}(/|$)", "real_time"),
                             bench_value(special, rf"^specialised/point_lights_{count}(/|$)", "real_time"),
                             bench_value(special, rf"^general/point_lights_{count}(/|$)", "real_time"))

    def per_light(column, more):
        low, high = light_rows[1][column], light_rows[more][column]
        return None if low is None or high is None else (high - low) / (more - 1)

    lights = "| point lights (draw + readback) | bare loop | phongd, specialised | ÷ bare | phongd, general |\n|---|---|---|---|---|\n"
    for count, (bare_ms, special_ms, general_ms) in light_rows.items():
        lights += f"| {count} | {ms(bare_ms)} | {ms(special_ms)} | {ratio(special_ms, bare_ms)} | {ms(general_ms)} |\n"
    for more in (4, 16):
        b, p, g = per_light(0, more), per_light(1, more), per_light(2, more)
        lights += f"| each light past the first, 1 → {more} | {ms(b)} | {ms(p)} | {ratio(p, b)} | {ms(g)} |\n"
    lights_method = ("`BM_BareDrawReadbackLights` of `build/bench/phongd_bare_loop_bench` (EGL: the bare loop compiled "
                     "for 1, 4 or 16 point lights) beside `point_lights_N` of `build/bench/phongd_specialisation_bench`: "
                     f"the same ring of N lights sharing the textbook light's intensity, median of {f.repetitions}.")
    return {"table": table, "method": method, "lights": lights, "lights_method": lights_method}


# ---------------------------------------------------------------- PNG settings
def png_settings(f):
    render = f.entries("render")
    encode = bench_value(render, r"^BM_EncodePng(/|$)", "real_time")
    libpng = bench_value(render, r"^BM_EncodePngLibpngBaseline", "real_time")
    encode_bytes = bench_value(render, r"^BM_EncodePng(/|$)", "png_bytes")
    libpng_bytes = bench_value(render, r"^BM_EncodePngLibpngBaseline", "png_bytes")
    table = f"""| encoder | encode | bytes |
|---|---|---|
| phongd's PngWriter: libdeflate level 2, Sub (served) | {ms(encode)} | {grouped(encode_bytes or 0)} |
| plain libpng: zlib level 1, Sub (`BM_EncodePngLibpngBaseline`) | {ms(libpng)} | {grouped(libpng_bytes or 0)} |

| libdeflate level | None | Sub | Up |
|---|---|---|---|
"""
    sweep = {}
    for b in bench_entries(render, r"^BM_PngWriterSettings/"):
        m = re.search(r"filter:(\d+)/level:(\d+)", b["run_name"])
        if m:
            sweep[(int(m.group(1)), int(m.group(2)))] = b
    for level in sorted({level for _, level in sweep}):
        cells = []
        for png_filter in (0, 1, 2):
            b = sweep.get((png_filter, level))
            cells.append("–" if b is None else f"{b['real_time']:.2f} ms, {grouped(b.get('png_bytes', 0))} B")
        table += f"| {level}{' (served: Sub)' if level == 2 else ''} | " + " | ".join(cells) + " |\n"
    method = (f"`BM_EncodePng`, `BM_EncodePngLibpngBaseline` and the filter × level sweep `BM_PngWriterSettings` of "
              f"`build/bench/phongd_render_bench`, the textbook sphere at 512×512, median of {f.repetitions}.")
    return {"table": table, "method": method}


# ---------------------------------------------------------------- the docs' tables
def reference_times(f):
    lines = [l for l in f.text("reference-times").splitlines() if l.startswith("reference")]
    text = "\n".join(f"- {l}" for l in lines)
    mesh = f.run("inline-mesh")
    runs = [tuple(r) for r in mesh["runs"]]
    if runs:
        text += (f"\n- a 101,760-triangle inline mesh (a UV sphere, normals computed), 512×512, 1 ray per\n"
                 f"  pixel, through its BVH: {median([d for _, d in runs]):.0f} ms of ray casting, "
                 f"{median([w for w, _ in runs]) / 1e6:.2f} s for the whole `phongd render`\n"
                 f"  including parsing {mesh['json_bytes'] / 1e6:.1f} MB of JSON (median of {len(runs)}).")
    return text


def accuracy_table(f):
    if not f.results.has("accuracy-front"):
        return "(bench/accuracy_charts.sh did not run: --no-write)"
    rows = f.run("accuracy-front")["rows"]
    return "| method | level | triangles | render ms | interior max |\n|---|---|---|---|---|\n" + "\n".join(
        "| %s | %s | %s | %.2f | %.2f/255 |" % (r["method"], r["level"] if r["method"] != "auto" else
                                                r["plan"].split("objects=")[-1] + " (auto, " + r["budget"] + ")",
                                                r["triangles"], float(r["render_ms"]), 255 * float(r["interior_max"]))
        for r in sorted(rows, key=lambda r: float(r["render_ms"])))


def area_light_samples(f):
    return "\n".join(l for l in f.text("area-light-samples").splitlines() if l.startswith("|"))


def mesh_file_speed(f):
    lines = f.text("mesh-file").splitlines()
    return (next((l for l in lines if "triangles" in l), "") + f" (`phongd_mesh_file_bench` at {f.commit}):\n\n" +
            "\n".join(l for l in lines if l.startswith("|")))


def budget_calibration(f):
    return f"`bench/budget_calibration.py --markdown` at {f.commit}:\n\n" + f.text("budget-calibration").rstrip("\n")


def budget_cost(f):
    return (f"`build/bench/phongd_budget_bench --repeats {1 if f.quick else 7}` at {f.commit}, EGL on "
            f"{f.gl.get('renderer', '?')} (ms: draw + readback, median):\n\n" + f.text("budget-cost").rstrip("\n"))


def measured(f):
    """README.md's "Measured" section."""
    fr, h, c = frame(f), http(f), cli(f)
    return f"""{f.mode}Generated by {f.stamp} on this {f.cpus}-core machine ({f.gl.get('renderer', '?')}); every
figure, with how each was taken: [docs/speed.md](docs/speed.md). Each ratio divides by the bare
hand-written GL loop of the same frame, measured in the same run.

{fr['table']}

{c['table']}

Under load (loopback, wrk, `/v1/render` of the textbook sphere, {f.info.get('workers')} workers, {f.seconds} s a run, median of {f.alternations}):

{h['table']}
{h['memory_line']}"""


def containers_failover(f):
    text = f.text("containers-failover")
    return "```\n" + text + ("" if text.endswith("\n") or not text else "\n") + "```"


def containers_images(f):
    return f.text("containers-images")


def numeric_before_after(f):
    return f.text("numeric-before-after") + f"\nMeasured at commit {f.commit}."


def numeric_cost(f):
    text = f.text("numeric-cost")
    return ("```\n" + text + ("" if text.endswith("\n") or not text else "\n") + "```\n\n"
            f"Measured at commit {f.commit} by `bench/depth_cost.sh`.")


def worst_requests(f):
    return f.text("worst-requests")


def mesh_parse(f):
    """phongd_mesh_parse_bench's tables, with the line that names the mesh."""
    lines = f.text("mesh-parse").splitlines()
    return (f"`build/bench/phongd_mesh_parse_bench --repeats {1 if f.quick else 11}` at {f.commit}: " +
            next((l for l in lines if "triangles" in l), "") + ".\n\n" +
            "\n".join(l if l.startswith("|") else "" for l in lines[1:]).strip("\n") + "\n")


# ---------------------------------------------------------------- docs/speed.md, whole
def speed_md(f):
    fr, h, c, st, w = frame(f), http(f), cli(f), startup(f), workers(f)
    sp, png, timing = specialisation(f), png_settings(f), server_timing(f)
    e, o, gl, info = fr["egl"], fr["osmesa"], f.gl, f.info
    elapsed = int(f.results["elapsed_s"])
    isolated = timing["isolated"]
    draws = 3 if f.quick else 15  # the scripts' --repeat
    return f"""# Speed figures

<!-- Generated by bench/figures.sh: do not edit, run it again. -->
{f.mode}Generated by {f.stamp}, in one run of {elapsed // 60} min {elapsed % 60} s, on this machine:
{f.results.machine['cpu_model']}, {f.cpus} cores; GL_RENDERER {gl.get('renderer', '?')} ({gl.get('version', '?')}) through
{info.get('backend', '?')}, and {fr['osmesa_renderer'] or '?'} through OSMesa.

The baseline of every ratio is the bare loop, `bench/BareLoopBench.cpp`: the textbook frame by a
hand-written GL 3.3 loop (one program, the same {grouped(e['triangles'] or 0)}-triangle sphere, one RGBA8
framebuffer, glFinish, glReadPixels, plain libpng), measured in the same run as the figure it divides.

## The frame, stage by stage

{fr['method']}

{fr['table']}

The bare loop's first frame on a fresh context, with an empty shader cache (compile, link, llvmpipe's
JIT, draw): {ms(e['first_frame'], 0)} (EGL), {ms(o['first_frame'], 0)} (OSMesa). Its steady rate, frames/s:
{e['bare_rate_1']:.1f} with 1 thread and {e['bare_rate_2']:.1f} with 2 (EGL); {o['bare_rate_1']:.1f} and
{o['bare_rate_2']:.1f} (OSMesa).

## Under HTTP load

{h['method']}

{h['table']}
{h['memory_line']}

The server's own render time (`Server-Timing: render`) under 2 connections, median: {ms(h['under_load'], 1)};
isolated (requests 2–12 of a fresh server, one at a time): {min(isolated):.1f}–{max(isolated):.1f} ms.
The 12th:

{timing['text'].split(chr(10) + chr(10))[0]}

## The command line

{c['method']}

{c['table']}

## Specialised programs

{sp['method']}

{sp['table']}
### The cost of a light

{sp['lights_method']}

{sp['lights']}
## Start-up, and a program not warmed

{st['method']}

{st['table']}
## Render workers × llvmpipe threads

{w['method']}

{w['table']}
## PNG settings

{png['method']}

{png['table']}
## The textbook sphere by method and tessellation

The Pareto front of `bench/accuracy_charts.sh` (`phongd bench`, EGL; its chart and every
run are in [accuracy.md](accuracy.md)), fastest first:

{accuracy_table(f)}

The reference ray caster itself:

{reference_times(f)}

## Area-light samples

`bench/area_light_samples.sh egl` (render time: median of {draws} draws + readbacks).

{area_light_samples(f)}

## The mesh path against the primitive path

<!-- figures:mesh-path-speed:begin -->
{f.text('mesh-path-speed')}<!-- figures:mesh-path-speed:end -->

Where the time goes (`perf record` of the server while each form is sent, and the server CPU
column): the primitive's CPU is mostly llvmpipe's rasteriser threads, then the render
worker's draw calls and the PNG encoding. A mesh uploaded once (`PUT /v1/meshes`) costs about
the same: its request is a 403-byte scene, its GL buffers are the mesh cache's, and the planner
takes its facts (normal turn, longest edge, area, and the pixels it covered in this view) from
the mesh-facts cache instead of walking its triangles. A `.glb` sent with each scene adds
cpp-httplib's reading of the multipart body (its search for the parts' boundary, byte by
byte, the largest share), one SHA-256 pass over the file's bytes for the scene's digest (a
file sent again keeps the content digest its mesh had then), and tinygltf's reading of it
(below); a node that leaves its mesh in place costs no transform of each vertex. An inline
mesh adds the reading of its decimal numbers, the most of any form, and one SHA-256 pass over
its arrays (the scene's digest and the mesh's content digest share it); where cores are idle,
its long arrays are read, and hashed, side by side on helper threads, and on a busy machine
on the request's thread alone. Either body is received straight into cpp-httplib's buffer.
The wall-time ratios move with the machine's load far more than the CPU ratios:
on a busy machine a request's wall time is mostly a wait for a core.

The same mesh read alone, and a frame of a larger one planned, in CPU time (all its threads): the JSON by
nlohmann's reader alone, and with its long number arrays read ahead; the whole `parseScene`
(its depth check, the arrays' conversion and the mesh's digest besides); `loadGltf` of the
same mesh as a `.glb`; `planFrame` with the mesh not seen before (its facts measured) and seen
before (its facts kept).

{mesh_parse(f)}"""


# ---------------------------------------------------------------- the blocks
# (file, marker tag, text). The tag is what the markers say: <!-- TAG:begin -->
# and <!-- TAG:end -->.
BLOCKS = [
    ("README.md", "figures", measured),
    ("README.md", "figures:server-timing", lambda f: server_timing(f)["text"]),
    ("README.md", "figures:workers", lambda f: workers(f)["table"].rstrip("\n")),
    ("docs/accuracy.md", "figures:reference-times", reference_times),
    ("docs/lights.md", "figures:area-light-samples", area_light_samples),
    ("docs/scene-format.md", "figures:png-settings", lambda f: png_settings(f)["table"].rstrip("\n")),
    ("docs/scene-format.md", "figures:mesh-file-speed", mesh_file_speed),
    ("docs/error-budget.md", "figures:budget-calibration", budget_calibration),
    ("docs/error-budget.md", "figures:budget-cost", budget_cost),
    ("docs/hardening.md", "worst-requests", worst_requests),
    ("docs/containers.md", "figures:containers-failover", containers_failover),
    ("docs/containers.md", "figures:containers-images", containers_images),
    ("docs/stability.md", "figures:numeric-before-after", numeric_before_after),
    ("docs/stability.md", "figures:numeric-cost", numeric_cost),
]

# Blocks whose text comes from a script's own output, written as it is even in
# a quick run (the script says what it measured).
_AS_PRINTED = {"figures:containers-failover", "figures:containers-images", "figures:numeric-before-after",
               "figures:numeric-cost"}


def texts(results):
    """({(file, tag): block text}, docs/speed.md's text or None, {what: why skipped})."""
    f = Figures(results)
    blocks, skipped = {}, {}
    for path, tag, make in BLOCKS:
        try:
            text = make(f)
        except MissingRun as missing:
            skipped[f"{path} {tag}"] = f"needs the run {missing.run!r}"
            continue
        if f.quick and tag != "figures" and tag not in _AS_PRINTED:  # that one says so in its text already
            text = QUICK_NOTE + text
        blocks[(path, tag)] = text.rstrip("\n") + "\n"
    try:
        speed = speed_md(f)
    except MissingRun as missing:
        speed = None
        skipped["docs/speed.md"] = f"needs the run {missing.run!r}"
    return blocks, speed, skipped
