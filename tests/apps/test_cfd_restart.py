"""End-to-end tests of checkpoint/restart and mapped starts of `vtank cfd` (docs/flow.md,
"Stopping and continuing a run"): a run stopped at a checkpoint and continued with --restart
writes the same residuals/forces/probes files, byte for byte, as the run that did not stop; bad
checkpoints exit 2 naming the file; map_from starts a finer mesh from a coarse run's fields."""
import json
import os
import pathlib
import subprocess
import tempfile
import unittest

VTANK = os.environ.get("VTANK", "build/vtank")
SOURCE = pathlib.Path(os.environ.get("VTANK_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DFG = SOURCE / "examples" / "14_dfg_2d2" / "case.toml"
CAVITY = SOURCE / "examples" / "10_cavity_re100" / "case.toml"
# DFG 2D-2 on level 0; the p preconditioner rebuilt for every matrix (bit-identical restarts).
SHORT_DFG = ["mesh.level=0", "mesh.around=1.0", "mesh.wake=1.0", "output.write_fields=false",
             "solvers.p.reuse_preconditioner=0", "output.checkpoint_every=5"]


def vtank(*args):
    return subprocess.run([VTANK, *map(str, args)], capture_output=True, text=True, timeout=600)


def has_cfd():
    return vtank("cfd", "--help").returncode == 0


def sets(assignments):
    return [x for a in assignments for x in ("--set", a)]


@unittest.skipUnless(has_cfd(), "vtank built without the CFD layers")
class Restart(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def run_ok(self, *args):
        result = vtank(*args)
        self.assertEqual(result.returncode, 0, result.stderr)
        return result

    def test_transient_restart_continues_the_monitor_files_bit_for_bit(self):
        full, split = self.dir / "full", self.dir / "split"
        self.run_ok("cfd", DFG, "-o", full, *sets(SHORT_DFG + ["solver.end_time=0.06"]))
        self.run_ok("cfd", DFG, "-o", split, *sets(SHORT_DFG + ["solver.end_time=0.03"]))
        self.assertEqual(sorted(p.name for p in (split / "checkpoints").iterdir()),
                         ["step_00000010", "step_00000015"])  # the last two are kept
        result = self.run_ok("cfd", DFG, "-o", split, "--restart", "latest",
                             *sets(SHORT_DFG + ["solver.end_time=0.06"]))
        self.assertIn("restart from", result.stderr + result.stdout)
        for name in ("residuals.csv", "forces.csv", "probes.csv"):
            self.assertEqual((full / name).read_bytes(), (split / name).read_bytes(), name)
        summary = json.loads((split / "summary.json").read_text())
        self.assertEqual(summary["steps"], 30)
        self.assertEqual(summary["restarted_from"], 15)

    def test_steady_restart_continues_the_iterations(self):
        short = ["mesh.cells=[12,12,1]", "output.write_fields=false"]
        full, split = self.dir / "full", self.dir / "split"
        self.run_ok("cfd", CAVITY, "-o", full, *sets(short + ["solver.max_iterations=20"]))
        self.run_ok("cfd", CAVITY, "-o", split, *sets(short + ["solver.max_iterations=10"]))
        self.run_ok("cfd", CAVITY, "-o", split, "--restart",
                    split / "checkpoints" / "step_00000010",
                    *sets(short + ["solver.max_iterations=20"]))
        self.assertEqual((full / "residuals.csv").read_bytes(),
                         (split / "residuals.csv").read_bytes())
        self.assertEqual((full / "forces.csv").read_bytes(), (split / "forces.csv").read_bytes())

    def test_bad_checkpoints_exit_2_naming_the_file(self):
        out = self.dir / "run"
        self.run_ok("cfd", DFG, "-o", out, *sets(SHORT_DFG + ["solver.end_time=0.01"]))
        checkpoint = out / "checkpoints" / "step_00000005"
        data = bytearray((checkpoint / "rank_0.bin").read_bytes())
        data[len(data) // 2] ^= 0xFF
        (checkpoint / "rank_0.bin").write_bytes(bytes(data))
        result = vtank("cfd", DFG, "-o", out, "--restart", checkpoint,
                       *sets(SHORT_DFG + ["solver.end_time=0.02"]))
        self.assertEqual(result.returncode, 2)
        self.assertIn(str(checkpoint / "rank_0.bin") + ": checksum mismatch", result.stderr)
        result = vtank("cfd", DFG, "-o", self.dir / "other", "--restart", checkpoint,
                       *sets(SHORT_DFG[1:] + ["mesh.level=1", "solver.end_time=0.02"]))
        self.assertEqual(result.returncode, 2)
        result = vtank("cfd", DFG, "-o", out, "--restart", "latest",
                       *sets(["mesh.level=1", "output.write_fields=false"]))
        self.assertEqual(result.returncode, 2)  # latest is step 5, now corrupt or another mesh

    def test_mapped_start_from_a_coarser_run(self):
        coarse, fine = self.dir / "coarse", self.dir / "fine"
        self.run_ok("cfd", DFG, "-o", coarse, *sets(SHORT_DFG + ["solver.end_time=0.02"]))
        source = coarse / "checkpoints" / "step_00000010"
        result = self.run_ok("cfd", DFG, "-o", fine, *sets(
            ["mesh.level=1", "mesh.around=1.0", "mesh.wake=1.0", "output.write_fields=false",
             "solver.end_time=0.03", f'initial.map_from="{source}"']))
        log = result.stderr + result.stdout
        self.assertIn("mapped start from", log)
        self.assertIn("onto 3584 cells", log)
        summary = json.loads((fine / "summary.json").read_text())
        self.assertAlmostEqual(summary["time"], 0.03, places=12)  # started at the source's 0.02
        self.assertEqual(summary["steps"], 5)


if __name__ == "__main__":
    unittest.main()
