# SurfaceDeformation is the C++ class's semantics: the same result as arap.deform to the bit, the
# invariants of the plain iteration, and an interactive loop on one factorization.
import numpy as np
import pytest

import arap


def session(p, energy="spokes-and-rims"):
    d = arap.SurfaceDeformation(p.V, p.F, energy=energy)
    d.insert_roi(p.roi)
    d.insert_controls(p.controls)
    d.preprocess()
    return d


@pytest.mark.parametrize("energy", arap.surface_energies)
def test_class_equals_one_off_function(cactus, energy):
    p = cactus
    d = session(p, energy)
    d.set_targets(p.controls, p.targets)
    report = d.deform(record_energy=True)  # the defaults: the one-off function's
    P, expected = arap.deform(p.V, p.F, p.roi, p.controls, p.targets, energy=energy, return_report=True)
    assert np.array_equal(d.positions, P)
    assert report.iterations == expected.iterations and report.energy_trace == expected.energy_trace


def test_plain_iteration_invariants(cactus):
    p = cactus
    d = session(p)
    d.set_targets(p.controls, p.targets)
    report = d.deform(30, 0, acceleration="none", record_energy=True)
    P = d.positions
    assert report.iterations == 30 and not report.converged
    assert np.array_equal(P[p.controls], p.targets)  # handles on their targets
    assert np.array_equal(P[p.fixed], p.V[p.fixed])  # the rest untouched
    trace = np.array(report.energy_trace)
    assert len(trace) == 30
    # A local-global round never increases the energy (up to rounding).
    assert (np.diff(trace) <= 1e-12 * trace[:-1]).all()


def test_drag_loop_continues_and_resets(cactus):
    p = cactus
    d = session(p)
    d.set_targets(p.controls, p.targets)
    d.deform(5, 0, acceleration="none")
    for _ in range(3):
        d.translate(p.controls, [0.002, 0.001, 0.003])
        d.deform(5, 0, acceleration="none")
    moved = p.targets + 3 * np.array([0.002, 0.001, 0.003])
    assert np.allclose(d.positions[p.controls], moved, rtol=0, atol=1e-12)
    d.reset()
    assert np.array_equal(d.positions, p.V)


def test_rotate_matrix_and_quaternion_agree(cactus):
    p = cactus
    angle = 0.3
    c, s = np.cos(angle), np.sin(angle)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    q = np.array([np.cos(angle / 2), 0, 0, np.sin(angle / 2)])
    center = p.V[p.controls].mean(axis=0)
    results = []
    for rotation in (R, q):
        d = session(p)
        d.rotate(p.controls, rotation, center, translation=[0.0, 0.0, 0.1])
        d.deform(0, 0)
        results.append(d.positions[p.controls])
    expected = (p.V[p.controls] - center) @ R.T + center + [0, 0, 0.1]
    assert np.allclose(results[0], expected, rtol=0, atol=1e-12)
    assert np.allclose(results[1], expected, rtol=0, atol=1e-12)


def test_overwrite_initial_geometry_makes_current_the_rest(cactus):
    p = cactus
    d = session(p)
    d.set_targets(p.controls, p.targets)
    d.deform(10, 0)
    P = d.positions
    d.overwrite_initial_geometry()
    d.reset()
    assert np.array_equal(d.positions, P)
