// P/Invoke declarations of the shellgrid C ABI (include/shellgrid.h). The only file with DllImport.
//
// Rules: size_t is UIntPtr, int32_t status is int, const char* inputs are NUL-terminated UTF-8 byte[]
// (see ShellGridLibrary.Utf8), returned const char* are IntPtr read by ShellGridLibrary.FromUtf8.
// Caller-allocated outputs are arrays (null for the count query). Adding a stage means adding its
// functions here, its structs to Structs.cs, and a SafeHandle subclass per handle type.
using System;
using System.Runtime.InteropServices;

namespace ShellGrid.Native
{
    internal static class NativeMethods
    {
        /// <summary>Library name: libshellgrid.so (Linux), libshellgrid.dylib (macOS), shellgrid.dll (Windows).</summary>
        internal const string Library = "shellgrid";

        /// <summary>SG_ABI_VERSION of the header these declarations mirror.</summary>
        internal const uint ExpectedAbiVersion = 1;

        /// <summary>The loaded library's ABI version (checked equal to ExpectedAbiVersion).</summary>
        internal static readonly uint LoadedAbiVersion;

        // Runs before the first call of any function below: a library with another ABI version is never called.
        static NativeMethods()
        {
            LoadedAbiVersion = sg_abi_version();
            if (LoadedAbiVersion != ExpectedAbiVersion)
            {
                throw new ShellGridLoadException(string.Format(
                    "the shellgrid library has C ABI version {0}, this binding needs {1}: use ShellGrid.Native from the same shellgrid release as the library",
                    LoadedAbiVersion, ExpectedAbiVersion));
            }
        }

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern uint sg_abi_version();

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern IntPtr sg_version();

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern IntPtr sg_last_error_message();

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern IntPtr sg_status_name(int status);

        // ---- mesh ----

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern SgMeshInfo sg_mesh_info_default();

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int sg_mesh_validate(
            [In] double[] xyz, UIntPtr n_vertices, [In] uint[] tri, UIntPtr n_tri, ref SgMeshInfo info);

        // ---- built-in surfaces ----

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int sg_builtin_surface_count(out UIntPtr count);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int sg_builtin_surface_name(
            UIntPtr index, [Out] byte[] buf, UIntPtr capacity, out UIntPtr len);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern SgBuiltinSurfaceInfo sg_builtin_surface_info_default();

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int sg_builtin_surface_info([In] byte[] name, ref SgBuiltinSurfaceInfo info);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int sg_builtin_surface_mesh(
            [In] byte[] name, [Out] double[] xyz, UIntPtr xyz_capacity, [Out] uint[] tri, UIntPtr tri_capacity,
            out UIntPtr n_vertices, out UIntPtr n_tri);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int sg_builtin_surface_supports(
            [In] byte[] name, [Out] double[] xyz, UIntPtr capacity, out UIntPtr n_points);
    }
}
