"""The render step of bench/figures on a stored results file
(bench/testdata/figures-results.json: the results of a --quick run, one
repetition per benchmark, with two more alternations of its HTTP runs, their
numbers scaled by 0.8 and 0.9 so that the median is neither the first nor the
mean, and the worst-requests table of docs/hardening.md as its step's output).

    python3 -m unittest tests/FiguresRenderTest.py        (from the repository's root)

FIGURES_REGENERATE=1 rewrites the expected docs/speed.md
(bench/testdata/figures-speed.md) from the stored results: do that only when
the render step is meant to write something else, and read the difference."""
import copy, json, os, re, shutil, subprocess, sys, tempfile, unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, ROOT)

from bench.figures import blocks, render  # noqa: E402
from bench.figures.results import Results  # noqa: E402

STORED = os.path.join(ROOT, "bench", "testdata", "figures-results.json")
EXPECTED_SPEED = os.path.join(ROOT, "bench", "testdata", "figures-speed.md")


def load():
    return Results.load(STORED)


def median_entry(entries, prefix):
    """The value the docs should show for a benchmark: its median aggregate, else its one run."""
    found = [b for b in entries if b["run_name"].startswith(prefix)]
    medians = [b for b in found if b.get("aggregate_name") == "median"]
    return (medians or found)[0]


class RenderTest(unittest.TestCase):
    def test_the_same_results_give_the_same_docs(self):
        first = render.texts(load())
        # The same data with every object's keys in reverse order: nothing may depend on order.
        def reverse(value):
            if isinstance(value, dict):
                return {k: reverse(value[k]) for k in reversed(list(value))}
            if isinstance(value, list):
                return [reverse(v) for v in value]
            return value
        second = render.texts(Results(reverse(load().data)))
        self.assertEqual(first, second)
        self.assertIsNotNone(first[1])

    def test_speed_md_is_the_stored_one(self):
        speed = render.texts(load())[1]
        if os.environ.get("FIGURES_REGENERATE") == "1":
            with open(EXPECTED_SPEED, "w") as f:
                f.write(speed)
        with open(EXPECTED_SPEED) as f:
            self.assertEqual(speed, f.read())

    def test_the_frame_table_shows_the_bare_loop_and_phongd_medians(self):
        results = load()
        bare = median_entry(results.run("bare-egl")["entries"], "BM_BareDrawReadback")["real_time"]
        draw = median_entry(results.run("render")["entries"], "BM_DrawReadback/0")["real_time"]
        measured = render.texts(results)[0][("README.md", "figures")]
        self.assertIn(f"| bare loop: draw + readback | {bare:.2f} ms", measured)
        self.assertIn(f"| phongd: draw + readback | {draw:.2f} ms", measured)
        self.assertIn(f"| {draw / bare:.2f} (CPU", measured)
        self.assertIn(f"at commit {results['commit_short']} ({results['tree']})", measured)

    def test_the_http_rows_are_medians_of_the_alternations(self):
        results = load()
        self.assertEqual(results.options["alternations"], 3)
        rates = [results.run(f"alt-{a}-wrk-2")["rps"] for a in (1, 2, 3)]
        self.assertEqual(len(set(rates)), 3, "the stored alternations must differ, or a median proves nothing")
        measured = render.texts(results)[0][("README.md", "figures")]
        row = re.search(r"^\| 2 connections \| ([0-9.]+) \|", measured, re.M)
        self.assertIsNotNone(row)
        self.assertEqual(row.group(1), f"{sorted(rates)[1]:.1f}")

    def test_a_step_that_did_not_run_leaves_its_blocks(self):
        results = load()
        for name in [n for n, run in results.data["runs"].items() if run["step"] == "workers"]:
            del results.data["runs"][name]
        texts, speed, skipped = render.texts(results)
        self.assertNotIn(("README.md", "figures:workers"), texts)
        self.assertIsNone(speed)
        self.assertIn("README.md figures:workers", skipped)
        self.assertIn(("README.md", "figures"), texts)
        self.assertIn(("docs/scene-format.md", "figures:png-settings"), texts)

    def test_a_step_run_alone_gets_its_blocks(self):
        # --only budget: no http step, so no /v1/info of its own; the GL renderer comes from the
        # /v1/info read when measuring began.
        results = load()
        info = results.run("info")["info"]
        results.data["runs"] = {n: r for n, r in results.data["runs"].items() if r["step"] == "budget"}
        results.data["machine"]["phongd_info"] = info
        texts, speed, _ = render.texts(results)
        self.assertEqual(set(texts), {("docs/error-budget.md", "figures:budget-calibration"),
                                      ("docs/error-budget.md", "figures:budget-cost")})
        self.assertIn(f"EGL on {info['gl']['renderer']} (ms", texts[("docs/error-budget.md", "figures:budget-cost")])
        self.assertIsNone(speed)

    def test_a_quick_run_says_so_in_every_block(self):
        results = load()
        self.assertTrue(results.options["quick"])
        texts, speed, _ = render.texts(results)
        self.assertTrue(texts[("README.md", "figures")].startswith("**A `--quick` smoke run**"))
        self.assertTrue(texts[("README.md", "figures:workers")].startswith(render.QUICK_NOTE))
        self.assertIn("**A `--quick` smoke run**", speed)
        results.data["options"]["quick"] = False
        texts, speed, _ = render.texts(results)
        self.assertFalse(any("--quick" in t for t in texts.values()))
        self.assertNotIn("--quick", speed)


