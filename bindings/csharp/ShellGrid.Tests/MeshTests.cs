using System;
using System.Linq;
using ShellGrid.Native;

namespace ShellGrid.Tests
{
    public static class MeshTests
    {
        [Test]
        public static void UnitSquareClosedForm()
        {
            MeshInfo m = Mesh.Validate(Meshes.SquareXyz(), Meshes.SquareTri());
            Check.Equal(4L, m.VertexCount, "V");
            Check.Equal(2L, m.FaceCount, "F");
            Check.Equal(5L, m.EdgeCount, "E");
            Check.Equal(4L, m.BoundaryEdgeCount, "boundary edges");
            Check.Equal(1, m.BoundaryLoopCount, "loops");
            Check.Equal(1L, m.EulerCharacteristic, "chi");
            Check.Equal(0L, m.Genus, "genus");
            Check.Close(1.0, m.Area, 1e-15, "area");
            Check.True(m.BoundingBoxMin.SequenceEqual(new double[] { 0, 0, 0 }), "bbox min");
            Check.True(m.BoundingBoxMax.SequenceEqual(new double[] { 1, 1, 0 }), "bbox max");
            Check.Close(1.0, m.EdgeLengthMin, 1e-15, "min edge");
            Check.Close(Math.Sqrt(2), m.EdgeLengthMax, 1e-15, "max edge");
            Check.Close((4 + Math.Sqrt(2)) / 5, m.EdgeLengthMean, 1e-15, "mean edge");
        }

        [Test]
        public static void ScaledGridCounts()
        {
            double[] xyz; uint[] tri;
            Meshes.Grid(5, 3, out xyz, out tri);
            MeshInfo m = Mesh.Validate(xyz.Select(v => v * 2.5).ToArray(), tri);
            Check.Equal(24L, m.VertexCount, "V");
            Check.Equal(30L, m.FaceCount, "F");
            Check.Equal(24L + 30 - 1, m.EdgeCount, "E from Euler for a disc");
            Check.Equal(16L, m.BoundaryEdgeCount, "boundary edges");
            Check.Close(15 * 2.5 * 2.5, m.Area, 1e-12, "area");
        }

        [Test]
        public static void HoleGivesTwoLoops()
        {
            double[] xyz; uint[] tri;
            Meshes.Grid(3, 3, out xyz, out tri);
            var middle = new uint[] { 5, 6, 9, 10 };
            var kept = Enumerable.Range(0, tri.Length / 3)
                .Where(f => !(middle.Contains(tri[3 * f]) && middle.Contains(tri[3 * f + 1]) && middle.Contains(tri[3 * f + 2])))
                .SelectMany(f => new[] { tri[3 * f], tri[3 * f + 1], tri[3 * f + 2] }).ToArray();
            MeshInfo m = Mesh.Validate(xyz, kept);
            Check.Equal(2, m.BoundaryLoopCount, "loops");
            Check.Equal(0L, m.EulerCharacteristic, "chi");
        }

        [Test]
        public static void NonFiniteCoordinates()
        {
            foreach (double bad in new[] { double.NaN, double.PositiveInfinity, double.NegativeInfinity })
            {
                double[] xyz = Meshes.SquareXyz();
                xyz[7] = bad;
                Check.Fails("SG_ERR_NON_FINITE", () => Mesh.Validate(xyz, Meshes.SquareTri()), "vertex 2");
            }
        }

        [Test]
        public static void IndexOutOfRange()
        {
            Check.Fails("SG_ERR_INDEX_OUT_OF_RANGE", () => Mesh.Validate(Meshes.SquareXyz(), new uint[] { 0, 1, 2, 0, 2, 4 }),
                "face 1 references vertex 4");
            Check.Fails("SG_ERR_INDEX_OUT_OF_RANGE",
                () => Mesh.Validate(Meshes.SquareXyz(), new uint[] { 0, 1, uint.MaxValue }), "4294967295");
        }

        [Test]
        public static void EmptyMesh()
        {
            Check.Fails("SG_ERR_EMPTY_MESH", () => Mesh.Validate(new double[0], new uint[0]));
            Check.Fails("SG_ERR_EMPTY_MESH", () => Mesh.Validate(Meshes.SquareXyz(), new uint[0]));
        }

