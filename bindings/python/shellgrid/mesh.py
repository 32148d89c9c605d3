"""Mesh validation: ``sg_mesh_validate``."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

from . import _arrays, _native


class SgMeshInfo(ctypes.Structure):
    """Mirror of the C ``SgMeshInfo`` (include/shellgrid.h); field order and types must match it exactly."""

    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("n_boundary_loops", ctypes.c_uint32),
        ("n_vertices", ctypes.c_uint64),
        ("n_faces", ctypes.c_uint64),
        ("n_edges", ctypes.c_uint64),
        ("n_boundary_edges", ctypes.c_uint64),
        ("euler_characteristic", ctypes.c_int64),
        ("genus", ctypes.c_int64),
        ("area", ctypes.c_double),
        ("bbox_min", ctypes.c_double * 3),
        ("bbox_max", ctypes.c_double * 3),
        ("edge_length_min", ctypes.c_double),
        ("edge_length_mean", ctypes.c_double),
        ("edge_length_max", ctypes.c_double),
    ]


_native.register(
    "sg_mesh_validate",
    ctypes.c_int32,
    [_native.c_double_p, ctypes.c_size_t, _native.c_uint32_p, ctypes.c_size_t, ctypes.POINTER(SgMeshInfo)],
)
_native.register("sg_mesh_info_default", SgMeshInfo, [])


@dataclass(frozen=True)
class MeshInfo:
    """Summary of a valid roof mesh. Lengths in model units, area in model units squared."""

    n_vertices: int
    n_faces: int
    n_edges: int
    n_boundary_edges: int
    n_boundary_loops: int
    euler_characteristic: int
    genus: int
    area: float
    bbox_min: tuple
    bbox_max: tuple
    edge_length_min: float
    edge_length_mean: float
    edge_length_max: float

    @classmethod
    def _from_c(cls, s: SgMeshInfo) -> "MeshInfo":
        return cls(
            n_vertices=s.n_vertices,
            n_faces=s.n_faces,
            n_edges=s.n_edges,
            n_boundary_edges=s.n_boundary_edges,
            n_boundary_loops=s.n_boundary_loops,
            euler_characteristic=s.euler_characteristic,
            genus=s.genus,
            area=s.area,
            bbox_min=tuple(s.bbox_min),
            bbox_max=tuple(s.bbox_max),
            edge_length_min=s.edge_length_min,
            edge_length_mean=s.edge_length_mean,
            edge_length_max=s.edge_length_max,
        )


def validate_mesh(xyz, tri) -> MeshInfo:
    """Validates a roof mesh and summarises it.

    Args:
        xyz: vertex positions, shape ``(n, 3)`` (or flat ``(3n,)``), converted to float64.
        tri: triangles as 0-based vertex indices, shape ``(m, 3)`` (or flat ``(3m,)``), converted to uint32.

    Raises:
        ValueError / TypeError: bad shape, negative or fractional indices (checked before the C call).
        ShellgridError: the library's verdict, e.g. ``SG_ERR_EMPTY_MESH``, ``SG_ERR_NON_FINITE``,
            ``SG_ERR_INDEX_OUT_OF_RANGE``, ``SG_ERR_NON_MANIFOLD_EDGE``, ``SG_ERR_INCONSISTENT_ORIENTATION``,
            ``SG_ERR_CLOSED_SURFACE``; its message names the vertex or face and the fix.
    """
    points = _arrays.points_in(xyz, "xyz")
    faces = _arrays.indices_in(tri, "tri")
    info = _native.checked_default("sg_mesh_info_default", SgMeshInfo)
    _native.call("sg_mesh_validate", points.pointer, points.count, faces.pointer, faces.count, ctypes.byref(info))
    return MeshInfo._from_c(info)
