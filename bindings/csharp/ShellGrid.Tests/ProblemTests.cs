using System;
using System.IO;
using System.Linq;
using System.Threading;
using ShellGrid.Native;

namespace ShellGrid.Tests
{
    /// <summary>The gene interface, grids and the optimiser: every call, error paths, callbacks, threads, the case study.</summary>
    public static class ProblemTests
    {
        static readonly double[] CaseGenes = { 1900, 15, 0.1, -0.2 };

        static Problem CaseStudy()
        {
            return Problem.FromFile(Path.Combine(Program.Arg("repo"), "examples", "case_study.json"));
        }

        static double[][] Rows(int n, int seed)
        {
            var rng = new Random(seed);
            return Enumerable.Range(0, n).Select(_ => new[] {
                1800 + 200 * rng.NextDouble(), 60 * rng.NextDouble(), 2 * rng.NextDouble() - 1, 2 * rng.NextDouble() - 1 })
                .ToArray();
        }

        static bool SameBits(double[] a, double[] b)
        {
            return a.Length == b.Length && a.Zip(b, (x, y) => BitConverter.DoubleToInt64Bits(x) == BitConverter.DoubleToInt64Bits(y)).All(s => s);
        }

        [Test]
        public static void GenesObjectivesConstraints()
        {
            using (Problem p = CaseStudy())
            {
                Check.Equal("length,angle,dx,dy", string.Join(",", p.Genes.Select(g => g.Name)), "gene names");
                Gene length = p.Genes[0];
                Check.Equal(GeneKind.Real, length.Kind, "kind");
                Check.Equal(1800.0, length.Min, "min");
                Check.Equal(2000.0, length.Max, "max");
                Check.Equal(1.0, length.Step, "step");
                Check.Equal(0, length.ChoiceCount, "choices");
                Check.Equal("length_cov,strain_energy_j", string.Join(",", p.Objectives), "objectives");
                Check.Equal("g_valid_grid", string.Join(",", p.Constraints), "constraints");
            }
        }

        [Test]
        public static void CaseStudyDesign()
        {
            using (Problem p = CaseStudy())
            using (Grid g = p.Decode(CaseGenes))
            {
                Evaluation e = p.Evaluate(CaseGenes);
                Check.True(e.Objectives[0] > 0 && e.Objectives[0] < 0.2, "length cov in (0, 0.2)");
                Check.True(e.Objectives[1] > 0, "strain energy > 0");
                Check.True(e.Constraints[0] <= 0, "feasible");
                Check.Equal(e.Objectives[0], g.Metrics.member_cov, "length_cov is the grid's member cov");
                Check.True(SameBits(e.Objectives, p.Evaluate((double[])CaseGenes.Clone()).Objectives), "deterministic");
            }
        }

        [Test]
        public static void BadGenes()
        {
            using (Problem p = CaseStudy())
            {
                Check.Fails("SG_ERR_GENE_COUNT", () => p.Evaluate(new double[] { 1900, 15, 0.1 }));
                Check.Fails("SG_ERR_GENE_COUNT", () => p.Evaluate(new double[0]));
                Check.Fails("SG_ERR_NON_FINITE", () => p.Evaluate(new[] { 1900, double.NaN, 0.1, -0.2 }));
                var e = Check.Fails("SG_ERR_GENE_OUT_OF_RANGE", () => p.Evaluate(new[] { 1700, 15, 0.1, -0.2 }));
                Check.Equal(StatusCode.GeneOutOfRange, e.Code, "code");
                Check.Fails("SG_ERR_GENE_OUT_OF_RANGE", () => p.Decode(new[] { 1900, 15, 1.5, -0.2 }));
                Check.Throws<ArgumentNullException>(() => p.Evaluate(null), "null genes");
                Check.Throws<ArgumentNullException>(() => p.Decode(null), "null genes");
            }
        }

        [Test]
        public static void BadConfigurations()
        {
            Check.Fails("SG_ERR_PARSE", () => Problem.FromJson("{\"surface\": 3}"), "surface");
            Check.Fails("SG_ERR_INVALID_PROBLEM", () => Problem.FromJson(
                "{\"surface\": {\"builtin\": \"dome\"}, \"genes\": [{\"name\": \"angle\", \"min\": 0, \"max\": 60}],"
                + " \"objectives\": [\"neg_buckling_factor\"]}"), "buckling_modes");
            Check.Throws<ArgumentNullException>(() => Problem.FromJson(null), "null json");
            Check.Throws<ArgumentException>(() => Problem.FromJson("{\0}"), "NUL in json");
            Check.Throws<IOException>(() => Problem.FromFile("/nonexistent/problem.json"), "missing file");
        }

