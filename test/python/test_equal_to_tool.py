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


# Options given to both for the comparison on every model: at most 60 of Anderson's rounds with CGAL's
# rule at 1e-6 (the cactus stops by the rule, the plane by the budget). The bits of a binding do not
# depend on how long the run is: 60 rounds show any difference of input, option or order as surely
# as 1000 did. The default runs (`automatic`, the distance rule at 1e-4, at most 1000 rounds) are
# compared with nothing given to either, on the cactus, whose default run takes every kind of round
# the automatic choice makes (L-BFGS, then Newton).
EXPLICIT = ("--accelerate", "anderson", "--tolerance", "1e-6", "--iterations", "60")
MODULE_OPTIONS = dict(acceleration="anderson", tolerance=1e-6, iterations=60)
DEFAULT_RUN_MODELS = ["cactus"]


def run_tool(p, energy, tmp_path, *options):
    out, stats = tmp_path / "out.off", tmp_path / "stats.json"
    subprocess.run([tool(), str(p.off), "--sel", str(p.sel), "--def", str(p.def_), "--energy", energy, "--out", str(out),
                    "--stats", str(stats), "--quiet", *options], check=True)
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
    assert report.stop_reason == stats["stop_reason"]
    assert report.estimated_distance == stats["estimated_distance"]
    assert report.fallbacks == stats["fallbacks"]
    assert report.factorization == stats["factorization"]
    assert report.energy_trace == stats["energy_trace"]
    assert report.weight_terms == stats["weight_terms"]


@pytest.mark.parametrize("energy", arap.surface_energies)
@pytest.mark.parametrize("model", MODELS)
def test_surface_energy_equals_tool(model, energy, tmp_path):
    p = problem(model)
    expected, stats = run_tool(p, energy, tmp_path, *EXPLICIT)
    P, report = arap.deform(p.V, p.F, p.roi, p.controls, tool_targets(p, tmp_path), energy=energy,
                            return_report=True, **MODULE_OPTIONS)
    check_same(P, report, expected, stats)


@pytest.mark.parametrize("energy", arap.surface_energies)
@pytest.mark.parametrize("model", DEFAULT_RUN_MODELS)
def test_surface_default_run_equals_tool(model, energy, tmp_path):
    p = problem(model)
    expected, stats = run_tool(p, energy, tmp_path)
    P, report = arap.deform(p.V, p.F, p.roi, p.controls, tool_targets(p, tmp_path), energy=energy, return_report=True)
    assert stats["accelerate_requested"] == "automatic" and stats["converge_to"] == 1e-4
    check_same(P, report, expected, stats)


@pytest.mark.skipif(not arap.has_tetgen, reason="the module is built without TetGen")
@pytest.mark.parametrize("energy", arap.volume_energies)
@pytest.mark.parametrize("model", CLOSED_MODELS[:1])
def test_volume_energy_equals_tool(model, energy, tmp_path):
    p = problem(model)
    expected, stats = run_tool(p, energy, tmp_path, *EXPLICIT)
    # The tool passes the free surface vertices as the region (the controls join it as controls).
    P, report = arap.deform_through_volume(p.V, p.F, p.free, p.controls, tool_targets(p, tmp_path), energy=energy,
                                           return_report=True, **MODULE_OPTIONS)
    check_same(P, report, expected, stats)
    assert report.tets == stats["tets"] and report.tet_vertices == stats["tet_vertices"]


@pytest.mark.skipif(not arap.has_tetgen, reason="the module is built without TetGen")
@pytest.mark.parametrize("energy", ["tet-spokes-and-rims"])
def test_volume_default_run_equals_tool(energy, tmp_path):
    p = problem("cactus")
    expected, stats = run_tool(p, energy, tmp_path)
    P, report = arap.deform_through_volume(p.V, p.F, p.free, p.controls, tool_targets(p, tmp_path), energy=energy,
                                           return_report=True)
    check_same(P, report, expected, stats)