        [Test]
        public static void DegenerateDuplicateAndOrientation()
        {
            double[] five = Meshes.SquareXyz().Concat(new double[] { 2, 0, 0 }).ToArray();
            Check.Fails("SG_ERR_DEGENERATE_FACE", () => Mesh.Validate(five, new uint[] { 0, 1, 2, 0, 2, 3, 0, 1, 4 }), "face 2");
            Check.Fails("SG_ERR_DUPLICATE_FACE", () => Mesh.Validate(Meshes.SquareXyz(), new uint[] { 0, 1, 2, 0, 2, 3, 1, 2, 0 }));
            Check.Fails("SG_ERR_INCONSISTENT_ORIENTATION",
                () => Mesh.Validate(Meshes.SquareXyz(), new uint[] { 0, 1, 2, 0, 3, 2 }), "orient");
        }

        [Test]
        public static void TopologyErrors()
        {
            double[] tent = Meshes.SquareXyz().Concat(new double[] { 0.5, 0.5, 1 }).ToArray();
            Check.Fails("SG_ERR_NON_MANIFOLD_EDGE", () => Mesh.Validate(tent, new uint[] { 0, 1, 2, 0, 2, 3, 2, 0, 4 }));
            double[] tet = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
            Check.Fails("SG_ERR_CLOSED_SURFACE", () => Mesh.Validate(tet, new uint[] { 0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3 }));
            double[] two = Meshes.SquareXyz().Concat(Meshes.SquareXyz().Select((v, i) => i % 3 == 0 ? v + 5 : v)).ToArray();
            Check.Fails("SG_ERR_MULTIPLE_COMPONENTS", () => Mesh.Validate(two, new uint[] { 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7 }));
            double[] extra = Meshes.SquareXyz().Concat(new double[] { 9, 9, 9 }).ToArray();
            Check.Fails("SG_ERR_UNREFERENCED_VERTEX", () => Mesh.Validate(extra, Meshes.SquareTri()), "vertex 4");
            double[] bowtie = { 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0 };
            Check.Fails("SG_ERR_NON_MANIFOLD_VERTEX", () => Mesh.Validate(bowtie, new uint[] { 0, 1, 2, 0, 3, 4 }), "vertex 0");
        }

        [Test]
        public static void ManagedArgumentChecks()
        {
            Check.Equal("xyz", Check.Throws<ArgumentNullException>(() => Mesh.Validate(null, Meshes.SquareTri()), "null xyz").ParamName, "param");
            Check.Equal("tri", Check.Throws<ArgumentNullException>(() => Mesh.Validate(Meshes.SquareXyz(), null), "null tri").ParamName, "param");
            Check.Equal("xyz", Check.Throws<ArgumentException>(() => Mesh.Validate(new double[7], Meshes.SquareTri()), "ragged xyz").ParamName, "param");
            Check.Equal("tri", Check.Throws<ArgumentException>(() => Mesh.Validate(Meshes.SquareXyz(), new uint[5]), "ragged tri").ParamName, "param");
        }

        [Test]
        public static void InputsAreNotModified()
        {
            double[] xyz = Meshes.SquareXyz();
            uint[] tri = Meshes.SquareTri();
            Mesh.Validate(xyz, tri);
            Check.True(xyz.SequenceEqual(Meshes.SquareXyz()) && tri.SequenceEqual(Meshes.SquareTri()), "inputs unchanged");
        }

        [Test]
        public static void TooSmallStructSizeIsRefused()
        {
            SgMeshInfo info = new SgMeshInfo { struct_size = 8 };
            int status = NativeMethods.sg_mesh_validate(Meshes.SquareXyz(), (UIntPtr)4, Meshes.SquareTri(), (UIntPtr)2, ref info);
            var e = Check.Throws<ShellGridException>(() => ShellGridLibrary.Check(status), "check");
            Check.Equal(StatusCode.StructSize, e.Code, "code");
            Check.True(e.NativeMessage.Contains("struct_size"), e.NativeMessage);
            Check.Equal(0UL, info.n_vertices, "outputs only on success");
        }
    }
}
