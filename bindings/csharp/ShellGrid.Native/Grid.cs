using System;
using System.Runtime.InteropServices;
using ShellGrid.Native;

namespace ShellGrid
{
    /// <summary>Node flags of <see cref="Grid.NodeFlags"/> (<c>SG_NODE_*</c>).</summary>
    public static class NodeFlag
    {
        /// <summary>SG_NODE_INTERIOR</summary>
        public const byte Interior = 0;
        /// <summary>SG_NODE_BOUNDARY</summary>
        public const byte Boundary = 1;
        /// <summary>SG_NODE_CORNER: a boundary node on an outline corner.</summary>
        public const byte Corner = 2;
    }

    /// <summary>
    /// A triangular gridshell (<c>SgGrid*</c>) from <see cref="Problem.Decode"/>: nodes (model units), triangles,
    /// members and metrics. Immutable; valid after its problem is disposed.
    /// </summary>
    public sealed class Grid : IDisposable
    {
        private readonly GridHandle handle;

        internal Grid(GridHandle handle)
        {
            this.handle = handle;
        }

        /// <summary>Node positions, flat x, y, z (length 3 n), model units.</summary>
        public double[] Nodes
        {
            get { return CountThenCopy.Array<double>((double[] b, UIntPtr c, out UIntPtr n) => NativeMethods.sg_grid_nodes(handle, b, c, out n), 3); }
        }

        /// <summary>Triangles, flat node index triples (length 3 m).</summary>
        public uint[] Triangles
        {
            get { return CountThenCopy.Array<uint>((uint[] b, UIntPtr c, out UIntPtr n) => NativeMethods.sg_grid_triangles(handle, b, c, out n), 3); }
        }

        /// <summary>Members, flat node index pairs a &lt; b, sorted (length 2 k).</summary>
        public uint[] Members
        {
            get { return CountThenCopy.Array<uint>((uint[] b, UIntPtr c, out UIntPtr n) => NativeMethods.sg_grid_members(handle, b, c, out n), 2); }
        }

        /// <summary>Per-node <see cref="NodeFlag"/> values.</summary>
        public byte[] NodeFlags
        {
            get { return CountThenCopy.Array<byte>((byte[] b, UIntPtr c, out UIntPtr n) => NativeMethods.sg_grid_node_flags(handle, b, c, out n), 1); }
        }

        /// <summary>Members at each node.</summary>
        public uint[] Valences
        {
            get { return CountThenCopy.Array<uint>((uint[] b, UIntPtr c, out UIntPtr n) => NativeMethods.sg_grid_valences(handle, b, c, out n), 1); }
        }

        /// <summary>The headline metrics (sg_grid_metrics).</summary>
        public SgGridMetrics Metrics
        {
            get
            {
                SgGridMetrics m = NativeMethods.sg_grid_metrics_default();
                ShellGridLibrary.Check(NativeMethods.sg_grid_metrics(handle, ref m));
                return m;
            }
        }

        /// <summary>The full report (lattice, smoothing, metrics) as JSON text.</summary>
        public string ReportJson
        {
            get { return CountThenCopy.String((byte[] b, UIntPtr c, out UIntPtr n) => NativeMethods.sg_grid_report_json(handle, b, c, out n)); }
        }

        /// <summary>The library's default structure parameters (I-beam 250x120x6x8, 6061-T6, 1 kN/m2, 6 hinges).</summary>
        public static SgStructureParams DefaultStructure()
        {
            ShellGridLibrary.Load();
            return NativeMethods.sg_structure_params_default();
        }

        /// <summary>
        /// Analyses the grid as a rigid-jointed space frame (the grid's own model unit is used). Support points (flat
        /// x, y, z, model units) replace the automatic supports when given; <c>support_points</c> in
        /// <paramref name="structure"/> is ignored.
        /// </summary>
        /// <exception cref="ShellGridException">Mechanisms, supports off the grid, bad sections or materials.</exception>
        public SgFrameResult Analyze(SgStructureParams structure, double[] supportPoints = null)
        {
            if (supportPoints != null)
            {
                Mesh.CheckTriples(supportPoints, "supportPoints");
            }
            SgFrameResult result = NativeMethods.sg_frame_result_default();
            GCHandle pin = supportPoints != null ? GCHandle.Alloc(supportPoints, GCHandleType.Pinned) : default(GCHandle);
            try
            {
                structure.support_points = supportPoints != null ? pin.AddrOfPinnedObject() : IntPtr.Zero;
                structure.n_support_points = (UIntPtr)(supportPoints != null ? supportPoints.Length / 3 : 0);
                ShellGridLibrary.Check(NativeMethods.sg_grid_analyze(handle, ref structure, ref result, IntPtr.Zero));
            }
            finally
            {
                if (pin.IsAllocated)
                {
                    pin.Free();
                }
            }
            return result;
        }

        /// <summary>Frees the grid.</summary>
        public void Dispose()
        {
            handle.Dispose();
        }
    }
}