        [Test]
        public static void BatchEqualsSingleEvaluationsBitForBit()
        {
            using (Problem p = CaseStudy())
            {
                double[][] rows = Rows(6, 3);
                rows[4][1] = double.NaN;
                rows[5][0] = 5000;
                BatchEvaluation b = p.EvaluateBatch(rows);
                Check.Equal(6, b.RowCount, "rows");
                for (int i = 0; i < 4; i++)
                {
                    Check.Equal(0, b.Status[i], "status " + i);
                    Evaluation e = p.Evaluate(rows[i]);
                    Check.True(SameBits(e.Objectives, b.Objectives.Skip(2 * i).Take(2).ToArray()), "objectives row " + i);
                    Check.True(SameBits(e.Constraints, b.Constraints.Skip(i).Take(1).ToArray()), "constraints row " + i);
                }
                Check.Equal((int)StatusCode.NonFinite, b.Status[4], "NaN row");
                Check.Equal((int)StatusCode.GeneOutOfRange, b.Status[5], "out-of-range row");
                Check.True(double.IsNaN(b.Objectives[8]) && double.IsNaN(b.Constraints[5]), "failed rows are NaN");
                Check.Equal(0, p.EvaluateBatch(new double[0][]).RowCount, "empty batch");
                Check.Throws<ArgumentException>(() => p.EvaluateBatch(new[] { new double[3] }), "short row");
                Check.Throws<ArgumentNullException>(() => p.EvaluateBatch(null), "null rows");
            }
        }

        [Test]
        public static void BatchProgressCancelAndException()
        {
            using (Problem p = CaseStudy())
            {
                var calls = new System.Collections.Generic.List<long>();
                p.EvaluateBatch(Rows(5, 1), (done, total) =>
                {
                    GC.Collect();  // the native delegate must survive a collection during the call
                    GC.WaitForPendingFinalizers();
                    calls.Add(done);
                    Check.Equal(5L, total, "total");
                    return false;
                });
                Check.Equal(5L, calls.Last(), "progress reaches the total");
                GC.Collect();  // the delegate of the finished call may go; the next call makes its own
                int n = 4 * 4 * 8 + 1, cancels = 0;
                var e = Check.Fails("SG_ERR_CANCELLED", () => p.EvaluateBatch(Rows(n, 2), (d, t) => { cancels++; return true; }));
                Check.Equal(StatusCode.Cancelled, e.Code, "code");
                Check.Equal(1, cancels, "one callback before the cancel");
                int thrown = 0;
                var boom = Check.Throws<InvalidOperationException>(() => p.EvaluateBatch(Rows(n, 2), (d, t) =>
                {
                    thrown++;
                    throw new InvalidOperationException("from the callback");
                }), "exception re-thrown");
                Check.Equal("from the callback", boom.Message, "the callback's own exception");
                Check.Equal(1, thrown, "the exception cancelled the batch");
                Check.True(p.Evaluate(CaseGenes).Objectives[0] > 0, "usable afterwards");
            }
        }

        [Test]
        public static void EvaluateFromSeveralThreads()
        {
            using (Problem p = CaseStudy())
            {
                double[][] rows = Rows(8, 11);
                double[][] expected = rows.Select(r => p.Evaluate(r).Objectives).ToArray();
                var got = new double[8][];
                Exception error = null;
                var threads = Enumerable.Range(0, 8).Select(i => new Thread(() =>
                {
                    try { got[i] = p.Evaluate(rows[i]).Objectives; }
                    catch (Exception e) { error = e; }
                })).ToList();
                threads.ForEach(t => t.Start());
                threads.ForEach(t => t.Join());
                Check.True(error == null, "no thread failed: " + error);
                for (int i = 0; i < 8; i++)
                {
                    Check.True(SameBits(expected[i], got[i]), "thread " + i + " result");
                }
            }
        }

