"""A real `phongd serve` on loopback, on a port the kernel picks, for every
bench program:

    with Server("build/phongd", "--workers", "1") as server:
        server.post("/v1/render", body)      # (status, seconds, body)
        server.status_mib("VmRSS")
        mark = server.log_offset()
        ...                                  # load
        server.log_since(mark)               # the server's log lines of that load

It starts `phongd serve --port 0`, reads the port from the server's own
"listening" log line (no free port is guessed and raced for), waits for
/v1/ready to answer 200 (bounded: ready_timeout seconds), and stops the server
on exit, whatever happens. The server's log (stdout and stderr) is kept in
log_path: a file of the caller's, or a temporary one removed on exit.

The image cache is off unless cache=True: a benchmark sends one scene again
and again, and measures renders, not cache hits."""
import json, os, subprocess, tempfile, time, urllib.error, urllib.request


class ServerError(RuntimeError):
    """The server stopped, or was not ready in time; the message ends with its log."""


class Server:
    def __init__(self, binary, *args, env=None, log_path=None, cache=False, ready_timeout=60.0):
        self.binary = binary
        self.args = ["serve", "--host", "127.0.0.1", "--port", "0", *([] if cache else ["--cache-bytes", "0"]), *args]
        self.env = env
        self.ready_timeout = ready_timeout
        self.own_log = log_path is None
        if self.own_log:
            handle, log_path = tempfile.mkstemp(prefix="phongd-serve-", suffix=".log")
            os.close(handle)
        self.log_path = log_path
        self.process = None
        self.port = None
        self.url = None
        self.pid = None

    @property
    def command(self):
        """The command line, as one string to quote in a figure's method."""
        return " ".join([self.binary, *self.args])

    # ------------------------------------------------------------ start and stop
    def __enter__(self):
        environment = dict(os.environ, **(self.env or {}))
        with open(self.log_path, "wb") as log:
            self.process = subprocess.Popen([self.binary, *self.args], stdout=log, stderr=subprocess.STDOUT,
                                            stdin=subprocess.DEVNULL, env=environment)
        self.pid = self.process.pid
        try:
            self._wait_until_ready()
        except BaseException:
            self._stop()
            raise
        return self

    def __exit__(self, *_):
        self._stop()
        if self.own_log:
            os.unlink(self.log_path)

    def _wait_until_ready(self):
        deadline = time.monotonic() + self.ready_timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise ServerError(f"phongd serve stopped (exit status {self.process.returncode}):\n{self.log()}")
            if self.port is None:
                self.port = self._listening_port()
                if self.port is not None:
                    self.url = f"http://127.0.0.1:{self.port}"
            if self.port is not None and self._ready():
                return
            time.sleep(0.05)
        raise ServerError(f"phongd serve was not ready in {self.ready_timeout:.0f} s:\n{self.log()}")

    def _listening_port(self):
        for line in self.log().splitlines():
            try:
                event = json.loads(line)
            except ValueError:
                continue
            if isinstance(event, dict) and event.get("msg") == "listening":
                return int(event["port"])
        return None

    def _ready(self):
        try:
            with urllib.request.urlopen(self.url + "/v1/ready", timeout=2) as answer:
                return answer.status == 200
        except (urllib.error.URLError, ConnectionError, OSError):
            return False

    def _stop(self):
        if self.process is None or self.process.poll() is not None:
            return
        self.process.terminate()
        try:
            self.process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()

    # ------------------------------------------------------------ requests
    def post(self, path, data, timeout=120):
        """(status, seconds, body) of one POST of JSON; an HTTP error is an answer, not an exception."""
        request = urllib.request.Request(self.url + path, data=data, headers={"Content-Type": "application/json"})
        start = time.monotonic()
        try:
            with urllib.request.urlopen(request, timeout=timeout) as answer:
                body, status = answer.read(), answer.status
        except urllib.error.HTTPError as error:
            body, status = error.read(), error.code
        return status, time.monotonic() - start, body

    def get_json(self, path, timeout=10):
        with urllib.request.urlopen(self.url + path, timeout=timeout) as answer:
            return json.load(answer)

    # ------------------------------------------------------------ the process
    def status_kib(self, name):
        """A line of /proc/PID/status in KiB (VmRSS, VmHWM, …); -1 when absent."""
        with open(f"/proc/{self.pid}/status") as f:
            for line in f:
                if line.startswith(name + ":"):
                    return int(line.split()[1])
        return -1

    def status_mib(self, name):
        kib = self.status_kib(name)
        return kib / 1024 if kib >= 0 else -1.0

    # ------------------------------------------------------------ the log
    def log(self):
        with open(self.log_path, errors="replace") as f:
            return f.read()

    def log_offset(self):
        """Where the log ends now: give it to log_since to read what came after."""
        return os.path.getsize(self.log_path)

    def log_since(self, offset):
        with open(self.log_path, "rb") as f:
            f.seek(offset)
            return f.read().decode(errors="replace")
