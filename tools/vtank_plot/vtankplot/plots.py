"""Matplotlib figures of one maneuver (headless, Agg backend), saved as PNG and SVG.

Earth frame of contract C: x north (initial course), y east (starboard), heading psi clockwise
from north. Trajectories are drawn as a chart: east to the right, north up, equal aspect.
"""

import io
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from matplotlib.ticker import MultipleLocator  # noqa: E402

from . import construct  # noqa: E402
from .outputs import atomic_write_bytes  # noqa: E402

DEG = math.pi / 180.0
STYLE = {
    "font.size": 9, "axes.titlesize": 10, "axes.labelsize": 9, "legend.fontsize": 8,
    "axes.grid": True, "grid.alpha": 0.35, "grid.linestyle": "-", "grid.linewidth": 0.5,
    "figure.dpi": 100, "savefig.dpi": 150, "svg.hashsalt": "vtank", "lines.linewidth": 1.4,
    "axes.prop_cycle": matplotlib.cycler(color=["#1f4e79", "#c0392b", "#2e8b57", "#8e44ad",
                                                 "#d68910", "#555555"]),
}
TRACK = "#1f4e79"
HULL_EDGE, HULL_FACE = "#444444", "#d9e2ec"
MARK = "#c0392b"


def hull_outline(L, B, n=14):
    """Plan-view outline of a simple hull, ship axes (forward, starboard) about midship, in m:
    parallel middle body from 0.25 L aft to 0.15 L forward of midship, an elliptic bow ending in a
    point at L/2 and a stern tapering to a transom of 0.6 B."""
    bow = [(0.15 * L + 0.35 * L * math.sin(a), 0.5 * B * math.cos(a))
           for a in np.linspace(0.0, 0.5 * math.pi, n)]
    stern = [(-0.25 * L - 0.25 * L * s, 0.5 * B * (1.0 - 0.4 * s * s))
             for s in np.linspace(0.0, 1.0, n // 2)]
    starboard = stern[::-1] + bow
    port = [(xs, -ys) for xs, ys in reversed(starboard)]
    return np.array(starboard + port[1:-1])


def outline_in_chart(L, B, x, y, psi):
    """Hull outline at midship position (x north, y east) and heading psi (rad), as chart
    coordinates (east, north)."""
    h = hull_outline(L, B)
    c, s = math.cos(psi), math.sin(psi)
    north = x + h[:, 0] * c - h[:, 1] * s
    east = y + h[:, 0] * s + h[:, 1] * c
    return np.column_stack([east, north])


def outline_times(track, L, n_max=14):
    """Sample times for ship outlines: evenly spaced along the track, at least 2 L apart."""
    ds = np.hypot(np.diff(track.x), np.diff(track.y))
    s = np.concatenate([[0.0], np.cumsum(ds)])
    spacing = max(2.0 * L, s[-1] / n_max)
    targets = np.arange(0.0, s[-1] + 1e-9, spacing)
    return [float(np.interp(v, s, track.t)) for v in targets]


def _title(m, what):
    text = f"{m.title_ship} — {m.name}: {what}"
    return text if len(text) <= 78 else f"{m.title_ship} — {m.name}\n{what}"


def _save(fig, folder, base, written):
    for ext in ("png", "svg"):
        buf = io.BytesIO()
        meta = {"Date": None} if ext == "svg" else {"Software": "vtank_plot"}
        fig.savefig(buf, format=ext, metadata=meta)
        atomic_write_bytes(f"{folder}/{base}.{ext}", buf.getvalue())
    plt.close(fig)
    written.append(base)


def _chart_axes(ax, L, along_course):
    """Equal-aspect chart axes in m, with ship lengths on the opposite axes. ``along_course``:
    original course to the right and starboard down (long, narrow tracks such as zigzags);
    otherwise north up and east to the right."""
    ax.set_aspect("equal", adjustable="datalim")
    if along_course:
        ax.invert_yaxis()
        names = ("x, along the original course (north) [m]", "y, starboard (east) [m]",
                 "x / L [-]", "y / L [-]")
    else:
        names = ("y, east (starboard of the original course) [m]",
                 "x, north (original course) [m]", "y / L [-]", "x / L [-]")
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    top = ax.secondary_xaxis("top", functions=(lambda v: v / L, lambda v: v * L))
    top.set_xlabel(names[2])
    right = ax.secondary_yaxis("right", functions=(lambda v: v / L, lambda v: v * L))
    right.set_ylabel(names[3])


def _dimension(ax, p, q, text, color=MARK, offset=(0, 0), ha="center", rotation=0):
    """Double arrow between chart points p and q with a label at its middle."""
    ax.annotate("", xy=q, xytext=p, arrowprops=dict(arrowstyle="<|-|>", color=color, lw=1.0,
                                                    shrinkA=0, shrinkB=0, mutation_scale=8))
    mid = (0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]))
    ax.annotate(text, xy=mid, xytext=offset, textcoords="offset points", color=color, ha=ha,
                va="center", fontsize=8, rotation=rotation,
                bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.85))


