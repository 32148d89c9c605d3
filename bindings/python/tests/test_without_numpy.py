"""Without numpy, the binding takes nested sequences and returns lists of tuples."""

from conftest import run_python

CODE = r"""
import sys
sys.modules['numpy'] = None  # makes `import numpy` fail
import shellgrid
from shellgrid import _arrays
assert _arrays.np is None
info = shellgrid.validate_mesh([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], [(0, 1, 2), (0, 2, 3)])
assert (info.n_vertices, info.n_faces, info.n_edges, info.area) == (4, 2, 5, 1.0), info
flat = shellgrid.validate_mesh([0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 2.0])
assert flat.n_faces == 1
xyz, tri, binfo = shellgrid.builtin_surface('dome')
assert isinstance(xyz, list) and len(xyz) == binfo.n_vertices and len(xyz[0]) == 3
assert isinstance(tri[0][0], int) and len(tri) == binfo.n_faces
again = shellgrid.validate_mesh(xyz, tri)
assert again.n_faces == binfo.n_faces
assert len(shellgrid.builtin_supports('dome')) == binfo.n_supports
for bad, exc in (([(0, 0)], ValueError), ([0, 1], ValueError)):
    try:
        shellgrid.validate_mesh(bad, [(0, 1, 2)])
        raise SystemExit('accepted ' + repr(bad))
    except exc:
        pass
for bad, exc in (([(0, 1, -1)], ValueError), ([(0, 1, 1.5)], ValueError), ([(0, 1, 'a')], TypeError)):
    try:
        shellgrid.validate_mesh([(0, 0, 0), (1, 0, 0), (0, 1, 0)], bad)
        raise SystemExit('accepted ' + repr(bad))
    except exc:
        pass
try:
    shellgrid.validate_mesh([(0, 0, float('nan')), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)])
except shellgrid.ShellgridError as e:
    assert e.name == 'SG_ERR_NON_FINITE'
print('ok')
"""


def test_binding_works_without_numpy():
    r = run_python(CODE, {})
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.strip() == "ok"
