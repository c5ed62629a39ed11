#!/usr/bin/env python3
"""Load and abuse probe of `phongd serve`, on loopback only.

Starts the given phongd binary (default build/phongd) once per probe, on a free
port of 127.0.0.1, runs bounded clients against it and prints one line of
figures per probe. Python's standard library only: sockets and threads.

    bench/load_probe.py [--phongd build/phongd] [--only NAME,...] [--clients-seconds 60]

Probes (names for --only):
  slowloris16    16 connections sending a header byte a second; health and a render meanwhile
  stalledbodies  16 bodies declared 1 MB, 10 bytes sent, then stalled; health and a render
  slowloris1000  1,000 slowloris connections; health latency, a render against its idle time
  idle500        500 idle connections held open; health and a render; then 2,000
  keepalive32    32 keep-alive clients rendering for 15 s against 2 workers: who got answers, how many 503
  clients50      50 clients against 2 workers for --clients-seconds: every client answered?, p99 of the 200s
  abandoned20    20 expensive (reference) renders abandoned after 0.3 s: server CPU time over the next 10 s
  sigterm        SIGTERM under 8 keep-alive clients: answers after it, time to exit, exit status;
                 SIGTERM during a long render; a second SIGTERM; SIGHUP with requests in flight
  wedged         /v1/ready and /v1/health while every render passes its deadline
  accesslog      log written after the answer; its ms against the client's; a 200 past the deadline?
  pipelined      two pipelined requests: how many answers
  longurl        a 100 KB URL: the status
"""
import argparse
import json
import os
import re
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HOST = "127.0.0.1"
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
with open(os.path.join(ROOT, "docs", "textbook-sphere.json"), "rb") as f:
    SPHERE = f.read()
# About 67 million rays: tens of seconds of one core.
EXPENSIVE = json.dumps({"objects": [{"type": "sphere"}],
                        "render": {"shading": "reference", "reference_samples": 16}}).encode()