def trajectory(m, folder, written):
    track = construct.Track(m.ts)
    L, B = m.L, m.B
    kind = m.kind
    span_x = float(np.ptp(track.x)) + L
    span_y = float(np.ptp(track.y)) + L
    along = kind != "turning" and span_x > 3.0 * span_y
    if along:
        fig, ax = plt.subplots(figsize=(10.0, 4.2), layout="constrained")
        chart = lambda x, y: (x, y)  # noqa: E731
    else:
        fig, ax = plt.subplots(figsize=(7.2, 6.6), layout="constrained")
        chart = lambda x, y: (y, x)  # noqa: E731
    for k, tq in enumerate(outline_times(track, L)):
        x, y, psi = track.at(tq)
        poly = outline_in_chart(L, B, x, y, psi)
        if along:
            poly = poly[:, ::-1]
        ax.add_patch(Polygon(poly, closed=True, fc=HULL_FACE, ec=HULL_EDGE, lw=0.7, zorder=2,
                             label="ship outline (L × B)" if k == 0 else None))
    ax.plot(*chart(track.x, track.y), color=TRACK, zorder=3, label="midship track")
    if kind == "turning":
        _mark_turning(ax, m, L)
    elif kind == "zigzag":
        z = construct.zigzag(m.ts, m.events)
        pts = [track.at(e["t"]) for e in z["executes"]]
        if pts:
            ax.plot(*chart(np.array([p[0] for p in pts]), np.array([p[1] for p in pts])), "v",
                    color=MARK, ms=5, zorder=4, label="rudder reversal (execute)")
    else:
        _mark_events(ax, m, chart)
    _chart_axes(ax, L, along)
    ax.autoscale_view()
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16 if along else -0.09), ncol=3,
              framealpha=0.9)
    ax.set_title(_title(m, "trajectory"))
    _save(fig, folder, "trajectory", written)


def _mark_events(ax, m, chart, n_max=12):
    """The maneuver's named events (rudder orders, pull-out, end, ...) on the track."""
    shown = [e for e in m.events if isinstance(e, dict) and
             all(isinstance(e.get(k), (int, float)) for k in ("x_m", "y_m"))][:n_max]
    for k, e in enumerate(shown):
        px, py = chart(float(e["x_m"]), float(e["y_m"]))
        ax.plot(px, py, "o", color=MARK, ms=4, zorder=5, label="events" if k == 0 else None)
        t = e.get("t_s")
        text = str(e.get("name", "")).replace("_", " ")
        if isinstance(t, (int, float)):
            text += f" (t = {t:.4g} s)"
        ax.annotate(text, xy=(px, py), xytext=(6, 4), textcoords="offset points", fontsize=7,
                    color=MARK)


def _mark_turning(ax, m, L):
    c = construct.turning(m.ts, m.events)
    p0 = c["p0"]
    course, normal = c["course"], c["normal"]
    chart = lambda p: (p[1], p[0])  # noqa: E731  (x, y) -> (east, north)
    ax.plot(*chart(p0), "o", color=MARK, ms=5, zorder=5, label="rudder order")
    reach = max(c.get("along90", 0.0), c.get("along180", 0.0), 1.5 * L) * 1.15
    end = (p0[0] + reach * course[0], p0[1] + reach * course[1])
    ax.plot([p0[1], end[1]], [p0[0], end[0]], "--", color="#777777", lw=0.9, zorder=1,
            label="original course")
    side = 1.0 if c["side"] == "starboard" else -1.0
    if "p90" in c:
        foot = (p0[0] + c["along90"] * course[0], p0[1] + c["along90"] * course[1])
        ax.plot(*chart(c["p90"]), "s", color=MARK, ms=5, zorder=5, label="90° heading change")
        off = -0.35 * L * side  # draw the advance arrow beside the original course
        a0 = (p0[0] + off * normal[0], p0[1] + off * normal[1])
        a1 = (foot[0] + off * normal[0], foot[1] + off * normal[1])
        _dimension(ax, chart(a0), chart(a1),
                   f"advance {c['advance_m'] / L:.2f} L ({c['advance_m']:.4g} m)",
                   offset=(-9 * side, 0), rotation=90)
        _dimension(ax, chart(foot), chart(c["p90"]),
                   f"transfer {c['transfer_m'] / L:.2f} L ({c['transfer_m']:.4g} m)",
                   offset=(0, 9))
    if "p180" in c:
        foot = (p0[0] + c["along180"] * course[0], p0[1] + c["along180"] * course[1])
        ax.plot(*chart(c["p180"]), "D", color=MARK, ms=5, zorder=5, label="180° heading change")
        _dimension(ax, chart(foot), chart(c["p180"]),
                   f"tactical diameter {c['tactical_diameter_m'] / L:.2f} L "
                   f"({c['tactical_diameter_m']:.4g} m)", offset=(0, -10))
    if "steady_circle" in c:
        xc, yc, radius = c["steady_circle"]
        ax.add_patch(Circle((yc, xc), radius, fill=False, ls=(0, (2, 2)), ec="#2e8b57", lw=1.1,
                            zorder=4,
                            label=f"steady circle, D = {2 * radius / L:.2f} L"))
        ax.plot(yc, xc, "+", color="#2e8b57", ms=7)


