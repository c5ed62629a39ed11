"""bench/figures/compare.py: the docs' figures at two git revisions, side by side,
read from a small git repository made for the test.

    python3 -m unittest tests/FiguresCompareTest.py        (from the repository's root)"""
import os, subprocess, sys, tempfile, unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, ROOT)

from bench.figures import compare  # noqa: E402

BEFORE_README = """# phongd
Some prose with 3 numbers, 1.5 and 2.
<!-- figures:begin -->
Generated at 0b89512 on 2 cores.
| form | req/s | ratio |
|---|---|---|
| primitive | 128.5 | 1.00 |
| inline | 85.3 | 1.51 |
| glb | 92.7 | 1.39 |
<!-- figures:end -->
Prose after, 7 and 8.
"""

AFTER_README = BEFORE_README.replace("0b89512", "4ee2d42").replace("| 85.3 | 1.51 |", "| 101.0 | 1.27 |") \
    .replace("| glb | 92.7 | 1.39 |\n", "| glb | 92.7 | 1.39 |\n| uploaded | 128.0 | 1.00 |\n") \
    .replace("Prose after, 7 and 8.", "Prose after, 9 and 10.")

SPEED = "# Speed\n\nThe frame takes 5.1 ms.\n"


def git(root, *args):
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=root, check=True,
                   capture_output=True)


def write(root, path, text, mode="w"):
    os.makedirs(os.path.dirname(os.path.join(root, path)) or root, exist_ok=True)
    with open(os.path.join(root, path), mode) as f:
        f.write(text)


class MergeLineTest(unittest.TestCase):
    def test_each_differing_number_is_written_before_arrow_after(self):
        self.assertEqual(compare.merge_line("| inline | 85.3 | 1.51 | 352 |", "| inline | 101.0 | 1.51 | 1,580,606 |"),
                         "| inline | 85.3 → 101.0 | 1.51 | 352 → 1,580,606 |")

    def test_a_commit_hash_is_a_value_and_a_word_is_not(self):
        self.assertEqual(compare.skeleton("at 0b89512 (clean), decade 1e-06"), "at # (clean), decade #")
        self.assertEqual(compare.skeleton("level 95 of phong/24, x86"), "level # of phong/#, x86")

    def test_lines_align_by_their_words(self):
        lines, changed = compare.side_by_side("a 1\nb 2\nc 3", "a 1\nb 5\nnew 4\nc 3")
        self.assertEqual(lines, ["a 1", "b 2 → 5", "after only: new 4", "c 3"])
        self.assertEqual(changed, 2)
        lines, changed = compare.side_by_side("a 1\nb 2\nc 3", "a 1\nb 5\nnew 4\nc 3", changed_only=True)
        self.assertEqual(lines, ["b 2 → 5", "after only: new 4"])


class ReportTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        root = self.root = self.folder.name
        git(root, "init", "-q")
        write(root, "README.md", BEFORE_README)
        write(root, "docs/speed.md", SPEED)
        write(root, "docs/nested/inner.md", "<!-- figures:inner:begin -->\n1\n<!-- figures:inner:end -->\n")
        write(root, "docs/images/same.png", "\x89PNG same")
        write(root, "docs/images/drawn.png", "\x89PNG first")
        write(root, "docs/bench/gone.csv", "a,b\n1,2\n")
        git(root, "add", "-A")
        git(root, "commit", "-q", "-m", "before")
        git(root, "tag", "before")
        write(root, "README.md", AFTER_README)
        write(root, "docs/speed.md", SPEED.replace("5.1", "4.8"))
        write(root, "docs/nested/inner.md", "<!-- figures:inner:begin -->\n2\n<!-- figures:inner:end -->\n")
        write(root, "docs/images/drawn.png", "\x89PNG second")
        os.remove(os.path.join(root, "docs/bench/gone.csv"))
        write(root, "docs/images/new.svg", "<svg/>")
        git(root, "add", "-A")
        git(root, "commit", "-q", "-m", "after")

    def tearDown(self):
        self.folder.cleanup()

    def test_every_block_and_picture_is_compared(self):
        text = compare.report("before", "HEAD", root=self.root)
        self.assertIn("## README.md `figures`", text)
        self.assertIn("| inline | 85.3 → 101.0 | 1.51 → 1.27 |", text)
        self.assertIn("| primitive | 128.5 | 1.00 |", text)  # the same at both: as it is
        self.assertIn("after only: | uploaded | 128.0 | 1.00 |", text)
        self.assertIn("Generated at 0b89512 → ", text)
        self.assertIn("The frame takes 5.1 → 4.8 ms.", text)  # docs/speed.md whole
        self.assertNotIn("Prose after", text)  # outside every block: not a figure
        self.assertNotIn("figures:inner", text)  # docs/*.md only, not the folders below
        self.assertIn("1 byte-identical at both; 3 not:", text)
        self.assertIn("- changed: docs/images/drawn.png", text)
        self.assertIn("- added: docs/images/new.svg", text)
        self.assertIn("- removed: docs/bench/gone.csv", text)
        self.assertIn("- README.md `figures`: 3 lines differ", text)

    def test_changed_only_leaves_out_what_did_not_change(self):
        text = compare.report("before", "HEAD", changed_only=True, root=self.root)
        self.assertIn("| inline | 85.3 → 101.0 | 1.51 → 1.27 |", text)
        self.assertNotIn("| primitive | 128.5 | 1.00 |", text)

    def test_the_same_revision_twice_differs_nowhere(self):
        text = compare.report("HEAD", "HEAD", root=self.root)
        self.assertNotIn("→ ", text.split("\n", 1)[1])
        self.assertIn("3 byte-identical at both; 0 not:", text)


if __name__ == "__main__":
    unittest.main()
