"""Cost of the Python binding layer over the raw C call (numbers go to BENCHMARKS.md, section `bindings`).

Run after `cargo build --release`:  python3 bench/bindings_python.py
Needs numpy (pip install numpy). Prints the best of 7 repeats per call, in microseconds.
"""

import ctypes
import sys
import timeit
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bindings" / "python"))

import numpy as np  # noqa: E402

import shellgrid  # noqa: E402
from shellgrid import _arrays, _native  # noqa: E402
from shellgrid.mesh import SgMeshInfo  # noqa: E402


def best_us(fn, number):
    return min(timeit.repeat(fn, number=number, repeat=7)) / number * 1e6


def main():
    xyz, tri, info = shellgrid.builtin_surface("case-study")
    p, t = _arrays.points_in(xyz), _arrays.indices_in(tri)
    out = SgMeshInfo()
    out.struct_size = ctypes.sizeof(SgMeshInfo)
    raw = _native.lib().sg_mesh_validate
    strided = np.zeros((len(xyz), 6))
    strided[:, ::2] = xyz
    view = strided[:, ::2]
    tri64 = tri.astype(np.int64)
    def overhead(points, faces):
        """Everything validate_mesh does besides the C call: conversions, struct default, status check, result."""
        a, b = _arrays.points_in(points), _arrays.indices_in(faces)
        s = _native.checked_default("sg_mesh_info_default", SgMeshInfo)
        _native.check(0)
        return a, b, shellgrid.MeshInfo._from_c(s)

    rows = [
        ("binding overhead, float64 + uint32 inputs", lambda: overhead(xyz, tri), 2000),
        ("binding overhead, strided view + int64 (copies)", lambda: overhead(view, tri64), 2000),
        ("raw ctypes sg_mesh_validate (case-study)", lambda: raw(p.pointer, p.count, t.pointer, t.count, ctypes.byref(out)), 200),
        ("validate_mesh(xyz float64, tri uint32)", lambda: shellgrid.validate_mesh(xyz, tri), 200),
        ("validate_mesh(strided view, tri int64)", lambda: shellgrid.validate_mesh(view, tri64), 200),
        ("builtin_surface('case-study')", lambda: shellgrid.builtin_surface("case-study"), 200),
        ("builtin_surfaces()", shellgrid.builtin_surfaces, 2000),
    ]
    problem = shellgrid.Problem.from_file(Path(__file__).resolve().parents[1] / "examples" / "case_study.json")
    genes = np.array([1900.0, 15.0, 0.1, -0.2])
    obj, con = np.zeros(2), np.zeros(1)
    dp = ctypes.POINTER(ctypes.c_double)
    raw_eval = _native.lib().sg_problem_evaluate
    batch = np.tile(genes, (16, 1))
    rows += [
        ("raw ctypes sg_problem_evaluate (case study)",
         lambda: raw_eval(problem, genes.ctypes.data_as(dp), 4, obj.ctypes.data_as(dp), 2, con.ctypes.data_as(dp), 1), 10),
        ("Problem.evaluate(genes)", lambda: problem.evaluate(genes), 10),
        ("16 x Problem.evaluate", lambda: [problem.evaluate(g) for g in batch], 1),
        ("Problem.evaluate_batch(16 rows)", lambda: problem.evaluate_batch(batch), 1),
        ("Problem.evaluate_batch(16 rows, progress)", lambda: problem.evaluate_batch(batch, lambda d, t: False), 1),
        ("Problem.decode(genes) + nodes + members", lambda: (lambda g: (g.nodes, g.members))(problem.decode(genes)), 10),
    ]
    print(f"case-study: {info.n_vertices} vertices, {info.n_faces} faces; numpy {np.__version__}")
    for name, fn, number in rows:
        print(f"{name:45s} {best_us(fn, number):9.1f} us")


if __name__ == "__main__":
    main()
