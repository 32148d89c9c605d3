using System;
using ShellGrid.Native;

namespace ShellGrid
{
    /// <summary>Properties of a built-in roof.</summary>
    public sealed class BuiltinSurfaceInfo
    {
        /// <summary>The roof's name, e.g. "case-study".</summary>
        public string Name { get; internal set; }
        /// <summary>Vertex count of the input mesh.</summary>
        public long VertexCount { get; internal set; }
        /// <summary>Triangle count of the input mesh.</summary>
        public long FaceCount { get; internal set; }
        /// <summary>Number of suggested hinged support points.</summary>
        public int SupportCount { get; internal set; }
        /// <summary>One model unit in metres (0.001 for millimetres).</summary>
        public double ModelUnitM { get; internal set; }
        /// <summary>Suggested grid member length, model units.</summary>
        public double GridLength { get; internal set; }
    }

    /// <summary>The input mesh of a built-in roof as flat arrays (model units).</summary>
    public sealed class BuiltinSurface
    {
        /// <summary>Properties of the roof.</summary>
        public BuiltinSurfaceInfo Info { get; internal set; }
        /// <summary>x, y, z of each vertex (length 3 * VertexCount).</summary>
        public double[] Xyz { get; internal set; }
        /// <summary>Three 0-based vertex indices per triangle, counter-clockwise seen from above (length 3 * FaceCount).</summary>
        public uint[] Tri { get; internal set; }
    }

    /// <summary>The built-in parametric roofs (sg_builtin_surface_*): the default case study and test surfaces.</summary>
    public static class Builtins
    {
        /// <summary>Number of built-in roofs.</summary>
        public static int Count
        {
            get
            {
                ShellGridLibrary.Load();
                UIntPtr count;
                ShellGridLibrary.Check(NativeMethods.sg_builtin_surface_count(out count));
                return checked((int)(ulong)count);
            }
        }

        /// <summary>Name of roof <paramref name="index"/> (0 = the default case study).</summary>
        /// <exception cref="ShellGridException">SG_ERR_INVALID_ARGUMENT for an index out of range.</exception>
        public static string Name(int index)
        {
            if (index < 0)
            {
                throw new ArgumentOutOfRangeException("index", index, "must not be negative");
            }
            ShellGridLibrary.Load();
            return CountThenCopy.String(delegate(byte[] buf, UIntPtr capacity, out UIntPtr len)
            {
                return NativeMethods.sg_builtin_surface_name((UIntPtr)index, buf, capacity, out len);
            });
        }

        /// <summary>All names, the default first.</summary>
        public static string[] Names()
        {
            var names = new string[Count];
            for (int i = 0; i < names.Length; i++)
            {
                names[i] = Name(i);
            }
            return names;
        }

        /// <summary>Properties of roof <paramref name="name"/>.</summary>
        /// <exception cref="ShellGridException">SG_ERR_UNKNOWN_NAME for an unknown name.</exception>
        public static BuiltinSurfaceInfo Info(string name)
        {
            byte[] cname = ShellGridLibrary.Utf8(name, "name");
            ShellGridLibrary.Load();
            SgBuiltinSurfaceInfo info = NativeMethods.sg_builtin_surface_info_default();
            ShellGridLibrary.Check(NativeMethods.sg_builtin_surface_info(cname, ref info));
            return new BuiltinSurfaceInfo
            {
                Name = name,
                VertexCount = (long)info.n_vertices,
                FaceCount = (long)info.n_faces,
                SupportCount = (int)info.n_supports,
                ModelUnitM = info.model_unit_m,
                GridLength = info.grid_length,
            };
        }

        /// <summary>The input mesh of roof <paramref name="name"/>.</summary>
        /// <exception cref="ShellGridException">SG_ERR_UNKNOWN_NAME for an unknown name.</exception>
        public static BuiltinSurface Surface(string name)
        {
            BuiltinSurfaceInfo info = Info(name);
            byte[] cname = ShellGridLibrary.Utf8(name, "name");
            UIntPtr nv, nt;
            ShellGridLibrary.Check(NativeMethods.sg_builtin_surface_mesh(
                cname, null, UIntPtr.Zero, null, UIntPtr.Zero, out nv, out nt));
            double[] xyz = CountThenCopy.Allocate<double>(nv, 3);
            uint[] tri = CountThenCopy.Allocate<uint>(nt, 3);
            UIntPtr nv2, nt2;
            ShellGridLibrary.Check(NativeMethods.sg_builtin_surface_mesh(
                cname, xyz, (UIntPtr)xyz.Length, tri, (UIntPtr)tri.Length, out nv2, out nt2));
            CountThenCopy.Unchanged(nv, nv2);
            CountThenCopy.Unchanged(nt, nt2);
            return new BuiltinSurface { Info = info, Xyz = xyz, Tri = tri };
        }

        /// <summary>Suggested hinged support points of roof <paramref name="name"/>: x, y, z per point, model units.</summary>
        /// <exception cref="ShellGridException">SG_ERR_UNKNOWN_NAME for an unknown name.</exception>
        public static double[] Supports(string name)
        {
            byte[] cname = ShellGridLibrary.Utf8(name, "name");
            ShellGridLibrary.Load();
            return CountThenCopy.Array<double>(delegate(double[] buf, UIntPtr capacity, out UIntPtr n)
            {
                return NativeMethods.sg_builtin_surface_supports(cname, buf, capacity, out n);
            }, 3);
        }
    }
}
