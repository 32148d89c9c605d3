#!/usr/bin/env python3
"""shellgrid flatten vs libigl ARAP (and LSCM) on the same meshes, one run each.

Setup:  pip install libigl numpy      (tested with libigl 2.6.3 / numpy 2)
Run:    python3 bench/flatten_vs_libigl.py [OUT_DIR]

1. `cargo run --release --example flatten_bench -- OUT_DIR` writes the meshes (the four built-in
   roofs, 1.1k-2.1k faces, and copies split 1-to-4: 4.6k, 6.2k, 7.7k, 30.8k and 33k faces) and prints shellgrid's time
   (best of 3, in process, file output excluded) and report per mesh.
2. libigl on each OBJ: harmonic initialisation with the boundary on a circle (libigl tutorial 503),
   `arap_precomputation` + `arap_solve` with 100 iterations and one pinned vertex, timed from the harmonic map to the
   result (file reading excluded); and `lscm` alone with two pinned boundary vertices.
3. Both results are measured the same way here: edge-length ratio 2D/3D rms error over unique edges,
   flipped faces (signed uv area <= 0, either orientation taken as the reference for libigl).
"""
import json
import os
import subprocess
import sys
import time

import igl
import numpy as np


def edges_of(F):
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    return np.unique(E, axis=0)


def rms_length_error(V, F, uv):
    E = edges_of(F)
    l3 = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    l2 = np.linalg.norm(uv[E[:, 0]] - uv[E[:, 1]], axis=1)
    r = l2 / l3
    return float(np.sqrt(np.mean((r - 1.0) ** 2)))


def flipped(F, uv):
    a, b, c = uv[F[:, 0]], uv[F[:, 1]], uv[F[:, 2]]
    s = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    return int(min(np.sum(s <= 0), np.sum(s >= 0)))


def libigl_arap(V, F, iterations=100):
    t = time.perf_counter()
    bnd = np.asarray(igl.boundary_loop(F), dtype=np.int32)
    bnd_uv = igl.map_vertices_to_circle(np.asfortranarray(V), bnd)
    uv0 = igl.harmonic(V, F, bnd.astype(np.int64), np.ascontiguousarray(bnd_uv), 1)
    data = igl.ARAPData()
    data.max_iter = iterations
    # One pinned vertex (translation), as shellgrid does; an empty pin set fails to factor.
    b = np.array([bnd[0]], dtype=np.int32)
    igl.arap_precomputation(V, F, 2, b, data)
    uv = igl.arap_solve(uv0[b], data, uv0)
    return time.perf_counter() - t, uv


def libigl_lscm(V, F):
    t = time.perf_counter()
    bnd = igl.boundary_loop(F)
    b = np.array([bnd[0], bnd[len(bnd) // 2]], dtype=np.int64)
    bc = np.array([[0.0, 0.0], [1.0, 0.0]])
    res = igl.lscm(V, F, b, bc)
    uv = res[0] if isinstance(res, tuple) else res
    dt = time.perf_counter() - t
    # LSCM is conformal, not isometric: rescale by total length before measuring.
    E = edges_of(F)
    s = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).sum() / np.linalg.norm(uv[E[:, 0]] - uv[E[:, 1]], axis=1).sum()
    return dt, uv * s


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "target/flatten-bench"
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    lines = subprocess.run(
        ["cargo", "run", "--release", "--quiet", "--example", "flatten_bench", "--", out],
        cwd=root, check=True, capture_output=True, text=True,
    ).stdout.splitlines()
    print(f"{'mesh':<22}{'faces':>7} | {'shellgrid s':>11} {'rms %':>7} {'flip':>4} {'method':>12} | "
          f"{'igl ARAP s':>10} {'rms %':>7} {'flip':>4} | {'igl LSCM s':>10} {'rms %':>7} | {'ARAP/ours':>9}")
    for line in lines:
        row = json.loads(line)
        path = row["file"] if os.path.isabs(row["file"]) else os.path.join(root, row["file"])
        obj = igl.readOBJ(path)  # V, TC, N, F, FTC, FN
        V = np.asarray(obj[0], dtype=np.float64)
        F = np.asarray(obj[3], dtype=np.int64)
        r = row["report"]
        ta, uva = libigl_arap(V, F)
        tl, uvl = libigl_lscm(V, F)
        name = os.path.splitext(os.path.basename(path))[0]
        print(f"{name:<22}{row['faces']:>7} | {row['seconds']:>11.4f} {100 * r['edge_length_rms_error']:>7.3f} "
              f"{r['flipped_triangles']:>4} {r['method']:>12} | {ta:>10.4f} {100 * rms_length_error(V, F, uva):>7.3f} "
              f"{flipped(F, uva):>4} | {tl:>10.4f} {100 * rms_length_error(V, F, uvl):>7.3f} | {ta / row['seconds']:>8.1f}x")


if __name__ == "__main__":
    main()
