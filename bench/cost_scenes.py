#!/usr/bin/env python3
"""Writes the scenes that bench/CostBench.cpp times and the heavy-scene checks
use: full-screen planes under more and more light evaluations, a finely
tessellated sphere, a stack of meshes.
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
