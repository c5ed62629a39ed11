"""bench/figures/server.py's Server against a real `phongd serve`: the port
the server reports, ready before the block is entered, its log readable from
a mark, stopped on exit; and a server that cannot start is an error with its
log, at once, not a wait.

    PHONGD=build/phongd python3 -m unittest tests/FiguresServerGLTest.py   (from the repository's root)"""
import json, os, sys, time, unittest, urllib.request

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, ROOT)

from bench.figures.parse import render_durations  # noqa: E402
from bench.figures.server import Server, ServerError  # noqa: E402

PHONGD = os.environ.get("PHONGD", os.path.join(ROOT, "build", "phongd"))
SCENE = json.dumps({"image": {"width": 16, "height": 16}, "objects": [{"type": "sphere"}]}).encode()


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie is gone for our purpose: reaped by wait() it would not exist at all.
    with open(f"/proc/{pid}/stat") as f:
        return f.read().rsplit(")", 1)[1].split()[0] != "Z"


class ServerTest(unittest.TestCase):
    def test_ready_on_its_port_logs_and_stops(self):
        with Server(PHONGD, "--workers", "1") as server:
            self.assertIn(f"--port 0", server.command)
            with urllib.request.urlopen(server.url + "/v1/ready", timeout=5) as answer:
                self.assertEqual(answer.status, 200)
            self.assertEqual(server.get_json("/v1/info")["workers"], 1)
            # Two requests, a mark between them: the log from the mark holds the second one's line only.
            # Bounded waits: a request's line is written after its answer.
            def wait_for_lines(offset, count):
                deadline = time.monotonic() + 10
                while len(render_durations(server.log_since(offset))) < count and time.monotonic() < deadline:
                    time.sleep(0.05)
                return render_durations(server.log_since(offset))

            self.assertEqual(server.post("/v1/render", SCENE)[0], 200)
            self.assertEqual(len(wait_for_lines(0, 1)), 1)
            mark = server.log_offset()
            status, seconds, body = server.post("/v1/render", SCENE)
            self.assertEqual(status, 200)
            self.assertTrue(body.startswith(b"\x89PNG"))
            self.assertEqual(len(wait_for_lines(mark, 1)), 1)
            self.assertEqual(len(wait_for_lines(0, 2)), 2)
            self.assertGreater(server.status_kib("VmRSS"), 0)
            status, _, body = server.post("/v1/render", b"{")
            self.assertEqual(status, 400)
            pid, log_path = server.pid, server.log_path
        self.assertFalse(alive(pid))
        self.assertFalse(os.path.exists(log_path), "the server's own temporary log is removed")

    def test_a_log_of_the_callers_is_kept(self):
        log_path = os.path.join(ROOT, "build", "figures-server-test.log")
        self.addCleanup(lambda: os.path.exists(log_path) and os.unlink(log_path))
        with Server(PHONGD, log_path=log_path) as server:
            port = server.port
        with open(log_path) as f:
            self.assertIn(f'"port":{port}', f.read().replace(" ", ""))

    def test_a_server_that_cannot_start_is_an_error_with_its_log(self):
        began = time.monotonic()
        with self.assertRaises(ServerError) as raised:
            with Server(PHONGD, "--no-such-flag"):
                self.fail("entered a server that did not start")
        self.assertLess(time.monotonic() - began, 30, "it waited for a server that had exited")
        self.assertIn("no-such-flag", str(raised.exception))


if __name__ == "__main__":
    unittest.main()