class Server:
    def __init__(self, binary, flags):
        self.logfile = tempfile.NamedTemporaryFile(prefix="phongd-probe-", suffix=".log", delete=False)
        # The image cache off: the probes send one scene again and again, and
        # measure renders, not cache hits. Every probe connects from one
        # address and measures the whole connection bound: no per-client bound.
        self.proc = subprocess.Popen([binary, "serve", "--host", HOST, "--port", "0", "--cache-bytes", "0",
                                      "--max-connections-per-client", "0"] + flags,
                                     stdout=subprocess.DEVNULL, stderr=self.logfile)
        deadline = time.time() + 60
        while time.time() < deadline:
            m = re.search(r'"msg":"listening".*"port":(\d+)', self.log())
            if m:
                self.port = int(m.group(1))
                return
            if self.proc.poll() is not None:
                raise RuntimeError("phongd exited: " + self.log())
            time.sleep(0.05)
        raise RuntimeError("phongd did not start")

    def log(self):
        with open(self.logfile.name, errors="replace") as f:
            return f.read()

    def rss_kib(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        return -1

    def cpu_seconds(self):
        with open(f"/proc/{self.proc.pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def wait_exit(self, seconds):
        """The exit status, or a word that it had to be killed."""
        try:
            return self.proc.wait(seconds)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
            return f"killed after {seconds} s"

    def __enter__(self):
        return self

    def __exit__(self, *_):
        self.stop()

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        os.unlink(self.logfile.name)


def request_bytes(method, path, body=b"", extra="", close=False):
    head = f"{method} {path} HTTP/1.1\r\nHost: x\r\n" + extra
    if body or method == "POST":
        head += f"Content-Type: application/json\r\nContent-Length: {len(body)}\r\n"
    if close:
        head += "Connection: close\r\n"
    return head.encode() + b"\r\n" + body


def read_answer(sock):
    """One HTTP answer from sock: (status, headers dict, body); status 0 on close/timeout."""
    data = b""
    while b"\r\n\r\n" not in data:
        chunk = sock.recv(65536)
        if not chunk:
            return 0, {}, b""
        data += chunk
    head, rest = data.split(b"\r\n\r\n", 1)
    lines = head.decode("latin-1").split("\r\n")
    status = int(lines[0].split()[1])
    headers = {}
    for line in lines[1:]:
        k, _, v = line.partition(":")
        headers[k.strip().lower()] = v.strip()
    length = int(headers.get("content-length", "0"))
    while len(rest) < length:
        chunk = sock.recv(65536)
        if not chunk:
            break
        rest += chunk
    return status, headers, rest[:length]


def one(port, method, path, body=b"", timeout=20.0, extra=""):
    """A fresh connection, one request: (status, seconds, headers); status 0 when unanswered."""
    start = time.monotonic()
    try:
        with socket.create_connection((HOST, port), timeout=timeout) as s:
            s.sendall(request_bytes(method, path, body, extra, close=True))
            status, headers, _ = read_answer(s)
    except OSError:
        status, headers = 0, {}
    return status, time.monotonic() - start, headers


def health(port, timeout=20.0):
    return one(port, "GET", "/v1/health", timeout=timeout)


def render(port, body=SPHERE, timeout=20.0):
    return one(port, "POST", "/v1/render", body, timeout=timeout)


def median_render(port, n=5):
    return statistics.median(render(port)[1] for _ in range(n))


def fmt(status, seconds):
    return f"{status or 'no answer'} in {seconds * 1000:.0f} ms"


class Holders:
    """count sockets, each in a thread-free loop driven by one pacing thread."""

    def __init__(self, port, count, prefix, trickle, interval=1.0):
        self.socks, self.stop = [], threading.Event()
        for _ in range(count):
            try:
                s = socket.create_connection((HOST, port), timeout=5)
                if prefix:
                    s.sendall(prefix)
                self.socks.append(s)
            except OSError:
                break
        self.trickle, self.interval = trickle, interval
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def run(self):
        while not self.stop.wait(self.interval):
            if not self.trickle:
                continue
            for s in self.socks:
                try:
                    s.send(self.trickle, socket.MSG_DONTWAIT)
                except OSError:
                    pass

    def alive(self):
        n = 0
        for s in self.socks:
            try:
                s.setblocking(False)
                if s.recv(1, socket.MSG_PEEK) == b"":
                    continue
            except BlockingIOError:
                pass
            except OSError:
                continue
            n += 1
        return n

    def close(self):
        self.stop.set()
        self.thread.join()
        for s in self.socks:
            s.close()


def probe_holders(binary, label, count, prefix, trickle, hold=3.0):
    with Server(binary, ["--workers", "2"]) as server:
        idle = median_render(server.port)
        rss0 = server.rss_kib()
        h = Holders(server.port, count, prefix, trickle)
        time.sleep(hold)
        rss1 = server.rss_kib()
        hs = [health(server.port, timeout=15) for _ in range(5)]
        rs = [render(server.port, timeout=15) for _ in range(5)]
        held = h.alive()
        h.close()
        worst_health = max(hs, key=lambda a: (a[0] == 0, a[1]))
        ok_renders = [r[1] for r in rs if r[0] == 200]
        print(f"{label}: {len(h.socks)} connections opened, {held} still open after the probes; "
              f"health worst {fmt(worst_health[0], worst_health[1])} "
              f"(answered {sum(1 for a in hs if a[0] == 200)}/5); "
              f"render median {statistics.median(ok_renders) * 1000 if ok_renders else float('nan'):.0f} ms "
              f"({len(ok_renders)}/5 answered 200; idle median {idle * 1000:.0f} ms); "
              f"server RSS {rss0} KiB before, {rss1} KiB with them")


def slowloris16(binary, _):
    probe_holders(binary, "slowloris16", 16, b"GET /v1/health HTTP/1.1\r\n", b"X")


def stalledbodies(binary, _):
    probe_holders(binary, "stalledbodies", 16,
                  b"POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                  b"Content-Length: 1000000\r\n\r\n0123456789", None)


def slowloris1000(binary, _):
    probe_holders(binary, "slowloris1000", 1000, b"GET /v1/health HTTP/1.1\r\n", b"X", hold=5.0)


def idle500(binary, _):
    probe_holders(binary, "idle500", 500, None, None)
    probe_holders(binary, "idle2000", 2000, None, None)


def run_clients(port, clients, seconds, body=SPHERE):
    """clients keep-alive loops for seconds: per client [(status, seconds, retry_after)]."""
    results = [[] for _ in range(clients)]
    end = time.monotonic() + seconds

    def client(i):
        s = None
        while time.monotonic() < end:
            try:
                if s is None:
                    s = socket.create_connection((HOST, port), timeout=15)
                start = time.monotonic()
                s.sendall(request_bytes("POST", "/v1/render", body))
                status, headers, _ = read_answer(s)
                results[i].append((status, time.monotonic() - start, "retry-after" in headers))
                if status == 0 or headers.get("connection") == "close":
                    s.close()
                    s = None
            except OSError:
                results[i].append((0, 15.0, False))
                if s:
                    s.close()
                s = None
        if s:
            s.close()

    threads = [threading.Thread(target=client, args=(i,)) for i in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return results


def summarize_clients(label, results):
    answered = sum(1 for r in results if any(s in (200, 503) for s, _, _ in r))
    oks = sorted(t for r in results for s, t, _ in r if s == 200)
    busy = [x for r in results for x in r if x[0] == 503]
    other = [x for r in results for x in r if x[0] not in (200, 503)]
    p = lambda q: oks[min(len(oks) - 1, int(q * len(oks)))] * 1000 if oks else float("nan")
    print(f"{label}: {answered}/{len(results)} clients answered; {len(oks)} × 200 (p50 {p(0.5):.0f} ms, "
          f"p99 {p(0.99):.0f} ms), {len(busy)} × 503 ({sum(1 for x in busy if x[2])} with Retry-After), "
          f"{len(other)} unanswered or other")


def keepalive32(binary, _):
    with Server(binary, ["--workers", "2"]) as server:
        summarize_clients("keepalive32 (15 s)", run_clients(server.port, 32, 15))


def clients50(binary, args):
    with Server(binary, ["--workers", "2"]) as server:
        summarize_clients(f"clients50 ({args.clients_seconds} s)", run_clients(server.port, 50, args.clients_seconds))


def abandon(port, count, extra=""):
    """count expensive renders, each on its own connection, closed 0.3 s after sending."""
    socks = []
    for _ in range(count):
        s = socket.create_connection((HOST, port))
        s.sendall(request_bytes("POST", "/v1/render", EXPENSIVE, extra))
        socks.append(s)
    time.sleep(0.3)
    for s in socks:
        s.close()


def abandoned20(binary, _):
    with Server(binary, ["--workers", "2"]) as server:
        idle = median_render(server.port)
        cpu0 = server.cpu_seconds()
        abandon(server.port, 20)
        t0 = time.monotonic()
        fresh = render(server.port, timeout=30)
        time.sleep(max(0.0, 10 - (time.monotonic() - t0)))
        cpu = server.cpu_seconds() - cpu0
        print(f"abandoned20: server CPU {cpu:.1f} s in the 10.3 s after 20 abandoned reference renders; "
              f"a fresh render right after: {fmt(fresh[0], fresh[1])} (idle {idle * 1000:.0f} ms)")


def sigterm(binary, _):
    # Under keep-alive load.
    server = Server(binary, ["--workers", "2"])
    stamps = []
    stop = threading.Event()

    def client():
        try:
            s = socket.create_connection((HOST, server.port), timeout=15)
            while not stop.is_set():
                s.sendall(request_bytes("POST", "/v1/render", SPHERE))
                status, headers, _ = read_answer(s)
                stamps.append((time.monotonic(), status, headers.get("connection", "")))
                if status == 0 or headers.get("connection") == "close":
                    break
        except OSError:
            pass

    threads = [threading.Thread(target=client) for _ in range(8)]
    for t in threads:
        t.start()
    time.sleep(2)
    t_signal = time.monotonic()
    server.proc.send_signal(signal.SIGTERM)
    code = server.wait_exit(30)
    exit_s = time.monotonic() - t_signal
    stop.set()
    for t in threads:
        t.join()
    after = [x for x in stamps if x[0] > t_signal and x[1]]
    lost = [x for x in stamps if x[0] > t_signal and not x[1]]
    print(f"sigterm under 8 keep-alive clients: {len(after)} answers after the signal "
          f"({sum(1 for x in after if x[2] == 'close')} with Connection: close), {len(lost)} requests sent on a "
          f"keep-alive connection as it was closed, exit {code} after {exit_s:.2f} s")
    server.stop()

    # During a long render (reference, about 2 s of one core at 128²×16²).
    long_scene = json.dumps({"image": {"width": 128, "height": 128}, "objects": [{"type": "sphere"}],
                             "render": {"shading": "reference", "reference_samples": 16}}).encode()
    server = Server(binary, ["--workers", "2"])
    box = {}
    t = threading.Thread(target=lambda: box.setdefault("a", render(server.port, long_scene, timeout=60)))
    t.start()
    time.sleep(0.3)
    t_signal = time.monotonic()
    server.proc.send_signal(signal.SIGTERM)
    code = server.wait_exit(60)
    t.join()
    print(f"sigterm during a long render: the render answered {fmt(box['a'][0], box['a'][1])}, "
          f"Connection: {box['a'][2].get('connection', '-')}; exit {code} after {time.monotonic() - t_signal:.2f} s")
    server.stop()

    # A second SIGTERM while the first drains.
    server = Server(binary, ["--workers", "2"])
    t = threading.Thread(target=lambda: box.setdefault("b", render(server.port, EXPENSIVE, timeout=60)))
    t.start()
    time.sleep(0.3)
    t_signal = time.monotonic()
    server.proc.send_signal(signal.SIGTERM)
    time.sleep(0.5)
    server.proc.send_signal(signal.SIGTERM)
    code = server.wait_exit(30)
    t.join()
    print(f"second sigterm: exit {code} {time.monotonic() - t_signal - 0.5:.2f} s after the second signal")
    server.stop()

    # SIGHUP with 8 requests in flight.
    server = Server(binary, ["--workers", "2"])
    answers = []
    threads = [threading.Thread(target=lambda: answers.append(render(server.port, long_scene, timeout=60)))
               for _ in range(8)]
    for t in threads:
        t.start()
    time.sleep(0.3)
    server.proc.send_signal(signal.SIGHUP)
    for t in threads:
        t.join()
    alive = server.proc.poll() is None
    print(f"sighup with 8 renders in flight: {sum(1 for a in answers if a[0] == 200)}/8 answered 200; "
          f"server {'still serving: health ' + str(health(server.port)[0]) if alive else 'gone, exit ' + str(server.proc.returncode)}")
    server.stop()


def wedged(binary, _):
    with Server(binary, ["--workers", "2", "--deadline-ms", "300"]) as server:
        statuses = [render(server.port, EXPENSIVE)[0] for _ in range(6)]
        print(f"wedged: renders {statuses}; then /v1/ready {one(server.port, 'GET', '/v1/ready')[0]}, "
              f"/v1/health {health(server.port)[0]}")


def accesslog(binary, _):
    with Server(binary, ["--workers", "2"]) as server:
        # A request whose client goes away before the answer: what does the log say?
        abandon(server.port, 1, "X-Request-Id: probe-gone\r\n")
        # Under 32 clients, one request timed by the client and by the log.
        load = threading.Thread(target=run_clients, args=(server.port, 32, 6))
        load.start()
        time.sleep(2)
        start = time.monotonic()
        status, _, _ = one(server.port, "GET", "/v1/health", extra="X-Request-Id: probe-timed\r\n")
        client_ms = (time.monotonic() - start) * 1000
        load.join()
        time.sleep(1)
        lines = [json.loads(x) for x in server.log().splitlines() if x.startswith("{")]
        gone = [x for x in lines if x.get("id") == "probe-gone"]
        timed = [x for x in lines if x.get("id") == "probe-timed"]
        print(f"accesslog: abandoned request logged as {[(x.get('status'), x.get('sent')) for x in gone]}; "
              f"a health check under 32 render clients, {status}: client {client_ms:.0f} ms, log ms "
              f"{[round(x.get('ms') or 0) for x in timed]}")
    # A 200 past the deadline: large frames against a deadline near their render time.
    with Server(binary, ["--workers", "1", "--deadline-ms", "250"]) as server:
        big = json.loads(SPHERE)
        big["image"] = dict(big.get("image", {}), width=2048, height=2048)
        body = json.dumps(big).encode()
        answers = [render(server.port, body) for _ in range(12)]
        late = [a[1] for a in answers if a[0] == 200 and a[1] > 0.25]
        print(f"accesslog deadline 250 ms, 2048² frames: statuses {sorted(set(a[0] for a in answers))}, "
              f"{len(late)} × 200 past the deadline as the client times it, connect and transfer included "
              f"(worst {max(late) * 1000 if late else 0:.0f} ms)")


def pipelined(binary, _):
    with Server(binary, ["--workers", "2"]) as server:
        with socket.create_connection((HOST, server.port), timeout=5) as s:
            s.sendall(request_bytes("GET", "/v1/health") + request_bytes("GET", "/v1/ready", close=True))
            wire = b""
            try:
                while chunk := s.recv(65536):  # the second asks to close: read to the end
                    wire += chunk
            except OSError:
                pass
            answers = wire.count(b"HTTP/1.1 200")
        print(f"pipelined: {answers}/2 answered")


def longurl(binary, _):
    with Server(binary, ["--workers", "1"]) as server:
        status, seconds, _ = one(server.port, "GET", "/" + "a" * 100_000, timeout=15)
        print(f"longurl: 100 KB URL → {fmt(status, seconds)}")


PROBES = [slowloris16, stalledbodies, slowloris1000, idle500, keepalive32, clients50, abandoned20, sigterm,
          wedged, accesslog, pipelined, longurl]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--phongd", default=os.path.join(ROOT, "build", "phongd"))
    parser.add_argument("--only", default="")
    parser.add_argument("--clients-seconds", type=int, default=60)
    args = parser.parse_args()
    only = set(filter(None, args.only.split(",")))
    for probe in PROBES:
        if only and probe.__name__ not in only:
            continue
        t = time.monotonic()
        try:
            probe(args.phongd, args)
        except Exception as error:  # a probe that breaks says so and the rest go on
            print(f"{probe.__name__}: probe failed: {error!r}")
        print(f"  ({probe.__name__} took {time.monotonic() - t:.0f} s)", file=sys.stderr)
        sys.stdout.flush()


if __name__ == "__main__":
    main()
