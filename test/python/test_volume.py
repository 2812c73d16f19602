# The volume side: TetGen's mesh of the inside, VolumeDeformation over it equal to the one-off
# deform_through_volume to the bit, and the errors of a surface that bounds no volume.
import numpy as np
import pytest

import arap
from conftest import problem

pytestmark = pytest.mark.skipif(not arap.has_tetgen, reason="the module is built without TetGen")


def test_tetrahedralize_keeps_the_surface_vertices(cactus):
    p = cactus
    TV, T = arap.tetrahedralize(p.V, p.F)
    assert TV.shape[1] == 3 and T.shape[1] == 4 and T.dtype == np.int64
    assert np.array_equal(TV[: len(p.V)], p.V)
    assert T.min() >= 0 and T.max() < len(TV)


@pytest.mark.parametrize("energy", arap.volume_energies)
def test_volume_class_equals_deform_through_volume(cactus, energy):
    p = cactus
    TV, T = arap.tetrahedralize(p.V, p.F)
    d = arap.VolumeDeformation(TV, T, energy=energy)
    # As deform_surface_through_volume: the free surface vertices, the interior, then the controls.
    d.insert_roi(p.free)
    d.insert_roi(np.arange(len(p.V), len(TV)))
    d.insert_controls(p.controls)
    d.preprocess()
    d.set_targets(p.controls, p.targets)
    # The default energy runs both defaults to the answer (the class's are the one-off function's);
    # the others 20 rounds, which show a difference of terms as surely.
    options = {} if energy == "tet-spokes-and-rims" else dict(iterations=20, tolerance=0.0)
    report = d.deform(record_energy=True, **options)
    expected, through = arap.deform_through_volume(p.V, p.F, p.free, p.controls, p.targets, energy=energy,
                                                   return_report=True, **options)
    assert np.array_equal(d.positions[: len(p.V)], expected)
    assert report.iterations == through.iterations and report.energy_trace == through.energy_trace


def test_open_surface_is_a_value_error():
    p = problem("bar")
    with pytest.raises(ValueError, match="not closed"):
        arap.tetrahedralize(p.V, p.F)
    with pytest.raises(ValueError, match="not closed"):
        arap.deform_through_volume(p.V, p.F, p.free, p.controls, p.targets)


def test_bad_tetrahedra(cactus):
    TV = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    with pytest.raises(ValueError, match="T has shape"):
        arap.VolumeDeformation(TV, [[0, 1, 2]])
    with pytest.raises(ValueError, match="T row 0 has index 4"):
        arap.VolumeDeformation(TV, [[0, 1, 2, 4]])
    with pytest.raises(ValueError, match="uses vertex 2 twice"):
        arap.VolumeDeformation(TV, [[0, 1, 2, 2]])
    with pytest.raises(ValueError, match="is not one of tet-spokes"):
        arap.VolumeDeformation(TV, [[0, 1, 2, 3]], energy="spokes")
    flat = TV.copy()
    flat[3] = [1, 1, 0]
    d = arap.VolumeDeformation(flat, [[0, 1, 2, 3]])
    d.insert_roi([1, 2, 3])
    d.insert_controls([3])
    with pytest.raises(ValueError, match="degenerate"):
        d.preprocess()
