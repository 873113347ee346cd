"""The run report: one document model rendered as Markdown (``report.md``, images linked) and as
a self-contained HTML page (``report.html``, images embedded as data URIs)."""

import base64
import html
import math
import os
import re

from .outputs import atomic_write_text

G = 9.80665  # standard gravity [m/s^2]
KNOT = 1852.0 / 3600.0  # [m/s]
UNIT_SUFFIXES = (("_kgpm3", "kg/m³"), ("_m2ps", "m²/s"), ("_degps", "°/s"), ("_mps", "m/s"),
                 ("_deg", "°"), ("_rps", "1/s"),
                 ("_rpm", "rpm"), ("_kn", "kn"), ("_Nm", "N·m"), ("_N", "N"), ("_m2", "m²"),
                 ("_m3", "m³"), ("_kg", "kg"), ("_m", "m"), ("_L", "L"), ("_s", "s"))
PLOT_CAPTIONS = {"trajectory": "Trajectory with ship outlines and metric construction",
                 "heading_rudder": "Heading change and rudder angle",
                 "yaw_rate": "Yaw rate", "speed_drift": "Speed and drift angle",
                 "spiral": "Spiral: steady r′ against δ, both branches"}


def split_unit(key):
    """('advance', 'L') for 'advance_L'; names without a unit suffix are dimensionless; '_nd'
    marks a time made non-dimensional with U0/L."""
    if key.endswith("_nd") and len(key) > 3:
        return key[:-3] + " (× U₀/L)", "-"
    for suffix, unit in UNIT_SUFFIXES:
        if key.endswith(suffix) and len(key) > len(suffix):
            return key[: -len(suffix)], unit
    return key, "-"


#: Particulars and approach quantities under their naval-architecture names.
KNOWN_NAMES = {
    "name": "Name", "scale": "Scale", "L": "Length between perpendiculars L_pp",
    "Lpp": "Length between perpendiculars L_pp", "B": "Breadth B", "d": "Draught d",
    "T": "Draught T", "displacement": "Displacement volume ∇", "x_G": "Centre of gravity x_G "
    "(forward of midship)", "C_b": "Block coefficient C_b", "D_P": "Propeller diameter D_P",
    "H_R": "Rudder span H_R", "A_R": "Rudder area A_R", "U0": "Approach speed U₀",
    "k_zz_over_L": "Yaw radius of gyration k_zz / L", "GM_T": "Metacentric height GM_T",
    "mass": "Mass m", "rho": "Water density ρ", "nu": "Kinematic viscosity ν",
    "citation": "Source of the data",
}


def pretty(name):
    if name in KNOWN_NAMES:
        return KNOWN_NAMES[name]
    text = re.sub(r"(?<![a-z])to_(\d+)$", r"to_\1°_heading_change", name)
    text = text.replace("_", " ").strip()
    if len(text) <= 3:  # a symbol (x_G, d, ...): keep its case
        return text
    return text[:1].upper() + text[1:]


def with_unit(value, unit):
    text = fmt(value)
    if unit in ("-", "") or not isinstance(value, (int, float)) or isinstance(value, bool):
        return text
    return text + ("°" if unit == "°" else " " + unit)


def grouped_rows(items):
    """[(label, 'value unit = value unit')] with the same quantity in several units (advance_m,
    advance_L) on one row, in first-seen order."""
    groups = {}
    for key, value in items:
        base, unit = split_unit(key)
        groups.setdefault(base, []).append(with_unit(value, unit))
    return [(pretty(base), " = ".join(vals)) for base, vals in groups.items()]


def fmt(value):
    if value is None:
        return "n/a"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        if not math.isfinite(value):
            return str(value)
        if value == 0 or 1e-3 <= abs(value) < 1e6:
            return f"{value:.4g}" if abs(value) < 1e4 else f"{value:.6g}"
        return f"{value:.4e}"
    if isinstance(value, (list, tuple)):
        return ", ".join(fmt(v) for v in value)
    return str(value)


