#!/usr/bin/env python3
"""Writes the mesh-file seeds of the fuzz corpus (fuzz/corpus/): a small cube
as .glb, as .gltf with its buffer as a data: URI, and as OBJ with an MTL, and
a scene carrying each. Run from anywhere; rewrites the files in place."""
import base64
import json
import pathlib
import struct

HERE = pathlib.Path(__file__).resolve().parent / "corpus"

CORNERS = [(x, y, z) for z in (-0.5, 0.5) for y in (-0.5, 0.5) for x in (-0.5, 0.5)]
TRIANGLES = [0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 4, 6, 0, 6, 2,
             1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3]


def gltf_document(buffer_uri=None):
    positions = struct.pack("<24f", *[c for corner in CORNERS for c in corner])
    indices = struct.pack("<36H", *TRIANGLES)
    binary = positions + indices
    buffer = {"byteLength": len(binary)}
    if buffer_uri is not None:
        buffer["uri"] = buffer_uri(binary)
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        # A parent with a matrix over a child with TRS: both transform paths.
        "nodes": [{"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.25, 0, 0, 1], "children": [1]},
                  {"mesh": 0, "rotation": [0, 0.2588190451, 0, 0.9659258263], "scale": [1, 1.5, 1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.3, 1]}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
             "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]},
            {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(positions)},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices)}],
        "buffers": [buffer],
    }
    return document, binary


def glb():
    document, binary = gltf_document()
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(text), b"JSON") + text +
            struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def gltf_text():
    document, _ = gltf_document(
        lambda data: "data:application/octet-stream;base64," + base64.b64encode(data).decode())
    return json.dumps(document, separators=(",", ":")).encode()


OBJ = "mtllib cube.mtl\n" + "".join("v %g %g %g\n" % c for c in CORNERS) + "usemtl clay\n" + "".join(
    "f %d %d %d\n" % tuple(i + 1 for i in TRIANGLES[t:t + 3]) for t in range(0, len(TRIANGLES), 3))
MTL = "newmtl clay\nKa 0.1 0.05 0.02\nKd 0.8 0.4 0.2\nKs 0.5 0.5 0.5\nNs 24\n"


def scene(fields):
    return json.dumps({"image": {"width": 64, "height": 64},
                       "camera": {"position": [1.5, 1.2, 2.5]},
                       "objects": [dict({"type": "mesh"}, **fields)]}) + "\n"


def main():
    HERE.mkdir(exist_ok=True)
    (HERE / "cube.glb").write_bytes(glb())
    (HERE / "cube.gltf").write_bytes(gltf_text())
    (HERE / "cube.obj").write_text(OBJ)
    (HERE / "mesh_glb.json").write_text(scene({"gltf": base64.b64encode(glb()).decode()}))
    (HERE / "mesh_gltf.json").write_text(scene({"gltf": base64.b64encode(gltf_text()).decode()}))
    (HERE / "mesh_obj.json").write_text(scene({"obj": OBJ, "mtl": MTL}))


if __name__ == "__main__":
    main()
