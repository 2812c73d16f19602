# The whole energy from Python (doc/python.md, doc/rigidity_and_handles.md): rigidity weights, soft
# controls and soft points give arap_deform's results to the bit, on the surface, through the volume
# and on a tetrahedral mesh file, as does a soup the tool repairs; bad arrays raise ValueError naming
# the argument and leave the object as it was. Runs are short (a few rounds): equality to the bit
# needs no convergence.
import json
import subprocess

import numpy as np
import pytest

import arap
from conftest import problem, read_off, tool

ROUNDS = ("--accelerate", "anderson", "--tolerance", "1e-6", "--iterations", "40")
MODULE_ROUNDS = dict(acceleration="anderson", tolerance=1e-6, iterations=40)


def run_tool(mesh, sel, def_, energy, tmp_path, *options, out_name="out.off", rounds=ROUNDS):
    out, stats = tmp_path / out_name, tmp_path / "stats.json"
    subprocess.run([tool(), str(mesh), "--sel", str(sel), "--def", str(def_), "--energy", energy, "--out", str(out),
                    "--stats", str(stats), "--quiet", *rounds, *options], check=True)
    return out, json.load(open(stats))


_targets = {}


def tool_targets(p, tmp_path):
    # The tool's own targets (its --iterations 0 run puts the handles there), as test_equal_to_tool.py.
    if p.name not in _targets:
        out, _ = run_tool(p.off, p.sel, p.def_, "spokes", tmp_path, "--iterations", "0", rounds=())
        _targets[p.name] = read_off(out)[0][p.controls]
    return _targets[p.name]


def check_same(P, report, expected, stats):
    assert np.array_equal(P, expected), f"largest difference {np.abs(P - expected).max()}"
    assert report.iterations == stats["iterations"]
    assert report.energy_trace == stats["energy_trace"]
    assert report.handle_trace == stats["handle_trace"]
    for key in ("final_handle_energy", "final_rigidity_energy"):
        assert getattr(report, key) == stats[key], key


def rigidity_of(p):
    # Stiffer towards the handles, 0 on a few vertices.
    w = 1.0 + 9.0 * (np.arange(len(p.V)) % 7) / 6.0
    w[::97] = 0.0
    return w


def free_face(p, k=0):
    # The k-th face whose three vertices are free: its point is in the region.
    return int(np.flatnonzero((p.status[p.F] == 1).all(axis=1))[k])


def write_lines(path, rows):
    path.write_text("".join(" ".join(repr(float(x)) if i else str(int(x)) for i, x in enumerate(r)) + "\n" for r in rows))


@pytest.mark.parametrize("option", ["rigidity", "soft", "points"])
def test_surface_option_equals_tool(option, tmp_path):
    p = problem("cactus")
    targets = tool_targets(p, tmp_path)
    kwargs, options = {}, []
    if option == "rigidity":
        kwargs["rigidity"] = rigidity_of(p)
        np.savetxt(tmp_path / "w.rig", kwargs["rigidity"], fmt="%.17g")
        options = ["--rigidity", str(tmp_path / "w.rig")]
    elif option == "soft":
        kwargs["soft_controls"] = 0.5
        options = ["--soft-handles", "0.5"]
    else:
        f = [free_face(p, 0), free_face(p, 5)]
        b = np.array([[0.2, 0.3, 0.5], [0.6, 0.3, 0.1]])
        t = np.einsum("kj,kji->ki", b, p.V[p.F[f]]) + [0.0, 0.5, 0.2]
        w = np.array([5.0, 2.0])
        write_lines(tmp_path / "p.txt", [[f[k], *b[k], *t[k], w[k]] for k in range(2)])
        kwargs.update(point_faces=f, point_barycentric=b, point_targets=t, point_weights=w)
        options = ["--point-handles", str(tmp_path / "p.txt")]
    out, stats = run_tool(p.off, p.sel, p.def_, "spokes-and-rims", tmp_path, *options)
    P, report = arap.deform(p.V, p.F, p.roi, p.controls, targets, return_report=True, **MODULE_ROUNDS, **kwargs)
    check_same(P, report, read_off(out)[0], stats)
    if option != "rigidity":
        assert report.final_handle_energy > 0


@pytest.mark.skipif(not arap.has_tetgen, reason="the module is built without TetGen")
def test_through_volume_equals_tool(tmp_path):
    # tet-elements: its cells are tetrahedra, so the rigidity takes the whole rule (inside vertices,
    # then the mean of the corners).
    energy = "tet-elements"
    p = problem("cylinder")
    targets = tool_targets(p, tmp_path)
    w = rigidity_of(p)
    np.savetxt(tmp_path / "w.rig", w, fmt="%.17g")
    f = free_face(p)
    b = np.array([[0.2, 0.3, 0.5]])
    t = b @ p.V[p.F[f]] + [0.0, 0.0, 1.0]
    write_lines(tmp_path / "p.txt", [[f, *b[0], *t[0], 3.0]])
    out, stats = run_tool(p.off, p.sel, p.def_, energy, tmp_path, "--rigidity", str(tmp_path / "w.rig"),
                          "--soft-handles", "2", "--point-handles", str(tmp_path / "p.txt"))
    P, report = arap.deform_through_volume(p.V, p.F, p.free, p.controls, targets, energy=energy, return_report=True,
                                           rigidity=w, soft_controls=2.0, point_faces=[f], point_barycentric=b,
                                           point_targets=t, point_weights=[3.0], **MODULE_ROUNDS)
    check_same(P, report, read_off(out)[0], stats)


