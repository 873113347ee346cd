"""Geometric constructions of the standard maneuver metrics, recovered from a time series.

The plots mark where each metric is read off (ITTC 7.5-04-02-01; IMO MSC.137(76) and
MSC/Circ.1053 definitions): advance and transfer at 90 deg heading change, tactical diameter at
180 deg, the steady turning circle; zigzag executes and overshoot angles; spiral steady points.
Between output samples the heading is interpolated as a cubic Hermite polynomial with psi' = r
and the midship position with its earth-frame velocity, so the construction points do not depend
on the output interval to first order. vtank's own metrics.json values remain authoritative; the
report prints those.
"""

import csv
import math
import os

import numpy as np

DEG = math.pi / 180.0


def _hermite(t0, t1, f0, f1, d0, d1, tq):
    """Cubic Hermite interpolation on [t0, t1] with end values f and derivatives d."""
    h = t1 - t0
    if h <= 0.0:
        return f0
    s = (tq - t0) / h
    h00 = (1 + 2 * s) * (1 - s) ** 2
    h10 = s * (1 - s) ** 2
    h01 = s * s * (3 - 2 * s)
    h11 = s * s * (s - 1)
    return h00 * f0 + h10 * h * d0 + h01 * f1 + h11 * h * d1


class Track:
    """Time series with Hermite interpolation of heading and position (angles in rad inside)."""

    def __init__(self, ts):
        self.t = ts["t_s"]
        self.x = ts["x_m"]
        self.y = ts["y_m"]
        self.psi = np.unwrap(ts["psi_deg"] * DEG)
        self.r = ts["r_degps"] * DEG
        u, v = ts["u_mps"], ts["v_mps"]
        # Earth-frame velocity of the midship point (x north, y east, psi clockwise from north).
        self.xdot = u * np.cos(self.psi) - v * np.sin(self.psi)
        self.ydot = u * np.sin(self.psi) + v * np.cos(self.psi)

    def _interval(self, tq):
        i = int(np.searchsorted(self.t, tq, side="right")) - 1
        i = min(max(i, 0), len(self.t) - 2)
        while i + 1 < len(self.t) - 1 and self.t[i + 1] <= self.t[i]:
            i += 1  # skip zero-length intervals of duplicated event rows
        return i

    def at(self, tq):
        """(x, y, psi) at time tq."""
        i = self._interval(tq)
        j = i + 1
        t0, t1 = self.t[i], self.t[j]
        return (_hermite(t0, t1, self.x[i], self.x[j], self.xdot[i], self.xdot[j], tq),
                _hermite(t0, t1, self.y[i], self.y[j], self.ydot[i], self.ydot[j], tq),
                _hermite(t0, t1, self.psi[i], self.psi[j], self.r[i], self.r[j], tq))

    def first_crossing(self, values, level, start=0):
        """First time after index ``start`` where ``values`` (per sample) reaches ``level``
        from below, refined with the Hermite heading when ``values`` is a heading change."""
        above = np.flatnonzero(values[start:] >= level)
        if above.size == 0:
            return None
        j = start + int(above[0])
        if j == 0:
            return float(self.t[0])
        return float(self.t[j - 1]), float(self.t[j])


def rudder_order_time(ts, events=()):
    """Time of the first rudder order: a named event, else the first non-zero commanded angle."""
    for e in events or ():
        name = str(e.get("name", "")).lower()
        if name in ("rudder_order", "start"):
            if isinstance(e.get("t_s"), (int, float)):
                return float(e["t_s"])
    cmd = ts.get("delta_cmd_deg", ts["delta_deg"])
    nz = np.flatnonzero(np.abs(cmd) > 1e-9)
    return float(ts["t_s"][nz[0]]) if nz.size else float(ts["t_s"][0])


def _solve_heading(track, psi0, sign, level, bracket):
    """Time in ``bracket`` where sign*(psi - psi0) equals ``level`` (rad), by bisection."""
    lo, hi = bracket
    f = lambda tq: sign * (track.at(tq)[2] - psi0) - level  # noqa: E731
    flo = f(lo)
    if flo >= 0.0:
        return lo
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if f(mid) >= 0.0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def fit_circle(x, y):
    """Least-squares circle (Kasa fit): centre (xc, yc) and radius."""
    a = np.column_stack([2 * x, 2 * y, np.ones_like(x)])
    b = x * x + y * y
    (xc, yc, c), *_ = np.linalg.lstsq(a, b, rcond=None)
    return float(xc), float(yc), float(math.sqrt(c + xc * xc + yc * yc))


