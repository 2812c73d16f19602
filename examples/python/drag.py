#!/usr/bin/env python3
"""An interactive-style loop: 30 small moves of the cactus's handle, one deform per frame on one
factorization, and the time each frame takes.

Usage: PYTHONPATH=build/python python3 examples/python/drag.py [data/botsch08]
"""
import pathlib
import sys
import time

import numpy as np

import arap

data = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2] / "data" / "botsch08")
off = data / "cactus.off"
n, m, _ = np.loadtxt(off, skiprows=1, max_rows=1, dtype=np.int64)
V = np.loadtxt(off, skiprows=2, max_rows=n)
F = np.loadtxt(off, skiprows=2 + n, max_rows=m, usecols=(1, 2, 3), dtype=np.int64)
status = arap.read_selection(str(data / "cactus.sel"), len(V))  # 0 fixed, 1 free, 2 handle
handles = np.flatnonzero(status == 2)

d = arap.SurfaceDeformation(V, F, energy="spokes-and-rims")
d.insert_roi(np.flatnonzero(status > 0))
d.insert_controls(handles)
report = d.preprocess()  # builds and factors the system once
print(f"{len(V)} vertices, {len(handles)} handle vertices; preprocess {report.preprocess_seconds:.4f} s "
      f"({report.factorization})")

# The handle follows a small arc, as a mouse would move it; each frame sets the new targets and runs
# 5 local-global rounds from the last frame's shape.
center = V[handles].mean(axis=0)
frames = []
for k in range(1, 31):
    offset = 0.01 * np.array([np.sin(k / 5), 0.5 * k / 30, 1 - np.cos(k / 5)])
    start = time.perf_counter()
    d.set_targets(handles, V[handles] + offset)
    d.deform(5, 0, acceleration="none")
    frames.append(time.perf_counter() - start)
    print(f"frame {k:2d}: {1000 * frames[-1]:.2f} ms")

P = d.positions
print(f"mean {1000 * np.mean(frames):.2f} ms per frame; the handle moved by {np.linalg.norm(P[handles] - V[handles], axis=1).max():.4f}")
