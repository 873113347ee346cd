"""Tests of vtank_plot on analytic contract-C fixtures (make_fixtures.py).

The constructions are checked against closed-form values (circle: advance = transfer = R,
tactical diameter = steady diameter = 2R; zigzag psi = A sin(wt): overshoot = A - b; spiral:
roots of delta = -20 r' + 400 r'^3), and the command against its contract: files written
atomically, exit code 2 with file and column named for bad input.
"""

import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL_DIR = os.path.dirname(HERE)
SCRIPT = os.path.join(TOOL_DIR, "vtank_plot.py")
FIXTURE = os.path.join(HERE, "fixtures", "run_synthetic")

try:
    import matplotlib  # noqa: F401
    import numpy
    import numpy.testing
    HAVE_DEPS = True
except ImportError:  # the tests skip cleanly without Debian's python3-matplotlib/numpy
    HAVE_DEPS = False

if HAVE_DEPS:
    sys.path.insert(0, TOOL_DIR)
    sys.path.insert(0, HERE)
    from vtankplot import construct, outputs, report  # noqa: E402
    import make_fixtures  # noqa: E402


def run_tool(*args):
    env = dict(os.environ, VTANK_PLOT_REEXEC="1")  # test this interpreter, never another one
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                          env=env, timeout=300)


@unittest.skipUnless(HAVE_DEPS, "python3-matplotlib / python3-numpy not installed")
class ConstructionTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="vtank_plot_test_")
        make_fixtures.main(["make_fixtures", self.tmp])

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def maneuver(self, name):
        return outputs.Maneuver(os.path.join(self.tmp, name))

    def test_committed_fixtures_are_current(self):
        """The committed fixtures equal what make_fixtures.py writes (to rounding)."""
        def same(a, b, where):
            if isinstance(a, dict):
                self.assertEqual(sorted(a), sorted(b), where)
                for k in a:
                    same(a[k], b[k], f"{where}.{k}")
            elif isinstance(a, list):
                self.assertEqual(len(a), len(b), where)
                for k, (p, q) in enumerate(zip(a, b)):
                    same(p, q, f"{where}[{k}]")
            elif isinstance(a, float):
                self.assertAlmostEqual(a, b, delta=1e-9 * max(1.0, abs(a)), msg=where)
            else:
                self.assertEqual(a, b, where)

        for name in ("turning_35_starboard", "zigzag_10_10_starboard", "spiral"):
            hint = f"{name}: rerun tools/vtank_plot/tests/make_fixtures.py"
            new = outputs.read_timeseries(os.path.join(self.tmp, name, "timeseries.csv"))
            old = outputs.read_timeseries(os.path.join(FIXTURE, name, "timeseries.csv"))
            self.assertEqual(list(new), list(old), hint)
            for col in new:
                numpy.testing.assert_allclose(new[col], old[col], rtol=1e-8, atol=1e-9,
                                              err_msg=f"{hint} ({col})")
            same(outputs.read_json(os.path.join(self.tmp, name, "metrics.json")),
                 outputs.read_json(os.path.join(FIXTURE, name, "metrics.json")), hint)

    def test_turning_circle_construction(self):
        m = self.maneuver("turning_35_starboard")
        self.assertEqual(m.kind, "turning")
        c = construct.turning(m.ts, m.events)
        R = 2.6 * m.L
        self.assertEqual(c["side"], "starboard")
        self.assertAlmostEqual(c["t0"], 0.0)
        # Hermite interpolation between 0.5 s samples: error far below 1e-4 L
        self.assertAlmostEqual(c["advance_m"], R, delta=1e-4 * m.L)
        self.assertAlmostEqual(c["transfer_m"], R, delta=1e-4 * m.L)
        self.assertAlmostEqual(c["tactical_diameter_m"], 2 * R, delta=1e-4 * m.L)
        self.assertAlmostEqual(c["t90"], 0.5 * math.pi * R / 1.0, delta=1e-4)
        xc, yc, radius = c["steady_circle"]
        self.assertAlmostEqual(radius, R, delta=1e-6 * R)
        self.assertAlmostEqual(yc, R, delta=1e-6 * R)
        self.assertAlmostEqual(xc, 0.0, delta=1e-6 * R)

    def test_port_turn_mirrors(self):
        m = self.maneuver("turning_35_starboard")
        ts = dict(m.ts)
        for col in ("y_m", "psi_deg", "r_degps", "delta_deg", "delta_cmd_deg"):
            ts[col] = -ts[col]
        c = construct.turning(ts, m.events)
        self.assertEqual(c["side"], "port")
        self.assertAlmostEqual(c["advance_m"], 2.6 * m.L, delta=1e-4 * m.L)
        self.assertAlmostEqual(c["across180"], -5.2 * m.L, delta=1e-4 * m.L)

    def test_zigzag_overshoots(self):
        m = self.maneuver("zigzag_10_10_starboard")
        self.assertEqual(m.kind, "zigzag")
        z = construct.zigzag(m.ts, m.events)
        self.assertGreaterEqual(len(z["executes"]), 4)
        for e in z["executes"][:4]:
            self.assertAlmostEqual(abs(e["dpsi_deg"]), 10.0, delta=1e-6)
        self.assertGreaterEqual(len(z["overshoots"]), 4)
        for o in z["overshoots"][:4]:
            self.assertAlmostEqual(o["overshoot_deg"], 5.0, delta=1e-3)
        # alternating sides: first overshoot to starboard, second to port
        self.assertGreater(z["overshoots"][0]["dpsi_deg"], 0.0)
        self.assertLess(z["overshoots"][1]["dpsi_deg"], 0.0)
        self.assertAlmostEqual(z["overshoots"][0]["t"], 15.0, delta=1e-3)  # quarter period

    def test_spiral_branches(self):
        m = self.maneuver("spiral")
        branches = construct.spiral(m.ts, m.L, m.doc)
        self.assertEqual(len(branches), 2)
        down, up = branches
        self.assertEqual(down[0][0], 15.0)
        self.assertEqual(down[-1][0], -15.0)
        self.assertEqual(up[-1][0], 15.0)
        for d, r in down + up:  # each point satisfies the steady relation
            self.assertAlmostEqual(-20.0 * r + 400.0 * r ** 3, d, delta=0.02)
        at_zero = [r for d, r in down if d == 0.0] + [r for d, r in up if d == 0.0]
        self.assertGreater(at_zero[0], 0.2)  # hysteresis: the two branches differ at delta = 0
        self.assertLess(at_zero[1], -0.2)

    def test_spiral_from_vtank_table(self):
        """A steady-state table in metrics.json takes precedence over the time series."""
        m = self.maneuver("spiral")
        rows = [[10.0, 0.3], [0.0, 0.2], [-10.0, -0.3], [0.0, -0.2], [10.0, 0.3]]
        doc = {"table": {"columns": ["delta_deg", "r_prime"], "rows": rows}}
        branches = construct.spiral(m.ts, m.L, doc)
        self.assertEqual(branches, [[(10.0, 0.3), (0.0, 0.2), (-10.0, -0.3)],
                                    [(-10.0, -0.3), (0.0, -0.2), (10.0, 0.3)]])
        doc = {"table": {"columns": ["delta_deg", "r_degps", "U_mps"],
                         "rows": [[5.0, 1.0, 0.5]]}}
        (((d, r),),) = construct.spiral(m.ts, 7.0, doc)
        self.assertAlmostEqual(r, 1.0 * math.pi / 180.0 * 7.0 / 0.5)

    def test_unit_suffixes(self):
        self.assertEqual(report.split_unit("advance_L"), ("advance", "L"))
        self.assertEqual(report.split_unit("yaw_rate_degps"), ("yaw_rate", "°/s"))
        self.assertEqual(report.split_unit("steady_speed_ratio"), ("steady_speed_ratio", "-"))


