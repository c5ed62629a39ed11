"""Raw outputs into plain data: Google Benchmark JSON, wrk's report, curl's
response headers, phongd's JSON log. Nothing here runs anything or writes."""
import json, re

# The fields of a Google Benchmark entry that the figures read; the counters a
# benchmark sets (readback_ms, png_bytes, …) are kept whatever their names.
_BENCHMARK_DROPPED = {"family_index", "per_family_instance_index", "repetition_index", "threads", "iterations",
                      "repetitions"}


def benchmark_entries(text):
    """The entries of one `--benchmark_format=json` output, without the context block."""
    return [{k: v for k, v in b.items() if k not in _BENCHMARK_DROPPED} for b in json.loads(text)["benchmarks"]]


_WRK_UNIT_MS = {"us": 1e-3, "ms": 1.0, "s": 1e3, "m": 6e4}


def wrk_report(text):
    """requests/s, p50 and p99 in ms, requests served, bad answers (non-2xx or socket errors) of one wrk --latency run."""

    def latency(percent):
        m = re.search(rf"^\s*{percent}%\s+([0-9.]+)(us|ms|s|m)\s*$", text, re.M)
        return float(m.group(1)) * _WRK_UNIT_MS[m.group(2)] if m else None

    rps = re.search(r"^Requests/sec:\s+([0-9.]+)", text, re.M)
    count = re.search(r"^\s*(\d+) requests in", text, re.M)
    bad = re.search(r"Non-2xx or 3xx responses:\s+(\d+)", text)
    errors = re.search(r"Socket errors: connect (\d+), read (\d+), write (\d+), timeout (\d+)", text)
    return {"rps": float(rps.group(1)) if rps else None, "p50": latency(50), "p99": latency(99),
            "requests": int(count.group(1)) if count else 0,
            "bad": (int(bad.group(1)) if bad else 0) + (sum(map(int, errors.groups())) if errors else 0)}


WRK_UNITS = {"rps": "requests/s", "p50": "ms", "p99": "ms", "requests": "requests", "bad": "requests"}


def render_durations(log_text):
    """The Server-Timing render;dur (ms) of every /v1/render line of a phongd log."""
    durations = []
    for line in log_text.splitlines():
        try:
            event = json.loads(line)
        except ValueError:
            continue
        if not isinstance(event, dict):
            continue
        m = re.search(r"render;dur=([0-9.]+)", event.get("timing", ""))
        if m and event.get("path") == "/v1/render":
            durations.append(float(m.group(1)))
    return durations


def response_headers(text):
    """(status line, {lower-case name: value}) of curl -D output."""
    lines = text.replace("\r", "").splitlines()
    fields = {l.split(":", 1)[0].lower(): l.split(":", 1)[1].strip() for l in lines[1:] if ":" in l}
    return lines[0], fields


def render_duration(fields):
    """The render;dur of one response's Server-Timing, in ms, or None."""
    m = re.search(r"render;dur=([0-9.]+)", fields.get("server-timing", ""))
    return float(m.group(1)) if m else None