def _time_axis(ax):
    ax.set_xlabel("time t [s]")


def _rudder_lines(ax, ts):
    t = ts["t_s"]
    ax.plot(t, ts["delta_deg"], label="rudder angle δ [°]", color="#c0392b")
    if "delta_cmd_deg" in ts:
        ax.plot(t, ts["delta_cmd_deg"], "--", lw=0.9, color="#c0392b", alpha=0.6,
                label="commanded rudder δ_cmd [°]")


def heading_rudder(m, folder, written):
    """Zigzag: heading change and rudder on one axis (the standard zigzag chart) with executes
    and overshoots marked; otherwise heading change above, rudder angle below."""
    ts = m.ts
    t = ts["t_s"]
    t0 = construct.rudder_order_time(ts, m.events)
    track = construct.Track(ts)
    psi0 = track.at(t0)[2]
    dpsi = (track.psi - psi0) / DEG
    if m.kind == "zigzag":
        fig, ax = plt.subplots(figsize=(8.0, 4.6), layout="constrained")
        ax.plot(t, dpsi, label="heading change ψ − ψ₀ [°]", color=TRACK)
        _rudder_lines(ax, ts)
        z = construct.zigzag(ts, m.events)
        for e in z["executes"]:
            ax.axhline(e["dpsi_deg"], color="#999999", lw=0.6, ls=":")
            ax.plot(e["t"], e["dpsi_deg"], "v", color=MARK, ms=4)
        for k, o in enumerate(z["overshoots"][:4]):
            ax.annotate("", xy=(o["t"], o["dpsi_deg"]), xytext=(o["t"], o["execute_deg"]),
                        arrowprops=dict(arrowstyle="<|-|>", color=MARK, lw=1.0,
                                        mutation_scale=8, shrinkA=0, shrinkB=0))
            ordinal = ("1st", "2nd", "3rd", "4th")[k]
            ax.annotate(f"{ordinal} overshoot\n{o['overshoot_deg']:.2f}°",
                        xy=(o["t"], o["dpsi_deg"]), xytext=(6, 10 if o["dpsi_deg"] > 0 else -22),
                        textcoords="offset points", fontsize=8, color=MARK)
        ax.margins(y=0.2)
        _time_axis(ax)
        ax.set_ylabel("angle [°]")
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3, framealpha=0.9)
        ax.set_title(_title(m, "heading and rudder angle"))
    else:
        fig, (ax, a2) = plt.subplots(2, 1, figsize=(8.0, 5.4), layout="constrained", sharex=True,
                                     gridspec_kw={"height_ratios": [3, 2]})
        ax.plot(t, dpsi, color=TRACK)
        ax.set_ylabel("heading change ψ − ψ₀ [°]")
        if m.kind == "turning":
            span = float(np.max(np.abs(dpsi)))
            if 180.0 <= span <= 1440.0:
                ax.yaxis.set_major_locator(MultipleLocator(90.0 if span <= 900.0 else 180.0))
            c = construct.turning(ts, m.events)
            for deg, marker in ((90, "s"), (180, "D")):
                if f"t{deg}" in c:
                    tq = c[f"t{deg}"]
                    ax.plot(tq, deg * (1 if c["side"] == "starboard" else -1), marker,
                            color=MARK, ms=5)
                    ax.annotate(f"{deg}° at t = {tq:.4g} s",
                                xy=(tq, deg * (1 if c["side"] == "starboard" else -1)),
                                xytext=(8, -4), textcoords="offset points", fontsize=8,
                                color=MARK)
        _rudder_lines(a2, ts)
        a2.set_ylabel("rudder angle [°]")
        a2.margins(y=0.15)
        a2.legend(loc="best", framealpha=0.9)
        _time_axis(a2)
        ax.set_title(_title(m, "heading and rudder angle"))
    _save(fig, folder, "heading_rudder", written)


