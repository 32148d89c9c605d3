using System;
using System.Runtime.InteropServices;

namespace ShellGrid
{
    /// <summary>
    /// Base of every opaque shellgrid handle (SgMesh*, SgSurface*, SgGrid*, ...). The runtime frees the handle
    /// exactly once: on Dispose, or by the finalizer if it was never disposed, and never while a P/Invoke call
    /// is using it (SafeHandle reference counting). C handles are immutable, so one handle may be used from
    /// several threads at once.
    /// </summary>
    /// <remarks>
    /// A handle type is a sealed subclass with a public parameterless constructor (the P/Invoke marshaller
    /// creates it for <c>out</c> parameters) that calls its <c>sg_*_free</c> function in <see cref="Free"/>:
    /// <code>
    /// public sealed class SurfaceHandle : ShellGridHandle
    /// {
    ///     protected override void Free(IntPtr handle) { NativeMethods.sg_surface_free(handle); }
    /// }
    /// // [DllImport(Library)] static extern int sg_surface_new(..., out SurfaceHandle surface);
    /// </code>
    /// </remarks>
    public abstract class ShellGridHandle : SafeHandle
    {
        /// <summary>An invalid (NULL) handle, to be set by the marshaller or by <see cref="SafeHandle.SetHandle"/>.</summary>
        protected ShellGridHandle() : base(IntPtr.Zero, true) { }

        /// <summary>NULL is the only invalid value.</summary>
        public override bool IsInvalid
        {
            get { return handle == IntPtr.Zero; }
        }

        /// <summary>Calls the handle type's free function once.</summary>
        protected sealed override bool ReleaseHandle()
        {
            Free(handle);
            return true;
        }

        /// <summary>Frees <paramref name="handle"/> (never NULL) with the C <c>sg_*_free</c> function of this handle type.</summary>
        protected abstract void Free(IntPtr handle);
    }
}
