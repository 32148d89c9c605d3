using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace ShellGrid.Tests
{
    /// <summary>A handle type built like the real ones will be, over the C stand-in in native/handle_probe.c.</summary>
    public sealed class ProbeHandle : ShellGridHandle
    {
        protected override void Free(IntPtr handle)
        {
            ProbeNative.probe_free(handle);
        }
    }

    internal static class ProbeNative
    {
        const string Library = "sg_handle_probe";

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int probe_new(int value, out ProbeHandle probe);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int probe_value(ProbeHandle probe, out int value);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern void probe_free(IntPtr probe);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        internal static extern int probe_free_count();
    }

    /// <summary>A handle whose free function only counts, for the SafeHandle semantics.</summary>
    public sealed class CountingHandle : ShellGridHandle
    {
        public static int Frees;

        public CountingHandle() { }

        public CountingHandle(IntPtr value) { SetHandle(value); }

        protected override void Free(IntPtr handle)
        {
            System.Threading.Interlocked.Increment(ref Frees);
        }
    }

    public static class HandleTests
    {
        [Test]
        public static void DisposeFreesOnce()
        {
            CountingHandle.Frees = 0;
            var h = new CountingHandle((IntPtr)0x1000);
            Check.True(!h.IsInvalid && !h.IsClosed, "open");
            h.Dispose();
            h.Dispose();
            Check.True(h.IsClosed, "closed");
            Check.Equal(1, CountingHandle.Frees, "frees");
        }

        [Test]
        public static void NullHandleIsNeverFreed()
        {
            CountingHandle.Frees = 0;
            var h = new CountingHandle(IntPtr.Zero);
            Check.True(h.IsInvalid, "NULL is invalid");
            h.Dispose();
            Check.Equal(0, CountingHandle.Frees, "frees");
        }

        [Test]
        public static void AddRefDefersTheFree()
        {
            CountingHandle.Frees = 0;
            var h = new CountingHandle((IntPtr)0x2000);
            bool added = false;
            h.DangerousAddRef(ref added);
            h.Dispose();
            Check.Equal(0, CountingHandle.Frees, "still referenced by a call in flight");
            h.DangerousRelease();
            Check.Equal(1, CountingHandle.Frees, "freed after the last release");
        }

        [MethodImpl(MethodImplOptions.NoInlining)]
        static void Abandon()
        {
            new CountingHandle((IntPtr)0x3000);
        }

        [Test]
        public static void FinalizerFreesAnAbandonedHandle()
        {
            CountingHandle.Frees = 0;
            Abandon();
            for (int i = 0; i < 10 && CountingHandle.Frees == 0; i++)
            {
                GC.Collect();
                GC.WaitForPendingFinalizers();
            }
            Check.Equal(1, CountingHandle.Frees, "frees");
        }

        [Test]
        public static void NativeOutHandleRoundTrip()
        {
            int before = ProbeNative.probe_free_count();
            ProbeHandle h;
            Check.Equal(0, ProbeNative.probe_new(42, out h), "new");
            Check.True(!h.IsInvalid, "valid");
            int value;
            Check.Equal(0, ProbeNative.probe_value(h, out value), "value");
            Check.Equal(42, value, "value read through the handle");
            h.Dispose();
            Check.Equal(before + 1, ProbeNative.probe_free_count(), "freed by Dispose");
            Check.Throws<ObjectDisposedException>(() => ProbeNative.probe_value(h, out value), "use after dispose");
            Check.Equal(before + 1, ProbeNative.probe_free_count(), "not freed twice");
        }

        [Test]
        public static void NativeHandlesFromManyThreads()
        {
            int before = ProbeNative.probe_free_count();
            var threads = new System.Threading.Thread[8];
            int wrong = 0;
            for (int k = 0; k < threads.Length; k++)
            {
                int id = k;
                threads[k] = new System.Threading.Thread(() =>
                {
                    for (int i = 0; i < 100; i++)
                    {
                        ProbeHandle h;
                        ProbeNative.probe_new(id * 1000 + i, out h);
                        using (h)
                        {
                            int v;
                            if (ProbeNative.probe_value(h, out v) != 0 || v != id * 1000 + i)
                            {
                                System.Threading.Interlocked.Increment(ref wrong);
                            }
                        }
                    }
                });
                threads[k].Start();
            }
            foreach (var t in threads)
            {
                t.Join();
            }
            Check.Equal(0, wrong, "wrong values");
            Check.Equal(before + 800, ProbeNative.probe_free_count(), "every handle freed once");
        }
    }
}
