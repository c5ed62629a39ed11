"""The docs' marked blocks: what lies between the lines <!-- TAG:begin --> and
<!-- TAG:end --> of a file (TAG "figures", "figures:NAME", …) is generated;
the marker lines and everything outside them stay as they are."""
import os


class MarkersMissing(ValueError):
    pass


def replace_block(text, tag, body):
    """TEXT with the block TAG's contents replaced by BODY; MarkersMissing when
    its markers are missing, repeated or out of order."""
    begin, end = f"<!-- {tag}:begin -->", f"<!-- {tag}:end -->"
    if text.count(begin) != 1 or text.count(end) != 1 or text.index(begin) > text.index(end):
        raise MarkersMissing(f"no single <!-- {tag}:begin/end --> pair")
    head, rest = text.split(begin)
    _, tail = rest.split(end)
    return f"{head}{begin}\n{body.strip(chr(10))}\n{end}{tail}"


def write_blocks(blocks, root="."):
    """Writes {(file, tag): body} into the files under ROOT, each file read and
    written once. Returns {(file, tag): None or why it was skipped}; a file
    with a block it cannot find keeps that block as it was, and gets the others."""
    outcome, by_file = {}, {}
    for (path, tag), body in blocks.items():
        by_file.setdefault(path, []).append((tag, body))
    for path, entries in by_file.items():
        full = os.path.join(root, path)
        if not os.path.exists(full):
            for tag, _ in entries:
                outcome[(path, tag)] = f"no file {path}"
            continue
        with open(full) as f:
            text = original = f.read()
        for tag, body in entries:
            try:
                text = replace_block(text, tag, body)
                outcome[(path, tag)] = None
            except MarkersMissing as error:
                outcome[(path, tag)] = str(error)
        if text != original:
            with open(full, "w") as f:
                f.write(text)
    return outcome
