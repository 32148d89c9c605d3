using System;
using System.Collections.Generic;

namespace ShellGrid.Tests
{
    /// <summary>Marks a public static parameterless method as a test.</summary>
    [AttributeUsage(AttributeTargets.Method)]
    public sealed class TestAttribute : Attribute { }

    /// <summary>A test assertion failed.</summary>
    public sealed class CheckFailed : Exception
    {
        public CheckFailed(string message) : base(message) { }
    }

    /// <summary>The assertion helpers (no test framework is available under Mono here).</summary>
    public static class Check
    {
        public static void True(bool condition, string what)
        {
            if (!condition)
            {
                throw new CheckFailed(what);
            }
        }

        public static void Equal<T>(T expected, T actual, string what)
        {
            if (!EqualityComparer<T>.Default.Equals(expected, actual))
            {
                throw new CheckFailed(string.Format("{0}: expected {1}, got {2}", what, expected, actual));
            }
        }

        /// <summary>|expected - actual| within rel * max(1, |expected|).</summary>
        public static void Close(double expected, double actual, double rel, string what)
        {
            if (!(Math.Abs(expected - actual) <= rel * Math.Max(1.0, Math.Abs(expected))))
            {
                throw new CheckFailed(string.Format("{0}: expected {1:R}, got {2:R}", what, expected, actual));
            }
        }

        public static TException Throws<TException>(Action action, string what) where TException : Exception
        {
            try
            {
                action();
            }
            catch (TException e)
            {
                return e;
            }
            catch (Exception e)
            {
                throw new CheckFailed(string.Format("{0}: expected {1}, got {2}: {3}", what, typeof(TException).Name,
                    e.GetType().Name, e.Message));
            }
            throw new CheckFailed(string.Format("{0}: expected {1}, nothing was thrown", what, typeof(TException).Name));
        }

        /// <summary>Asserts a ShellGridException with status name <paramref name="name"/> whose message contains <paramref name="part"/>.</summary>
        public static ShellGridException Fails(string name, Action action, string part = null)
        {
            var e = Throws<ShellGridException>(action, name);
            Equal(name, e.StatusName, "status name");
            Equal(name, ShellGridLibrary.StatusName(e.Status), "status code matches name");
            if (part != null)
            {
                True(e.NativeMessage.Contains(part), string.Format("message '{0}' contains '{1}'", e.NativeMessage, part));
            }
            return e;
        }
    }
}