        [Test]
        public static void GridAccessorsAndAnalysis()
        {
            Grid g;
            using (Problem p = CaseStudy())
            {
                g = p.Decode(CaseGenes);
            }
            using (g)  // outlives its problem
            {
                SgGridMetrics m = g.Metrics;
                double[] nodes = g.Nodes;
                uint[] tri = g.Triangles, members = g.Members, valences = g.Valences;
                byte[] flags = g.NodeFlags;
                Check.Equal((int)m.n_nodes * 3, nodes.Length, "nodes");
                Check.Equal((int)m.n_triangles * 3, tri.Length, "triangles");
                Check.Equal((int)m.n_members * 2, members.Length, "members");
                Check.Equal((int)m.n_nodes, flags.Length, "flags");
                Check.Equal((long)m.n_interior, (long)flags.Count(f => f == NodeFlag.Interior), "interior count");
                var count = new uint[m.n_nodes];
                for (int k = 0; k < members.Length; k += 2)
                {
                    Check.True(members[k] < members[k + 1], "a < b");
                    count[members[k]]++;
                    count[members[k + 1]]++;
                }
                Check.True(count.SequenceEqual(valences), "valence = members per node");
                Check.True(tri.All(i => i < m.n_nodes), "triangle indices in range");
                Check.True(g.ReportJson.StartsWith("{") && g.ReportJson.Contains("\"metrics\""), "report JSON");

                SgStructureParams s = Grid.DefaultStructure();
                SgFrameResult r = g.Analyze(s);
                Check.Equal(m.n_members, r.n_members, "analysed members");
                Check.True(r.strain_energy_j > 0 && r.mass_kg > 0, "energy and mass");
                Check.Close(r.strain_energy_j, r.element_energy_j, 1e-8, "energy = work");
                s.load_kn_m2 = 2 * s.load_kn_m2;
                Check.Close(4 * r.strain_energy_j, g.Analyze(s).strain_energy_j, 1e-9, "U ~ load^2");
                var boundary = Enumerable.Range(0, flags.Length).Where(i => flags[i] != NodeFlag.Interior).ToList();
                double[] supports = boundary.Where((_, k) => k % Math.Max(1, boundary.Count / 6) == 0)
                    .SelectMany(i => new[] { nodes[3 * i], nodes[3 * i + 1], nodes[3 * i + 2] }).ToArray();
                Check.True(g.Analyze(Grid.DefaultStructure(), supports).strain_energy_j > 0, "given supports");
                Check.Throws<ArgumentException>(() => g.Analyze(Grid.DefaultStructure(), new double[] { 1, 2 }), "support triples");
                SgStructureParams bad = Grid.DefaultStructure();
                bad.youngs_modulus = -1;
                Check.Throws<ShellGridException>(() => g.Analyze(bad), "negative E");

                // several load cases and a point load (20 kN down, 1 mm off an interior node)
                int node = Array.IndexOf(flags, NodeFlag.Interior);
                double[] at = { nodes[3 * node] + 1.0, nodes[3 * node + 1], nodes[3 * node + 2] };
                var cases = new[] { new SgLoadCase { load_kn_m2 = 2.0 }, new SgLoadCase { load_kn_m2 = 0.0 } };
                var point = new[] { SgPointLoad.Create(at, new double[] { 0, 0, -2e4 }, 2) };
                SgFrameResult[] all = g.AnalyzeCases(Grid.DefaultStructure(), null, cases, point);
                Check.Equal(3, all.Length, "three load cases");
                Check.Close(r.strain_energy_j, all[0].strain_energy_j, 1e-15, "the first case");
                Check.Close(4 * r.strain_energy_j, all[1].strain_energy_j, 1e-9, "twice the area load");
                Check.True(all[2].strain_energy_j > 0 && all[2].equilibrium_residual < 1e-8, "the point load alone");
                var twice = new[] { SgPointLoad.Create(at, new double[] { 0, 0, -4e4, 0, 0, 0 }, 1) };
                SgFrameResult[] doubled = g.AnalyzeCases(Grid.DefaultStructure(), null, new[] { cases[1] }, twice);
                Check.Close(4 * all[2].strain_energy_j, doubled[1].strain_energy_j, 1e-9, "U ~ point load^2");
                Check.Throws<ShellGridException>(() => g.AnalyzeCases(Grid.DefaultStructure(), null, null, point),
                    "point load in a missing case");
                Check.Throws<ArgumentException>(() => SgPointLoad.Create(at, new double[] { 0, 0 }), "two components");
            }
            Check.Throws<ObjectDisposedException>(() => { var unused = g.Nodes; }, "disposed grid");
        }

