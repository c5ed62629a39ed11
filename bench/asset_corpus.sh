#!/usr/bin/env bash
# The asset corpus table of docs/assets.md: runs AssetCorpusGLTest (every
# glTF 2.0 and OBJ model of Debian's assimp-testmodels, through HTTP and
# through `phongd render`, framed with "fit") and puts the table it writes
# between the figures:asset-corpus markers. Needs build/tests/phongd_http_tests.
#   bench/asset_corpus.sh
set -euo pipefail
cd "$(dirname "$0")/.."
table=$(mktemp)
trap 'rm -f "$table"' EXIT
PHONGD_CORPUS_TABLE="$table" build/tests/phongd_http_tests --gtest_filter='AssetCorpusGLTest.*' >&2
commit=$(git rev-parse --short HEAD)
python3 - "$table" "$commit" <<'PY'
import re, sys
table, commit = open(sys.argv[1]).read(), sys.argv[2]
path = "docs/assets.md"
doc = open(path).read()
begin, end = "<!-- figures:asset-corpus:begin -->", "<!-- figures:asset-corpus:end -->"
body = f"{begin}\n(`bench/asset_corpus.sh` at {commit})\n\n{table}{end}"
doc, n = re.subn(re.escape(begin) + ".*?" + re.escape(end), lambda _: body, doc, flags=re.S)
if n != 1:
    sys.exit(f"{path}: no figures:asset-corpus markers")
open(path, "w").write(doc)
PY
echo "docs/assets.md: asset corpus table updated" >&2
