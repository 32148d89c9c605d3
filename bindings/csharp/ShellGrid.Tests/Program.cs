using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;

namespace ShellGrid.Tests
{
    /// <summary>
    /// Runs every [Test] method and prints "N passed, N failed". Arguments (set by run_tests.sh):
    ///   --repo DIR          the repository root (Cargo.toml, include/shellgrid.h)
    ///   --layout FILE       output of bindings/layout/sg_layout.c
    ///   --fake-abi-dir DIR  a folder holding a libshellgrid.so whose sg_abi_version() is 999
    ///   --empty-dir DIR     a folder without any library
    ///   --only NAME         run the tests whose name contains NAME
    ///   --child-load        (internal) child process of the load tests
    /// </summary>
    public static class Program
    {
        public static readonly Dictionary<string, string> Args = new Dictionary<string, string>();

        public static string Arg(string name)
        {
            string value;
            if (!Args.TryGetValue(name, out value))
            {
                throw new CheckFailed("missing command-line argument --" + name);
            }
            return value;
        }

        public static int Main(string[] argv)
        {
            for (int i = 0; i < argv.Length; i++)
            {
                string key = argv[i].TrimStart('-');
                bool hasValue = i + 1 < argv.Length && !argv[i + 1].StartsWith("--");
                Args[key] = hasValue ? argv[++i] : "";
            }
            if (Args.ContainsKey("child-load"))
            {
                return LoadTests.ChildMain();
            }
            string only = Args.ContainsKey("only") ? Args["only"] : null;
            var tests = typeof(Program).Assembly.GetTypes()
                .SelectMany(t => t.GetMethods(BindingFlags.Public | BindingFlags.Static))
                .Where(m => m.GetCustomAttributes(typeof(TestAttribute), false).Length > 0)
                .Where(m => only == null || (m.DeclaringType.Name + "." + m.Name).Contains(only))
                .OrderBy(m => m.DeclaringType.Name + "." + m.Name, StringComparer.Ordinal)
                .ToList();
            int passed = 0, failed = 0;
            foreach (MethodInfo test in tests)
            {
                string name = test.DeclaringType.Name + "." + test.Name;
                try
                {
                    test.Invoke(null, null);
                    passed++;
                }
                catch (TargetInvocationException e)
                {
                    failed++;
                    Console.WriteLine("FAIL {0}: {1}", name, e.InnerException is CheckFailed
                        ? e.InnerException.Message : e.InnerException.ToString());
                }
            }
            Console.WriteLine("{0} passed, {1} failed", passed, failed);
            return failed == 0 && passed > 0 ? 0 : 1;
        }
    }
}