class BlocksTest(unittest.TestCase):
    TEXT = "head\n<!-- figures:x:begin -->\nold\n<!-- figures:x:end -->\ntail\n"

    def test_only_what_lies_between_the_markers_changes(self):
        self.assertEqual(blocks.replace_block(self.TEXT, "figures:x", "\nnew\nlines\n\n"),
                         "head\n<!-- figures:x:begin -->\nnew\nlines\n<!-- figures:x:end -->\ntail\n")

    def test_missing_repeated_or_reversed_markers_are_refused(self):
        for text in ("no markers\n", self.TEXT + self.TEXT,
                     "<!-- figures:x:end -->\n<!-- figures:x:begin -->\n"):
            with self.assertRaises(blocks.MarkersMissing):
                blocks.replace_block(text, "figures:x", "new")
        # "figures" is not "figures:x": the README's own block is told apart from the named ones.
        with self.assertRaises(blocks.MarkersMissing):
            blocks.replace_block(self.TEXT, "figures", "new")

    def test_the_docs_keep_everything_outside_their_blocks(self):
        texts = render.texts(load())[0]
        work = tempfile.mkdtemp(prefix="figures-render-test-")
        self.addCleanup(shutil.rmtree, work)
        for path in {p for p, _ in texts}:
            os.makedirs(os.path.join(work, os.path.dirname(path)), exist_ok=True)
            shutil.copy(os.path.join(ROOT, path), os.path.join(work, path))
        # A file without one of its blocks keeps that one and gets the others.
        with open(os.path.join(work, "docs/error-budget.md")) as f:
            budget = f.read().replace("<!-- figures:budget-cost:end -->", "")
        with open(os.path.join(work, "docs/error-budget.md"), "w") as f:
            f.write(budget)
        outcome = blocks.write_blocks(texts, root=work)
        self.assertIsNotNone(outcome[("docs/error-budget.md", "figures:budget-cost")])
        self.assertIsNone(outcome[("docs/error-budget.md", "figures:budget-calibration")])

        def outside(text):
            return re.sub(r"(<!-- (\S+):begin -->\n).*?(<!-- \2:end -->)", r"\1\3", text, flags=re.S)

        for (path, tag), why in outcome.items():
            with open(os.path.join(ROOT, path)) as f:
                before = f.read()
            if path == "docs/error-budget.md":
                before = budget
            with open(os.path.join(work, path)) as f:
                after = f.read()
            self.assertEqual(outside(before), outside(after), path)
            if why is None:
                self.assertIn(f"<!-- {tag}:begin -->\n{texts[(path, tag)]}<!-- {tag}:end -->", after)

    def test_render_command_prints_speed_md(self):
        done = subprocess.run([sys.executable, "-m", "bench.figures", "render", STORED, "--no-write"], cwd=ROOT,
                              capture_output=True, text=True, timeout=60)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(done.stdout, render.texts(load())[1])


if __name__ == "__main__":
    unittest.main()
