#!/usr/bin/env python3
"""The mesh path against the primitive path, served: one `build/phongd serve`
(image cache off), one kept-alive connection per form, the forms alternated in
one run, each alternation sending --requests requests of each form in turn.

The forms draw the same 35,720 triangles at the same 512x512 pixels, Phong:
  - the textbook sphere primitive (docs/textbook-sphere.json) at tessellation 95;
  - the same triangles (the tessellation's own layout, with their normals) as an
    inline mesh of JSON numbers;
  - the same as a .glb, sent as a file set (multipart/form-data, `"file"`);
  - the same .glb uploaded once (PUT /v1/meshes, before the runs), each scene
    naming it by its id (`"mesh": "sha256:…"`).
It prints a Markdown table: req/s (median over the alternations), the ratio of
each form's time per request to the primitive's, Server-Timing's median
parse and render, and the server's CPU time per request (all its threads,
llvmpipe's included) with its ratio to the primitive's. With --write it puts the table into docs/speed.md between
<!-- figures:mesh-path-speed:begin --> and <!-- figures:mesh-path-speed:end -->.

    bench/mesh_path_speed.py [--alternations 5] [--requests 20] [--phongd build/phongd] [--baseline OTHER] [--write]

--phongd serves with another build's binary (the table's commit is this
checkout's); --baseline BINARY serves a second build beside it, each
alternation measuring the baseline's forms and then --phongd's, and prints
the baseline's table first: a before and after under the same load.
"""
import argparse, contextlib, hashlib, http.client, json, math, os, re, statistics, struct, subprocess, sys, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures.server import Server as PhongdServer  # noqa: E402

LEVEL = 95  # stacks; slices are twice as many: 190 · (2 · 95 − 2) = 35,720 triangles
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def sphere(stacks):
    """The sphere tessellation's triangles (its layout, as bench/figures.sh's inline sphere), unit
    radius, with the vertices it repeats (each pole, the seam at phi = 2 pi) given once: a closed
    mesh, as the renderer sees its own primitive (FaceCulling.h matches vertices by index)."""
    slices = 2 * stacks
    positions, ids = [0.0, 1.0, 0.0], {}
    for j in range(1, stacks):
        theta = math.pi * j / stacks
        for i in range(slices):
            phi = 2 * math.pi * i / slices
            ids[j, i] = len(positions) // 3
            positions += [math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)]
    south = len(positions) // 3
    positions += [0.0, -1.0, 0.0]

    def vertex(j, i):
        return 0 if j == 0 else south if j == stacks else ids[j, i % slices]

    indices = []
    for j in range(stacks):
        for i in range(slices):
            a, b, c, d = vertex(j, i), vertex(j, i + 1), vertex(j + 1, i), vertex(j + 1, i + 1)
            if j != 0:
                indices += [a, c, b]
            if j != stacks - 1:
                indices += [b, c, d]
    positions = [round(p, 6) for p in positions]
    return positions, list(positions), indices  # a unit sphere's normal is its position