def yaw_rate(m, folder, written):
    ts = m.ts
    t = ts["t_s"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8.0, 5.0), layout="constrained", sharex=True)
    a1.plot(t, ts["r_degps"], color=TRACK)
    a1.set_ylabel("yaw rate r [°/s]")
    rp = ts["r_degps"] * DEG * m.L / np.maximum(ts["U_mps"], 1e-12)
    a2.plot(t, rp, color="#2e8b57")
    a2.set_ylabel("r′ = r L / U [-]")
    _time_axis(a2)
    a1.set_title(_title(m, "yaw rate"))
    _save(fig, folder, "yaw_rate", written)


def speed_drift(m, folder, written):
    ts = m.ts
    t = ts["t_s"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8.0, 5.4), layout="constrained", sharex=True)
    a1.plot(t, ts["U_mps"], label="speed U [m/s]", color=TRACK)
    a1.plot(t, ts["u_mps"], "--", label="surge u [m/s]", color="#8e44ad", lw=1.0)
    a1.plot(t, ts["v_mps"], ":", label="sway v (midship) [m/s]", color="#d68910", lw=1.2)
    a1.set_ylabel("velocity [m/s]")
    U0 = m.ship.get("U0_mps")
    if isinstance(U0, (int, float)) and U0 > 0:
        right = a1.secondary_yaxis("right", functions=(lambda v: v / U0, lambda v: v * U0))
        right.set_ylabel("U / U₀ [-]")
    a1.legend(loc="best", framealpha=0.9)
    a2.plot(t, ts["beta_deg"], color="#c0392b")
    a2.set_ylabel("drift angle β [°]")
    _time_axis(a2)
    a1.set_title(_title(m, "speed and drift angle"))
    _save(fig, folder, "speed_drift", written)


def spiral(m, folder, written):
    reverse = "reverse" in str(m.maneuver.get("kind", "")).lower()
    branches, unsteady = construct.spiral_analysis(m.ts, m.L, m.doc, folder=m.folder,
                                                   sweep="r" if reverse else "delta")
    fig, ax = plt.subplots(figsize=(6.8, 5.2), layout="constrained")
    styles = [("o-", "#1f4e79", 4, 3), ("s--", "#c0392b", 7, 2), ("^-.", "#2e8b57", 6, 2),
              ("d:", "#8e44ad", 6, 2)]
    for k, br in enumerate(branches):
        d = [p[0] for p in br]
        r = [p[1] for p in br]
        fmt, col, size, z = styles[k % len(styles)]
        swept = r if reverse else d
        sweep = ("r′" if reverse else "δ") + (" decreasing" if len(swept) > 1 and
                                               swept[-1] < swept[0] else " increasing")
        label = (f"branch {k + 1} ({sweep})" if len(branches) > 1 else
                 "steady points (r′ set by the autopilot)" if reverse else "steady points")
        ax.plot(d, r, fmt, color=col, ms=size, mfc="none" if k else col, zorder=z, label=label)
        if len(d) > 1:
            i = len(d) // 2
            ax.annotate("", xy=(d[i], r[i]), xytext=(d[i - 1], r[i - 1]),
                        arrowprops=dict(arrowstyle="-|>", color=col, lw=1.0, mutation_scale=10))
    if unsteady:
        ax.plot([p[0] for p in unsteady], [p[1] for p in unsteady], "x", color="#777777",
                ms=6, label="not steady at the end of the hold")
    ax.axhline(0.0, color="#555555", lw=0.7)
    ax.axvline(0.0, color="#555555", lw=0.7)
    width = m.metrics.get("loop_width_deg")
    if isinstance(width, (int, float)):
        ax.annotate(f"loop width {width:.2f}°", xy=(0.02, 0.96), xycoords="axes fraction",
                    va="top", fontsize=9, color=MARK)
    ax.set_xlabel("rudder angle δ [°] (positive to starboard)")
    ax.set_ylabel("steady non-dimensional yaw rate r′ = r L / U [-]")
    ax.legend(loc="lower right", framealpha=0.9)
    ax.set_title(_title(m, "reverse (Bech) spiral, r′(δ)" if reverse else "spiral, r′(δ)"))
    _save(fig, folder, "spiral", written)


def plot_maneuver(m):
    """Writes every plot of a maneuver into its folder; returns the base names written."""
    written = []
    with plt.rc_context(STYLE):
        if m.has_timeseries:
            trajectory(m, m.folder, written)
            heading_rudder(m, m.folder, written)
            yaw_rate(m, m.folder, written)
            speed_drift(m, m.folder, written)
        if m.kind == "spiral":
            spiral(m, m.folder, written)
    return written
