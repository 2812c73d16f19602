# Shared by the tests of the Python module arap: the bundled Botsch08 problems, read with NumPy,
# and the arap_deform tool the results are compared with. CTest sets PYTHONPATH to the module's build
# folder, ARAP_DATA_DIR to data/ and ARAP_DEFORM to the tool.
import os
import pathlib

import numpy as np
import pytest

import arap

DATA = pathlib.Path(os.environ.get("ARAP_DATA_DIR", pathlib.Path(__file__).resolve().parents[2] / "data"))
MODELS = ["bar", "cactus", "cylinder", "plane"]
CLOSED_MODELS = ["cactus", "cylinder"]


def read_off(path):
    """Vertices (n, 3) float64 and triangles (m, 3) int64 of an ASCII OFF file."""
    tokens = [t for line in open(path) if not line.lstrip().startswith("#") for t in line.split()]
    assert tokens[0] == "OFF"
    n, m = int(tokens[1]), int(tokens[2])
    V = np.array(tokens[4 : 4 + 3 * n], dtype=np.float64).reshape(n, 3)
    rows = np.array(tokens[4 + 3 * n : 4 + 3 * n + 4 * m], dtype=np.int64).reshape(m, 4)
    assert (rows[:, 0] == 3).all()
    return V, rows[:, 1:].copy()


class Problem:
    """A Botsch08 model with its selection and handle transform."""

    def __init__(self, name):
        self.name = name
        self.off = DATA / "botsch08" / f"{name}.off"
        self.sel = DATA / "botsch08" / f"{name}.sel"
        self.def_ = DATA / "botsch08" / f"{name}.def"
        self.V, self.F = read_off(self.off)
        self.status = arap.read_selection(str(self.sel), len(self.V))
        self.transform = arap.read_transform(str(self.def_))
        self.roi = np.flatnonzero(self.status > 0)  # as arap_deform: every non-fixed vertex, controls too
        self.free = np.flatnonzero(self.status == 1)
        self.controls = np.flatnonzero(self.status == 2)
        self.fixed = np.flatnonzero(self.status == 0)
        L, t = self.transform[:3, :3], self.transform[:3, 3]
        self.targets = self.V[self.controls] @ L.T + t


_problems = {}


def problem(name):
    if name not in _problems:
        _problems[name] = Problem(name)
    return _problems[name]


@pytest.fixture
def cactus():
    return problem("cactus")


def tool():
    path = os.environ.get("ARAP_DEFORM")
    if not path or not os.path.exists(path):
        pytest.skip("ARAP_DEFORM does not name the arap_deform tool")
    return path
