"""Python binding of the shellgrid C library (ctypes; numpy arrays in and out).

    >>> import shellgrid
    >>> xyz, tri, info = shellgrid.builtin_surface("dome")
    >>> shellgrid.validate_mesh(xyz, tri).n_faces == info.n_faces
    True

Design problems (the gene interface) are :class:`Problem` objects: ``Problem.from_file(path).evaluate(genes)``,
``evaluate_batch``, ``decode`` (a :class:`Grid`) and ``optimize`` (a :class:`Front`); ``shellgrid.pymoo`` adapts
them to pymoo.

The library is found through ``SHELLGRID_LIB``, then the repository's ``target/release``, then the system
search path, and is loaded on first use; its C ABI version must equal :data:`ABI_VERSION`.
"""

from ._native import (
    ABI_VERSION,
    LibraryLoadError,
    ShellgridError,
    find_library,
    library_path,
    status_name,
)
from ._native import lib as _lib
from .builtins import BuiltinSurfaceInfo, builtin_supports, builtin_surface, builtin_surface_info, builtin_surfaces
from .grid import FrameResult, Grid, GridMetrics
from .mesh import MeshInfo, validate_mesh
from .problem import Front, FrontInfo, Gene, Problem


def version() -> str:
    """The shellgrid library's version, e.g. ``"0.1.0"``."""
    return _lib().sg_version().decode("utf-8")


def abi_version() -> int:
    """The loaded library's C ABI version (equal to :data:`ABI_VERSION` once loaded)."""
    return _lib().sg_abi_version()


__all__ = [
    "ABI_VERSION",
    "BuiltinSurfaceInfo",
    "FrameResult",
    "Front",
    "FrontInfo",
    "Gene",
    "Grid",
    "GridMetrics",
    "LibraryLoadError",
    "MeshInfo",
    "Problem",
    "ShellgridError",
    "abi_version",
    "builtin_supports",
    "builtin_surface",
    "builtin_surface_info",
    "builtin_surfaces",
    "find_library",
    "library_path",
    "status_name",
    "validate_mesh",
    "version",
]
