# Bad input raises ValueError naming the problem, a failure changes neither the inputs nor the
# object, and hostile arguments never crash the interpreter.
import itertools

import numpy as np
import pytest

import arap


def small():
    # A square of two triangles: vertex 0 fixed (outside the region), 3 the control.
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float64)
    F = np.array([[0, 1, 2], [1, 3, 2]])
    return V, F, np.array([1, 2, 3]), np.array([3]), np.array([[1.0, 1.0, 0.5]])


def test_small_problem_works():
    V, F, roi, controls, targets = small()
    P = arap.deform(V, F, roi, controls, targets)
    assert np.array_equal(P[3], targets[0]) and np.array_equal(P[0], V[0])


@pytest.mark.parametrize(
    "change, match",
    [
        (dict(V=np.zeros((4, 2))), "V has shape \\(4, 2\\); it must have shape \\(n, 3\\)"),
        (dict(V=np.zeros(12)), "V has shape"),
        (dict(F=np.array([[0, 1]])), "F has shape"),
        (dict(F=np.array([[0, 1, 4]])), "F row 0 has index 4"),
        (dict(F=np.array([[0, 1, -1]])), "F row 0 has index -1"),
        (dict(F=np.array([[0, 1, 1]])), "uses vertex 1 twice"),
        (dict(F=np.array([[0, 1, 2], [0, 1, 2], [0, 1, 2]]), repair=False), "does not make a surface"),
        (dict(F=np.array([[0, 1, 2], [1, 2, 3]]), repair=False), "pass repair=True"),
        (dict(F=np.array([[0.0, 1.0, 2.0]])), "must hold integers"),
        (dict(roi=np.array([1, 7])), "roi has index 7 at position 1"),
        (dict(roi=np.array([[1, 2]])), "roi has shape \\(1, 2\\)"),
        (dict(controls=np.array([-3])), "controls has index -3"),
        (dict(targets=np.zeros((2, 3))), "targets has shape \\(2, 3\\); it must have shape \\(1, 3\\)"),
        (dict(targets=np.array([[np.nan, 0, 0]])), "targets row 0 has a non-finite coordinate"),
        (dict(V=np.array([[0, 0, 0], [1, 0, 0], [0, np.inf, 0], [1, 1, 0]])), "V row 2 has a non-finite"),
        (dict(energy="tet-elements"), "energy 'tet-elements' is not one of spokes, spokes-and-rims, sr-arap"),
        (dict(acceleration="fast"), "acceleration 'fast' is not one of automatic, anderson, lbfgs, newton, newton-krylov, none"),
        (dict(sr_update="random"), "sr_update"),
        (dict(alpha=-1.0), "alpha"),
        (dict(tolerance=float("nan")), "tolerance"),
        (dict(V="cactus.off"), "V has shape \\(\\)"),
        (dict(V=None), "V is None"),
        (dict(V=np.zeros((4, 3), dtype=complex)), "V has dtype"),
        (dict(roi=np.array([], dtype=np.int64), controls=np.array([], dtype=np.int64), targets=np.zeros((0, 3))),
         "empty ROI"),
        # Everything free but one control: fine. Nothing fixed and no control: unconstrained.
        (dict(roi=np.array([0, 1, 2, 3]), controls=np.array([], dtype=np.int64), targets=np.zeros((0, 3))),
         "unconstrained"),
    ],
)
def test_bad_input_raises_value_error(change, match):
    V, F, roi, controls, targets = small()
    args = dict(V=V, F=F, roi=roi, controls=controls, targets=targets)
    kwargs = {k: v for k, v in change.items() if k not in args}
    args.update({k: v for k, v in change.items() if k in args})
    with pytest.raises(ValueError, match=match):
        arap.deform(args["V"], args["F"], args["roi"], args["controls"], args["targets"], **kwargs)