def turning(ts, events=()):
    """Turning-circle construction: points at rudder order, 90 deg and 180 deg heading change,
    advance/transfer/tactical diameter in m along and across the original course, the steady
    circle (fitted over the last 360 deg when the run covers at least 450 deg)."""
    track = Track(ts)
    t0 = rudder_order_time(ts, events)
    x0, y0, psi0 = track.at(t0)
    dpsi = track.psi - psi0
    start = int(np.searchsorted(track.t, t0))
    sign = 1.0 if dpsi[-1] >= 0.0 else -1.0
    course = np.array([math.cos(psi0), math.sin(psi0)])
    normal = np.array([-math.sin(psi0), math.cos(psi0)])  # to starboard of the original course
    out = {"t0": t0, "p0": (x0, y0), "psi0": psi0, "side": "starboard" if sign > 0 else "port",
           "course": course, "normal": normal}
    for deg in (90.0, 180.0):
        br = track.first_crossing(sign * dpsi, deg * DEG, start)
        if br is None:
            continue
        tq = br if isinstance(br, float) else _solve_heading(track, psi0, sign, deg * DEG, br)
        xq, yq, _ = track.at(tq)
        d = np.array([xq - x0, yq - y0])
        out[f"t{int(deg)}"] = tq
        out[f"p{int(deg)}"] = (xq, yq)
        out[f"along{int(deg)}"] = float(d @ course)
        out[f"across{int(deg)}"] = float(d @ normal)
    if "along90" in out:
        out["advance_m"] = out["along90"]
        out["transfer_m"] = abs(out["across90"])
    if "across180" in out:
        out["tactical_diameter_m"] = abs(out["across180"])
    total = float(np.max(sign * dpsi))
    if total >= 450.0 * DEG:
        sel = sign * dpsi >= total - 2.0 * math.pi
        if np.count_nonzero(sel) >= 8:
            xc, yc, radius = fit_circle(track.x[sel], track.y[sel])
            out["steady_circle"] = (xc, yc, radius)
    return out


def _hermite_slope(t0, t1, f0, f1, d0, d1, tq):
    """Time derivative of :func:`_hermite`."""
    h = t1 - t0
    s = (tq - t0) / h
    return ((6 * s * s - 6 * s) * f0 + (3 * s * s - 4 * s + 1) * h * d0
            + (6 * s - 6 * s * s) * f1 + (3 * s * s - 2 * s) * h * d1) / h


def _extremum(track, i0, i1, sign):
    """Extremum of sign*psi over samples [i0, i1], refined where the Hermite heading's slope
    (equal to r at the samples) changes sign."""
    seg = sign * track.psi[i0:i1 + 1]
    k = i0 + int(np.argmax(seg))
    best_t, best = float(track.t[k]), float(track.psi[k])
    for a in (k - 1, k):
        if a < i0 or a + 1 > i1 or track.t[a + 1] <= track.t[a]:
            continue
        args = (track.t[a], track.t[a + 1], track.psi[a], track.psi[a + 1], track.r[a],
                track.r[a + 1])
        if sign * track.r[a] > 0.0 >= sign * track.r[a + 1]:
            lo, hi = float(track.t[a]), float(track.t[a + 1])
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                if sign * _hermite_slope(*args, mid) > 0.0:
                    lo = mid
                else:
                    hi = mid
            tm = 0.5 * (lo + hi)
            pm = _hermite(*args, tm)
            if sign * pm > sign * best:
                best_t, best = tm, float(pm)
    return best_t, best


def zigzag(ts, events=()):
    """Zigzag construction: executes (rudder reversals) and the overshoot after each.

    Returns t0/psi0, a list of executes ``{t, dpsi_deg}`` and overshoots ``{t, dpsi_deg,
    overshoot_deg}`` (heading change beyond the execute heading, deg)."""
    track = Track(ts)
    cmd = ts.get("delta_cmd_deg", ts["delta_deg"])
    t0 = rudder_order_time(ts, events)
    _, _, psi0 = track.at(t0)
    sgn = np.sign(np.where(np.abs(cmd) > 1e-9, cmd, 0.0))
    nonzero = np.flatnonzero(sgn)
    reversals = [int(nonzero[k]) for k in range(1, nonzero.size)
                 if sgn[nonzero[k]] != sgn[nonzero[k - 1]]]
    executes, overshoots = [], []
    for n, i in enumerate(reversals):
        te = float(track.t[i])
        for e in events or ():  # an event row at the exact switching time, if named so
            if "execute" in str(e.get("name", "")).lower() and abs(e.get("t_s", 1e99) - te) < \
                    (track.t[i] - track.t[max(i - 1, 0)]) + 1e-12:
                te = float(e["t_s"])
        dpsi_e = (track.at(te)[2] - psi0) / DEG
        executes.append({"t": te, "dpsi_deg": dpsi_e, "delta_cmd_deg": float(cmd[i])})
        end = reversals[n + 1] if n + 1 < len(reversals) else len(track.t) - 1
        sign = 1.0 if dpsi_e >= 0.0 else -1.0
        tm, pm = _extremum(track, i, end, sign)
        peak = (pm - psi0) / DEG
        if end == len(track.t) - 1 and abs(track.r[-1]) > 1e-9 and tm >= track.t[-1]:
            continue  # the heading is still growing at the end: no overshoot yet
        overshoots.append({"t": tm, "dpsi_deg": peak, "overshoot_deg": abs(peak) - abs(dpsi_e),
                           "execute_deg": dpsi_e})
    return {"t0": t0, "psi0": psi0, "executes": executes, "overshoots": overshoots}