def write_medit(path, TV, T):
    with open(path, "w") as out:
        out.write(f"MeshVersionFormatted 2\nDimension 3\nVertices\n{len(TV)}\n")
        out.writelines(f"{x!r} {y!r} {z!r} 0\n" for x, y, z in TV)
        out.write(f"Tetrahedra\n{len(T)}\n")
        out.writelines(f"{a + 1} {b + 1} {c + 1} {d + 1} 0\n" for a, b, c, d in T)
        out.write("End\n")


@pytest.mark.skipif(not arap.has_tetgen, reason="the module is built without TetGen")
def test_tet_mesh_points_and_rigidity_equal_tool(tmp_path):
    p = problem("cylinder")
    TV, T = arap.tetrahedralize(p.V, p.F)
    write_medit(tmp_path / "c.mesh", TV, T)
    status = np.concatenate([p.status, np.ones(len(TV) - len(p.V), dtype=np.int8)])
    (tmp_path / "c.sel").write_text("".join(f"{s}\n" for s in status))
    w = 1.0 + (np.arange(len(T)) % 3)
    np.savetxt(tmp_path / "w.rig", w, fmt="%.17g")
    inside = np.flatnonzero((status[T] == 1).all(axis=1))
    cells = [int(inside[len(inside) // 3]), int(inside[len(inside) // 2])]
    b = np.array([[0.1, 0.2, 0.3, 0.4], [0.25, 0.25, 0.25, 0.25]])
    t = np.einsum("kj,kji->ki", b, TV[T[cells]]) + [0.0, 0.3, 0.0]
    write_lines(tmp_path / "p.txt", [[cells[k], *b[k], *t[k], 4.0] for k in range(2)])
    out, stats = run_tool(tmp_path / "c.mesh", tmp_path / "c.sel", p.def_, "tet-elements", tmp_path, "--rigidity",
                          str(tmp_path / "w.rig"), "--point-handles", str(tmp_path / "p.txt"), out_name="out.mesh")
    d = arap.VolumeDeformation(TV, T, energy="tet-elements", rigidity=w)
    d.insert_roi(np.flatnonzero(status > 0))
    d.insert_controls(p.controls)
    k = d.insert_points(cells, b, 4.0, t)
    assert list(k) == [0, 1] and d.num_points == 2
    d.preprocess()
    # The tool's targets: its --iterations 0 run puts the handles there.
    placed, _ = run_tool(tmp_path / "c.mesh", tmp_path / "c.sel", p.def_, "tet-elements", tmp_path, "--iterations", "0",
                         out_name="placed.mesh", rounds=())
    d.set_targets(p.controls, read_medit_points(placed)[p.controls])
    report = d.deform(40, 1e-6, acceleration="anderson", record_energy=True)
    check_same(d.positions, report, read_medit_points(out), stats)


def read_medit_points(path):
    lines = open(path).read().split("\n")
    at = lines.index("Vertices")
    n = int(lines[at + 1])
    return np.array([[float(x) for x in line.split()[:3]] for line in lines[at + 2 : at + 2 + n]])


def test_repaired_soup_equals_tool(tmp_path):
    # The bar with every other face of its first hundred turned: the tool repairs the orientations,
    # and so does the module by default, with the output in the input's numbering.
    p = problem("bar")
    F = p.F.copy()
    F[:100:2] = F[:100:2, ::-1]
    off = tmp_path / "bar.off"
    with open(off, "w") as out:
        out.write(f"OFF\n{len(p.V)} {len(F)} 0\n")
        out.writelines(f"{x!r} {y!r} {z!r}\n" for x, y, z in p.V)
        out.writelines(f"3 {a} {b} {c}\n" for a, b, c in F)
    targets = tool_targets(p, tmp_path)
    out, stats = run_tool(off, p.sel, p.def_, "spokes-and-rims", tmp_path)
    assert stats["reoriented_faces"] > 0
    P, report = arap.deform(p.V, F, p.roi, p.controls, targets, return_report=True, **MODULE_ROUNDS)
    check_same(P, report, read_off(out)[0], stats)
    with pytest.raises(ValueError, match="pass repair=True"):
        arap.deform(p.V, F, p.roi, p.controls, targets, repair=False)


def test_a_bowtie_vertex_is_repaired_and_follows_its_copies():
    # Two triangles meeting at vertex 0 only: its copy shares its position and role.
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]], dtype=np.float64)
    F = np.array([[0, 1, 2], [0, 3, 4]])
    P = arap.deform(V, F, [0, 1, 2, 3, 4], [1, 3], [[1, 0, 1], [-1, 0, 1]], iterations=50)
    assert P.shape == (5, 3) and np.isfinite(P).all()
    assert np.array_equal(P[1], [1, 0, 1]) and np.array_equal(P[3], [-1, 0, 1])


