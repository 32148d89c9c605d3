"""The binding from several threads: results and thread-local error messages stay per thread."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np

import shellgrid

SQUARE = (np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float), np.array([[0, 1, 2], [0, 2, 3]]))


def worker(k):
    """Alternates a valid mesh and a mesh whose bad index is unique to this worker; returns what it saw."""
    seen = []
    for i in range(200):
        info = shellgrid.validate_mesh(*SQUARE)
        seen.append(info.n_edges == 5 and info.area == 1.0)
        bad = 100 + 1000 * k + i
        try:
            shellgrid.validate_mesh(SQUARE[0], [[0, 1, 2], [0, 2, bad]])
            seen.append(False)
        except shellgrid.ShellgridError as e:
            seen.append(e.name == "SG_ERR_INDEX_OUT_OF_RANGE" and f"references vertex {bad}," in e.message)
    return all(seen)


def test_validate_from_many_threads():
    with ThreadPoolExecutor(max_workers=8) as pool:
        assert all(pool.map(worker, range(16)))


def test_first_load_from_many_threads_is_safe():
    """Loading on first use from several threads at once (fresh process) gives one library and right answers."""
    from conftest import run_python

    code = (
        "import threading, shellgrid\n"
        "out = []\n"
        "def go():\n"
        "    out.append((shellgrid.library_path(), shellgrid.builtin_surface('dome')[2].n_faces))\n"
        "ts = [threading.Thread(target=go) for _ in range(8)]\n"
        "[t.start() for t in ts]; [t.join() for t in ts]\n"
        "print(len(out), len(set(out)))\n"
    )
    r = run_python(code, {})
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["8", "1"]


def test_builtin_meshes_from_many_threads_are_identical():
    ref = shellgrid.builtin_surface("case-study")
    with ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda _: shellgrid.builtin_surface("case-study"), range(12)))
    for xyz, tri, info in results:
        assert np.array_equal(xyz, ref[0]) and np.array_equal(tri, ref[1]) and info == ref[2]
