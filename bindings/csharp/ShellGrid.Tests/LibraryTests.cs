using System;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace ShellGrid.Tests
{
    public static class LibraryTests
    {
        static string Header()
        {
            return File.ReadAllText(Path.Combine(Program.Arg("repo"), "include", "shellgrid.h"));
        }

        [Test]
        public static void VersionMatchesCargoToml()
        {
            string cargo = File.ReadAllText(Path.Combine(Program.Arg("repo"), "Cargo.toml"));
            string expected = Regex.Match(cargo, "^version\\s*=\\s*\"([^\"]+)\"", RegexOptions.Multiline).Groups[1].Value;
            Check.Equal(expected, ShellGridLibrary.Version, "version");
        }

        [Test]
        public static void AbiVersionMatchesHeader()
        {
            uint expected = uint.Parse(Regex.Match(Header(), "#define SG_ABI_VERSION (\\d+)").Groups[1].Value);
            Check.Equal(expected, ShellGridLibrary.ExpectedAbiVersion, "binding's ABI version");
            Check.Equal(expected, ShellGridLibrary.AbiVersion, "library's ABI version");
        }

        /// <summary>"SG_ERR_NON_MANIFOLD_EDGE" -> "NonManifoldEdge".</summary>
        static string Pascal(string cName)
        {
            string rest = cName.StartsWith("SG_ERR_") ? cName.Substring(7) : cName.Substring(3);
            return string.Concat(rest.Split('_').Select(w => w.Substring(0, 1) + w.Substring(1).ToLowerInvariant()));
        }

        [Test]
        public static void StatusNamesAndEnumMatchHeader()
        {
            var codes = Regex.Matches(Header(), "#define (SG_(?:OK|ERR_\\w+)) (\\d+)").Cast<Match>()
                .ToDictionary(m => m.Groups[1].Value, m => int.Parse(m.Groups[2].Value));
            Check.True(codes.Count > 10, "header parsed");
            foreach (var kv in codes)
            {
                Check.Equal(kv.Key, ShellGridLibrary.StatusName(kv.Value), "sg_status_name");
            }
            // Every enum member names a header code with the same value (codes added later keep working as ints).
            foreach (StatusCode code in Enum.GetValues(typeof(StatusCode)))
            {
                var match = codes.Where(kv => Pascal(kv.Key) == code.ToString()).ToList();
                Check.Equal(1, match.Count, "header code for StatusCode." + code);
                Check.Equal(match[0].Value, (int)code, "value of StatusCode." + code);
            }
            Check.Equal("SG_UNKNOWN_STATUS", ShellGridLibrary.StatusName(999), "unknown status");
        }

        [Test]
        public static void ExceptionCarriesStatusNameAndMessage()
        {
            var e = Check.Fails("SG_ERR_INDEX_OUT_OF_RANGE",
                () => Mesh.Validate(Meshes.SquareXyz(), new uint[] { 0, 1, 5 }), "face 0 references vertex 5");
            Check.Equal(21, e.Status, "status");
            Check.Equal(StatusCode.IndexOutOfRange, e.Code, "code");
            Check.True(e.Message.StartsWith("SG_ERR_INDEX_OUT_OF_RANGE (21): face 0"), e.Message);
        }
    }
}
