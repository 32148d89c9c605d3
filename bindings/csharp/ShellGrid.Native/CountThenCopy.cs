using System;

namespace ShellGrid
{
    /// <summary>
    /// The C count-then-copy protocol: call with null buffers to learn the counts, allocate, call again with
    /// the buffers and check that the counts did not change.
    /// </summary>
    internal static class CountThenCopy
    {
        /// <summary>A C function writing a NUL-terminated string: (buffer or null, capacity in bytes, out length with NUL).</summary>
        internal delegate int StringCall(byte[] buffer, UIntPtr capacity, out UIntPtr length);

        /// <summary>A C function writing <c>count</c> items of <c>perItem</c> elements each: (buffer or null, capacity in elements, out count).</summary>
        internal delegate int ArrayCall<T>(T[] buffer, UIntPtr capacity, out UIntPtr count);

        /// <summary>Reads a string output.</summary>
        internal static string String(StringCall call)
        {
            UIntPtr length;
            ShellGridLibrary.Check(call(null, UIntPtr.Zero, out length));
            byte[] buffer = Allocate<byte>(length, 1);
            UIntPtr again;
            ShellGridLibrary.Check(call(buffer, (UIntPtr)buffer.Length, out again));
            Unchanged(length, again);
            return ShellGridLibrary.FromUtf8(buffer);
        }

        /// <summary>Reads an array output of <c>count * perItem</c> elements.</summary>
        internal static T[] Array<T>(ArrayCall<T> call, int perItem)
        {
            UIntPtr count;
            ShellGridLibrary.Check(call(null, UIntPtr.Zero, out count));
            T[] buffer = Allocate<T>(count, perItem);
            UIntPtr again;
            ShellGridLibrary.Check(call(buffer, (UIntPtr)buffer.Length, out again));
            Unchanged(count, again);
            return buffer;
        }

        /// <summary>A managed buffer for <paramref name="count"/> items of <paramref name="perItem"/> elements.</summary>
        internal static T[] Allocate<T>(UIntPtr count, int perItem)
        {
            ulong n = checked((ulong)count * (ulong)perItem);
            if (n > int.MaxValue)
            {
                throw new OverflowException(string.Format("{0} elements do not fit a .NET array", n));
            }
            return new T[n];
        }

        /// <summary>Fails when a count changed between the size query and the copy (a library bug: inputs are immutable).</summary>
        internal static void Unchanged(UIntPtr first, UIntPtr second)
        {
            if (first != second)
            {
                throw new InvalidOperationException(string.Format(
                    "shellgrid count changed between the size query ({0}) and the copy ({1})", first, second));
            }
        }
    }
}
