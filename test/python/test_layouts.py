# Any reasonable NumPy layout and integer type gives the same result to the bit, and no input is
# ever written (the inputs are made read-only: a write would raise).
import numpy as np
import pytest

import arap


def frozen(a):
    a = np.array(a, copy=True, order="K")
    a.setflags(write=False)
    return a


def layouts(p):
    yield "C int64", p.V, p.F, p.roi, p.controls, p.targets
    yield "Fortran", np.asfortranarray(p.V), np.asfortranarray(p.F), p.roi, p.controls, np.asfortranarray(p.targets)
    yield "int32", p.V, p.F.astype(np.int32), p.roi.astype(np.int32), p.controls.astype(np.int32), p.targets
    yield "uint32 / uint64", p.V, p.F.astype(np.uint32), p.roi.astype(np.uint64), p.controls.astype(np.uint16), p.targets
    # Strided views into larger arrays (no contiguous copy exists anywhere).
    V2 = np.zeros((len(p.V), 6))
    V2[:, ::2] = p.V
    F2 = np.zeros((2 * len(p.F), 3), dtype=np.int64)
    F2[::2] = p.F
    yield "strided views", V2[:, ::2], F2[::2], p.roi[::-1][::-1], p.controls, p.targets
    yield "lists", p.V.tolist(), p.F.tolist(), p.roi.tolist(), p.controls.tolist(), p.targets.tolist()


def test_layouts_and_dtypes_give_the_same_bits(cactus):
    p = cactus
    expected = arap.deform(p.V, p.F, p.roi, p.controls, p.targets, iterations=20)
    for name, V, F, roi, controls, targets in layouts(p):
        P = arap.deform(V, F, roi, controls, targets, iterations=20)
        assert np.array_equal(P, expected), name


def test_inputs_are_never_written(cactus):
    p = cactus
    args = [frozen(a) for a in (p.V, p.F, p.roi, p.controls, p.targets)]
    before = [a.copy() for a in args]
    P = arap.deform(*args, iterations=20)
    P[:] = 0  # the result is the caller's own array
    for a, b in zip(args, before):
        assert np.array_equal(a, b)
    d = arap.SurfaceDeformation(args[0], args[1])
    d.insert_roi(args[2])
    d.insert_controls(args[3])
    d.set_targets(args[3], args[4])
    d.deform(5, 0)
    positions = d.positions
    positions[:] = 0  # a copy: the object is not changed
    assert not np.array_equal(d.positions, positions)
    for a, b in zip(args, before):
        assert np.array_equal(a, b)


def test_float32_positions_read_as_their_values(cactus):
    p = cactus
    V32 = p.V.astype(np.float32)
    expected = arap.deform(V32.astype(np.float64), p.F, p.roi, p.controls, p.targets, iterations=10)
    assert np.array_equal(arap.deform(V32, p.F, p.roi, p.controls, p.targets, iterations=10), expected)
