using System;
using System.Linq;
using System.Threading;

namespace ShellGrid.Tests
{
    public static class ThreadTests
    {
        /// <summary>
        /// 8 threads alternate a valid mesh and a mesh whose bad index is unique to the thread and iteration:
        /// every result is right and every error message is the thread's own (sg_last_error_message is thread-local).
        /// </summary>
        [Test]
        public static void ValidateFromManyThreads()
        {
            const int threads = 8, rounds = 200;
            int wrong = 0;
            string firstWrong = null;
            var workers = Enumerable.Range(0, threads).Select(k => new Thread(() =>
            {
                for (int i = 0; i < rounds; i++)
                {
                    try
                    {
                        MeshInfo m = Mesh.Validate(Meshes.SquareXyz(), Meshes.SquareTri());
                        if (m.EdgeCount != 5 || m.Area != 1.0)
                        {
                            throw new Exception("wrong summary");
                        }
                        uint bad = (uint)(100 + 1000 * k + i);
                        try
                        {
                            Mesh.Validate(Meshes.SquareXyz(), new uint[] { 0, 1, 2, 0, 2, bad });
                            throw new Exception("accepted a bad index");
                        }
                        catch (ShellGridException e)
                        {
                            if (e.Code != StatusCode.IndexOutOfRange || !e.NativeMessage.Contains("references vertex " + bad + ","))
                            {
                                throw new Exception("foreign message: " + e.NativeMessage);
                            }
                        }
                    }
                    catch (Exception e)
                    {
                        if (Interlocked.Increment(ref wrong) == 1)
                        {
                            firstWrong = e.Message;
                        }
                    }
                }
            })).ToList();
            workers.ForEach(t => t.Start());
            workers.ForEach(t => t.Join());
            Check.Equal(0, wrong, "wrong results (first: " + firstWrong + ")");
        }

        [Test]
        public static void BuiltinMeshesFromManyThreadsAreIdentical()
        {
            var reference = Builtins.Surface("case-study");
            var results = new BuiltinSurface[6];
            var workers = Enumerable.Range(0, results.Length)
                .Select(k => new Thread(() => { results[k] = Builtins.Surface("case-study"); })).ToList();
            workers.ForEach(t => t.Start());
            workers.ForEach(t => t.Join());
            foreach (var r in results)
            {
                Check.True(r.Xyz.SequenceEqual(reference.Xyz) && r.Tri.SequenceEqual(reference.Tri), "identical");
            }
        }
    }
}
