"""validate_mesh: closed-form summaries, every library error path, and the array conversions."""

import math

import numpy as np
import pytest

import shellgrid
from shellgrid import ShellgridError

# Unit square in the XY plane, two triangles, normals up.
SQUARE_XYZ = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)
SQUARE_TRI = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.uint32)


def grid(nx, ny):
    """A planar nx x ny grid of unit squares, each split into two triangles: V = (nx+1)(ny+1), F = 2 nx ny."""
    xyz = np.array([[i, j, 0.0] for j in range(ny + 1) for i in range(nx + 1)])
    tri = []
    for j in range(ny):
        for i in range(nx):
            a = j * (nx + 1) + i
            b, c, d = a + 1, a + nx + 2, a + nx + 1
            tri += [[a, b, c], [a, c, d]]
    return xyz, np.array(tri, dtype=np.uint32)


def expect_error(name, xyz, tri, message_part=None):
    with pytest.raises(ShellgridError) as e:
        shellgrid.validate_mesh(xyz, tri)
    assert e.value.name == name, e.value
    assert shellgrid.status_name(e.value.status) == name
    if message_part:
        assert message_part in e.value.message, e.value.message
    return e.value


def test_unit_square_closed_form():
    info = shellgrid.validate_mesh(SQUARE_XYZ, SQUARE_TRI)
    assert isinstance(info, shellgrid.MeshInfo)
    assert (info.n_vertices, info.n_faces, info.n_edges, info.n_boundary_edges) == (4, 2, 5, 4)
    assert (info.n_boundary_loops, info.euler_characteristic, info.genus) == (1, 1, 0)
    assert info.area == pytest.approx(1.0, rel=1e-15)
    assert info.bbox_min == (0.0, 0.0, 0.0) and info.bbox_max == (1.0, 1.0, 0.0)
    assert info.edge_length_min == pytest.approx(1.0)
    assert info.edge_length_max == pytest.approx(math.sqrt(2))
    assert info.edge_length_mean == pytest.approx((4 + math.sqrt(2)) / 5)


def test_scaled_grid_counts_and_area():
    xyz, tri = grid(5, 3)
    info = shellgrid.validate_mesh(xyz * 2.5, tri)
    assert (info.n_vertices, info.n_faces) == (24, 30)
    assert info.n_edges == 24 + 30 - 1  # Euler: V - E + F = 1 for a disc
    assert info.n_boundary_edges == 2 * (5 + 3)
    assert info.area == pytest.approx(15 * 2.5**2)


def test_disc_with_hole_has_two_loops():
    xyz, tri = grid(3, 3)
    keep = [t for t in tri.tolist() if not (set(t) <= {5, 6, 9, 10})]  # drop the middle square's two triangles
    info = shellgrid.validate_mesh(xyz, keep)
    assert (info.n_boundary_loops, info.euler_characteristic, info.genus) == (2, 0, 0)


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_coordinate(bad):
    xyz = SQUARE_XYZ.copy()
    xyz[2, 1] = bad
    expect_error("SG_ERR_NON_FINITE", xyz, SQUARE_TRI, "vertex 2")


def test_index_out_of_range():
    expect_error("SG_ERR_INDEX_OUT_OF_RANGE", SQUARE_XYZ, [[0, 1, 2], [0, 2, 4]], "face 1 references vertex 4")


def test_index_at_uint32_max_is_out_of_range():
    expect_error("SG_ERR_INDEX_OUT_OF_RANGE", SQUARE_XYZ, np.array([[0, 1, 2**32 - 1]], dtype=np.int64))


@pytest.mark.parametrize(
    "xyz, tri",
    [
        (np.zeros((0, 3)), np.zeros((0, 3), dtype=np.uint32)),
        ([], []),
        (SQUARE_XYZ, np.zeros((0, 3), dtype=np.uint32)),
    ],
)
def test_empty_mesh(xyz, tri):
    expect_error("SG_ERR_EMPTY_MESH", xyz, tri)


def test_degenerate_face():
    xyz = np.vstack([SQUARE_XYZ, [[2, 0, 0]]])
    expect_error("SG_ERR_DEGENERATE_FACE", xyz, [[0, 1, 2], [0, 2, 3], [0, 1, 4]], "face 2")


def test_duplicate_face():
    expect_error("SG_ERR_DUPLICATE_FACE", SQUARE_XYZ, [[0, 1, 2], [0, 2, 3], [1, 2, 0]])


def test_inconsistent_orientation():
    expect_error("SG_ERR_INCONSISTENT_ORIENTATION", SQUARE_XYZ, [[0, 1, 2], [0, 3, 2]], "orient")


def test_non_manifold_edge():
    xyz = np.vstack([SQUARE_XYZ, [[0.5, 0.5, 1.0]]])
    expect_error("SG_ERR_NON_MANIFOLD_EDGE", xyz, [[0, 1, 2], [0, 2, 3], [2, 0, 4]])


def test_closed_surface():
    tet = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]
    expect_error("SG_ERR_CLOSED_SURFACE", tet, [[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]])


def test_multiple_components():
    xyz = np.vstack([SQUARE_XYZ, SQUARE_XYZ + [5, 0, 0]])
    expect_error("SG_ERR_MULTIPLE_COMPONENTS", xyz, [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])


def test_unreferenced_vertex():
    xyz = np.vstack([SQUARE_XYZ, [[9, 9, 9]]])
    expect_error("SG_ERR_UNREFERENCED_VERTEX", xyz, SQUARE_TRI, "vertex 4")


