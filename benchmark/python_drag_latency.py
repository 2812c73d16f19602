#!/usr/bin/env python3
"""Per-frame cost of an interactive drag from Python, beside the C++ drag_latency benchmark.

The same steps as benchmark/drag_latency.cpp on the Botsch08 plane: the region and the handles of
plane.sel, preprocess, a first deform (not timed), then per drag: move the handles by
(0.002, 0.001, 0.003) and deform again from the last solution, 5 plain rounds, tolerance 0, every
core; the mean over the drags. Two ways to move the handles: translate() (what drag_latency calls)
and set_targets() with the new positions (what a viewer does). With --cpp, the C++ benchmark runs
before and after each Python run (drag_latency --levels 0 --no-cgal), so that both see the same
machine load, and the table gives the ratio.

Usage: python_drag_latency.py [--data DIR] [--drags D] [--rounds K] [--repeats R] [--cpp PATH]
Run with the interpreter the module was built for and PYTHONPATH=build/python.
"""
import argparse
import pathlib
import statistics
import subprocess
import time

import numpy as np

import arap


def read_off(path):
    n, m, _ = np.loadtxt(path, skiprows=1, max_rows=1, dtype=np.int64)
    V = np.loadtxt(path, skiprows=2, max_rows=n)
    F = np.loadtxt(path, skiprows=2 + n, max_rows=m, usecols=(1, 2, 3), dtype=np.int64)
    return V, F


def drag_seconds(V, F, status, drags, rounds, use_targets):
    d = arap.SurfaceDeformation(V, F)
    d.insert_roi(np.flatnonzero(status > 0))
    handles = np.flatnonzero(status == 2)
    d.insert_controls(handles)
    d.preprocess()
    d.deform(rounds, 0, acceleration="none")  # the first deform, outside the timing
    step = np.array([0.002, 0.001, 0.003])
    targets = V[handles].copy()
    total = 0.0
    for _ in range(drags):
        t0 = time.perf_counter()
        if use_targets:
            targets += step
            d.set_targets(handles, targets)
        else:
            d.translate(handles, step)
        d.deform(rounds, 0, acceleration="none")
        total += time.perf_counter() - t0
    return total / drags


def cpp_seconds(binary, drags, rounds):
    out = subprocess.run([binary, "--levels", "0", "--no-cgal", "--drags", str(drags), "--rounds", str(rounds)],
                         check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] == "plane":
            return float(cells[4])
    raise RuntimeError("no plane row in drag_latency's output:\n" + out)


def main():
    root = pathlib.Path(__file__).resolve().parents[1]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=str(root / "data" / "botsch08"))
    parser.add_argument("--drags", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--cpp", help="the drag_latency executable, run beside each Python run")
    a = parser.parse_args()

    V, F = read_off(f"{a.data}/plane.off")
    status = arap.read_selection(f"{a.data}/plane.sel", len(V))
    runs = {"python translate": [], "python set_targets": [], "C++ drag_latency": []}
    for _ in range(a.repeats):
        if a.cpp:
            runs["C++ drag_latency"].append(cpp_seconds(a.cpp, a.drags, a.rounds))
        runs["python translate"].append(drag_seconds(V, F, status, a.drags, a.rounds, False))
        runs["python set_targets"].append(drag_seconds(V, F, status, a.drags, a.rounds, True))
        if a.cpp:
            runs["C++ drag_latency"].append(cpp_seconds(a.cpp, a.drags, a.rounds))
    cpp = statistics.median(runs["C++ drag_latency"]) if a.cpp else None
    print(f"plane: {len(V)} vertices, {a.rounds} rounds per drag, mean of {a.drags} drags per run, median of "
          f"{a.repeats} runs (C++: {2 * a.repeats} runs)\n")
    print("| what | s per drag (median) | runs | vs C++ |\n|---|---|---|---|")
    for name, values in runs.items():
        if not values:
            continue
        median = statistics.median(values)
        ratio = f"{median / cpp:.3f}" if cpp else "n/a"
        print(f"| {name} | {median:.4f} | {' '.join(f'{v:.4f}' for v in values)} | {ratio} |")


if __name__ == "__main__":
    main()
