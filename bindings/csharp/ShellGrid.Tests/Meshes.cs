using System.Collections.Generic;

namespace ShellGrid.Tests
{
    /// <summary>Small meshes with known answers.</summary>
    public static class Meshes
    {
        /// <summary>Unit square in the XY plane, two triangles, normals up.</summary>
        public static double[] SquareXyz() { return new double[] { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 }; }

        public static uint[] SquareTri() { return new uint[] { 0, 1, 2, 0, 2, 3 }; }

        /// <summary>A planar nx x ny grid of unit squares, two triangles each.</summary>
        public static void Grid(int nx, int ny, out double[] xyz, out uint[] tri)
        {
            var p = new List<double>();
            for (int j = 0; j <= ny; j++)
            {
                for (int i = 0; i <= nx; i++)
                {
                    p.Add(i); p.Add(j); p.Add(0);
                }
            }
            var t = new List<uint>();
            for (int j = 0; j < ny; j++)
            {
                for (int i = 0; i < nx; i++)
                {
                    uint a = (uint)(j * (nx + 1) + i), b = a + 1, c = a + (uint)nx + 2, d = a + (uint)nx + 1;
                    t.AddRange(new[] { a, b, c, a, c, d });
                }
            }
            xyz = p.ToArray();
            tri = t.ToArray();
        }
    }
}