def glb(positions, normals, indices):
    """A glTF 2.0 binary of one mesh: positions, normals, uint32 indices."""
    def pad(data, fill):
        return data + fill * (-len(data) % 4)
    pos = struct.pack(f"<{len(positions)}f", *positions)
    nrm = struct.pack(f"<{len(normals)}f", *normals)
    idx = struct.pack(f"<{len(indices)}I", *indices)
    binary = pos + nrm + idx
    count = len(positions) // 3
    lows = [min(positions[k::3]) for k in range(3)]
    highs = [max(positions[k::3]) for k in range(3)]
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(nrm), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos) + len(nrm), "byteLength": len(idx), "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lows, "max": highs},
                      {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5125, "count": len(indices), "type": "SCALAR"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    text = pad(json.dumps(doc, separators=(",", ":")).encode(), b" ")
    binary = pad(binary, b"\0")
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def multipart(scene, files):
    boundary = "phongd-mesh-path-speed"
    body = b""
    for name, data, kind in [("scene", scene, "application/json")] + files:
        body += (f"--{boundary}\r\nContent-Disposition: form-data; name=\"{name}\"; filename=\"{name}\"\r\n"
                 f"Content-Type: {kind}\r\n\r\n").encode() + data + b"\r\n"
    return body + f"--{boundary}--\r\n".encode(), f"multipart/form-data; boundary={boundary}"


def forms():
    textbook = json.load(open(os.path.join(ROOT, "docs", "textbook-sphere.json")))
    material = textbook["objects"][0]["material"]
    primitive = dict(textbook, render={"shading": "phong", "tessellation": LEVEL})
    positions, normals, indices = sphere(LEVEL)
    inline = dict(primitive, objects=[{"type": "mesh", "positions": positions, "normals": normals,
                                       "indices": indices, "material": material}])
    file_scene = dict(primitive, objects=[{"type": "mesh", "file": "sphere.glb", "material": material}])
    sphere_glb = glb(positions, normals, indices)
    file_body, file_type = multipart(json.dumps(file_scene).encode(), [("sphere.glb", sphere_glb, "model/gltf-binary")])
    # Named by the id PUT /v1/meshes answers for these bytes: their SHA-256 (table() uploads them first).
    uploaded = dict(primitive, objects=[{"type": "mesh", "mesh": "sha256:" + hashlib.sha256(sphere_glb).hexdigest(),
                                         "material": material}])
    compact = (",", ":")
    return [
        ("textbook primitive (sphere, tessellation 95)", json.dumps(primitive, separators=compact).encode(),
         "application/json"),
        ("the same triangles inline (positions, normals, indices)", json.dumps(inline, separators=compact).encode(),
         "application/json"),
        (".glb file set (multipart)", file_body, file_type),
        ("the same .glb uploaded once, named by its id", json.dumps(uploaded, separators=compact).encode(),
         "application/json"),
    ], len(indices) // 3, sphere_glb


def upload(port, data):
    """PUT /v1/meshes of a .glb; its id."""
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    try:
        connection.request("PUT", "/v1/meshes", body=data, headers={"Content-Type": "model/gltf-binary"})
        answer = connection.getresponse()
        body = answer.read()
        if answer.status not in (200, 201):
            raise RuntimeError(f"PUT /v1/meshes: HTTP {answer.status}: {body[:300]!r}")
        return json.loads(body)["mesh"]
    finally:
        connection.close()


def timing(header, name):
    found = re.search(rf"(?:^|, ){name};dur=([0-9.]+)", header or "")
    return float(found.group(1)) if found else float("nan")


def server_cpu_ms(pid):
    """The CPU time the server has run, all its threads (llvmpipe's, and those
    that served a connection and ended): on a busy machine a request's wall
    time is mostly a wait for a core, its CPU time is what it cost. Counted in
    clock ticks (utime + stime, /proc/PID/stat), so summed over a whole run."""
    with open(f"/proc/{pid}/stat") as stat:
        fields = stat.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) * 1000.0 / os.sysconf("SC_CLK_TCK")


def measure(port, body, kind, requests, pid=None):
    """req/s of `requests` requests on one kept-alive connection, their Server-Timing parse and render,
    and the server's CPU milliseconds over them all (where its pid is given)."""
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    parse, render = [], []
    cpu_start = server_cpu_ms(pid) if pid else 0.0
    try:
        start = time.monotonic()
        for _ in range(requests):
            connection.request("POST", "/v1/render", body=body, headers={"Content-Type": kind})
            answer = connection.getresponse()
            image = answer.read()
            if answer.status != 200 or not image.startswith(b"\x89PNG"):
                raise RuntimeError(f"HTTP {answer.status}: {image[:300]!r}")
            parse.append(timing(answer.getheader("Server-Timing"), "parse"))
            render.append(timing(answer.getheader("Server-Timing"), "render"))
        seconds = time.monotonic() - start
    finally:
        connection.close()
    cpu = server_cpu_ms(pid) - cpu_start if pid else float("nan")
    return requests / seconds, statistics.median(parse), statistics.median(render), cpu