def _rows_to_points(rows, L):
    """(delta_deg, r', branch) from table rows (dicts with unit-suffixed column names)."""
    if not rows or not isinstance(rows[0], dict):
        return None
    keys = list(rows[0])
    dkey = next((k for k in ("delta_deg", "rudder_angle_deg", "delta_cmd_deg") if k in keys),
                None) or next((k for k in keys if k.startswith("delta")), None)
    rkey = next((k for k in ("r_prime", "steady_r_prime", "r_nd") if k in keys), None)
    if dkey is None:
        return None
    out = []
    for row in rows:
        if rkey is not None:
            r = float(row[rkey])
        elif "r_degps" in row and "U_mps" in row:
            r = float(row["r_degps"]) * DEG * L / float(row["U_mps"])
        else:
            return None
        steady = row.get("steady", 1)
        out.append((float(row[dkey]), r, row.get("branch"), bool(steady)))
    return out


def spiral_table(doc, folder=None):
    """Rows of the spiral's steady-state table, if vtank wrote one: metrics.json ``table``
    (``{"columns": [...], "rows": [[...]]}`` or a list of objects), a list of objects under
    ``steady_points``/``points``, or a CSV ``table.csv``/``spiral.csv``/``steady_points.csv``."""
    for holder in (doc or {}, (doc or {}).get("metrics", {}), (doc or {}).get("maneuver", {})):
        if not isinstance(holder, dict):
            continue
        for key in ("table", "steady_points", "points", "spiral_points", "spiral"):
            t = holder.get(key)
            if isinstance(t, dict) and isinstance(t.get("columns"), list) and \
                    isinstance(t.get("rows"), list):
                return [dict(zip(t["columns"], r)) for r in t["rows"]]
            if isinstance(t, list) and t and isinstance(t[0], dict):
                return t
    if folder:
        for name in ("table.csv", "spiral.csv", "steady_points.csv", "spiral_table.csv"):
            path = os.path.join(folder, name)
            if os.path.exists(path):
                with open(path, newline="", encoding="utf-8") as f:
                    rows = list(csv.DictReader(f))
                return [{k: (v if k == "branch" else float(v)) for k, v in r.items()}
                        for r in rows]
    return None


def spiral_analysis(ts, L, doc=None, settle_fraction=0.25, folder=None, sweep="delta"):
    """Spiral steady points (delta_deg, r') in test order, split into sweep branches, and the
    points that vtank flagged as not steady. Returns ``(branches, unsteady)``.

    From the steady-state table when vtank wrote one, else from the time series: for every hold
    of the commanded rudder angle, the mean of r' = r L / U over the last ``settle_fraction`` of
    the hold. A new branch starts where the sweep direction reverses: of delta for the direct
    (Dieudonne) spiral, of r' for the reverse (Bech) spiral (``sweep="r"``)."""
    pts = _rows_to_points(spiral_table(doc, folder), L)
    if pts is None:
        cmd = ts.get("delta_cmd_deg", ts["delta_deg"])
        t = ts["t_s"]
        rp = ts["r_degps"] * DEG * L / np.maximum(ts["U_mps"], 1e-12)
        edges = [0] + [i for i in range(1, len(cmd)) if abs(cmd[i] - cmd[i - 1]) > 1e-9] \
            + [len(cmd)]
        pts = []
        for a, b in zip(edges[:-1], edges[1:]):
            if b - a < 3:
                continue
            tcut = t[a] + (1.0 - settle_fraction) * (t[b - 1] - t[a])
            sel = slice(a, b)
            mask = t[sel] >= tcut
            pts.append((float(cmd[a]), float(np.mean(rp[sel][mask])), None, True))
    unsteady = [(d, r) for d, r, _, ok in pts if not ok]
    pts = [p for p in pts if p[3]]
    if any(p[2] is not None for p in pts):
        names = []
        for p in pts:
            if p[2] not in names:
                names.append(p[2])
        return [[(d, r) for d, r, b, _ in pts if b == n] for n in names], unsteady
    axis = 1 if sweep == "r" else 0
    branches, current, direction = [], [], 0
    for k, p in enumerate(pts):
        if k > 0:
            step = np.sign(p[axis] - pts[k - 1][axis])
            if direction and step and step != direction:
                branches.append(current)
                current = [pts[k - 1][:2]]
            if step:
                direction = step
        current.append(p[:2])
    if current:
        branches.append(current)
    return branches, unsteady


def spiral(ts, L, doc=None, settle_fraction=0.25, folder=None, sweep="delta"):
    """The sweep branches of :func:`spiral_analysis`."""
    return spiral_analysis(ts, L, doc, settle_fraction, folder, sweep)[0]
