#!/usr/bin/env python3
"""Two memory checks against a real `phongd serve` on loopback, each binary in
turn (say an old build and a new one):
  boxes:  20 boxes at distinct tessellation levels (100, 120, ... 480), one
          after another; resident memory at start and 3 s after.
  bodies: 16 concurrent bodies of about 16 MiB of empty objects (valid JSON,
          invalid scene); peak resident memory (VmHWM) and 3 s after.

  bench/memory_rows.py boxes|bodies BINARY...

Only 127.0.0.1 is contacted; each run sends 20 or 16 requests."""
import json, sys, threading, time

from figures.server import Server


def run(binary, check):
    with Server(binary) as server:
        start = server.status_mib("VmRSS")
        if check == "boxes":
            for level in range(100, 500, 20):
                scene = {"image": {"width": 256, "height": 256}, "render": {"tessellation": level},
                         "objects": [{"type": "box"}]}
                server.post("/v1/render", json.dumps(scene).encode())
            time.sleep(3)
            print(f"{binary}: RSS {start:.0f} MiB at start, {server.status_mib('VmRSS'):.0f} MiB "
                  f"after 20 boxes at levels 100..480 and 3 s idle")
        else:
            count = (16 * 1024 * 1024 - 300000) // 3
            data = b'{"objects": [{"type": "sphere"}], "x": [' + b"{}," * count + b"{}]}"
            statuses = []
            threads = [threading.Thread(target=lambda: statuses.append(server.post("/v1/render", data)[0]))
                       for _ in range(16)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            peak = server.status_mib("VmHWM")
            time.sleep(3)
            print(f"{binary}: 16 bodies of {len(data)} B, answered {sorted(set(statuses))}: peak RSS {peak:.0f} MiB, "
                  f"{server.status_mib('VmRSS'):.0f} MiB 3 s after")


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("boxes", "bodies"):
        sys.exit(__doc__)
    for binary in sys.argv[2:]:
        run(binary, sys.argv[1])
