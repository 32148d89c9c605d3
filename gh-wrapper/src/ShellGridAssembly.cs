using System;
using System.Drawing;
using System.IO;
using System.Runtime.InteropServices;
using Grasshopper.Kernel;

namespace ShellGridGh
{
    /// <summary>The plug-in's identity in Grasshopper.</summary>
    public sealed class ShellGridAssemblyInfo : GH_AssemblyInfo
    {
        /// <summary>Plug-in name.</summary>
        public override string Name { get { return "ShellGrid"; } }

        /// <summary>No icon yet.</summary>
        public override Bitmap Icon { get { return null; } }

        /// <summary>One-line description.</summary>
        public override string Description
        {
            get { return "Structured triangular gridshells on free-form roofs: remesh, flatten, grid, analyse, optimise"; }
        }

        /// <summary>Stable plug-in identity.</summary>
        public override Guid Id { get { return new Guid("3d5a8f61-2b7c-4e90-a1d4-7c6b9e0f2a33"); } }

        /// <summary>Author.</summary>
        public override string AuthorName { get { return "shellgrid contributors"; } }

        /// <summary>Where to report problems.</summary>
        public override string AuthorContact { get { return "the shellgrid issue tracker"; } }
    }

    /// <summary>
    /// Makes the native shellgrid library next to the .gha loadable before any component runs: Rhino's
    /// process does not search a plug-in's folder for native libraries by itself.
    /// </summary>
    public sealed class ShellGridPriority : GH_AssemblyPriority
    {
        /// <summary>Preloads the native library; a missing library is reported later by each component.</summary>
        public override GH_LoadingInstruction PriorityLoad()
        {
            string folder = Path.GetDirectoryName(typeof(ShellGridPriority).Assembly.Location);
#if NETCOREAPP
            NativeLibrary.SetDllImportResolver(typeof(ShellGrid.ShellGridLibrary).Assembly, (name, assembly, path) =>
            {
                if (name != "shellgrid")
                {
                    return IntPtr.Zero;
                }
                foreach (string file in new[] { "shellgrid.dll", "libshellgrid.dylib", "libshellgrid.so" })
                {
                    IntPtr handle;
                    if (NativeLibrary.TryLoad(Path.Combine(folder, file), out handle))
                    {
                        return handle;
                    }
                }
                return IntPtr.Zero;
            });
#else
            // .NET Framework (Windows): once loaded by full path, DllImport("shellgrid") finds the loaded module.
            LoadLibrary(Path.Combine(folder, "shellgrid.dll"));
#endif
            return GH_LoadingInstruction.Proceed;
        }

#if !NETCOREAPP
        [DllImport("kernel32", CharSet = CharSet.Unicode, SetLastError = true)]
        private static extern IntPtr LoadLibrary(string path);
#endif
    }
}
