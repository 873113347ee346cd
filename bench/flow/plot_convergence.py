#!/usr/bin/python3
"""Plots steady convergence histories of `vtank cfd` runs: max(initial residual of u, of p)
against the SIMPLE iteration, one panel per case, from the runs' residuals.csv. Usage:
    plot_convergence.py OUT.png "PANEL|LABEL:OUTPUT_DIR" ["PANEL|LABEL:OUTPUT_DIR" ...]
e.g. (docs/img/flow_steady_anderson.png, docs/flow-performance.md "sixth round"):
    plot_convergence.py out.png "cavity Re 100|plain:DIR0" "cavity Re 100|anderson 2:DIR2" ..."""
import csv
import pathlib
import sys


def history(folder):
    with open(pathlib.Path(folder) / "residuals.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return ([int(r["iteration"]) for r in rows],
            [max(float(r["residual_u"]), float(r["residual_p"])) for r in rows])


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = {}
    for spec in sys.argv[2:]:
        head, folder = spec.rsplit(":", 1)
        panel, label = head.split("|", 1)
        panels.setdefault(panel, []).append((label, folder))
    fig, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.0), sharey=True)
    axes = axes if len(panels) > 1 else [axes]
    for ax, (panel, runs) in zip(axes, panels.items()):
        for label, folder in runs:
            it, res = history(folder)
            ax.semilogy(it, res, label=f"{label} ({it[-1]} it.)")
        ax.set_title(panel, fontsize=9)
        ax.set_xlabel("SIMPLE iteration")
        ax.grid(True, which="major", alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("max initial residual (u, p)")
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=110)
    print("wrote", sys.argv[1])


if __name__ == "__main__":
    main()
