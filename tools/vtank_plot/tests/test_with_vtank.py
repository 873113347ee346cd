"""End-to-end: vtank_plot on real `vtank run` outputs of the bundled KVLCC2 examples.

Needs the vtank executable in VTANK_EXE (ctest sets it); skipped otherwise. The metric
constructions that the plots draw are recomputed here from the 0.5 s time series (Hermite
interpolation between samples) and must agree with vtank's own event-located metrics: advance,
transfer and tactical diameter within 1e-6 L, zigzag overshoots within 1e-4 deg.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL_DIR = os.path.dirname(HERE)
ROOT = os.path.dirname(os.path.dirname(TOOL_DIR))
VTANK = os.environ.get("VTANK_EXE", "")

try:
    import matplotlib  # noqa: F401
    import numpy  # noqa: F401
    HAVE_DEPS = True
except ImportError:
    HAVE_DEPS = False

if HAVE_DEPS:
    sys.path.insert(0, TOOL_DIR)
    from vtankplot import construct, outputs  # noqa: E402

OVERSHOOTS = ("first_overshoot_deg", "second_overshoot_deg", "overshoot_3_deg",
              "overshoot_4_deg")


@unittest.skipUnless(HAVE_DEPS and os.access(VTANK, os.X_OK), "needs VTANK_EXE and matplotlib")
class WithVtankTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="vtank_plot_e2e_")
        cls.runs = {}
        for example in ("01_kvlcc2_turning", "02_kvlcc2_zigzag"):
            out = os.path.join(cls.tmp, example)
            case = os.path.join(ROOT, "examples", example, "case.toml")
            p = subprocess.run([VTANK, "run", case, "-o", out, "--plots", "off"],
                               capture_output=True, text=True, timeout=300)
            if p.returncode != 0:
                raise AssertionError(f"vtank run {case} failed: {p.stderr[-2000:]}")
            cls.runs[example] = out

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def maneuvers(self, example):
        return [outputs.Maneuver(f) for f in outputs.find_maneuvers(self.runs[example])]

    def test_turning_construction_matches_vtank_metrics(self):
        ms = self.maneuvers("01_kvlcc2_turning")
        self.assertEqual({m.name for m in ms}, {"turning_35_starboard", "turning_35_port"})
        for m in ms:
            self.assertEqual(m.kind, "turning")
            c = construct.turning(m.ts, m.events)
            self.assertEqual(c["side"], m.maneuver["side"])
            for ours, theirs in (("advance_m", "advance_L"), ("transfer_m", "transfer_L"),
                                 ("tactical_diameter_m", "tactical_diameter_L")):
                self.assertAlmostEqual(c[ours] / m.L, m.metrics[theirs], delta=1e-6,
                                       msg=f"{m.name}: {ours}")

    def test_zigzag_overshoots_match_vtank_metrics(self):
        ms = self.maneuvers("02_kvlcc2_zigzag")
        self.assertEqual(len(ms), 4)
        for m in ms:
            self.assertEqual(m.kind, "zigzag")
            z = construct.zigzag(m.ts, m.events)
            checked = 0
            for o, name in zip(z["overshoots"], OVERSHOOTS):
                if name in m.metrics:
                    self.assertAlmostEqual(o["overshoot_deg"], m.metrics[name], delta=1e-4,
                                           msg=f"{m.name}: {name}")
                    checked += 1
            self.assertGreaterEqual(checked, 2, m.name)

    def test_tool_on_turning_run(self):
        out = self.runs["01_kvlcc2_turning"]
        env = dict(os.environ, VTANK_PLOT_REEXEC="1")
        p = subprocess.run([sys.executable, os.path.join(TOOL_DIR, "vtank_plot.py"), out,
                            "--quiet"], capture_output=True, text=True, env=env, timeout=600)
        self.assertEqual(p.returncode, 0, p.stderr)
        for name in ("turning_35_starboard", "turning_35_port"):
            for base in ("trajectory", "heading_rudder", "yaw_rate", "speed_drift"):
                self.assertTrue(os.path.getsize(os.path.join(out, name, base + ".png")) > 10000)
        with open(os.path.join(out, "report.md"), encoding="utf-8") as f:
            md = f.read()
        self.assertIn("| turning_35_starboard | Turning: tactical diameter |", md)
        self.assertIn("| Length between perpendiculars L_pp | 7 m |", md)
        self.assertIn("## Force model", md)


if __name__ == "__main__":
    unittest.main()
