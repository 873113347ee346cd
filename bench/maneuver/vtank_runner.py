"""vtank side of compare_shipmmg.py: running `vtank run` and the bench_maneuver benchmark, and
timing runs (wall clock and CPU)."""

import contextlib
import glob
import json
import os
import resource
import shutil
import statistics
import subprocess
import tempfile
import time


class Timings:
    """Wall-clock and CPU seconds of repeated runs (CPU: this process, or its children)."""

    def __init__(self):
        self.wall, self.cpu = [], []

    @contextlib.contextmanager
    def measure(self, children=False):
        who = resource.RUSAGE_CHILDREN if children else resource.RUSAGE_SELF
        r0, w0 = resource.getrusage(who), time.perf_counter()
        yield
        w1, r1 = time.perf_counter(), resource.getrusage(who)
        self.wall.append(w1 - w0)
        self.cpu.append((r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime))

    def summary(self):
        return {"wall_min": min(self.wall), "wall_median": statistics.median(self.wall),
                "cpu_min": min(self.cpu), "cpu_median": statistics.median(self.cpu),
                "wall": self.wall, "cpu": self.cpu}


def turn_to_override(args, degrees):
    """`--set` that makes the case's first starboard turning circle run to ``degrees``: the key
    name is taken from the resolved case (`vtank check CASE --print`)."""
    import tomllib
    p = subprocess.run([args.vtank, "check", args.case, "--print"], capture_output=True,
                       text=True)
    if p.returncode != 0:
        raise RuntimeError(f"vtank check {args.case} failed: {p.stderr.strip()[-500:]}")
    text = p.stdout[p.stdout.find("format_version"):] if "format_version" in p.stdout \
        else p.stdout
    maneuvers = tomllib.loads(text).get("maneuvers", [])
    for k, m in enumerate(maneuvers):
        if m.get("type") == "turning_circle" and m.get("side", "starboard") == "starboard":
            key = next((name for name in m if name.startswith("heading_change")), None)
            if key is None:
                raise RuntimeError("turning circle without a heading_change key")
            return f"maneuvers[{k}].{key}={degrees:g}"
    raise RuntimeError(f"{args.case}: no starboard turning circle")


def vtank_command(args, out_dir):
    return [args.vtank, "run", args.case, "-o", out_dir, "--plots", "off"] + \
        [a for s in args.set for a in ("--set", s)]


def run_vtank(args, reps):
    """Runs `vtank run` ``reps`` times (whole process) and reads the turning-circle outputs."""
    import numpy as np
    times, folder = Timings(), None
    out_root = tempfile.mkdtemp(prefix="vtank_cmp_")
    try:
        for k in range(reps):
            out_dir = os.path.join(out_root, f"run{k}")
            with times.measure(children=True):
                p = subprocess.run(vtank_command(args, out_dir), capture_output=True, text=True)
            if p.returncode != 0:
                raise RuntimeError(f"`{' '.join(vtank_command(args, out_dir))}` failed "
                                   f"({p.returncode}): {p.stderr.strip()[-800:]}")
        cands = sorted(glob.glob(os.path.join(out_dir, "*turning*starboard*", "metrics.json"))) \
            or sorted(glob.glob(os.path.join(out_dir, "*turning*", "metrics.json")))
        if not cands:
            raise RuntimeError(f"no turning-circle maneuver in {out_dir}")
        folder = os.path.dirname(cands[0])
        with open(cands[0]) as f:
            doc = json.load(f)
        names = open(os.path.join(folder, "timeseries.csv")).readline().strip().split(",")
        data = np.loadtxt(os.path.join(folder, "timeseries.csv"), delimiter=",", skiprows=1,
                          ndmin=2)
        ts = {n: data[:, i] for i, n in enumerate(names)}
        return times, doc, ts, os.path.basename(folder)
    finally:
        shutil.rmtree(out_root, ignore_errors=True)


def run_vtank_bench(path, reps):
    """Turning benchmarks of the bench/maneuver Google-benchmark binary: {name: Timings} (each
    repetition is the mean over its iterations)."""
    p = subprocess.run([path, "--benchmark_format=json", "--benchmark_filter=Turning",
                        f"--benchmark_repetitions={reps}"], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{path} failed: {p.stderr[-500:]}")
    doc = json.loads(p.stdout)
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    out = {}
    for b in doc["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        f = scale[b.get("time_unit", "ns")]
        t = out.setdefault(b.get("run_name", b["name"]), Timings())
        t.wall.append(b["real_time"] * f)
        t.cpu.append(b["cpu_time"] * f)
    return out


def vtank_metric(doc, *keys):
    m = doc.get("metrics", {})
    L = doc.get("ship", {}).get("L_m")
    for k in keys:
        if k in m and isinstance(m[k], (int, float)):
            return float(m[k])
        if k.endswith("_L") and k[:-2] + "_m" in m and L:
            return float(m[k[:-2] + "_m"]) / L
    return None
