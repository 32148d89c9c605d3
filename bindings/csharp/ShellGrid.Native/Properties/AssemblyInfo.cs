using System.Runtime.CompilerServices;

// The test program checks struct layouts and calls NativeMethods directly for the raw error paths.
[assembly: InternalsVisibleTo("ShellGrid.Tests")]
