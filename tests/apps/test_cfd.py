"""End-to-end tests of `vtank cfd`: every CFD example runs shortened (coarse mesh, a few
iterations or steps) and writes its documented outputs; bad input exits 2 naming file:line:key."""
import csv
import json
import os
import pathlib
import shutil
import subprocess
import tempfile
import unittest

VTANK = os.environ.get("VTANK", "build/vtank")
SOURCE = pathlib.Path(os.environ.get("VTANK_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXAMPLES = SOURCE / "examples"

# Example folder -> overrides that shorten it (coarse mesh, few iterations/steps).
SHORT = {
    "10_cavity_re100": ["mesh.cells=[12,12,1]", "solver.max_iterations=15"],
    "11_cavity_re400": ["mesh.cells=[12,12,1]", "solver.max_iterations=15"],
    "12_cavity_re1000": ["mesh.cells=[12,12,1]", "solver.max_iterations=15"],
    "13_dfg_2d1": ["mesh.level=0", "solver.max_iterations=15"],
    "14_dfg_2d2": ["mesh.level=0", "solver.end_time=0.01", "output.fields_every=2"],
}
FORCE_PARTS = ["F", "Fp", "Fv", "M", "Mp", "Mv", "C", "CM"]


def vtank(*args, cwd=None):
    return subprocess.run([VTANK, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=600)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in row] for row in rows[1:]]


def has_cfd():
    return vtank("cfd", "--help").returncode == 0


@unittest.skipUnless(has_cfd(), "vtank built without the CFD layers")
class Examples(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def run_example(self, name):
        case = EXAMPLES / name / "case.toml"
        out = pathlib.Path(self.tmp.name) / name
        args = ["cfd", case, "-o", out]
        for assignment in SHORT[name]:
            args += ["--set", assignment]
        result = vtank(*args)
        self.assertEqual(result.returncode, 0, result.stderr)
        summary = json.loads((out / "summary.json").read_text())
        resolved = (out / "resolved_case.toml").read_text()
        self.assertIn("# --set " + SHORT[name][0], resolved)
        header, rows = read_csv(out / "residuals.csv")
        self.assertEqual(header[1:], ["time", "dt", "outer_iterations", "residual_u",
                                      "residual_p", "continuity", "max_courant",
                                      "linear_iterations_u", "linear_iterations_p"])
        self.assertEqual(header[0], "iteration" if summary["steady"] else "step")
        self.assertEqual(len(rows), summary["iterations" if summary["steady"] else "steps"])
        for row in rows:
            self.assertTrue(all(x == x for x in row), "NaN in residuals.csv")
        header, rows = read_csv(out / "forces.csv")
        force = "lid" if "cavity" in name else "cylinder"
        expected = [f"{force}_{part}{axis}" for part in FORCE_PARTS for axis in "xyz"]
        self.assertEqual(header[1:], expected)
        self.assertGreater(len(rows), 0)
        # Total = pressure + viscous in every row (x components).
        for row in rows:
            self.assertAlmostEqual(row[1], row[4] + row[7], delta=1e-12 + 1e-9 * abs(row[1]))
        header, _ = read_csv(out / "probes.csv")
        self.assertIn(header[1], ["centre_u", "front_u"])
        self.assertTrue((out / "fields.pvd").exists())
        self.assertIn(force, summary["forces"])
        return out, summary

    def test_cavity_examples_write_the_centreline_profiles(self):
        for name in ("10_cavity_re100", "11_cavity_re400", "12_cavity_re1000"):
            with self.subTest(example=name):
                out, _ = self.run_example(name)
                header, rows = read_csv(out / "u_vertical.csv")
                self.assertEqual(header, ["y", "u"])
                self.assertEqual(len(rows), 129)
                self.assertEqual((rows[0][0], rows[-1][0]), (0.0, 1.0))
                self.assertAlmostEqual(rows[-1][1], 1.0, places=12)  # the lid speed
                self.assertAlmostEqual(rows[0][1], 0.0, places=12)   # the wall at rest
                header, rows = read_csv(out / "v_horizontal.csv")
                self.assertEqual(header, ["x", "v"])
                self.assertEqual(len(rows), 129)

    def test_every_cfd_example_has_a_shortened_run(self):
        cfd = sorted(p.parent.name for p in EXAMPLES.glob("*/case.toml")
                     if "[fluid]" in p.read_text())
        self.assertEqual(cfd, sorted(SHORT))

    def test_dfg_2d1_is_steady_with_drag_and_pressure_probes(self):
        out, summary = self.run_example("13_dfg_2d1")
        self.assertTrue(summary["steady"])
        self.assertEqual(set(summary["probes"]), {"front", "back"})
        self.assertGreater(summary["forces"]["cylinder"]["coefficients"][0], 0.0)  # drag

    def test_dfg_2d2_is_transient_with_time_columns(self):
        out, summary = self.run_example("14_dfg_2d2")
        self.assertFalse(summary["steady"])
        header, rows = read_csv(out / "forces.csv")
        self.assertEqual(header[0], "time")
        self.assertAlmostEqual(rows[-1][0], 0.01, places=9)


@unittest.skipUnless(has_cfd() and shutil.which("mpirun"), "needs the CFD layers and mpirun")
class Parallel(unittest.TestCase):
    def test_two_ranks_give_the_forces_and_profiles_of_one_rank(self):
        """Same case on 1 and 2 ranks (METIS partition): equal to the linear-solver tolerance
        (p 1e-6, U 1e-8 normalised residuals), so 1e-5 relative is a bound, not a fit."""
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        case = EXAMPLES / "10_cavity_re100" / "case.toml"
        results = {}
        with tempfile.TemporaryDirectory() as tmp:
            for np in (1, 2):
                out = pathlib.Path(tmp) / f"np{np}"
                run = subprocess.run(
                    ["mpirun", "--oversubscribe", "-np", str(np), VTANK, "-q", "cfd", case,
                     "-o", out, "--set", "mesh.cells=[16,16,1]", "--set",
                     "solver.max_iterations=40"], capture_output=True, text=True, env=env,
                    timeout=600)
                self.assertEqual(run.returncode, 0, run.stderr)
                summary = json.loads((out / "summary.json").read_text())
                self.assertEqual(summary["ranks"], np)
                _, profile = read_csv(out / "u_vertical.csv")
                results[np] = (summary["forces"]["lid"]["force"], profile)
            (f1, p1), (f2, p2) = results[1], results[2]
            scale = max(abs(x) for x in f1)
            for a, b in zip(f1, f2):
                self.assertAlmostEqual(a, b, delta=1e-5 * scale)
            for a, b in zip(p1, p2):
                self.assertEqual(a[0], b[0])
                self.assertAlmostEqual(a[1], b[1], delta=1e-5)


@unittest.skipUnless(has_cfd(), "vtank built without the CFD layers")
class InputErrors(unittest.TestCase):
    BASE = """format_version = 1
[mesh]
generator = "cavity"
cells = [4, 4, 1]
[fluid]
nu = 0.01
[[boundary]]
patch = "lid"
type = "no_slip_wall"
translation = [1.0, 0.0, 0.0]
[[boundary]]
patch = "fixedWalls"
type = "no_slip_wall"
"""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def check(self, text):
        case = self.dir / "case.toml"
        case.write_text(text)
        result = vtank("cfd", case, "--check")
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        return case, result.stderr

    def test_valid_case_checks_ok(self):
        case = self.dir / "case.toml"
        case.write_text(self.BASE)
        result = vtank("cfd", case, "--check")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertFalse((self.dir / "output").exists())

    def test_unknown_key_names_file_line_and_key(self):
        case, err = self.check(self.BASE + "[solver]\nrelax_uu = 0.5\n")
        self.assertIn(f"vtank: error: {case}:15: solver.relax_uu: unknown key 'relax_uu', "
                      "did you mean 'relax_u'?", err)

    def test_unknown_patch_lists_the_patches(self):
        case, err = self.check(self.BASE.replace('patch = "lid"', 'patch = "lidd"'))
        self.assertIn(f"vtank: error: {case}:8: boundary[0].patch: unknown patch 'lidd'; the mesh "
                      "has: fixedWalls, lid, frontAndBack, did you mean 'lid'?", err)

    def test_missing_boundary_names_the_patch(self):
        text = self.BASE[:self.BASE.index("[[boundary]]\npatch = \"fixedWalls\"")]
        case, err = self.check(text)
        self.assertIn(f"vtank: error: {case}:7: boundary: no [[boundary]] entry for patch "
                      "fixedWalls (every non-empty patch needs one)", err)

    def test_key_of_another_boundary_type_is_refused(self):
        case, err = self.check(self.BASE + "pressure = 1.0\n")
        self.assertIn(f"vtank: error: {case}:14: boundary[1].pressure: key 'pressure' is not used "
                      "by boundary type 'no_slip_wall'", err)

    def test_fluid_needs_exactly_one_viscosity(self):
        case, err = self.check(self.BASE.replace("nu = 0.01", "nu = 0.01\nRe = 100"))
        self.assertIn("fluid: give exactly one of nu, viscosity (with density) or Re", err)

    def test_override_of_an_unknown_scheme_is_bad_input(self):
        case = self.dir / "case.toml"
        case.write_text(self.BASE)
        result = vtank("cfd", case, "--check", "--set", "solver.convection=linear_upwnd")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--set: solver.convection: ", result.stderr)

    def test_anderson_acceleration_is_refused_by_a_transient_algorithm(self):
        case, err = self.check(self.BASE + "[solver]\nalgorithm = \"pimple\"\n"
                               "anderson_depth = 2\n")
        self.assertIn(f"vtank: error: {case}:16: solver.anderson_depth: key 'anderson_depth' is "
                      "not used by a transient algorithm ('pimple')", err)

    def test_smoother_with_an_explicit_preconditioner_is_refused_for_u(self):
        # [solvers.U] is merged over vtank's U defaults (bicgstab + ilu): the user's own
        # preconditioner must still be seen, and the default must not count.
        case, err = self.check(self.BASE + "[solvers.U]\nsolver = \"symgs\"\n"
                               "preconditioner = \"ilu\"\n")
        self.assertIn(f"vtank: error: {case}:16: solvers.U.preconditioner: solver = symgs takes "
                      "no preconditioner ('ilu' would be ignored); remove the key or set "
                      "\"none\"", err)
        case = self.dir / "case.toml"
        for ok in ("", "preconditioner = \"none\"\n"):
            case.write_text(self.BASE + "[solvers.U]\nsolver = \"symgs\"\n" + ok)
            result = vtank("cfd", case, "--check")
            self.assertEqual(result.returncode, 0, result.stderr)

    def test_steady_tolerance_below_the_linear_tolerance_is_refused(self):
        # The initial residuals floor at the linear solvers' tolerance: such a run never stops.
        case, err = self.check(self.BASE + "[solver]\ntolerance = 1e-8\n"
                               "[solvers.p]\ntolerance = 1e-6\n")
        self.assertIn(f"vtank: error: {case}:15: solver.tolerance: steady tolerance 1e-08 is "
                      "below [solvers.p] tolerance 1e-06", err)


if __name__ == "__main__":
    unittest.main()
