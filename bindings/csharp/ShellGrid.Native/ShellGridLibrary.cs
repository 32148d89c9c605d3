using System;
using System.Runtime.InteropServices;
using System.Text;
using ShellGrid.Native;

namespace ShellGrid
{
    /// <summary>
    /// The loaded shellgrid native library: version queries, the load check, and the status-to-exception rule
    /// that every managed call uses.
    /// </summary>
    /// <remarks>
    /// The library is resolved by the runtime's usual DllImport search for "shellgrid": next to the assembly
    /// (Grasshopper: next to the .gha), the system path (PATH on Windows), LD_LIBRARY_PATH / DYLD_LIBRARY_PATH,
    /// or a Mono dllmap. Its ABI version is checked before any other function is called.
    /// </remarks>
    public static class ShellGridLibrary
    {
        private static volatile bool loaded;

        /// <summary>The C ABI version this binding was written for (SG_ABI_VERSION of include/shellgrid.h).</summary>
        public const uint ExpectedAbiVersion = NativeMethods.ExpectedAbiVersion;

        /// <summary>
        /// Loads the library and checks its ABI version. Throws <see cref="ShellGridLoadException"/> with a message a
        /// user can act on; every managed API call does this first, so calling it is optional.
        /// </summary>
        public static void Load()
        {
            if (loaded)
            {
                return;
            }
            try
            {
                if (NativeMethods.LoadedAbiVersion == ExpectedAbiVersion)
                {
                    loaded = true;
                }
            }
            catch (TypeInitializationException e)
            {
                var load = e.InnerException as ShellGridLoadException;
                if (load != null)
                {
                    throw new ShellGridLoadException(load.Message, e);
                }
                if (e.InnerException is DllNotFoundException || e.InnerException is EntryPointNotFoundException
                    || e.InnerException is BadImageFormatException)
                {
                    throw new ShellGridLoadException(
                        "cannot load the shellgrid native library (" + e.InnerException.Message + "): put "
                        + "shellgrid.dll / libshellgrid.so / libshellgrid.dylib next to ShellGrid.Native.dll or on the "
                        + "library search path (PATH, LD_LIBRARY_PATH, DYLD_LIBRARY_PATH)", e);
                }
                throw;
            }
        }

        /// <summary>The loaded library's C ABI version (equal to <see cref="ExpectedAbiVersion"/>).</summary>
        public static uint AbiVersion
        {
            get { Load(); return NativeMethods.LoadedAbiVersion; }
        }

        /// <summary>The library version, e.g. "0.1.0".</summary>
        public static string Version
        {
            get { Load(); return FromUtf8(NativeMethods.sg_version()); }
        }

        /// <summary>The symbolic name of a status code ("SG_OK", "SG_ERR_NULL_POINTER", ..., "SG_UNKNOWN_STATUS").</summary>
        public static string StatusName(int status)
        {
            Load();
            return FromUtf8(NativeMethods.sg_status_name(status));
        }

        /// <summary>Throws <see cref="ShellGridException"/> for a non-zero status, with this thread's last error message.</summary>
        internal static void Check(int status)
        {
            if (status != 0)
            {
                string message = FromUtf8(NativeMethods.sg_last_error_message());
                throw new ShellGridException(status, FromUtf8(NativeMethods.sg_status_name(status)), message);
            }
        }

        /// <summary><paramref name="value"/> as NUL-terminated UTF-8 for a const char* argument.</summary>
        internal static byte[] Utf8(string value, string argument)
        {
            if (value == null)
            {
                throw new ArgumentNullException(argument);
            }
            if (value.IndexOf('\0') >= 0)
            {
                throw new ArgumentException("must not contain NUL characters", argument);
            }
            byte[] bytes = new byte[Encoding.UTF8.GetByteCount(value) + 1];
            Encoding.UTF8.GetBytes(value, 0, value.Length, bytes, 0);
            return bytes;
        }

        /// <summary>Decodes a NUL-terminated UTF-8 C string (null for a NULL pointer).</summary>
        internal static string FromUtf8(IntPtr p)
        {
            if (p == IntPtr.Zero)
            {
                return null;
            }
            int n = 0;
            while (Marshal.ReadByte(p, n) != 0)
            {
                n++;
            }
            byte[] bytes = new byte[n];
            Marshal.Copy(p, bytes, 0, n);
            return Encoding.UTF8.GetString(bytes);
        }

        /// <summary>Decodes a NUL-terminated UTF-8 buffer filled by a count-then-copy call.</summary>
        internal static string FromUtf8(byte[] buffer)
        {
            int n = Array.IndexOf(buffer, (byte)0);
            return Encoding.UTF8.GetString(buffer, 0, n < 0 ? buffer.Length : n);
        }
    }
}
