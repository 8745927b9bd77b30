#!/usr/bin/env python3
"""Grid evaluation plus isolines at 1024², Rust (`apf bench`) against numpy + contourpy, in one run.

Both sides sample U_t of the paper-test1 scene on the same 1024×1024 grid over the same region
and trace the same 24 isoline levels (the levels `apf bench` chose, passed to contourpy).
Each side reports the median of its repetitions; the ratio is printed last. The Rust side's
grid and isolines medians are printed too, with their ratio (its isolines include the level
choice). The binary is `$APF_BIN`, else target/release/apf.

    pip install numpy contourpy
    cargo build --release -p apf_cli
    python3 bench/contourpy_compare.py [--grid 1024] [--repeat 9]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import contourpy
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
APF = Path(os.environ.get("APF_BIN", ROOT / "target" / "release" / "apf"))


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--grid", type=int, default=1024)
    parser.add_argument("--repeat", type=int, default=9)
    args = parser.parse_args()

    bench = json.loads(subprocess.check_output(
        [APF, "bench", "--grid", str(args.grid), "--repeat", str(args.repeat)]))
    scene = json.loads(subprocess.check_output([APF, "preset", "paper-test1"]))
    analysis = json.loads(subprocess.check_output(
        [APF, "analyze", "--no-onset", "-"], input=json.dumps(scene).encode()))
    alpha = analysis["attractors"][0]["alpha"]
    (x0, y0), (x1, y1) = bench["region"]
    levels = bench["levels"]
    n = args.grid

    goal = scene["goal"]
    obstacle = scene["obstacles"][0]
    attractor = scene["attractors"][0]

    def numpy_refresh():
        xs = np.linspace(x0, x1, n)
        ys = np.linspace(y0, y1, n)
        x, y = np.meshgrid(xs, ys)
        gx, gy = goal["position"]
        ox, oy = obstacle["position"]
        ax, ay = attractor["position"]
        u = 0.5 * goal["sigma"] * ((x - gx) ** 2 + (y - gy) ** 2)
        u += obstacle["beta"] * np.exp(-0.5 * obstacle["gamma"] * ((x - ox) ** 2 + (y - oy) ** 2))
        u -= alpha * np.exp(-0.5 * attractor["gamma"] * ((x - ax) ** 2 + (y - ay) ** 2))
        generator = contourpy.contour_generator(xs, ys, u)
        lines = [generator.lines(level) for level in levels]
        return sum(len(piece) for level_lines in lines for piece in level_lines)

    timings = []
    vertices = 0
    for _ in range(args.repeat):
        start = time.perf_counter()
        vertices = numpy_refresh()
        timings.append((time.perf_counter() - start) * 1e3)
    python_ms = statistics.median(timings)
    rust_ms = bench["grid_plus_isolines_ms"]
    print(json.dumps({
        "grid": n,
        "levels": len(levels),
        "repeat": args.repeat,
        "rust_grid_ms": round(bench["grid_ms"], 3),
        "rust_isolines_ms": round(bench["isolines_ms"], 3),
        "rust_isolines_over_grid": round(bench["isolines_ms"] / bench["grid_ms"], 2),
        "rust_grid_plus_isolines_ms": round(rust_ms, 3),
        "rust_isoline_vertices": bench["isoline_vertices"],
        "numpy_contourpy_ms": round(python_ms, 3),
        "contourpy_vertices": vertices,
        "numpy_version": np.__version__,
        "contourpy_version": contourpy.__version__,
        "speedup": round(python_ms / rust_ms, 2),
    }, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
