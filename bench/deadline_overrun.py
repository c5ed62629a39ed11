#!/usr/bin/env python3
"""How long a render worker goes on past a request's deadline: a real
`phongd serve --workers 1` on loopback, a heavy scene posted, then, as soon as
its answer (504, or 422 when refused) is in, tiny scenes that have to wait for
the same worker, posted until one is drawn (each one past its own deadline is
answered 504). The time until then, less a probe's own render, is the time
the worker spent on the heavy scene after answering it.

  bench/deadline_overrun.py [--binary build/phongd] [--deadline-ms 10000] scene.json ...

Only 127.0.0.1 is contacted; each scene is posted once."""
import argparse, os, sys, time

from figures.server import Server

PROBE = b'{"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]}'


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(here, "..", "build", "phongd"))
    parser.add_argument("--deadline-ms", type=int, default=10000)
    parser.add_argument("--probe-timeout", type=float, default=1800, help="seconds the probe may wait")
    parser.add_argument("scenes", nargs="+")
    args = parser.parse_args()
    with Server(args.binary, "--workers", "1", "--deadline-ms", str(args.deadline_ms)) as server:
        _, alone, _ = server.post("/v1/render", PROBE, 60)
        for path in args.scenes:
            with open(path, "rb") as f:
                data = f.read()
            status, heavy, body = server.post("/v1/render", data, args.probe_timeout)
            # A probe past its own deadline is answered 504 while the worker is
            # still busy: probe again until one is drawn.
            answered = time.monotonic()
            for _ in range(1000):
                probe_status, _, _ = server.post("/v1/render", PROBE, args.probe_timeout)
                if probe_status == 200 or time.monotonic() - answered > args.probe_timeout:
                    break
            waited = time.monotonic() - answered
            detail = body[:160].decode("utf-8", "replace") if status != 200 else ""
            print(f"{os.path.basename(path)}: {status} after {heavy:.2f} s; the worker was busy "
                  f"{max(waited - alone, 0.0):.2f} s more (probe {waited:.2f} s, alone {alone * 1000:.0f} ms) {detail}")
            sys.stdout.flush()

if __name__ == "__main__":
    main()
