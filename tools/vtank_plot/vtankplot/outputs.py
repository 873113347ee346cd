"""Reading vtank run outputs (interface contract C) and writing files atomically.

A run folder holds one sub-folder per maneuver with ``timeseries.csv`` and ``metrics.json``, plus
``summary.json`` and ``resolved_case.toml`` at the top. Every reading error raises
:class:`InputError` naming the file (and line/column where there is one); the command maps it to
exit code 2.
"""

import csv
import json
import math
import os
import tempfile

try:
    import tomllib  # Python >= 3.11
except ImportError:  # pragma: no cover - older interpreters: the case file is optional
    tomllib = None

import numpy as np

#: Columns every maneuver time series must have (contract C; SI, angles in degrees).
REQUIRED_COLUMNS = (
    "t_s", "x_m", "y_m", "psi_deg", "u_mps", "v_mps", "r_degps", "U_mps", "beta_deg",
    "delta_deg",
)


class InputError(Exception):
    """Bad or incomplete input: the message names the file (and line/column)."""


def _fmt_path(path):
    return os.path.relpath(path) if not os.path.isabs(str(path)) else str(path)


def read_timeseries(path, required=REQUIRED_COLUMNS, min_rows=2):
    """Returns ``{column: numpy array}`` sorted by time; event rows (duplicate times) are kept.
    Fewer than ``min_rows`` data rows is an error."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except FileNotFoundError:
        raise InputError(f"{_fmt_path(path)}: file not found") from None
    except OSError as e:
        raise InputError(f"{_fmt_path(path)}: cannot read: {e.strerror}") from None
    except UnicodeDecodeError:
        raise InputError(f"{_fmt_path(path)}: not a UTF-8 text file") from None
    rows = [r for r in rows if r and not (len(r) == 1 and not r[0].strip())]
    if not rows:
        raise InputError(f"{_fmt_path(path)}: empty file (expected a header line)")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(
            f"{_fmt_path(path)}: line 1: missing column{'s' if len(missing) > 1 else ''} "
            + ", ".join(f"'{c}'" for c in missing)
            + f" (header has: {','.join(header)})")
    if len(rows) - 1 < min_rows:
        raise InputError(f"{_fmt_path(path)}: needs at least {min_rows} data rows, has "
                         f"{len(rows) - 1}")
    data = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{_fmt_path(path)}: line {i}: {len(row)} fields, header has "
                             f"{len(header)}")
        for j, cell in enumerate(row):
            try:
                data[i - 2, j] = float(cell)
            except ValueError:
                raise InputError(f"{_fmt_path(path)}: line {i}, column '{header[j]}': "
                                 f"not a number: {cell!r}") from None
    order = np.argsort(data[:, header.index("t_s")], kind="stable")
    data = data[order]
    for c in required:
        col = data[:, header.index(c)]
        bad = np.flatnonzero(~np.isfinite(col))
        if bad.size:
            raise InputError(f"{_fmt_path(path)}: column '{c}': non-finite value at data row "
                             f"{int(order[bad[0]]) + 1}")
    return {h: data[:, j] for j, h in enumerate(header)}


def read_json(path, required_keys=()):
    """Parses a JSON file; ``required_keys`` are top-level keys that must exist."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except FileNotFoundError:
        raise InputError(f"{_fmt_path(path)}: file not found") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{_fmt_path(path)}: line {e.lineno}, column {e.colno}: invalid JSON: "
                         f"{e.msg}") from None
    if not isinstance(doc, dict):
        raise InputError(f"{_fmt_path(path)}: expected a JSON object at the top level")
    for k in required_keys:
        if k not in doc:
            raise InputError(f"{_fmt_path(path)}: missing key '{k}'")
    return doc


def read_case(path):
    """The resolved case as a dict, or None when absent (it is optional for plotting)."""
    if not os.path.exists(path) or tomllib is None:
        return None
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise InputError(f"{_fmt_path(path)}: invalid TOML: {e}") from None


