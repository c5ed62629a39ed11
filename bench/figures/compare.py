"""Every figure of the docs at two commits, side by side.

    python3 -m bench.figures compare BEFORE AFTER [--changed-only]

BEFORE and AFTER are git revisions (a commit, a branch, HEAD~3). The figures
are read from what each revision committed, not measured again: README.md and
docs/*.md at each (`git show`), every marked block (<!-- TAG:begin --> …
<!-- TAG:end -->, whoever wrote it: the render step or a script) and
docs/speed.md whole. Each block is printed once, as markdown, line by line:

- a line that is the same at both revisions is printed as it is;
- a line whose words are the same and whose numbers differ is printed once,
  each number that differs written "before → after";
- a line found at one revision only is printed with "before only:" or
  "after only:" in front.

The pictures and charts (docs/images/, docs/bench/) are listed last: how many
are byte-identical at both revisions, and each one added, removed or changed.

Nothing here judges a difference: a speed that moved with the machine's load
and a count that moved with the code look alike. The results files
(build/figures/results.json) say what the machine was doing."""
import difflib, re, subprocess

FILES_WITH_BLOCKS = ["README.md", "docs"]  # docs/*.md, not the folders below it
PICTURE_FOLDERS = ["docs/images", "docs/bench"]
WHOLE_FILES = ["docs/speed.md"]
ARROW = " → "

# A number as the docs write one (1,580,606 / 0.5 / -3 / 1e-06 / 12.5×), or a
# commit's short hash (at 0b89512): both change from one run to the next.
_VARYING = re.compile(r"(?<![\w.])(?:-?\d+(?:,\d{3})*(?:\.\d+)?(?:e[-+]?\d+)?|(?=[0-9a-f]*\d)[0-9a-f]{7,40})(?!\w)")
_BLOCK_BEGIN = re.compile(r"^<!-- (\S+):begin -->$", re.M)


def git(*args, root="."):
    return subprocess.run(["git", *args], cwd=root, check=True, capture_output=True, text=True).stdout


def files_at(revision, root="."):
    """{path: text} of the files that can hold blocks, at REVISION."""
    listed = git("ls-tree", "-r", "--name-only", revision, "--", *FILES_WITH_BLOCKS, root=root).split("\n")
    names = [n for n in listed if n.endswith(".md") and n.count("/") <= 1]
    return {n: git("show", f"{revision}:{n}", root=root) for n in names}


def blocks_of(files):
    """{(path, tag): body} of every marked block, and each whole file of WHOLE_FILES."""
    found = {}
    for path, text in sorted(files.items()):
        for begin in _BLOCK_BEGIN.finditer(text):
            tag = begin.group(1)
            end = text.find(f"<!-- {tag}:end -->", begin.end())
            if end >= 0:
                found[(path, tag)] = text[begin.end():end].strip("\n")
        if path in WHOLE_FILES:
            found[(path, "(whole file)")] = text.rstrip("\n")
    return found


def skeleton(line):
    """LINE with what varies between runs masked: lines with one skeleton are one line."""
    return _VARYING.sub("#", line)


def merge_line(before, after):
    """The one line BEFORE and AFTER (same skeleton) read as: each differing value "b → a"."""
    old = _VARYING.findall(before)
    new = iter(_VARYING.findall(after))
    pieces = _VARYING.split(after)
    merged = [pieces[0]]
    for i, value in enumerate(new):
        merged.append(value if value == old[i] else f"{old[i]}{ARROW}{value}")
        merged.append(pieces[i + 1])
    return "".join(merged)


def side_by_side(before, after, changed_only=False):
    """(the lines of one block before and after, merged; how many lines differ)."""
    old, new = before.split("\n"), after.split("\n")
    matcher = difflib.SequenceMatcher(None, [skeleton(l) for l in old], [skeleton(l) for l in new], autojunk=False)
    lines, changed = [], 0
    for op, i1, i2, j1, j2 in matcher.get_opcodes():
        if op == "equal":
            for a, b in zip(old[i1:i2], new[j1:j2]):
                if a == b:
                    if not changed_only:
                        lines.append(a)
                else:
                    lines.append(merge_line(a, b))
                    changed += 1
            continue
        lines.extend("before only: " + l for l in old[i1:i2])
        lines.extend("after only: " + l for l in new[j1:j2])
        changed += (i2 - i1) + (j2 - j1)
    return lines, changed


def pictures(before, after, root="."):
    """(how many pictures are byte-identical, [(status, path)] of the others)."""
    def blobs(revision):
        listing = git("ls-tree", "-r", revision, "--", *PICTURE_FOLDERS, root=root)
        return {line.split("\t", 1)[1]: line.split()[2] for line in listing.splitlines()}
    old, new = blobs(before), blobs(after)
    same = sum(1 for p in old if new.get(p) == old[p])
    others = [("removed", p) for p in sorted(old) if p not in new]
    others += [("added", p) for p in sorted(new) if p not in old]
    others += [("changed", p) for p in sorted(old) if p in new and new[p] != old[p]]
    return same, sorted(others, key=lambda entry: entry[1])


def report(before, after, changed_only=False, root="."):
    """The whole comparison as markdown."""
    old_commit = git("rev-parse", "--short", before, root=root).strip()
    new_commit = git("rev-parse", "--short", after, root=root).strip()
    old_blocks, new_blocks = blocks_of(files_at(before, root)), blocks_of(files_at(after, root))
    out = [f"# The docs' figures: {before} ({old_commit}) → {after} ({new_commit})", ""]
    summary = []
    for key in sorted(set(old_blocks) | set(new_blocks)):
        path, tag = key
        if key not in old_blocks or key not in new_blocks:
            summary.append(f"- {path} `{tag}`: {'after' if key in new_blocks else 'before'} only")
            continue
        lines, changed = side_by_side(old_blocks[key], new_blocks[key], changed_only)
        summary.append(f"- {path} `{tag}`: {changed} line{' differs' if changed == 1 else 's differ'}")
        if changed_only and not changed:
            continue
        out += [f"## {path} `{tag}`", "", *lines, ""]
    same, others = pictures(before, after, root)
    out += ["## Pictures and charts (" + ", ".join(PICTURE_FOLDERS) + ")", "",
            f"{same} byte-identical at both; {len(others)} not:", ""]
    out += [f"- {status}: {path}" for status, path in others] or ["- none"]
    out += ["", "## Summary", "", *summary, ""]
    return "\n".join(out)
