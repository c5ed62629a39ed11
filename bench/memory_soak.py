#!/usr/bin/env python3
"""Memory soak: a real `phongd serve` on loopback, fed a varied mix of valid
and invalid scenes (tessellation levels, image sizes, meshes, oversized and
malformed bodies) from a few client threads for a bounded time, its resident
memory (VmRSS of /proc/PID/status) sampled throughout, and again once the
load has stopped. Passes when, after warm-up, RSS stays within --tolerance
of its level during warm-up: the peak of every later window within
--tolerance of the warm-up's peak, and the idle RSS after the load too.
Instantaneous RSS swings with what is in flight (a 2048² frame, a box at
level 400 being tessellated), so windows' peaks are compared, not samples.

  bench/memory_soak.py [--binary build/phongd] [--seconds 600] [--clients 3]
                       [--warmup 0.2] [--window 60] [--tolerance 0.10] [--seed 1]
  bench/memory_soak.py --levels 20 [--binary build/phongd]

With --levels N it measures the mesh cache's worst case instead: one client
posts N flat-shaded boxes at tessellation levels 512, 511, ... (64x64 images),
one after another, to a server with one render worker, and prints the answers,
the server's peak resident memory (VmHWM) above its peak before them, and its
resident memory once the worker is idle.

Only 127.0.0.1 is ever contacted; every loop is bounded in time and count."""
import argparse, json, os, random, sys, threading, time, urllib.error, urllib.request

from figures.server import Server


def mesh(rng, triangles):
    positions, indices = [], []
    for t in range(triangles):
        for _ in range(3):
            positions += [round(rng.uniform(-1, 1), 4) for _ in range(3)]
        indices += [3 * t, 3 * t + 1, 3 * t + 2]
    return {"type": "mesh", "positions": positions, "indices": indices}


def body(rng):
    """One request body, and what kind it is (for the tally)."""
    kind = rng.choices(["level", "size", "mesh", "lights", "invalid", "syntax", "huge-numbers", "huge-objects"],
                       [30, 20, 12, 10, 12, 6, 5, 5])[0]
    size = rng.choice([64, 128, 256, 512])
    scene = {"image": {"width": size, "height": size}}
    if kind == "level":
        # Distinct levels of every primitive: the mesh cache's worst case.
        shape = rng.choice(["box", "sphere", "cylinder", "torus", "plane"])
        scene["render"] = {"tessellation": rng.randint(1, 400)}
        scene["objects"] = [{"type": shape}]
    elif kind == "size":
        scene["image"] = {"width": rng.choice([16, 333, 1024, 2048]), "height": rng.choice([16, 512, 1024, 2048])}
        scene["objects"] = [{"type": "sphere"}, {"type": "plane", "center": [0, -1, 0]}]
    elif kind == "mesh":
        scene["objects"] = [mesh(rng, rng.choice([10, 1000, 20000]))]
    elif kind == "lights":
        scene["lights"] = [{"type": "area", "samples": rng.choice([4, 16, 64])} for _ in range(rng.randint(1, 4))]
        scene["objects"] = [{"type": "sphere"}]
    elif kind == "invalid":
        scene["objects"] = [{"type": "sphere", "radius": -1}, {"type": "torus", "minor_radius": 1e-300}]
    elif kind == "syntax":
        return "syntax", b'{"objects": [{"type": "sphere",]}' + b" " * rng.randint(0, 100000)
    elif kind == "huge-numbers":
        n = rng.randint(1, 4) * 1000000
        return kind, b'{"objects": [{"type": "mesh", "positions": [' + b"0," * (n - 1) + b"0]}]}"
    else:
        n = rng.randint(1, 4) * 1000000
        return kind, b'{"objects": [{"type": "sphere"}], "x": [' + b"{}," * (n - 1) + b"{}]}"
    return kind, json.dumps(scene).encode()


