"""End-to-end tests of the vtank command: documented exit codes and exact error messages."""
import json
import os
import pathlib
import subprocess
import tempfile
import unittest

VTANK = os.environ.get("VTANK", "build/vtank")
SOURCE = pathlib.Path(os.environ.get("VTANK_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXAMPLE = SOURCE / "examples" / "01_kvlcc2_turning" / "case.toml"


def vtank(*args, cwd=None):
    return subprocess.run([VTANK, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=600)


class CommandLine(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = self.dir / name
        path.write_text(text)
        return path

    def test_version(self):
        result = vtank("--version")
        self.assertEqual(result.returncode, 0)
        self.assertRegex(result.stdout, r"^vtank \d+\.\d+\.\d+")

    def test_unknown_subcommand_is_bad_input(self):
        self.assertEqual(vtank("fly").returncode, 2)

    def test_missing_file_is_bad_input_naming_the_file(self):
        result = vtank("check", self.dir / "nope.toml")
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"vtank: error: {self.dir / 'nope.toml'}: cannot read file", result.stderr)

    def test_malformed_toml_names_file_and_line(self):
        case = self.write("bad.toml", "format_version = 1\n[ship\n")
        result = vtank("check", case)
        self.assertEqual(result.returncode, 2)
        self.assertRegex(result.stderr, rf"vtank: error: {case}:2: malformed TOML: ")

    def test_missing_format_version(self):
        case = self.write("case.toml", "title = 'x'\n")
        result = vtank("check", case)
        self.assertEqual(result.returncode, 2)
        self.assertIn("missing required key 'format_version'", result.stderr)

    def test_unknown_doc_topic_lists_topics(self):
        result = vtank("doc", "nonsense-topic")
        self.assertEqual(result.returncode, 2)
        self.assertIn("unknown documentation topic 'nonsense-topic'; topics: ", result.stderr)

    def test_doc_prints_markdown_reference(self):
        result = vtank("doc")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("| key | type | default | unit | allowed | description |", result.stdout)
        self.assertIn("format_version", result.stdout)

    def test_committed_reference_docs_are_current(self):
        if "linear-solver" not in vtank("doc", "list").stdout:
            self.skipTest("built without the CFD layers: the reference covers them")
        reference = SOURCE / "docs" / "reference" / "case-reference.md"
        result = vtank("doc")
        self.assertEqual(result.returncode, 0, result.stderr)
        committed = reference.read_text().split("\n", 2)[2]
        self.assertEqual(committed, result.stdout,
                         "docs/reference/case-reference.md is out of date: run "
                         "scripts/update-reference-docs.sh")

    @unittest.skipUnless(EXAMPLE.exists(), "example case not present")
    def test_example_checks_and_unknown_key_gets_suggestion(self):
        self.assertEqual(vtank("check", EXAMPLE).returncode, 0)
        text = EXAMPLE.read_text()
        # Misspell the first 'rudder_angle_deg' key of the example.
        self.assertIn("rudder_angle_deg", text)
        lines = text.splitlines()
        number = next(i for i, line in enumerate(lines) if line.startswith("rudder_angle_deg"))
        lines[number] = lines[number].replace("rudder_angle_deg", "rudder_angel_deg", 1)
        case = self.write("case.toml", "\n".join(lines) + "\n")
        for name in ("ship_file",):
            if name in text:  # keep relative paths of the example valid
                case.write_text(case.read_text().replace('ship_file = "',
                                                         f'ship_file = "{EXAMPLE.parent}/'))
        result = vtank("check", case)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertRegex(result.stderr,
                         rf"vtank: error: {case}:{number + 1}: maneuvers\[0\]\.rudder_angel_deg: "
                         r"unknown key 'rudder_angel_deg', did you mean 'rudder_angle_deg'\?")

    @unittest.skipUnless(EXAMPLE.exists(), "example case not present")
    def test_override_out_of_range_is_reported_as_command_line(self):
        result = vtank("check", EXAMPLE, "--set", "maneuvers[0].rudder_angle_deg=95")
        self.assertEqual(result.returncode, 2)
        self.assertRegex(result.stderr, r"vtank: error: --set: maneuvers\[0\]\.rudder_angle_deg: "
                                        r"value 95 deg is out of range")

    @unittest.skipUnless(EXAMPLE.exists(), "example case not present")
    def test_run_writes_resolved_case_and_outputs(self):
        out = self.dir / "out"
        result = vtank("run", EXAMPLE, "--output", out, "--plots", "off",
                       "--set", "maneuvers[0].rudder_angle_deg=20")
        self.assertEqual(result.returncode, 0, result.stderr)
        resolved = (out / "resolved_case.toml").read_text()
        self.assertIn("# --set maneuvers[0].rudder_angle_deg=20", resolved)
        self.assertIn("format_version = 1", resolved)
        summary = json.loads((out / "summary.json").read_text())
        self.assertTrue(summary)
        # The resolved case is itself a valid case that reproduces the run.
        resolved_case = self.dir / "resolved.toml"
        resolved_case.write_text(resolved)
        self.assertEqual(vtank("check", resolved_case).returncode, 0)

    @unittest.skipUnless(EXAMPLE.exists(), "example case not present")
    def test_sweep_writes_one_table(self):
        out = self.dir / "sweep"
        result = vtank("sweep", EXAMPLE, "--vary", "maneuvers[0].rudder_angle_deg=15,25,35",
                       "--output", out, "-j", "2")
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = (out / "sweep.csv").read_text().splitlines()
        maneuvers = EXAMPLE.read_text().count("[[maneuvers]]")
        self.assertEqual(len(rows), 1 + 3 * maneuvers)  # one row per variant and maneuver
        self.assertTrue(rows[0].startswith("variant,maneuvers[0].rudder_angle_deg,maneuver,"))
        self.assertTrue(all(row.endswith(",ok") for row in rows[1:]))
        header = rows[0].split(",")
        advance = header.index("advance_L")
        first = [row.split(",") for row in rows[1:] if row.split(",")[2] == "turning_35_starboard"]
        self.assertEqual([r[1] for r in first], ["15", "25", "35"])
        # More rudder, shorter advance.
        self.assertGreater(float(first[0][advance]), float(first[2][advance]))


if __name__ == "__main__":
    unittest.main()
