#!/usr/bin/env python3
"""vtank_plot: plots and a report for a vtank system-based run folder.

Usage: python3 tools/vtank_plot/vtank_plot.py OUTPUT_DIR [--no-report] [--quiet]

For every maneuver folder OUTPUT_DIR/<maneuver>/ (with timeseries.csv and metrics.json, see
docs/maneuvering-outputs.md) it writes trajectory, heading_rudder, yaw_rate, speed_drift (and, for
spirals, spiral) as PNG and SVG into that folder, then OUTPUT_DIR/report.md and a self-contained
OUTPUT_DIR/report.html. Exit status: 0 done, 2 bad or incomplete input (the message names the
file and column), 3 matplotlib/numpy unavailable.
Needs Debian's python3-matplotlib and python3-numpy only.
"""

import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SYSTEM_PYTHON = "/usr/bin/python3"


def _import_or_reexec():
    """Imports numpy and matplotlib; when this interpreter lacks them (e.g. a pyenv python ahead of
    Debian's on PATH) and the system python3 has them, re-runs the command with that one."""
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
        return True
    except ImportError as e:
        missing = e.name
    if (os.path.realpath(sys.executable) != os.path.realpath(SYSTEM_PYTHON)
            and os.access(SYSTEM_PYTHON, os.X_OK) and not os.environ.get("VTANK_PLOT_REEXEC")):
        os.environ["VTANK_PLOT_REEXEC"] = "1"
        os.execv(SYSTEM_PYTHON, [SYSTEM_PYTHON, os.path.abspath(__file__)] + sys.argv[1:])
    print(f"vtank_plot: error: Python module '{missing}' is not available to {sys.executable} "
          "(install Debian's python3-matplotlib and python3-numpy)", file=sys.stderr)
    return False


def _plot_one(folder):
    from vtankplot import outputs, plots
    return plots.plot_maneuver(outputs.Maneuver(folder))


def _plot_all(plots, maneuvers, jobs):
    """Plot base names per maneuver; maneuvers are drawn in ``jobs`` worker processes."""
    if jobs <= 1 or len(maneuvers) < 2:
        return [plots.plot_maneuver(m) for m in maneuvers]
    import concurrent.futures
    import multiprocessing
    ctx = multiprocessing.get_context("fork")
    with concurrent.futures.ProcessPoolExecutor(max_workers=min(jobs, len(maneuvers)),
                                                mp_context=ctx) as pool:
        return list(pool.map(_plot_one, [m.folder for m in maneuvers]))


def main(argv=None):
    parser = argparse.ArgumentParser(prog="vtank_plot", description=__doc__.split("\n\n")[0])
    parser.add_argument("output_dir", help="vtank run output folder (contains <maneuver>/ folders)")
    parser.add_argument("--no-report", action="store_true", help="plots only, no report")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    parser.add_argument("-j", "--jobs", type=int, default=min(4, os.cpu_count() or 1),
                        help="worker processes for the plots (default: cores, at most 4)")
    args = parser.parse_args(argv)
    if not _import_or_reexec():
        return 3
    sys.path.insert(0, HERE)
    from vtankplot import outputs, plots, report

    try:
        folders = outputs.find_maneuvers(args.output_dir)
        maneuvers = [outputs.Maneuver(f) for f in folders]
        case = outputs.read_case(os.path.join(args.output_dir, "resolved_case.toml"))
        written = {}
        for m, bases in zip(maneuvers, _plot_all(plots, maneuvers, args.jobs)):
            written[m.name] = bases
            if not args.quiet:
                print(f"vtank_plot: {m.name} ({m.kind}): "
                      + ", ".join(f"{p}.png/.svg" for p in bases))
        if not args.no_report:
            report.build(args.output_dir, maneuvers, case, written)
            if not args.quiet:
                print(f"vtank_plot: wrote {os.path.join(args.output_dir, 'report.md')} and "
                      "report.html")
    except outputs.InputError as e:
        print(f"vtank_plot: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"vtank_plot: error: {e.filename or args.output_dir}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