class Maneuver:
    """One maneuver folder: time series, metrics document and derived names."""

    def __init__(self, folder):
        self.folder = folder
        self.name = os.path.basename(os.path.normpath(folder))
        self.doc = read_json(os.path.join(folder, "metrics.json"), ("ship",))
        # A maneuver whose result is a steady-state table (reverse spiral) may have no samples.
        has_table = isinstance(self.doc.get("table"), (dict, list))
        self.ts = read_timeseries(os.path.join(folder, "timeseries.csv"),
                                  min_rows=0 if has_table else 2)
        ship = self.doc.get("ship", {})
        if not isinstance(ship, dict):
            raise InputError(f"{_fmt_path(os.path.join(folder, 'metrics.json'))}: 'ship' must be "
                             "an object")
        for key in ("L_m", "B_m"):
            value = ship.get(key)
            if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
                raise InputError(f"{_fmt_path(os.path.join(folder, 'metrics.json'))}: "
                                 f"'ship.{key}' must be a positive number (got {value!r})")
        self.ship = ship
        self.maneuver = self.doc.get("maneuver") or {}
        self.metrics = self.doc.get("metrics") or {}
        self.imo = self.doc.get("imo") or []
        self.events = self.doc.get("events") or []

    @property
    def has_timeseries(self):
        return len(self.ts["t_s"]) >= 2

    @property
    def kind(self):
        """Normalised maneuver kind: 'turning', 'zigzag', 'spiral', or the raw kind string."""
        raw = str(self.maneuver.get("kind", "") or self.maneuver.get("type", "")).lower()
        probe = raw or self.name.lower()
        for key in ("zigzag", "spiral", "initial_turning", "turning", "pull_out", "stopping"):
            if key.replace("_", "") in probe.replace("_", "").replace("-", ""):
                return key
        if "turn" in probe:
            return "turning"
        return raw or "other"

    @property
    def L(self):
        return float(self.ship["L_m"])

    @property
    def B(self):
        return float(self.ship["B_m"])

    @property
    def title_ship(self):
        name = str(self.ship.get("name", "ship"))
        scale = self.ship.get("scale")
        if isinstance(scale, str) and scale:
            return f"{name} ({scale} scale)"
        if isinstance(scale, (int, float)) and not isinstance(scale, bool):
            if scale > 1.0 + 1e-9:
                return f"{name} (model scale 1:{scale:.4g})"
            if abs(scale - 1.0) <= 1e-9 and "full" not in name.lower():
                return f"{name} (full scale)"
        return name


def find_maneuvers(output_dir):
    """The maneuver sub-folders of a run folder (those with a timeseries.csv), sorted by name."""
    if not os.path.isdir(output_dir):
        raise InputError(f"{_fmt_path(output_dir)}: not a folder")
    folders = sorted(os.path.join(output_dir, d) for d in os.listdir(output_dir)
                     if os.path.isfile(os.path.join(output_dir, d, "timeseries.csv")))
    if not folders:
        raise InputError(f"{_fmt_path(output_dir)}: no maneuver folder with a timeseries.csv "
                         "(expected <output_dir>/<maneuver>/timeseries.csv)")
    return _in_case_order(output_dir, folders)


def _in_case_order(output_dir, folders):
    """Orders the folders as summary.json lists the maneuvers (the case's order), if it does."""
    path = os.path.join(output_dir, "summary.json")
    if not os.path.exists(path):
        return folders
    doc = read_json(path)
    listed = doc.get("maneuvers")
    if not isinstance(listed, list):
        return folders
    names = [m if isinstance(m, str) else m.get("name") if isinstance(m, dict) else None
             for m in listed]
    rank = {n: k for k, n in enumerate(names) if isinstance(n, str)}
    return sorted(folders, key=lambda f: (rank.get(os.path.basename(f), len(rank)),
                                          os.path.basename(f)))


def atomic_write_bytes(path, data):
    """Writes ``data`` to a temporary file beside ``path`` and renames it over ``path``."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_text(path, text):
    atomic_write_bytes(path, text.encode("utf-8"))