class Document:
    """Blocks: ('h', level, text), ('p', text), ('table', header, rows), ('img', [(cap, path)])."""

    def __init__(self):
        self.blocks = []

    def heading(self, level, text):
        self.blocks.append(("h", level, text))

    def para(self, text):
        self.blocks.append(("p", text))

    def table(self, header, rows):
        if rows:
            self.blocks.append(("table", header, rows))

    def images(self, items):
        if items:
            self.blocks.append(("img", items))

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2])
            elif b[0] == "p":
                out.append(b[1])
            elif b[0] == "table":
                def cells(r):
                    return "| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |"
                out.append("\n".join([cells(b[1]), "|" + "---|" * len(b[1])]
                                     + [cells(r) for r in b[2]]))
            elif b[0] == "img":
                out.append("\n\n".join(f"![{cap}]({path})\n\n*{cap}*" for cap, path in b[1]))
        return "\n\n".join(out) + "\n"

    def html(self, root, title):
        body = []
        for b in self.blocks:
            if b[0] == "h":
                body.append(f"<h{b[1]}>{html.escape(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                body.append(f"<p>{_inline(b[1])}</p>")
            elif b[0] == "table":
                head = "".join(f"<th>{html.escape(str(c))}</th>" for c in b[1])
                rows = []
                for r in b[2]:
                    tds = []
                    for c in r:
                        cls = {"PASS": ' class="pass"', "FAIL": ' class="fail"'}.get(str(c), "")
                        tds.append(f"<td{cls}>{html.escape(str(c))}</td>")
                    rows.append("<tr>" + "".join(tds) + "</tr>")
                body.append(f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(rows)}"
                            "</tbody></table>")
            elif b[0] == "img":
                figs = []
                for cap, path in b[1]:
                    with open(os.path.join(root, path), "rb") as f:
                        data = base64.b64encode(f.read()).decode("ascii")
                    figs.append(f'<figure><img alt="{html.escape(cap)}" '
                                f'src="data:image/png;base64,{data}"><figcaption>'
                                f"{html.escape(cap)}</figcaption></figure>")
                body.append('<div class="figs">' + "".join(figs) + "</div>")
        return (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                f"<title>{html.escape(title)}</title><style>{CSS}</style></head><body>\n"
                + "\n".join(body) + "\n</body></html>\n")


CSS = ("body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1100px;margin:2em auto;"
       "padding:0 1em;color:#222;line-height:1.4}h1{border-bottom:2px solid #1f4e79}"
       "h2{color:#1f4e79;border-bottom:1px solid #ccc;margin-top:2em}"
       "table{border-collapse:collapse;margin:0.5em 0 1em}th,td{border:1px solid #bbb;"
       "padding:3px 9px;text-align:left}th{background:#e8eef5}td.pass{color:#1b7a3a;"
       "font-weight:bold}td.fail{color:#b03a2e;font-weight:bold}figure{margin:0.5em 0 1.5em}"
       "figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:0.9em;color:#555}"
       "code{background:#f3f3f3;padding:0 3px}")


def _inline(text):
    """`code` spans of the Markdown paragraphs, for HTML."""
    parts = html.escape(text).split("`")
    return "".join(f"<code>{p}</code>" if k % 2 else p for k, p in enumerate(parts))


def _scalars(table, prefix=""):
    for key, value in (table or {}).items():
        if isinstance(value, dict):
            yield from _scalars(value, f"{prefix}{key}.")
        elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            for k, v in enumerate(value):
                yield from _scalars(v, f"{prefix}{key}[{k}].")
        elif isinstance(value, list) and value and \
                all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            yield f"{prefix}{key}", "[" + fmt(value) + "]"
        elif isinstance(value, (int, float, str, bool)):
            yield f"{prefix}{key}", value


