// Blittable mirrors of the C ABI structs (include/shellgrid.h): same field order, types and names.
// Sizes and offsets are checked against the C compiler by bindings/csharp/run_tests.sh (layout drift test).
// Flags are int (int32_t), never bool. Every struct starts with struct_size, set by its sg_*_default filler.
using System.Runtime.InteropServices;

namespace ShellGrid.Native
{
    /// <summary>C <c>SgMeshInfo</c>: summary of a valid mesh, filled by <c>sg_mesh_validate</c>.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public unsafe struct SgMeshInfo
    {
        /// <summary>sizeof(SgMeshInfo), set by sg_mesh_info_default.</summary>
        public uint struct_size;
        /// <summary>Number of boundary loops (outline + holes).</summary>
        public uint n_boundary_loops;
        /// <summary>Vertex count.</summary>
        public ulong n_vertices;
        /// <summary>Triangle count.</summary>
        public ulong n_faces;
        /// <summary>Unique edge count.</summary>
        public ulong n_edges;
        /// <summary>Boundary edge count.</summary>
        public ulong n_boundary_edges;
        /// <summary>Euler characteristic V - E + F.</summary>
        public long euler_characteristic;
        /// <summary>Genus from chi = 2 - 2g - b.</summary>
        public long genus;
        /// <summary>Total area, model units squared.</summary>
        public double area;
        /// <summary>Bounding box minimum corner (x, y, z), model units.</summary>
        public fixed double bbox_min[3];
        /// <summary>Bounding box maximum corner (x, y, z), model units.</summary>
        public fixed double bbox_max[3];
        /// <summary>Shortest edge, model units.</summary>
        public double edge_length_min;
        /// <summary>Mean edge length, model units.</summary>
        public double edge_length_mean;
        /// <summary>Longest edge, model units.</summary>
        public double edge_length_max;
    }

    /// <summary>C <c>SgBuiltinSurfaceInfo</c>: properties of a built-in roof.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct SgBuiltinSurfaceInfo
    {
        /// <summary>sizeof(SgBuiltinSurfaceInfo), set by sg_builtin_surface_info_default.</summary>
        public uint struct_size;
        /// <summary>Number of suggested support points.</summary>
        public uint n_supports;
        /// <summary>Vertex count of the input mesh.</summary>
        public ulong n_vertices;
        /// <summary>Triangle count of the input mesh.</summary>
        public ulong n_faces;
        /// <summary>One model unit in metres (0.001 for millimetres).</summary>
        public double model_unit_m;
        /// <summary>Suggested grid member length, model units.</summary>
        public double grid_length;
    }
}