def fine_levels(binary, count):
    """The --levels mode: N distinct fine levels of a flat box, one request each."""
    with Server(binary, "--workers", "1") as server:
        before = server.status_mib("VmHWM")
        answers = {}
        for level in range(512, 512 - count, -1):
            scene = {"image": {"width": 64, "height": 64}, "render": {"shading": "flat", "tessellation": level},
                     "objects": [{"type": "box"}]}
            status, _, _ = server.post("/v1/render", json.dumps(scene).encode(), 300)
            answers[status] = answers.get(status, 0) + 1
        # A box answered 504 may still be tessellating: wait for the worker to be
        # free (a probe render would draw, and so change what is resident).
        while True:
            metrics = urllib.request.urlopen(server.url + "/metrics", timeout=10).read().decode()
            busy = [line for line in metrics.splitlines() if line.startswith("phongd_workers_busy")]
            if busy and float(busy[0].split()[-1]) == 0:
                break
            time.sleep(0.2)
        peak = server.status_mib("VmHWM")
        time.sleep(3.0)  # the allocator's idle trim runs within a second or two
        idle = server.status_mib("VmRSS")
        print(f"{count} flat boxes at levels 512..{512 - count + 1} (64x64): answers "
              + ", ".join(f"{count} x {status}" for status, count in sorted(answers.items())))
        print(f"peak resident memory above the peak before them: {peak - before:.0f} MiB "
              f"(before {before:.0f} MiB, peak {peak:.0f} MiB)")
        print(f"resident memory 3 s after the worker was free: {idle:.0f} MiB")
    return 0


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(here, "..", "build", "phongd"))
    parser.add_argument("--seconds", type=float, default=600)
    parser.add_argument("--clients", type=int, default=3)
    parser.add_argument("--warmup", type=float, default=0.2, help="share of the run counted as warm-up")
    parser.add_argument("--tolerance", type=float, default=0.10)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--sample", type=float, default=2.0, help="seconds between RSS samples")
    parser.add_argument("--window", type=float, default=60.0, help="seconds of each window after warm-up")
    parser.add_argument("--levels", type=int, default=0,
                        help="instead of the soak: this many flat boxes at levels 512, 511, ...")
    args = parser.parse_args()
    if args.levels:
        return fine_levels(args.binary, args.levels)

    with Server(args.binary) as server:
        url = server.url
        start = time.monotonic()
        stop_at = start + args.seconds
        tally, lock = {}, threading.Lock()

        def client(seed):
            rng = random.Random(seed)
            while time.monotonic() < stop_at:
                kind, data = body(rng)
                request = urllib.request.Request(url + "/v1/render", data=data,
                                                 headers={"Content-Type": "application/json"})
                try:
                    with urllib.request.urlopen(request, timeout=30) as answer:
                        answer.read()
                        status = answer.status
                except urllib.error.HTTPError as error:
                    error.read()
                    status = error.code
                except (urllib.error.URLError, ConnectionError, OSError):
                    status = "error"
                with lock:
                    tally[(kind, status)] = tally.get((kind, status), 0) + 1

        threads = [threading.Thread(target=client, args=(args.seed * 100 + i,)) for i in range(args.clients)]
        for t in threads:
            t.start()
        samples = []
        while time.monotonic() < stop_at:
            samples.append((time.monotonic() - start, server.status_mib("VmRSS") * 1024))
            time.sleep(args.sample)
        for t in threads:
            t.join()
        ended = time.monotonic() - start
        idle = []
        for _ in range(6):  # the allocator's idle trim runs within a second or two
            time.sleep(1.0)
            idle.append(server.status_mib("VmRSS") * 1024)

        warmup_end = args.seconds * args.warmup
        warm = [kib for t, kib in samples if t <= warmup_end]
        reference = max(warm) if warm else samples[0][1]
        windows = []
        t0 = warmup_end
        while t0 < ended:
            inside = [kib for t, kib in samples if t0 < t <= t0 + args.window]
            if inside:
                windows.append((t0, max(inside), sorted(inside)[len(inside) // 2]))
            t0 += args.window
        idle_rss = idle[-1]
        print(f"requests: {sum(tally.values())} in {ended:.0f} s from {args.clients} clients")
        for (kind, status), count in sorted(tally.items(), key=lambda kv: (kv[0][0], str(kv[0][1]))):
            print(f"  {kind:13s} {status!s:6s} {count}")
        print("RSS samples (s:MiB): " + ", ".join(f"{t:.0f}:{kib / 1024:.0f}" for t, kib in samples))
        print(f"warm-up (first {warmup_end:.0f} s): peak {reference / 1024:.0f} MiB")
        worst = reference
        for t0, peak, median in windows:
            worst = max(worst, peak)
            print(f"  window {t0:4.0f}-{t0 + args.window:4.0f} s: peak {peak / 1024:.0f} MiB "
                  f"({(peak - reference) / reference:+.1%}), median {median / 1024:.0f} MiB")
        print(f"idle, {len(idle)} s after the load stopped: {idle_rss / 1024:.0f} MiB "
              f"({(idle_rss - reference) / reference:+.1%} of the warm-up peak)")
        ok = worst <= reference * (1 + args.tolerance) and idle_rss <= reference * (1 + args.tolerance)
        print("flat within {:.0%}: {}".format(args.tolerance, "yes" if ok else "NO"))
        return 0 if ok else 1

if __name__ == "__main__":
    sys.exit(main())