def test_quad_face_in_the_region_deforms():
    # A polygon face is deformed as the mean of its fan triangulations (doc/surface.md).
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]], dtype=np.float64)
    F = np.array([[0, 1, 2, 3]])
    out = arap.deform(V, F, [1, 2], [2], [[1, 1, 1]])
    assert np.all(np.isfinite(out))
    assert np.array_equal(out[2], [1, 1, 1])
    assert np.array_equal(out[[0, 3, 4]], V[[0, 3, 4]])


def test_class_errors_change_nothing(cactus):
    p = cactus
    d = arap.SurfaceDeformation(p.V, p.F)
    d.insert_roi(p.roi)
    with pytest.raises(ValueError, match="indices has index"):
        d.insert_controls(np.append(p.controls, len(p.V)))  # checked whole before any is inserted
    d.insert_controls(p.controls)
    with pytest.raises(ValueError, match="is not a control vertex"):
        d.set_targets(p.free[:2], p.V[p.free[:2]])
    bad = p.targets.copy()
    bad[-1, 2] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        d.set_targets(p.controls, bad)
    with pytest.raises(ValueError, match="positions has shape"):
        d.set_targets(p.controls, p.targets[:-1])
    with pytest.raises(ValueError, match="rotation"):
        d.rotate(p.controls, np.eye(3) * 2, [0, 0, 0])
    with pytest.raises(ValueError, match="vector"):
        d.translate(p.controls, [1, 2])
    # None of it changed the object: the same result as a fresh one.
    d.set_targets(p.controls, p.targets)
    d.deform(10, 0)
    expected = arap.deform(p.V, p.F, p.roi, p.controls, p.targets, iterations=10, tolerance=0)
    assert np.array_equal(d.positions, expected)


HOSTILE = [
    None, 0, -1, 1e300, float("nan"), "x", b"\x00", [], [[]], [[[1]]], {}, object(), np.array(3),
    np.zeros((0,)), np.zeros((0, 3)), np.zeros((2, 3, 3)), np.zeros((5, 3), dtype=bool), np.zeros((5, 3), dtype="U3"),
    np.zeros((5, 3), dtype=object), np.zeros((5, 3), dtype=">f8"), np.full((5, 3), np.iinfo(np.int64).max),
    np.full((5, 3), np.iinfo(np.uint64).max, dtype=np.uint64), np.full(3, -2**31, dtype=np.int32), np.zeros((3, 1)),
    np.zeros((1, 3)), np.zeros((5, 4)), np.arange(12).reshape(4, 3)[::-1],
]


def test_fuzz_argument_checking_never_crashes():
    V, F, roi, controls, targets = small()
    base = [V, F, roi, controls, targets]
    rng = np.random.default_rng(1)
    for position, value in itertools.product(range(5), HOSTILE):
        args = list(base)
        args[position] = value
        try:
            arap.deform(*args, iterations=3)
        except (ValueError, TypeError):
            pass
    d = arap.SurfaceDeformation(V, F)
    d.insert_controls([3])
    for value, method in itertools.product(HOSTILE, ["insert_roi", "insert_controls", "set_targets", "translate",
                                                     "rotate"]):
        try:
            if method in ("insert_roi", "insert_controls"):
                getattr(d, method)(value)
            elif method == "set_targets":
                d.set_targets([3], value)
                d.set_targets(value, [[0, 0, 0]])
            elif method == "translate":
                d.translate([3], value)
            else:
                d.rotate([3], value, [0, 0, 0])
                d.rotate([3], [1, 0, 0, 0], value)
        except (ValueError, TypeError):
            pass
    # Random shapes and values for the faces and indices.
    for _ in range(200):
        shape = tuple(rng.integers(0, 5, size=rng.integers(1, 3)))
        F_random = rng.integers(-3, 8, size=shape)
        try:
            arap.deform(V, F_random, rng.integers(-1, 6, size=rng.integers(0, 5)), [3], [[1, 1, 1]], iterations=2)
        except (ValueError, TypeError):
            pass
