using System;
using ShellGrid.Native;

namespace ShellGrid
{
    /// <summary>Summary of a valid roof mesh. Lengths in model units, area in model units squared.</summary>
    public sealed class MeshInfo
    {
        /// <summary>Vertex count.</summary>
        public long VertexCount { get; private set; }
        /// <summary>Triangle count.</summary>
        public long FaceCount { get; private set; }
        /// <summary>Unique edge count.</summary>
        public long EdgeCount { get; private set; }
        /// <summary>Boundary edge count.</summary>
        public long BoundaryEdgeCount { get; private set; }
        /// <summary>Number of boundary loops (outline + holes).</summary>
        public int BoundaryLoopCount { get; private set; }
        /// <summary>Euler characteristic V - E + F.</summary>
        public long EulerCharacteristic { get; private set; }
        /// <summary>Genus from chi = 2 - 2g - b.</summary>
        public long Genus { get; private set; }
        /// <summary>Total area.</summary>
        public double Area { get; private set; }
        /// <summary>Bounding box minimum corner {x, y, z}.</summary>
        public double[] BoundingBoxMin { get; private set; }
        /// <summary>Bounding box maximum corner {x, y, z}.</summary>
        public double[] BoundingBoxMax { get; private set; }
        /// <summary>Shortest edge.</summary>
        public double EdgeLengthMin { get; private set; }
        /// <summary>Mean edge length.</summary>
        public double EdgeLengthMean { get; private set; }
        /// <summary>Longest edge.</summary>
        public double EdgeLengthMax { get; private set; }

        internal static unsafe MeshInfo FromNative(SgMeshInfo s)
        {
            return new MeshInfo
            {
                VertexCount = (long)s.n_vertices,
                FaceCount = (long)s.n_faces,
                EdgeCount = (long)s.n_edges,
                BoundaryEdgeCount = (long)s.n_boundary_edges,
                BoundaryLoopCount = (int)s.n_boundary_loops,
                EulerCharacteristic = s.euler_characteristic,
                Genus = s.genus,
                Area = s.area,
                BoundingBoxMin = new[] { s.bbox_min[0], s.bbox_min[1], s.bbox_min[2] },
                BoundingBoxMax = new[] { s.bbox_max[0], s.bbox_max[1], s.bbox_max[2] },
                EdgeLengthMin = s.edge_length_min,
                EdgeLengthMean = s.edge_length_mean,
                EdgeLengthMax = s.edge_length_max,
            };
        }
    }

    /// <summary>Mesh checks (sg_mesh_*).</summary>
    public static class Mesh
    {
        /// <summary>
        /// Validates a roof mesh given as flat arrays: <paramref name="xyz"/> holds x, y, z of each vertex
        /// (length 3n), <paramref name="tri"/> three 0-based vertex indices per triangle (length 3m).
        /// </summary>
        /// <exception cref="ArgumentNullException">An array is null.</exception>
        /// <exception cref="ArgumentException">An array's length is not a multiple of 3.</exception>
        /// <exception cref="ShellGridException">The library's verdict (SG_ERR_EMPTY_MESH, SG_ERR_NON_FINITE,
        /// SG_ERR_INDEX_OUT_OF_RANGE, SG_ERR_NON_MANIFOLD_EDGE, ...), the message naming the vertex or face and the fix.</exception>
        public static MeshInfo Validate(double[] xyz, uint[] tri)
        {
            CheckTriples(xyz, "xyz");
            CheckTriples(tri, "tri");
            ShellGridLibrary.Load();
            SgMeshInfo info = NativeMethods.sg_mesh_info_default();
            ShellGridLibrary.Check(NativeMethods.sg_mesh_validate(
                xyz, (UIntPtr)(xyz.Length / 3), tri, (UIntPtr)(tri.Length / 3), ref info));
            return MeshInfo.FromNative(info);
        }

        /// <summary>Checks that a flat array of triples is not null and has a length divisible by 3.</summary>
        internal static void CheckTriples(Array values, string argument)
        {
            if (values == null)
            {
                throw new ArgumentNullException(argument);
            }
            if (values.Length % 3 != 0)
            {
                throw new ArgumentException(
                    string.Format("length {0} is not a multiple of 3 (flat x, y, z / i, j, k triples)", values.Length),
                    argument);
            }
        }
    }
}
