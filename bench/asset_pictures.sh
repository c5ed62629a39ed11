#!/usr/bin/env bash
# The pictures of real assets in docs/assets.md: four models of Debian's
# assimp-testmodels, each sent as its file set (the scene's folder, on the
# command line), framed with "fit", drawn by `phongd render` into
# docs/images/asset-NAME.png and measured by `phongd compare` against the
# reference; the interior max of each goes between the figures:asset-pictures
# markers of docs/assets.md.
#   bench/asset_pictures.sh [PHONGD] [--pictures-to DIR]   (default build/phongd)
# --pictures-to DIR: only the pictures, written to DIR, not docs/ (no compare, no
# table; bench/doc_pictures.py --check compares them).
set -euo pipefail
cd "$(dirname "$0")/.."
phongd=build/phongd pictures=docs/images only_pictures=0
while [ $# -gt 0 ]; do
  case "$1" in
    --pictures-to) pictures=${2:?--pictures-to needs a folder}; only_pictures=1; shift ;;
    *) phongd=$1 ;;
  esac
  shift
done
phongd=$(realpath "$phongd")
mkdir -p "$pictures"
models=/usr/share/assimp/models
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rows="$work/rows"
: > "$rows"

# picture NAME FOLDER FILE DIRECTION WHAT FIELDS [OTHER FILES…]: FILE and the
# other files of FOLDER copied beside a scene that names FILE, with the
# object's further FIELDS (JSON members, or nothing); the camera looks from
# DIRECTION (x, y, z) at the model's bounds.
picture() {
  local name=$1 folder=$2 file=$3 direction=$4 what=$5 fields=$6
  shift 6
  local dir="$work/$name"
  mkdir -p "$dir"
  cp "$models/$folder/$file" "$dir/"
  for other in "$@"; do cp "$models/$folder/$other" "$dir/"; done
  cat > "$dir/scene.json" <<JSON
{"image": {"width": 384, "height": 288, "background": [0.08, 0.08, 0.1]},
 "camera": {"fit": true, "position": [$direction], "target": [0, 0, 0]},
 "ambient": 0.5,
 "lights": [{"type": "directional", "direction": [-0.4, -0.8, -0.5], "intensity": 0.8},
            {"type": "directional", "direction": [0.7, -0.3, 0.6], "intensity": 0.6}],
 "objects": [{"type": "mesh", "file": "$file"$fields}],
 "render": {"shading": "phong"}}
JSON
  "$phongd" render "$dir/scene.json" -o "$pictures/asset-$name.png"
  [ "$only_pictures" -eq 0 ] || return 0
  "$phongd" compare "$dir/scene.json" > "$dir/compare.json"
  python3 - "$dir/compare.json" "$name" "$what" "$file" >> "$rows" <<'PY'
import json, sys
result = json.load(open(sys.argv[1]))
interior = result["interior"]
print(f"| {sys.argv[2]} | `{sys.argv[4]}` | {sys.argv[3]} | {interior['max_error'] * 255:.3f}/255 | "
      f"{interior['mean_error'] * 255:.4f}/255 | {interior['pixels']} |")
PY
  echo "docs/images/asset-$name.png" >&2
}

picture engine glTF2/2CylinderEngine-glTF-Binary 2CylinderEngine.glb "1, 0.6, 1" \
  "34 primitives, 9 materials (baseColorFactor)" ""
# Its MTL writes Ka 1 and Kd 1 for both of its materials, which saturate under
# any ambient light: the scene sets ka for every part, so each part's own Kd
# and Ks (Ns 200 and 16; the default material's grey, on the −z face seen here) show.
picture cube-usemtl OBJ cube_usemtl.obj "-1.4, 0.9, -1.2" \
  "3 usemtl groups, one naming no material" ', "material": {"ka": 0.05}' cube_usemtl.mtl
picture box-textured glTF2/BoxTextured-glTF BoxTextured.gltf "1, 0.8, 1.4" \
  "baseColorTexture (PNG, its .bin beside)" "" BoxTextured0.bin CesiumLogoFlat.png
# Its MTL names its five JPEG maps with Windows paths (".\SpiderTex.jpg").
picture spider OBJ spider.obj "1, 0.7, 1.3" \
  "map_Kd with vt (5 JPEG maps, its .mtl beside)" "" spider.mtl SpiderTex.jpg drkwood2.jpg engineflare1.jpg \
  wal67ar_small.jpg wal69ar_small.jpg
[ "$only_pictures" -eq 0 ] || exit 0

commit=$(git rev-parse --short HEAD)
python3 - "$rows" "$commit" <<'PY'
import re, sys
rows, commit = open(sys.argv[1]).read(), sys.argv[2]
path = "docs/assets.md"
doc = open(path).read()
begin, end = "<!-- figures:asset-pictures:begin -->", "<!-- figures:asset-pictures:end -->"
table = ("| picture | file | what it shows | interior max | interior mean | interior pixels |\n"
         "|---|---|---|---|---|---|\n" + rows)
body = f"{begin}\n(`bench/asset_pictures.sh` at {commit}; Phong shading against the reference)\n\n{table}{end}"
doc, n = re.subn(re.escape(begin) + ".*?" + re.escape(end), lambda _: body, doc, flags=re.S)
if n != 1:
    sys.exit(f"{path}: no figures:asset-pictures markers")
open(path, "w").write(doc)
PY
echo "docs/assets.md: asset pictures updated" >&2
