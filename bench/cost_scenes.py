#!/usr/bin/env python3
"""Writes the scenes that bench/CostBench.cpp times and the heavy-scene checks
use: full-screen planes under more and more light evaluations, a finely
tessellated sphere, a stack of meshes, an OBJ square in parts with textures.
  bench/cost_scenes.py [DIR]   (default: build/cost-scenes)"""
import json, os, sys

here = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "cost-scenes")
os.makedirs(here, exist_ok=True)
camera = {"position": [0, 0, 3], "target": [0, 0, 0]}
plane = {"type": "plane", "normal": [0, 0, 1], "size": 10}


def area(i, samples):
    return {"type": "area", "center": [-1.5 + 0.2 * i, 2, 2], "u": [0.5, 0, 0], "v": [0, 0, 0.5],
            "samples": samples, "intensity": 0.1}


def point(i):
    return {"type": "point", "position": [-2 + 0.5 * i, 2, 2], "intensity": 0.15}


def stacked(layers, cells):
    positions, indices = [], []
    for layer in range(layers):
        z = -0.5 + layer * (1.0 / layers)
        base = len(positions) // 3
        for j in range(cells + 1):
            for i in range(cells + 1):
                positions += [-2 + 4 * i / cells, -2 + 4 * j / cells, round(z, 4)]
        for j in range(cells):
            for i in range(cells):
                a = base + j * (cells + 1) + i
                indices += [a, a + 1, a + cells + 2, a, a + cells + 2, a + cells + 1]
    return {"type": "mesh", "positions": positions, "indices": indices}


scenes = {
    "plane-1024-1point": {"image": {"width": 1024, "height": 1024}, "camera": camera, "lights": [point(0)],
                          "objects": [plane]},
    "plane-1024-8point": {"image": {"width": 1024, "height": 1024}, "camera": camera,
                          "lights": [point(i) for i in range(8)], "objects": [plane]},
    "plane-1024-area64": {"image": {"width": 1024, "height": 1024}, "camera": camera, "lights": [area(0, 64)],
                          "objects": [plane]},
    "plane-1024-16area64": {"image": {"width": 1024, "height": 1024}, "camera": camera,
                            "lights": [area(i, 64) for i in range(16)], "objects": [plane]},
    # The heaviest valid frame: 4096², 16 area lights of 64 samples, a full-screen plane.
    "plane-4096-16area64": {"image": {"width": 4096, "height": 4096}, "camera": camera,
                            "lights": [area(i, 64) for i in range(16)], "objects": [plane]},
    # Under the 16 MiB body limit, light enough not to be refused at a 12 s
    # deadline (about 30 s predicted), heavy enough to run into it.
    "plane-2048-16area64": {"image": {"width": 2048, "height": 2048}, "camera": camera,
                            "lights": [area(i, 64) for i in range(16)], "objects": [plane]},
    # A stacked mesh: one quad drawn 1.3 million times over at 4096²,
    # every layer covering the image.
    "stack-4096-quad-2.6M": {"image": {"width": 4096, "height": 4096}, "camera": camera, "lights": [point(0)],
                             "objects": [{"type": "mesh", "positions": [-2, -2, 0, 2, -2, 0, 2, 2, 0, -2, 2, 0],
                                          "indices": [0, 1, 2, 0, 2, 3] * 1300000}]},
    "sphere-512-level512-gouraud": {"image": {"width": 512, "height": 512}, "camera": camera,
                                    "lights": [point(0), point(1)],
                                    "render": {"shading": "gouraud", "tessellation": 512},
                                    "objects": [{"type": "sphere"}]},
    "stack-1024-16x100": {"image": {"width": 1024, "height": 1024}, "camera": camera, "lights": [point(0)],
                          "objects": [stacked(16, 100)]},
    # The reference's heavy row: 4096², 16×16 rays a pixel, area lights.
    "reference-4096-16x16-area": {"image": {"width": 4096, "height": 4096}, "camera": camera,
                                  "lights": [area(i, 16) for i in range(4)],
                                  "render": {"shading": "reference", "reference_samples": 16},
                                  "objects": [plane, {"type": "sphere", "radius": 0.5}]},
    "reference-256-4x4-area": {"image": {"width": 256, "height": 256}, "camera": camera,
                               "lights": [area(i, 16) for i in range(2)],
                               "render": {"shading": "reference", "reference_samples": 4},
                               "objects": [plane, {"type": "sphere", "radius": 0.5}]},
}
for name, scene in scenes.items():
    with open(os.path.join(here, name + ".json"), "w") as f:
        json.dump(scene, f, separators=(",", ":"))


# A mesh's parts and textures: an OBJ square of 32 × 32 cells (2,048
# triangles) filling a 512² image, in PARTS usemtl groups, each with the map
# TEXTURE (a checker PNG) or none; its file set beside the scene.
def checker_png(path, size):
    import struct, zlib
    rows = b"".join(b"\0" + bytes(((200, 40, 20) if ((x // 16 + y // 16) % 2) else (20, 60, 200))[c]
                                   for x in range(size) for c in range(3)) for y in range(size))
    chunk = lambda kind, data: (struct.pack(">I", len(data)) + kind + data +
                                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))


def parted_square(name, parts, texture):
    n = 32
    lines = [f"mtllib {name}.mtl"]
    lines += [f"v {-1 + 2 * i / n} {-1 + 2 * j / n} 0" for j in range(n + 1) for i in range(n + 1)]
    lines += [f"vt {4 * i / n} {4 * j / n}" for j in range(n + 1) for i in range(n + 1)]
    lines.append("vn 0 0 1")
    for c in range(n * n):
        if c % (n * n // parts) == 0:
            lines.append(f"usemtl m{c // (n * n // parts)}")
        a = (c // n) * (n + 1) + c % n + 1
        b, d = a + 1, a + n + 1
        lines += [f"f {a}/{a}/1 {b}/{b}/1 {d + 1}/{d + 1}/1", f"f {a}/{a}/1 {d + 1}/{d + 1}/1 {d}/{d}/1"]
    with open(os.path.join(here, name + ".obj"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(here, name + ".mtl"), "w") as f:
        for p in range(parts):
            f.write(f"newmtl m{p}\nKd 0.8 0.6 0.5\nKs 0.3 0.3 0.3\nNs 20\n" + (f"map_Kd {texture}\n" if texture else ""))
    scene = {"image": {"width": 512, "height": 512}, "camera": {"position": [0, 0, 2.2], "target": [0, 0, 0], "fov_y": 50},
             "lights": [{"type": "point", "position": [1, 1, 2]}],
             "objects": [{"type": "mesh", "file": name + ".obj"}], "render": {"shading": "phong"}}
    with open(os.path.join(here, name + ".json"), "w") as f:
        json.dump(scene, f, separators=(",", ":"))


for size in (256, 1024):
    checker_png(os.path.join(here, f"checker-{size}.png"), size)
for parts, size in ((1, 0), (64, 0), (1024, 0), (1, 256), (1024, 256), (1, 1024), (4, 1024)):
    parted_square(f"parts-{parts}" + (f"-tex{size}" if size else ""), parts, f"checker-{size}.png" if size else "")
