"""A real `phongd serve` on a free loopback port, for the bench scripts:

    with PhongdServer(binary, "--workers", "1") as server:
        server.post("/v1/render", body)      # (status, seconds, body)
        server.status_mib("VmRSS")

It waits for /v1/ready (60 s at most) and stops the server on exit."""
import socket, subprocess, time, urllib.error, urllib.request


class PhongdServer:
    def __init__(self, binary, *args):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = s.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}"
        # The image cache off: a benchmark sends one scene again and again to measure renders.
        self.process = subprocess.Popen([binary, "serve", "--host", "127.0.0.1", "--port", str(self.port),
                                         "--cache-bytes", "0", *args],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.pid = self.process.pid

    def __enter__(self):
        for _ in range(600):
            try:
                if urllib.request.urlopen(self.url + "/v1/ready", timeout=2).status == 200:
                    return self
            except (urllib.error.URLError, ConnectionError, OSError):
                time.sleep(0.1)
        self.__exit__(None, None, None)
        raise RuntimeError("the server never became ready")

    def __exit__(self, *_):
        self.process.terminate()
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()

    def post(self, path, data, timeout=120):
        request = urllib.request.Request(self.url + path, data=data, headers={"Content-Type": "application/json"})
        start = time.monotonic()
        try:
            with urllib.request.urlopen(request, timeout=timeout) as answer:
                body, status = answer.read(), answer.status
        except urllib.error.HTTPError as error:
            body, status = error.read(), error.code
        return status, time.monotonic() - start, body

    def status_mib(self, name):
        with open(f"/proc/{self.pid}/status") as f:
            for line in f:
                if line.startswith(name + ":"):
                    return int(line.split()[1]) / 1024
        return -1.0
