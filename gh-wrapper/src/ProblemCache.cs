using System;
using ShellGrid;

namespace ShellGridGh
{
    /// <summary>
    /// The <see cref="Problem"/> of a component's JSON input, kept between solutions: creating a problem prepares its
    /// surface (remesh + flatten), which a slider drag must not repeat. Rebuilt when the JSON or the folder changes.
    /// </summary>
    public sealed class ProblemCache : IDisposable
    {
        private Problem problem;
        private string json;
        private string folder;

        /// <summary>The problem of <paramref name="configuration"/> (file surfaces resolved against <paramref name="baseFolder"/>, null = current folder).</summary>
        public Problem Get(string configuration, string baseFolder)
        {
            if (problem == null || configuration != json || baseFolder != folder)
            {
                Dispose();
                problem = Problem.FromJson(configuration, string.IsNullOrEmpty(baseFolder) ? null : baseFolder);
                json = configuration;
                folder = baseFolder;
            }
            return problem;
        }

        /// <summary>Frees the cached problem.</summary>
        public void Dispose()
        {
            if (problem != null)
            {
                problem.Dispose();
                problem = null;
            }
        }
    }
}
