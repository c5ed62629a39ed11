#!/usr/bin/env python3
"""How long a render worker goes on past a request's deadline: a real
`phongd serve --workers 1` on loopback, a heavy scene posted, then, as soon as
its answer (504, or 422 when refused) is in, tiny scenes that have to wait for
the same worker, posted until one is drawn (each one past its own deadline is
answered 504). The time until then, less a probe's own render, is the time
the worker spent on the heavy scene after answering it.

  bench/deadline_overrun.py [--binary build/phongd] [--deadline-ms 10000] scene.json ...

Only 127.0.0.1 is contacted; each scene is posted once."""
import argparse, os, socket, subprocess, sys, time, urllib.error, urllib.request

PROBE = b'{"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]}'


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def post(url, data, timeout):
    request = urllib.request.Request(url, data=data, headers={"Content-Type": "application/json"})
    start = time.monotonic()
    try:
        with urllib.request.urlopen(request, timeout=timeout) as answer:
            body, status = answer.read(), answer.status
    except urllib.error.HTTPError as error:
        body, status = error.read(), error.code
    return status, time.monotonic() - start, body


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(here, "..", "build", "phongd"))
    parser.add_argument("--deadline-ms", type=int, default=10000)
    parser.add_argument("--probe-timeout", type=float, default=1800, help="seconds the probe may wait")
    parser.add_argument("scenes", nargs="+")
    args = parser.parse_args()
    port = free_port()
    server = subprocess.Popen([args.binary, "serve", "--host", "127.0.0.1", "--port", str(port), "--workers", "1",
                               "--deadline-ms", str(args.deadline_ms)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(600):
            try:
                if urllib.request.urlopen(base + "/v1/ready", timeout=2).status == 200:
                    break
            except (urllib.error.URLError, ConnectionError, OSError):
                time.sleep(0.1)
        _, alone, _ = post(base + "/v1/render", PROBE, 60)
        for path in args.scenes:
            with open(path, "rb") as f:
                data = f.read()
            status, heavy, body = post(base + "/v1/render", data, args.probe_timeout)
            # A probe past its own deadline is answered 504 while the worker is
            # still busy: probe again until one is drawn.
            answered = time.monotonic()
            for _ in range(1000):
                probe_status, _, _ = post(base + "/v1/render", PROBE, args.probe_timeout)
                if probe_status == 200 or time.monotonic() - answered > args.probe_timeout:
                    break
            waited = time.monotonic() - answered
            detail = body[:160].decode("utf-8", "replace") if status != 200 else ""
            print(f"{os.path.basename(path)}: {status} after {heavy:.2f} s; the worker was busy "
                  f"{max(waited - alone, 0.0):.2f} s more (probe {waited:.2f} s, alone {alone * 1000:.0f} ms) {detail}")
            sys.stdout.flush()
    finally:
        server.terminate()
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()


if __name__ == "__main__":
    main()