#: Units of the case file's top-level ship keys, which carry no unit suffix (see `vtank doc`).
CASE_SHIP_UNITS = {"L": "m", "B": "m", "d": "m", "T": "m", "displacement": "m3", "x_G": "m",
                   "rho": "kgpm3", "nu": "m2ps", "wetted_surface": "m2", "approach_speed": "mps",
                   "GM": "m"}
PARTICULARS_ORDER = ("name", "citation", "scale", "L", "B", "d", "T", "displacement", "x_G",
                     "k_zz", "m_x", "m_y", "J_z", "wetted_surface", "U0", "rho", "nu")
SHIP_NAME_ALIASES = {"approach_speed": "U0", "displacement_m3": "displacement"}


def _scale_text(value):
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        if value > 1.0 + 1e-9:
            return f"model, 1:{value:.5g}"
        if abs(value - 1.0) <= 1e-9:
            return "full scale"
    return fmt(value)


def _ship_rows(case, ship):
    """Main particulars: the scalars of metrics.json 'ship' and of the case's [ship] table,
    each quantity once."""
    items = [(k, v) for k, v in ship.items() if isinstance(v, (int, float, str, bool))]
    case_ship = (case or {}).get("ship")
    if isinstance(case_ship, dict):
        for k, v in case_ship.items():
            if isinstance(v, (int, float, str, bool)) and k != "format_version":
                unit = CASE_SHIP_UNITS.get(k)
                items.append((f"{k}_{unit}" if unit and isinstance(v, (int, float)) else k, v))
    rows, seen = [], set()
    rank = {k: i for i, k in enumerate(PARTICULARS_ORDER)}
    triples = []
    for key, value in items:
        base, unit = split_unit(key)
        triples.append((SHIP_NAME_ALIASES.get(base, base), unit, value))
    triples.sort(key=lambda b: rank.get(b[0], len(rank)))  # stable: first source wins ties
    for base, unit, value in triples:
        if base in seen:
            continue
        seen.add(base)
        if base == "scale":
            rows.append((pretty(base), _scale_text(value)))
        elif base in ("m_x", "m_y", "J_z"):
            rows.append((f"Added {'mass' if base != 'J_z' else 'moment of inertia'} {base}′ "
                         "(non-dimensional)", fmt(value)))
        elif base in ("k_zz", "k_xx"):
            rows.append((f"Radius of gyration {base} / L", fmt(value)))
        else:
            rows.append((pretty(base), with_unit(value, unit)))
    return rows


def _model_rows(case):
    """One row per model block of the case's ship (hull, propellers, rudders, steering, engine,
    ...): its type and coefficients as the case file gives them."""
    case_ship = (case or {}).get("ship")
    if not isinstance(case_ship, dict):
        return []
    rows = []
    for key, value in case_ship.items():
        blocks = [value] if isinstance(value, dict) else \
            value if isinstance(value, list) and value and all(isinstance(b, dict) for b in value) \
            else []
        for k, block in enumerate(blocks):
            label = pretty(key) + (f" {k + 1}" if len(blocks) > 1 else "")
            if "type" in block:
                label += f" ({block['type']})"
            parts = [f"{name} = {fmt(v)}" for name, v in _scalars(block) if name != "type"]
            rows.append((label, "; ".join(parts)))
    return rows


def _approach_rows(maneuvers, case):
    first = next((m for m in maneuvers if m.has_timeseries), maneuvers[0])
    ship, ts = first.ship, first.ts
    U0 = ship.get("U0_mps")
    if (not isinstance(U0, (int, float)) or U0 <= 0) and first.has_timeseries:
        U0 = float(ts["U_mps"][0])
    if not isinstance(U0, (int, float)) or U0 <= 0:
        return [("Approach speed U₀", "not recorded")]
    L = first.L
    rows = [("Approach speed U₀", f"{U0:.4g} m/s = {U0 / KNOT:.4g} kn"),
            ("Froude number Fn = U₀/√(gL)", f"{U0 / math.sqrt(G * L):.4f}"),
            ("L / U₀", f"{L / U0:.4g} s")]
    if "n_rps" in ts and first.has_timeseries:
        n0 = float(ts["n_rps"][0])
        rows.append(("Propeller revolutions at approach", f"{n0:.5g} 1/s = {60 * n0:.5g} rpm"))
    if "thrust_N" in ts and first.has_timeseries:
        rows.append(("Thrust at approach", with_unit(float(ts["thrust_N"][0]), "N")))
    approach = (case or {}).get("approach")
    if isinstance(approach, dict):
        rows += [(label + " (case file)", value)
                 for label, value in grouped_rows(list(_scalars(approach)))]
    return rows


