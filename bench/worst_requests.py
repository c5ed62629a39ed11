#!/usr/bin/env python3
"""The worst requests we can construct under the default limits, each against
a fresh `phongd serve` (default options but 1 render worker) on loopback: how
long its answer took, how long the worker went on after the deadline, the
server's peak resident memory above its idle peak, and what /v1/health and
/v1/ready said meanwhile (polled every 100 ms). Prints a Markdown table
(docs/hardening.md).

  bench/worst_requests.py [--binary build/phongd] [--only NAME ...] [--deadlines-ms MS ...]

Only 127.0.0.1 is contacted."""
import argparse, json, math, os, socket, sys, threading, time, urllib.error, urllib.request

from figures.server import Server as PhongdServer

PROBE = b'{"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]}'
DEADLINE_S = 10.0  # --deadline-ms's default


def circle_face(n):
    lines = [f"v {math.cos(2 * math.pi * i / n):.6f} {math.sin(2 * math.pi * i / n):.6f} 0" for i in range(n)]
    lines.append("f " + " ".join(str(i) for i in range(1, n + 1)))
    return json.dumps({"objects": [{"type": "mesh", "obj": "\n".join(lines) + "\n"}]}).encode()


def stacked(count):
    # Full-image triangles from the back forward: every fragment is shaded.
    positions, indices = [], []
    for i in range(count):
        z = -0.5 + 0.5 * i / count
        positions += [-6, -6, z, 6, -6, z, 0, 9, z]
        indices += [3 * i, 3 * i + 1, 3 * i + 2]
    return json.dumps({"objects": [{"type": "mesh", "positions": positions, "indices": indices}],
                       "render": {"shading": "phong"}}).encode()


def many_triangles_obj(faces):
    return json.dumps({"objects": [{"type": "mesh", "obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\n" + "f 1 2 3\n" * faces}]}).encode()