def table(alternations, requests, binary, baseline=None):
    """The table of `binary`'s forms; with a baseline binary, each alternation
    measures the baseline's forms and then binary's, two servers side by side,
    and the baseline's table comes first, so that before and after share the
    machine's load."""
    cases, triangles, sphere_glb = forms()
    binaries = ([baseline] if baseline else []) + [binary]
    runs = {b: {key: {name: [] for name, _, _ in cases} for key in ("rate", "parse", "render", "cpu")}
            for b in binaries}
    with contextlib.ExitStack() as stack:
        servers = {b: stack.enter_context(PhongdServer(b, "--workers", "1")) for b in binaries}
        for server in servers.values():
            upload(server.port, sphere_glb)
            for name, body, kind in cases:  # one warm-up request each: programs compiled, meshes cached
                measure(server.port, body, kind, 1)
        for _ in range(alternations):
            for b, server in servers.items():
                for name, body, kind in cases:
                    rate, p, r, c = measure(server.port, body, kind, requests, server.pid)
                    for key, value in (("rate", rate), ("parse", p), ("render", r), ("cpu", c)):
                        runs[b][key][name].append(value)
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                            text=True).stdout.strip()
    texts = []
    for b in binaries:
        rates, parse, render, cpu = (runs[b][key] for key in ("rate", "parse", "render", "cpu"))
        base = statistics.median(rates[cases[0][0]])

        def cpu_per_request(name):
            return sum(cpu[name]) / (alternations * requests)
        base_cpu = cpu_per_request(cases[0][0])
        served = f" (served by {b}, alternated with {binary if b == baseline else baseline})" if baseline else ""
        lines = [f"`bench/mesh_path_speed.py --alternations {alternations} --requests {requests}` at {commit}{served}: "
                 f"{triangles:,} triangles, 512×512, Phong, `phongd serve --workers 1 --cache-bytes 0`, one kept-alive "
                 f"connection per form, {alternations} alternations of {requests} requests each; req/s is the median "
                 f"over the alternations, the ratio is the form's time per request over the primitive's "
                 f"(the target: at most 1.3), parse and render are Server-Timing's medians; server CPU is the "
                 f"CPU time of all the server's threads (llvmpipe's included) per request, over all the "
                 f"alternations, and its ratio to the primitive's: what a request costs, where a busy machine "
                 f"makes wall time mostly a wait for a core.",
                 "",
                 "| form | bytes | req/s | time ÷ primitive | parse | render | server CPU | CPU ÷ primitive |",
                 "|---|---|---|---|---|---|---|---|"]
        for name, body, _ in cases:
            rate = statistics.median(rates[name])
            used = cpu_per_request(name)
            lines.append(f"| {name} | {len(body):,} | {rate:.1f} | {base / rate:.2f} | "
                         f"{statistics.median(parse[name]):.1f} ms | {statistics.median(render[name]):.1f} ms | "
                         f"{used:.1f} ms | {used / base_cpu:.2f} |")
        texts.append("\n".join(lines) + "\n")
    return "\n".join(texts)


def write(text):
    path = os.path.join(ROOT, "docs", "speed.md")
    begin, end = "<!-- figures:mesh-path-speed:begin -->", "<!-- figures:mesh-path-speed:end -->"
    doc = open(path).read()
    doc, n = re.subn(re.escape(begin) + ".*?" + re.escape(end), lambda _: f"{begin}\n{text}{end}", doc, flags=re.S)
    if n != 1:
        sys.exit(f"{path}: no figures:mesh-path-speed markers")
    open(path, "w").write(doc)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--alternations", type=int, default=5)
    parser.add_argument("--requests", type=int, default=20)
    parser.add_argument("--phongd", default=os.path.join(ROOT, "build", "phongd"), help="the binary to serve with")
    parser.add_argument("--baseline", help="another build's binary, alternated with --phongd's in the same run: "
                                               "its table first (a before and after under one load)")
    parser.add_argument("--write", action="store_true", help="put the table into docs/speed.md")
    args = parser.parse_args()
    if args.write and os.path.realpath(args.phongd) != os.path.realpath(os.path.join(ROOT, "build", "phongd")):
        sys.exit("--write measures this checkout's build/phongd only")
    if args.write and args.baseline:
        sys.exit("--write takes one binary's table: no --baseline")
    text = table(args.alternations, args.requests, args.phongd, args.baseline)
    sys.stdout.write(text)
    if args.write:
        write(text)
        print("docs/speed.md: mesh path speed table updated", file=sys.stderr)


if __name__ == "__main__":
    main()