        [Test]
        public static void OptimizeFrontHistoryAndCallbacks()
        {
            using (Problem p = CaseStudy())
            {
                var evaluations = new System.Collections.Generic.List<long>();
                using (Front f = p.Optimize(8, 3, 1, progress: (gen, ev, hv) => { evaluations.Add(ev); return false; }))
                {
                    SgFrontInfo info = f.Info;
                    Check.Equal("8,16,24", string.Join(",", evaluations), "progress per generation");
                    Check.Equal(24UL, info.n_history, "history");
                    Check.Equal(3UL, info.n_generations, "generations");
                    int n = (int)info.n_front;
                    Check.True(n >= 1, "non-empty front");
                    double[] genes = f.FrontGenes, obj = f.FrontObjectives;
                    Check.Equal(4 * n, genes.Length, "front genes");
                    Check.Equal(2 * n, obj.Length, "front objectives");
                    Check.Equal(n, f.FrontConstraints.Length, "front constraints");
                    Check.Equal(n, f.FrontGeneration.Length, "front generation");
                    Check.Equal(96, f.HistoryGenes.Length, "history genes");
                    Check.Equal(48, f.HistoryObjectives.Length, "history objectives");
                    Check.Equal(24, f.HistoryConstraints.Length, "history constraints");
                    Check.Equal(2.0, f.HistoryGeneration.Last(), "last generation");
                    for (int i = 0; i < n; i++)
                    {
                        var again = p.Evaluate(genes.Skip(4 * i).Take(4).ToArray()).Objectives;
                        Check.True(SameBits(again, obj.Skip(2 * i).Take(2).ToArray()), "front design re-evaluates");
                    }
                    using (Front same = p.Optimize(8, 3, 1))
                    {
                        Check.True(SameBits(genes, same.FrontGenes), "same seed, same front");
                    }
                }
                using (Front fewer = p.Optimize(8, 3, 1, offspring: 3))
                {
                    Check.Equal(14UL, fewer.Info.n_history, "8 + 2 x 3 evaluations");
                }
                Check.Throws<ArgumentOutOfRangeException>(() => p.Optimize(8, 3, offspring: -1), "negative offspring");
                using (Front stopped = p.Optimize(8, 10, 2, progress: (gen, ev, hv) => ev >= 16))
                {
                    Check.Equal(16UL, stopped.Info.n_history, "stopped after the second generation");
                }
                var boom = Check.Throws<InvalidOperationException>(
                    () => p.Optimize(8, 10, 2, progress: (gen, ev, hv) => { throw new InvalidOperationException("cb"); }),
                    "exception re-thrown");
                Check.Equal("cb", boom.Message, "own exception");
                Check.Fails("SG_ERR_INVALID_ARGUMENT", () => p.Optimize(1, 2));
                Check.Fails("SG_ERR_NON_FINITE", () => p.Optimize(8, 2, timeLimitSeconds: double.NaN));
                Check.Throws<ArgumentOutOfRangeException>(() => p.Optimize(-1, 2), "negative population");
                SgOptimizeParams wrong = Problem.DefaultOptimizeParams();
                wrong.struct_size = 4;
                Check.Fails("SG_ERR_STRUCT_SIZE", () => p.Optimize(wrong));
            }
        }

        [Test]
        public static void DisposedProblemIsRefused()
        {
            Problem p = CaseStudy();
            p.Dispose();
            p.Dispose();
            Check.Throws<ObjectDisposedException>(() => p.Evaluate(CaseGenes), "disposed problem");
        }

        [Test]
        public static void IntegerGeneAndNoConstraints()
        {
            const string dome = "{\"surface\": {\"builtin\": \"dome\"}, \"genes\": [{\"name\": \"angle\", \"min\": 0, \"max\": 60},"
                + " {\"name\": \"interior_iterations\", \"min\": 0, \"max\": 20}], \"objectives\": [\"length_cov\"]}";
            using (Problem p = Problem.FromJson(dome))
            {
                Check.Equal(GeneKind.Integer, p.Genes[1].Kind, "integer gene");
                Check.Equal(1.0, p.Genes[1].Step, "integer step");
                Check.Equal(0, p.Constraints.Length, "no constraints");
                Evaluation e = p.Evaluate(new double[] { 10, 5 });
                Check.Equal(1, e.Objectives.Length, "one objective");
                Check.Equal(0, e.Constraints.Length, "no constraint values");
                BatchEvaluation b = p.EvaluateBatch(new[] { new double[] { 10, 5 } });
                Check.True(SameBits(e.Objectives, b.Objectives), "batch = single");
                using (Front f = p.Optimize(6, 2))
                {
                    Check.Equal(0, f.FrontConstraints.Length, "front without constraints");
                }
            }
        }
    }
}
