# arap.deform and arap.deform_through_volume give arap_deform's result to the bit, on the four
# Botsch08 models and every energy (the volume energies on the closed ones), with the tool's default
# options; the report carries the tool's statistics. The targets are the tool's own (its run with
# --iterations 0 puts the handles there): NumPy's product with the transform can differ from Eigen's
# in the last bit, and the comparison is of the deformations, on the same input.
import json
import subprocess

import numpy as np
import pytest

import arap
from conftest import CLOSED_MODELS, MODELS, problem, read_off, tool


# Options given to both (the module and the tool share their defaults, but the comparison of the
# default runs is not in yet: see issue 22).
MODULE_DEFAULTS = ("--accelerate", "anderson", "--tolerance", "1e-6", "--iterations", "1000")
MODULE_OPTIONS = dict(acceleration="anderson", tolerance=1e-6, iterations=1000)


def run_tool(p, energy, tmp_path, *options):
    out, stats = tmp_path / "out.off", tmp_path / "stats.json"
    subprocess.run([tool(), str(p.off), "--sel", str(p.sel), "--def", str(p.def_), "--energy", energy, "--out", str(out),
                    "--stats", str(stats), "--quiet", *(options or MODULE_DEFAULTS)], check=True)
    return read_off(out)[0], json.load(open(stats))


_targets = {}


def tool_targets(p, tmp_path):
    if p.name not in _targets:
        placed, _ = run_tool(p, "spokes", tmp_path, "--iterations", "0")
        _targets[p.name] = placed[p.controls]
        assert np.allclose(_targets[p.name], p.targets, rtol=1e-15, atol=1e-15)
    return _targets[p.name]


def check_same(P, report, expected, stats):
    assert P.dtype == np.float64 and P.shape == expected.shape
    assert np.array_equal(P, expected), f"largest difference {np.abs(P - expected).max()}"
    assert report.iterations == stats["iterations"]
    assert report.converged == stats["converged"]
    assert report.fallbacks == stats["fallbacks"]
    assert report.factorization == stats["factorization"]
    assert report.energy_trace == stats["energy_trace"]
    assert report.weight_terms == stats["weight_terms"]


@pytest.mark.parametrize("energy", arap.surface_energies)
@pytest.mark.parametrize("model", MODELS)
def test_surface_energy_equals_tool(model, energy, tmp_path):
    p = problem(model)
    expected, stats = run_tool(p, energy, tmp_path)
    P, report = arap.deform(p.V, p.F, p.roi, p.controls, tool_targets(p, tmp_path), energy=energy,
                            return_report=True, **MODULE_OPTIONS)
    check_same(P, report, expected, stats)


@pytest.mark.skipif(not arap.has_tetgen, reason="the module is built without TetGen")
@pytest.mark.parametrize("energy", arap.volume_energies)
@pytest.mark.parametrize("model", CLOSED_MODELS)
def test_volume_energy_equals_tool(model, energy, tmp_path):
    p = problem(model)
    expected, stats = run_tool(p, energy, tmp_path)
    # The tool passes the free surface vertices as the region (the controls join it as controls).
    P, report = arap.deform_through_volume(p.V, p.F, p.free, p.controls, tool_targets(p, tmp_path), energy=energy,
                                           return_report=True, **MODULE_OPTIONS)
    check_same(P, report, expected, stats)
    assert report.tets == stats["tets"] and report.tet_vertices == stats["tet_vertices"]