@unittest.skipUnless(HAVE_DEPS, "python3-matplotlib / python3-numpy not installed")
class CommandTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="vtank_plot_cmd_")
        self.run_dir = os.path.join(self.tmp, "run")
        shutil.copytree(FIXTURE, self.run_dir)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_writes_plots_and_report(self):
        p = run_tool(self.run_dir)
        self.assertEqual(p.returncode, 0, p.stderr)
        expected = {"turning_35_starboard": ["trajectory", "heading_rudder", "yaw_rate",
                                             "speed_drift"],
                    "spiral": ["spiral"]}
        for name, bases in expected.items():
            for base in bases:
                for ext, magic in (("png", b"\x89PNG"), ("svg", b"<?xml")):
                    path = os.path.join(self.run_dir, name, f"{base}.{ext}")
                    with open(path, "rb") as f:
                        self.assertTrue(f.read(5).startswith(magic), path)
        with open(os.path.join(self.run_dir, "report.md"), encoding="utf-8") as f:
            md = f.read()
        self.assertIn("IMO MSC.137(76) assessment", md)
        self.assertIn("| turning_35_starboard | Tactical diameter | 5.2 | ≤ 5 | L | FAIL |", md)
        self.assertIn("| turning_35_starboard | Advance | 2.6 | ≤ 4.5 | L | PASS |", md)
        self.assertIn("| First overshoot | 5° |", md)
        self.assertIn("| Advance | 18.2 m = 2.6 L |", md)
        self.assertIn("| Draught d | 0.46 m |", md)
        self.assertIn("![turning_35_starboard: Trajectory", md)
        self.assertIn("Not compliant", md)
        # maneuvers in the case's order (summary.json), not alphabetical
        self.assertLess(md.index("## turning_35_starboard"), md.index("## zigzag_10_10"))
        self.assertLess(md.index("## zigzag_10_10"), md.index("## spiral"))
        with open(os.path.join(self.run_dir, "report.html"), encoding="utf-8") as f:
            page = f.read()
        self.assertEqual(page.count("data:image/png;base64,"), 13)  # 4 + 4 + 5 plots inline
        self.assertNotIn('src="turning', page)  # self-contained: no file references
        self.assertIn('<td class="fail">FAIL</td>', page)
        leftovers = [f for _, _, files in os.walk(self.run_dir) for f in files
                     if f.endswith(".tmp")]
        self.assertEqual(leftovers, [])

    def test_table_only_maneuver(self):
        """A reverse spiral has its steady-state table and no samples: spiral plot only."""
        for other in ("turning_35_starboard", "zigzag_10_10_starboard"):  # keep the test short
            shutil.rmtree(os.path.join(self.run_dir, other))
        folder = os.path.join(self.run_dir, "spiral")
        with open(os.path.join(folder, "timeseries.csv")) as f:
            header = f.readline()
        with open(os.path.join(folder, "timeseries.csv"), "w") as f:
            f.write(header)
        path = os.path.join(folder, "metrics.json")
        with open(path) as f:
            doc = json.load(f)
        doc["maneuver"]["kind"] = "reverse_spiral"
        doc["table"] = {"columns": ["r_prime", "delta_deg", "U_mps"],
                        "rows": [[-0.4, -10.0, 0.5], [0.0, 0.0, 1.0], [0.4, 10.0, 0.5]]}
        with open(path, "w") as f:
            json.dump(doc, f)
        p = run_tool(self.run_dir)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(os.path.exists(os.path.join(folder, "spiral.png")))
        self.assertFalse(os.path.exists(os.path.join(folder, "trajectory.png")))
        # without a table an empty time series is an error
        del doc["table"]
        with open(path, "w") as f:
            json.dump(doc, f)
        p = run_tool(self.run_dir)
        self.assertEqual(p.returncode, 2)
        self.assertIn("spiral/timeseries.csv: needs at least 2 data rows, has 0", p.stderr)

    def test_missing_column_names_file_and_column(self):
        path = os.path.join(self.run_dir, "zigzag_10_10_starboard", "timeseries.csv")
        with open(path) as f:
            lines = f.read().splitlines()
        header = lines[0].split(",")
        k = header.index("psi_deg")
        with open(path, "w") as f:
            for line in lines:
                cells = line.split(",")
                f.write(",".join(cells[:k] + cells[k + 1:]) + "\n")
        p = run_tool(self.run_dir)
        self.assertEqual(p.returncode, 2)
        self.assertIn("zigzag_10_10_starboard/timeseries.csv: line 1: missing column 'psi_deg'",
                      p.stderr)

    def test_non_numeric_cell(self):
        path = os.path.join(self.run_dir, "spiral", "timeseries.csv")
        with open(path) as f:
            lines = f.read().splitlines()
        cells = lines[3].split(",")
        cells[2] = "abc"
        lines[3] = ",".join(cells)
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        p = run_tool(self.run_dir)
        self.assertEqual(p.returncode, 2)
        self.assertIn("spiral/timeseries.csv: line 4, column 'y_m': not a number: 'abc'",
                      p.stderr)

    def test_bad_json_and_missing_outline(self):
        path = os.path.join(self.run_dir, "spiral", "metrics.json")
        with open(path, "w") as f:
            f.write('{"ship": {"L_m": 7.0,}}')
        p = run_tool(self.run_dir)
        self.assertEqual(p.returncode, 2)
        self.assertIn("spiral/metrics.json: line 1", p.stderr)
        with open(path, "w") as f:
            json.dump({"ship": {"name": "x", "L_m": 7.0}}, f)
        p = run_tool(self.run_dir)
        self.assertEqual(p.returncode, 2)
        self.assertIn("spiral/metrics.json: 'ship.B_m' must be a positive number", p.stderr)

    def test_not_a_run_folder(self):
        p = run_tool(os.path.join(self.tmp, "nowhere"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("nowhere: not a folder", p.stderr)
        empty = os.path.join(self.tmp, "empty")
        os.mkdir(empty)
        p = run_tool(empty)
        self.assertEqual(p.returncode, 2)
        self.assertIn("no maneuver folder with a timeseries.csv", p.stderr)


@unittest.skipUnless(HAVE_DEPS, "python3-matplotlib / python3-numpy not installed")
class AtomicWriteTest(unittest.TestCase):
    def test_replaces_and_leaves_no_temp(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "a.txt")
            outputs.atomic_write_text(path, "one")
            outputs.atomic_write_text(path, "two")
            with open(path) as f:
                self.assertEqual(f.read(), "two")
            self.assertEqual(os.listdir(d), ["a.txt"])

    def test_failed_write_keeps_old_file(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "a.txt")
            outputs.atomic_write_text(path, "old")

            with self.assertRaises(TypeError):
                outputs.atomic_write_bytes(path, 12345)  # not bytes: write fails midway
            with open(path) as f:
                self.assertEqual(f.read(), "old")
            self.assertEqual(os.listdir(d), ["a.txt"])


if __name__ == "__main__":
    unittest.main()