def test_bow_tie_vertex():
    xyz = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0]]
    expect_error("SG_ERR_NON_MANIFOLD_VERTEX", xyz, [[0, 1, 2], [0, 3, 4]], "vertex 0")


# ---- shapes and conversions (checked in Python before the C call) ----


@pytest.mark.parametrize("xyz", [np.zeros((4, 2)), np.zeros((2, 2, 3)), np.zeros(7), [[0, 0], [1, 1]]])
def test_bad_point_shape(xyz):
    with pytest.raises(ValueError, match="xyz must have shape"):
        shellgrid.validate_mesh(xyz, SQUARE_TRI)


@pytest.mark.parametrize("tri", [np.zeros((2, 4), dtype=np.uint32), np.zeros(5, dtype=np.uint32), [[0, 1]]])
def test_bad_triangle_shape(tri):
    with pytest.raises(ValueError, match="tri must have shape"):
        shellgrid.validate_mesh(SQUARE_XYZ, tri)


def test_negative_index_is_rejected_not_wrapped():
    with pytest.raises(ValueError, match="0..4294967295"):
        shellgrid.validate_mesh(SQUARE_XYZ, [[0, 1, 2], [0, 2, -1]])


def test_index_above_uint32_is_rejected():
    with pytest.raises(ValueError, match="0..4294967295"):
        shellgrid.validate_mesh(SQUARE_XYZ, np.array([[0, 1, 2**32]], dtype=np.int64))


def test_fractional_index_is_rejected():
    with pytest.raises(ValueError, match="non-integer"):
        shellgrid.validate_mesh(SQUARE_XYZ, [[0, 1, 2], [0, 2, 2.5]])


def test_non_numeric_index_is_rejected():
    with pytest.raises(TypeError, match="integer indices"):
        shellgrid.validate_mesh(SQUARE_XYZ, np.array([["a", "b", "c"]]))


def test_non_numeric_point_is_rejected():
    with pytest.raises(ValueError):
        shellgrid.validate_mesh([["x", 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])


@pytest.mark.parametrize("dtype", [np.int32, np.int64, np.uint16, np.uint64, np.float64])
def test_index_dtypes_are_converted(dtype):
    assert shellgrid.validate_mesh(SQUARE_XYZ, SQUARE_TRI.astype(dtype)).n_faces == 2


@pytest.mark.parametrize("dtype", [np.float32, np.int64, np.float16])
def test_point_dtypes_are_converted(dtype):
    info = shellgrid.validate_mesh(SQUARE_XYZ.astype(dtype), SQUARE_TRI)
    assert info.area == pytest.approx(1.0)


def test_flat_arrays_are_accepted():
    info = shellgrid.validate_mesh(SQUARE_XYZ.ravel(), SQUARE_TRI.ravel())
    assert (info.n_vertices, info.n_faces) == (4, 2)


def test_lists_and_tuples_are_accepted():
    info = shellgrid.validate_mesh(SQUARE_XYZ.tolist(), tuple(map(tuple, SQUARE_TRI.tolist())))
    assert info.n_edges == 5


def test_non_contiguous_views_are_copied_correctly():
    # Every second row of a padded array, and a column-sliced view: both non-contiguous.
    xyz, tri = grid(4, 4)
    padded = np.zeros((2 * len(xyz), 5))
    padded[::2, 1:4] = xyz * 3.0
    view = padded[::2, 1:4]
    assert not view.flags["C_CONTIGUOUS"]
    tri_view = np.asfortranarray(tri.astype(np.int64))[:, :]
    info = shellgrid.validate_mesh(view, tri_view)
    assert info.area == pytest.approx(16 * 9.0)
    assert info.bbox_max == (12.0, 12.0, 0.0)


def test_reversed_view_matches_the_copy():
    xyz, tri = grid(3, 2)
    rev = xyz[::-1]  # negative stride
    remapped = (len(xyz) - 1 - tri.astype(np.int64))
    a = shellgrid.validate_mesh(rev, remapped)
    b = shellgrid.validate_mesh(np.ascontiguousarray(rev), remapped)
    assert a == b


def test_inputs_are_not_modified():
    xyz, tri = grid(2, 2)
    xyz0, tri0 = xyz.copy(), tri.copy()
    shellgrid.validate_mesh(xyz, tri)
    assert np.array_equal(xyz, xyz0) and np.array_equal(tri, tri0)


def test_struct_size_check_reaches_python():
    """A caller that passes an SgMeshInfo with a too-small struct_size gets SG_ERR_STRUCT_SIZE."""
    import ctypes

    from shellgrid import _arrays, _native
    from shellgrid.mesh import SgMeshInfo

    p, t = _arrays.points_in(SQUARE_XYZ), _arrays.indices_in(SQUARE_TRI)
    info = SgMeshInfo()
    info.struct_size = 8
    with pytest.raises(ShellgridError) as e:
        _native.call("sg_mesh_validate", p.pointer, p.count, t.pointer, t.count, ctypes.byref(info))
    assert e.value.name == "SG_ERR_STRUCT_SIZE" and "struct_size" in e.value.message
    assert info.n_vertices == 0  # outputs only on success


def test_null_info_pointer_is_a_null_pointer_error():
    from shellgrid import _arrays, _native

    p, t = _arrays.points_in(SQUARE_XYZ), _arrays.indices_in(SQUARE_TRI)
    with pytest.raises(ShellgridError) as e:
        _native.call("sg_mesh_validate", p.pointer, p.count, t.pointer, t.count, None)
    assert e.value.name == "SG_ERR_NULL_POINTER" and "`info`" in e.value.message