def build(output_dir, maneuvers, case, plots):
    """Writes report.md and report.html into ``output_dir``; ``plots`` maps maneuver name to the
    plot base names written for it."""
    first = maneuvers[0]
    doc = Document()
    title = f"Maneuvering prediction — {first.title_ship}"
    doc.heading(1, title)
    run_name = os.path.basename(os.path.abspath(output_dir))
    doc.para(f"System-based (MMG-type) simulation by vtank; run folder `{run_name}`, "
             f"{len(maneuvers)} maneuver(s). Earth frame: x north along the original course, y "
             "east (starboard), heading clockwise; positions of the midship point. Lengths also "
             "in ship lengths L (Lpp).")
    doc.heading(2, "Ship particulars")
    doc.table(("Quantity", "Value"), _ship_rows(case, first.ship))
    model = _model_rows(case)
    if model:
        doc.heading(2, "Force model")
        doc.para("Coefficients as given in the resolved case (`resolved_case.toml`; units and "
                 "definitions: `vtank doc`).")
        doc.table(("Model", "Data"), model)
    doc.heading(2, "Approach condition")
    doc.table(("Quantity", "Value"), _approach_rows(maneuvers, case))
    doc.heading(2, "IMO MSC.137(76) assessment")
    rows = []
    for m in maneuvers:
        for c in m.imo:
            if not isinstance(c, dict):
                continue
            ok = c.get("pass")
            rows.append((m.name, pretty(str(c.get("criterion", "?"))), fmt(c.get("value")),
                         "≤ " + fmt(c.get("limit")), str(c.get("unit", "")),
                         "PASS" if ok is True else "FAIL" if ok is False else "n/a"))
    if rows:
        doc.table(("Maneuver", "Criterion", "Value", "Limit", "Unit", "Result"), rows)
        n_fail = sum(1 for r in rows if r[-1] == "FAIL")
        doc.para(f"{len(rows) - n_fail} of {len(rows)} criteria met."
                 + (" **Not compliant.**" if n_fail else ""))
    else:
        doc.para("No IMO criteria apply to the maneuvers of this run.")
    doc.para("Criteria of IMO Resolution MSC.137(76) (2002), Annex 5.3, with the explanatory notes "
             "MSC/Circ.1053; full-load, deep-water, calm conditions at the test speed.")
    for m in maneuvers:
        doc.heading(2, f"{m.name} ({m.kind.replace('_', ' ')})")
        params = grouped_rows([(k, v) for k, v in _scalars(m.maneuver) if k not in ("kind",)])
        if params:
            doc.heading(3, "Parameters")
            doc.table(("Parameter", "Value"), params)
        doc.heading(3, "Metrics")
        rows = grouped_rows([(k, v) for k, v in m.metrics.items()
                             if not isinstance(v, (list, dict))])
        doc.table(("Metric", "Value"), rows)
        if not rows:
            doc.para("No metrics recorded.")
        doc.heading(3, "Plots")
        doc.images([(f"{m.name}: {PLOT_CAPTIONS.get(p, p)}", f"{m.name}/{p}.png")
                    for p in plots.get(m.name, [])])
    md = doc.markdown()
    atomic_write_text(os.path.join(output_dir, "report.md"), md)
    atomic_write_text(os.path.join(output_dir, "report.html"), doc.html(output_dir, title))
    return md