def square_session():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float64)
    F = np.array([[0, 1, 2], [1, 3, 2]])
    d = arap.SurfaceDeformation(V, F)
    d.insert_roi([1, 2, 3])
    return d


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda d: d.insert_soft_controls([3], [0.0]), "weights has the weight 0"),
        (lambda d: d.insert_soft_controls([3], [np.nan]), "weights has a non-finite entry"),
        (lambda d: d.insert_soft_controls([3, 2], [1.0]), "weights has shape \\(1,\\); it must have shape \\(2,\\)"),
        (lambda d: d.insert_points([2], [[1, 0, 0]], [1.0]), "elements has index 2"),
        (lambda d: d.insert_points([0], [[0.5, 0.5, 1e-8]], [1.0]), "barycentric row 0 sums to"),
        (lambda d: d.insert_points([0], [[1, 0, 0, 0]], [1.0]), "barycentric has shape"),
        (lambda d: d.insert_points([0], [[1, 0, 0]], [-1.0]), "weights has the weight -1"),
        (lambda d: d.insert_points([0], [[1, 0, 0]], [1.0], [[np.inf, 0, 0]]), "targets row 0 has a non-finite"),
        (lambda d: d.set_point_targets([0], [[0, 0, 0]]), "points has index 0"),
    ],
)
def test_bad_handle_arrays_raise_and_change_nothing(call, match):
    d, fresh = square_session(), square_session()
    with pytest.raises(ValueError, match=match):
        call(d)
    assert d.num_points == 0
    for s in (d, fresh):
        s.insert_controls([3])
        s.set_targets([3], [[1.0, 1.0, 0.5]])
    assert np.array_equal(d.deform(10, 0).energy_trace, fresh.deform(10, 0).energy_trace)
    assert np.array_equal(d.positions, fresh.positions)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(rigidity=np.ones(3)), "rigidity has shape \\(3,\\); it must have shape \\(4,\\)"),
        (dict(rigidity=[1, 1, -1, 1]), "rigidity has the negative weight"),
        (dict(rigidity=[1, np.nan, 1, 1]), "rigidity has a non-finite entry"),
        (dict(soft_controls=[1, 1]), "soft_controls has shape"),
        (dict(soft_controls=-2.0), "soft_controls has the weight -2"),
        (dict(point_faces=[5], point_barycentric=[[1, 0, 0]], point_targets=[[0, 0, 0]], point_weights=1.0),
         "point_faces has index 5"),
        (dict(point_faces=[0], point_barycentric=[[0.3, 0.3, 0.3]], point_targets=[[0, 0, 0]], point_weights=1.0),
         "point_barycentric row 0 sums to"),
        (dict(point_faces=[0], point_barycentric=[[1, 0, 0]], point_targets=[[0, 0, 0]]), "point_faces needs"),
        (dict(point_barycentric=[[1, 0, 0]]), "point_barycentric is given without point_faces"),
    ],
)
def test_bad_one_off_arrays_raise(kwargs, match):
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], dtype=np.float64)
    F = np.array([[0, 1, 2], [1, 3, 2]])
    with pytest.raises(ValueError, match=match):
        arap.deform(V, F, [1, 2, 3], [3], [[1.0, 1.0, 0.5]], **kwargs)


def test_volume_rigidity_is_per_cell():
    TV = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]], dtype=np.float64)
    T = np.array([[0, 1, 2, 3], [1, 2, 3, 4]])
    with pytest.raises(ValueError, match="one weight per tetrahedron"):
        arap.VolumeDeformation(TV, T, energy="tet-elements", rigidity=np.ones(5))
    with pytest.raises(ValueError, match="one weight per vertex"):
        arap.VolumeDeformation(TV, T, energy="tet-spokes", rigidity=np.ones(2))
    d = arap.VolumeDeformation(TV, T, energy="tet-elements", rigidity=[1.0, 2.0])
    d.insert_roi([1, 2, 3, 4])
    d.insert_controls([0])
    with pytest.raises(ValueError, match="elements has index 2"):
        d.insert_points([2], [[1, 0, 0, 0]], 1.0)
    with pytest.raises(ValueError, match="barycentric row 0 sums to"):
        d.insert_points([1], [[0.5, 0.5, 0.5, 0]], 1.0)
    k = d.insert_points([1], [[0, 0, 0, 1]], 1.0, [[1.5, 1, 1]])
    d.set_point_targets(k, [[2.0, 1, 1]])
    report = d.deform(20, 0, acceleration="none", record_energy=True)
    assert report.final_handle_energy > 0 and report.final_rigidity_energy >= 0
    assert d.positions[4][0] > 1.0
