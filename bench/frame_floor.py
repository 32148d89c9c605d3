#!/usr/bin/env python3
"""The arithmetic floor of a direct static analysis on this core, against the issue's 5 ms goal.

A linear static solve of a rigid-jointed frame by sparse Cholesky cannot take less time than its
numeric factorisation's floating-point operations at the core's dense peak. This script measures
both on the 2,025-node (45 x 45) dome grid of `bench/frame_vs_opensees.py`:

- the factorisation's operation count: shellgrid's (AMD on the node graph, relaxed supernodes with
  their explicit zeros, the `factor_flops` field of `shellgrid analyze --json`) and METIS's nested
  dissection on the same node graph (exact column counts, the best of three seeds: the ordering
  that does best on large 2D meshes), so the floor does not rest on our ordering (shellgrid's
  count includes the zeros its relaxed supernodes compute, so its exact count is a little lower);
- the core's dense double-precision peak: numpy's matrix product (OpenBLAS) on one thread, the
  fastest of several runs at n = 1024 (dense blocks are the best case for a Cholesky kernel);
- shellgrid's whole `analyze` call (`seconds_static`, fastest of 20) for comparison.

It prints floor = fewest operations / peak. A floor above 5 ms means no direct factorisation
reaches the goal on this core, however well it is implemented.

Setup:  pip install numpy pymetis
Run:    cargo build --release && python3 bench/frame_floor.py [--shellgrid target/release/shellgrid] [--n 45]
"""

import os

for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[var] = "1"  # before numpy loads its BLAS: one core

import argparse  # noqa: E402
import json  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402

from frame_vs_opensees import write_dome_grid  # noqa: E402

GOAL_MS = 5.0


def dense_peak_gflops(n=1024, runs=7):
    """Fastest of `runs` n x n double-precision products, GFlop/s (2 n^3 operations each)."""
    import numpy as np

    rng = np.random.default_rng(1)
    a, b = rng.random((n, n)), rng.random((n, n))
    best = float("inf")
    for _ in range(runs):
        t = time.perf_counter()
        a @ b
        best = min(best, time.perf_counter() - t)
    return 2.0 * n**3 / best / 1e9


def node_graph(fe):
    """Each node's neighbours and free DOFs, from the exported FE model."""
    adj = [set() for _ in fe["nodes"]]
    for m in fe["members"]:
        i, j = m["nodes"]
        adj[i].add(j)
        adj[j].add(i)
    width = [6] * len(adj)
    for s in fe["supports"]:
        width[s["node"]] -= sum(1 for f in s["fixed"] if f)
    return adj, width


def cholesky_flops(adj, width, order):
    """Operations of the Cholesky factorisation with the nodes eliminated in `order`, each node's
    free DOFs together: the sum over DOF columns of the squared column count (diagonal included),
    the same count as shellgrid's `factor_flops` without relaxed supernodes' zeros."""
    position = {v: k for k, v in enumerate(order)}
    structure = [{u for u in adj[v] if position[u] > position[v]} for v in range(len(adj))]
    flops = 0
    for v in order:
        rows = structure[v]
        below = sum(width[u] for u in rows)
        flops += sum((width[v] - k + below) ** 2 for k in range(width[v]))
        if rows:  # the parent in the elimination tree inherits the rest of the structure
            parent = min(rows, key=position.__getitem__)
            structure[parent] |= rows - {parent}
    return flops


def metis_flops(adj, width):
    """The fewest operations of METIS nested dissection orders of the node graph (three seeds)."""
    import pymetis

    xadj, adjncy = [0], []
    for s in adj:
        adjncy.extend(sorted(s))
        xadj.append(len(adjncy))
    graph = pymetis.CSRAdjacency(xadj, adjncy)
    orders = (pymetis.nested_dissection(adjacency=graph, options=pymetis.Options(seed=seed))[0] for seed in range(3))
    return min(cholesky_flops(adj, width, list(perm)) for perm in orders)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shellgrid", default=os.path.join("target", "release", "shellgrid"))
    ap.add_argument("--n", type=int, default=45, help="dome grid of n x n nodes (default 45: 2,025 nodes)")
    args = ap.parse_args()
    try:
        import numpy  # noqa: F401
        import pymetis  # noqa: F401
    except ImportError as e:
        sys.exit(f"cannot import numpy or pymetis ({e}); run: pip install numpy pymetis")
    with tempfile.TemporaryDirectory() as tmp:
        obj, fe_path = os.path.join(tmp, "dome.obj"), os.path.join(tmp, "fe.json")
        write_dome_grid(obj, n=args.n)
        cmd = [args.shellgrid, "analyze", obj, "--units", "m", "--supports", "auto:6", "--json", "--repeat", "20",
               "--fe-model", fe_path]
        report = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        with open(fe_path) as f:
            fe = json.load(f)
    adj, width = node_graph(fe)
    ours, metis = report["factor_flops"], metis_flops(adj, width)
    peak = dense_peak_gflops()
    fewest = min(ours, metis)
    floor_ms = fewest / (peak * 1e9) * 1e3
    print(f"grid: {report['nodes']} nodes, {report['members']} members, {report['free_dofs']} free DOFs")
    print(f"factorisation: shellgrid (AMD, relaxed supernodes) {ours / 1e6:.1f} Mflop, "
          f"METIS nested dissection {metis / 1e6:.1f} Mflop")
    print(f"dense peak of one core (numpy/OpenBLAS matrix product, n = 1024): {peak:.1f} GFlop/s")
    print(f"floor: the fewer of the two, {fewest / 1e6:.1f} Mflop, at {peak:.1f} GFlop/s = {floor_ms:.2f} ms "
          f"for the factorisation alone")
    static_ms = report["seconds_static"] * 1e3
    print(f"shellgrid analyze (the whole static analysis, fastest of 20): {static_ms:.2f} ms, "
          f"{static_ms / floor_ms:.1f}x the floor")
    verdict = "above" if floor_ms > GOAL_MS else "below"
    print(f"the floor is {verdict} the {GOAL_MS:.0f} ms goal on this core")
    return 0


if __name__ == "__main__":
    sys.exit(main())
