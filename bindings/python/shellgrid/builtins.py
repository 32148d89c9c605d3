"""The built-in roofs: ``sg_builtin_surface_*``."""

from __future__ import annotations

import ctypes
from dataclasses import dataclass

from . import _arrays, _native


class SgBuiltinSurfaceInfo(ctypes.Structure):
    """Mirror of the C ``SgBuiltinSurfaceInfo`` (include/shellgrid.h)."""

    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("n_supports", ctypes.c_uint32),
        ("n_vertices", ctypes.c_uint64),
        ("n_faces", ctypes.c_uint64),
        ("model_unit_m", ctypes.c_double),
        ("grid_length", ctypes.c_double),
    ]


_native.register("sg_builtin_surface_info_default", SgBuiltinSurfaceInfo, [])
_native.register("sg_builtin_surface_info", ctypes.c_int32, [ctypes.c_char_p, ctypes.POINTER(SgBuiltinSurfaceInfo)])
_native.register(
    "sg_builtin_surface_mesh",
    ctypes.c_int32,
    [
        ctypes.c_char_p,
        _native.c_double_p,
        ctypes.c_size_t,
        _native.c_uint32_p,
        ctypes.c_size_t,
        _native.c_size_p,
        _native.c_size_p,
    ],
)
_native.register(
    "sg_builtin_surface_supports",
    ctypes.c_int32,
    [ctypes.c_char_p, _native.c_double_p, ctypes.c_size_t, _native.c_size_p],
)


@dataclass(frozen=True)
class BuiltinSurfaceInfo:
    """Properties of a built-in roof."""

    name: str
    #: Vertex count of the input mesh.
    n_vertices: int
    #: Triangle count of the input mesh.
    n_faces: int
    #: Number of suggested hinged support points.
    n_supports: int
    #: One model unit in metres (0.001 for millimetres).
    model_unit_m: float
    #: Suggested grid member length, model units.
    grid_length: float


def builtin_surfaces() -> list[str]:
    """The names of the built-in roofs, the default case study first."""
    count = ctypes.c_size_t()
    _native.call("sg_builtin_surface_count", ctypes.byref(count))
    return [_native.copy_string("sg_builtin_surface_name", i) for i in range(count.value)]


def builtin_surface_info(name: str) -> BuiltinSurfaceInfo:
    """Properties of built-in roof ``name``. Raises ShellgridError ``SG_ERR_UNKNOWN_NAME`` for an unknown name."""
    c_name = _native.c_string(name, "name")
    info = _native.checked_default("sg_builtin_surface_info_default", SgBuiltinSurfaceInfo)
    _native.call("sg_builtin_surface_info", c_name, ctypes.byref(info))
    return BuiltinSurfaceInfo(
        name=name,
        n_vertices=info.n_vertices,
        n_faces=info.n_faces,
        n_supports=info.n_supports,
        model_unit_m=info.model_unit_m,
        grid_length=info.grid_length,
    )


def builtin_surface(name: str):
    """The input mesh of built-in roof ``name``: ``(xyz, tri, info)``.

    ``xyz`` is a float64 array of shape ``(n, 3)`` in model units (see ``info.model_unit_m``), ``tri`` a uint32
    array of shape ``(m, 3)`` (lists of tuples without numpy), ``info`` a :class:`BuiltinSurfaceInfo`.
    """
    info = builtin_surface_info(name)
    c_name = _native.c_string(name, "name")
    fn = _native.lib().sg_builtin_surface_mesh

    def fill(buffers, counts):
        xyz, tri = buffers or (None, None)
        return fn(
            c_name,
            xyz.pointer if xyz else None,
            xyz.capacity if xyz else 0,
            tri.pointer if tri else None,
            tri.capacity if tri else 0,
            ctypes.byref(counts[0]),
            ctypes.byref(counts[1]),
        )

    (xyz, tri), _ = _native.count_then_copy(fill, 2, lambda nv, nt: (_arrays.points_out(nv), _arrays.indices_out(nt)))
    return xyz.result(), tri.result(), info


def builtin_supports(name: str):
    """The suggested hinged support points of built-in roof ``name``: float64 array ``(k, 3)``, model units."""
    c_name = _native.c_string(name, "name")
    fn = _native.lib().sg_builtin_surface_supports

    def fill(buffers, counts):
        out = buffers[0] if buffers else None
        return fn(c_name, out.pointer if out else None, out.capacity if out else 0, ctypes.byref(counts[0]))

    (points,), _ = _native.count_then_copy(fill, 1, lambda n: (_arrays.points_out(n),))
    return points.result()
