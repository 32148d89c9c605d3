using System;
using System.Diagnostics;
using System.IO;
using System.Reflection;

namespace ShellGrid.Tests
{
    /// <summary>
    /// Loading failures, each in a child process whose library search path holds a fake or no library (a process
    /// loads a native library once, so these cannot run in the main test process).
    /// </summary>
    public static class LoadTests
    {
        /// <summary>Child: every entry point must fail with ShellGridLoadException; prints one line per entry point.</summary>
        internal static int ChildMain()
        {
            var calls = new Action[]
            {
                ShellGridLibrary.Load,
                () => Mesh.Validate(Meshes.SquareXyz(), Meshes.SquareTri()),
                () => Builtins.Names(),
                () => Console.WriteLine(ShellGridLibrary.Version),
            };
            foreach (Action call in calls)
            {
                try
                {
                    call();
                    Console.WriteLine("LOADED");
                }
                catch (ShellGridLoadException e)
                {
                    Console.WriteLine("LOAD-ERROR " + e.Message);
                }
                catch (Exception e)
                {
                    Console.WriteLine("OTHER " + e.GetType().Name + " " + e.Message);
                }
            }
            return 0;
        }

        static string[] RunChild(string libraryDir)
        {
            string exe = Assembly.GetExecutingAssembly().Location;
            bool mono = Type.GetType("Mono.Runtime") != null;
            var info = new ProcessStartInfo(mono ? "mono" : Process.GetCurrentProcess().MainModule.FileName,
                (mono ? "\"" + exe + "\" " : "\"" + exe + "\" ") + "--child-load")
            {
                UseShellExecute = false,
                RedirectStandardOutput = true,
                RedirectStandardError = true,
            };
            info.EnvironmentVariables["LD_LIBRARY_PATH"] = libraryDir;
            info.EnvironmentVariables["DYLD_LIBRARY_PATH"] = libraryDir;
            info.EnvironmentVariables["PATH"] = libraryDir + Path.PathSeparator + Environment.GetEnvironmentVariable("PATH");
            using (Process p = Process.Start(info))
            {
                string output = p.StandardOutput.ReadToEnd();
                string error = p.StandardError.ReadToEnd();
                p.WaitForExit();
                Check.Equal(0, p.ExitCode, "child exit code (stderr: " + error + ")");
                return output.Split(new[] { '\n' }, StringSplitOptions.RemoveEmptyEntries);
            }
        }

        [Test]
        public static void AbiMismatchIsRefusedByEveryEntryPoint()
        {
            string[] lines = RunChild(Program.Arg("fake-abi-dir"));
            Check.Equal(4, lines.Length, "one line per entry point: " + string.Join(" | ", lines));
            foreach (string line in lines)
            {
                Check.True(line.StartsWith("LOAD-ERROR ") && line.Contains("ABI version 999, this binding needs " + ShellGridLibrary.ExpectedAbiVersion), line);
            }
        }

        [Test]
        public static void MissingLibraryGivesAnActionableError()
        {
            string[] lines = RunChild(Program.Arg("empty-dir"));
            Check.Equal(4, lines.Length, "one line per entry point: " + string.Join(" | ", lines));
            foreach (string line in lines)
            {
                Check.True(line.StartsWith("LOAD-ERROR cannot load the shellgrid native library"), line);
            }
        }
    }
}