def gltf_unused_buffer(unused_bytes):
    # One triangle, and a second data: buffer that nothing reads.
    import base64, struct
    triangle = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    def data(raw):
        return "data:application/octet-stream;base64," + base64.b64encode(raw).decode()
    asset = {"asset": {"version": "2.0"},
             "buffers": [{"byteLength": len(triangle), "uri": data(triangle)},
                         {"byteLength": unused_bytes, "uri": data(bytes(unused_bytes))}],
             "bufferViews": [{"buffer": 0, "byteLength": len(triangle)}],
             "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                            "min": [0, 0, 0], "max": [1, 1, 0]}],
             "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
             "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    gltf = base64.b64encode(json.dumps(asset).encode()).decode()
    return json.dumps({"objects": [{"type": "mesh", "gltf": gltf}]}).encode()


def long_json_string(length):
    # One string the scene does not use (an unknown member: 422 once read):
    # nlohmann's lexer reads all of it at once, inside itself.
    return b'{"objects": [{"type": "sphere"}], "note": "' + b"a" * length + b'"}'


def gltf_used_buffer(vertices):
    # A triangle soup of `vertices` corners, all read: what tinygltf parses and decodes.
    import base64, random, struct
    rng = random.Random(1)
    points = [rng.uniform(-1, 1) for _ in range(3 * vertices)]
    raw = struct.pack(f"<{3 * vertices}f", *points) + struct.pack(f"<{vertices}I", *range(vertices))
    asset = {"asset": {"version": "2.0"},
             "buffers": [{"byteLength": len(raw),
                          "uri": "data:application/octet-stream;base64," + base64.b64encode(raw).decode()}],
             "bufferViews": [{"buffer": 0, "byteLength": 12 * vertices},
                             {"buffer": 0, "byteOffset": 12 * vertices, "byteLength": 4 * vertices}],
             "accessors": [{"bufferView": 0, "componentType": 5126, "count": vertices, "type": "VEC3",
                            "min": [min(points[k::3]) for k in range(3)], "max": [max(points[k::3]) for k in range(3)]},
                           {"bufferView": 1, "componentType": 5125, "count": vertices, "type": "SCALAR"}],
             "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
             "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    gltf = base64.b64encode(json.dumps(asset).encode()).decode()
    return json.dumps({"objects": [{"type": "mesh", "gltf": gltf}]}).encode()


# name: (words, body, the server's options beyond the defaults)
REQUESTS = {
    "obj-face-256000": ("one OBJ face of 256,000 corners", lambda: circle_face(256_000)),
    "stacked-200000": ("200,000 stacked full-image triangles, inline", lambda: stacked(200_000)),
    "stacked-admitted": ("10,000 stacked full-image triangles (admitted: predicted under 3x the deadline)",
                         lambda: stacked(10_000)),
    "obj-3990000-faces": ("3,990,000 OBJ faces `f 1 2 3`", lambda: many_triangles_obj(3_990_000)),
    "gltf-unused-buffer": ("a .gltf with an unused 69 MB data: buffer", lambda: gltf_unused_buffer(69_000_000)),
    "json-string-127mb": ("one JSON string of 127 MB, `--deadline-ms 1000`", lambda: long_json_string(127_000_000),
                          ["--deadline-ms", "1000"]),
    "gltf-used-999999": ("a .gltf whose data: buffer holds 999,999 vertices, all read",
                         lambda: gltf_used_buffer(999_999)),
}


def watch_probes(server, stop, seen):
    while not stop.is_set():
        for route in ("/v1/health", "/v1/ready"):
            try:
                status = urllib.request.urlopen(server.url + route, timeout=5).status
            except urllib.error.HTTPError as error:
                status = error.code
            except OSError:
                status = "none"
            seen.setdefault(route, set()).add(status)
        time.sleep(0.1)


def run(binary, name, words, make, options=()):
    body = make()
    deadline_s = DEADLINE_S
    if "--deadline-ms" in options:
        deadline_s = float(options[list(options).index("--deadline-ms") + 1]) / 1000
    with PhongdServer(binary, "--workers", "1", *options) as server:
        server.post("/v1/render", PROBE, 60)
        idle_peak = server.status_mib("VmHWM")
        seen, stop = {}, threading.Event()
        watcher = threading.Thread(target=watch_probes, args=(server, stop, seen))
        watcher.start()
        try:
            status, seconds, answer = server.post("/v1/render", body, 600)
            # The worker is free again once a probe render is drawn.
            after = time.monotonic()
            while True:
                probe_status, _, _ = server.post("/v1/render", PROBE, 600)
                if probe_status == 200:
                    break
            busy_after = time.monotonic() - after
        finally:
            # A post that failed (a reset connection) must not leave the watcher running.
            stop.set()
            watcher.join()
        peak = server.status_mib("VmHWM") - idle_peak
    detail = ""
    try:
        problem = json.loads(answer)
        detail = (problem.get("errors") or [{}])[0].get("detail", problem.get("detail", ""))[:160]
    except (ValueError, AttributeError):
        pass
    past = max(seconds - deadline_s, 0.0)
    return (f"| {words} | {len(body) / 1e6:.1f} MB | {status} {detail} | {seconds:.2f} s | "
            f"{past:.2f} s | {busy_after:.2f} s | {peak:.0f} MiB | "
            f"{'/'.join(map(str, sorted(seen.get('/v1/health', []), key=str)))} | "
            f"{'/'.join(map(str, sorted(seen.get('/v1/ready', []), key=str)))} |")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(here, "..", "build", "phongd"))
    parser.add_argument("--only", nargs="*", default=list(REQUESTS))
    parser.add_argument("--deadlines-ms", nargs="*", type=int, default=[],
                        help="run each request once per deadline: where a deadline falls in a stretch "
                             "that is not checked, its row shows how far past it the answer came")
    args = parser.parse_args()
    print("| request | body | answer | answered after | past the deadline | worker busy after the answer "
          "| peak memory above idle | /v1/health meanwhile | /v1/ready meanwhile |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name in args.only:
        words, make, *options = REQUESTS[name]
        if not args.deadlines_ms:
            print(run(args.binary, name, words, make, *options), flush=True)
        for deadline in args.deadlines_ms:
            print(run(args.binary, name, f"{words}, `--deadline-ms {deadline}`", make,
                      [*(options[0] if options else []), "--deadline-ms", str(deadline)]), flush=True)


if __name__ == "__main__":
    sys.exit(main())
