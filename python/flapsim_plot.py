"""Plot the results of a flapsim run or sweep.

Usage: flapsim_plot.py RUN_DIR [--out DIR]

A single-wing run directory holds ``timeseries.csv`` (SI columns named
``name[unit]``) and ``summary.json``; it gives angles.png, forces.png,
lift_components.png, moments.png and power.png, in plotting units (ms, deg,
mN, uN*m, mW). A vehicle run (columns x_b[m], ...) gives body_position.png,
body_attitude.png, wing_angles.png, drive_torques.png, wing_forces.png,
path.png (the x-z plane) and flight.gif (an animation of the body in the x-z
plane). A sweep directory holds ``sweep.csv``; it gives sweep.png. An overset
run of ``flapsim mesh assemble`` holds ``assembly.csv`` and one ``<block>.pvd``
series per block; it gives assembly_counts.png (cells per status and the
assembly time against t) and, for 2D cases, assembly_<k>.png per time: one
panel per block, its cells coloured by status (hidden, active, fringe).
PNGs go to RUN_DIR/plots unless --out is given; each path written is printed.
Bad input ends with a one-line ``flapsim plot: <reason>`` on stderr.
"""

import argparse
import base64
import csv
import json
import math
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)
import numpy as np  # noqa: E402

STANDARD_GRAVITY = 9.80665  # m/s^2, converts mean_lift[mg] to newtons

# SI unit -> (factor, plotting unit)
DISPLAY_UNITS = {
    "s": (1e3, "ms"),
    "rad": (180.0 / math.pi, "deg"),
    "N": (1e3, "mN"),
    "N*m": (1e6, "µN·m"),
    "W": (1e3, "mW"),
    "m": (1.0, "m"),
}

LIFT_COMPONENTS = ("lift_trans[N]", "lift_rot1[N]", "lift_rot2[N]", "lift_add[N]")
PITCH_COMPONENTS = tuple(
    f"tau_aero_pitch_{part}[N*m]" for part in ("trans", "rot1", "rot2", "add")
)

# Columns that start the results part of sweep.csv; the columns before the
# first of them are the varied keys.
SWEEP_RESULT_COLUMNS = {
    "mean_lift[N]", "mean_lift[mg]", "mean_power[W]", "pitch_amplitude[rad]", "status",
    "final_x_b[m]",  # first result column of a vehicle sweep
}

# Result panels of a sweep figure: (column, factor, unit) per kind, the first being required.
SWEEP_PANELS = {
    "wing": [("mean_lift[mg]", 1.0, "mg"), ("mean_power[W]", 1e3, "mW")],
    "mav": [("final_pitch_b[rad]", 180.0 / math.pi, "deg"), ("final_x_b[m]", 1e3, "mm"),
            ("mean_wing_vertical_force_over_weight", 1.0, "")],
}


class PlotError(Exception):
    """Bad input, reported to the user as a one-line message."""


class Panel:
    """One axes of a time-series figure.

    ``columns`` are drawn if present, ``total`` (if present) as a thick black
    line; ``mean`` names a summary result drawn as a dashed line over the
    shaded averaging window.
    """

    def __init__(self, quantity, columns, total=None, mean=None):
        self.quantity = quantity
        self.columns = columns
        self.total = total
        self.mean = mean

    def present(self, series):
        return [c for c in (*self.columns, self.total) if c in series]


class Figure:
    """A time-series PNG; written only if one of ``requires`` (default: any
    panel column) is present."""

    def __init__(self, filename, title, panels, requires=None):
        self.filename = filename
        self.title = title
        self.panels = panels
        self.requires = requires

    def wanted(self, series):
        if self.requires is not None:
            return any(c in series for c in self.requires)
        return any(panel.present(series) for panel in self.panels)


TIMESERIES_FIGURES = (
    Figure("angles.png", "Wing angles",
           [Panel("angle", ("phi[rad]", "theta[rad]"))]),
    Figure("forces.png", "Aerodynamic forces",
           [Panel("lift", ("lift[N]", "lift_total[N]"), mean="mean_lift[N]"),
            Panel("drag", ("drag[N]",))]),
    Figure("lift_components.png", "Lift components",
           [Panel("lift", LIFT_COMPONENTS, total="lift[N]")],
           requires=LIFT_COMPONENTS),
    Figure("moments.png", "Moments",
           [Panel("pitching moment", PITCH_COMPONENTS, total="tau_aero_pitch[N*m]"),
            Panel("torque", ("tau_hinge[N*m]", "tau_drive[N*m]"))]),
    Figure("power.png", "Drive power",
           [Panel("power", ("power[W]",), mean="mean_power[W]")]),
    # Vehicle runs.
    Figure("body_position.png", "Body position (F0, x0 up)",
           [Panel("position", ("x_b[m]", "y_b[m]", "z_b[m]"))]),
    Figure("body_attitude.png", "Body attitude",
           [Panel("angle", ("pitch_b[rad]", "roll_b[rad]", "yaw_b[rad]"))]),
    Figure("wing_angles.png", "Wing angles",
           [Panel("flap angle", ("phi_1[rad]", "phi_2[rad]")),
            Panel("pitch angle", ("theta_1[rad]", "theta_2[rad]"))]),
    Figure("drive_torques.png", "Flapping drive torques",
           [Panel("torque", ("tau_drive_1[N*m]", "tau_drive_2[N*m]"))]),
    Figure("wing_forces.png", "Aerodynamic forces on the left wing (F0)",
           [Panel("vertical force", ("force_wing_1_x[N]",)),
            Panel("horizontal force", ("force_wing_1_z[N]",))]),
    # Clamped vehicle: the balance reading.
    Figure("clamp.png", "Clamp on the body (force in F0, moment about the CoM in F_b)",
           [Panel("force", ("clamp_force_x0[N]", "clamp_force_y0[N]", "clamp_force_z0[N]"),
                  mean="mean_clamp_force_x0[N]"),
            Panel("moment", ("clamp_moment_x_b[N*m]", "clamp_moment_y_b[N*m]",
                             "clamp_moment_z_b[N*m]"))]),
)


def path_figure(series, case):
    """The body CoM path in the x0-z0 plane (x0 up), like Fig. 3.14."""
    fig, ax = plt.subplots(figsize=(6.0, 6.0))
    ax.plot(series["z_b[m]"], series["x_b[m]"], lw=1.2)
    ax.plot(series["z_b[m]"][:1], series["x_b[m]"][:1], "go", label="start")
    ax.plot(series["z_b[m]"][-1:], series["x_b[m]"][-1:], "ro", label="end")
    ax.set_xlabel("z_b [m]")
    ax.set_ylabel("x_b [m] (up)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.suptitle(f"Body path — {case}" if case else "Body path")
    fig.tight_layout()
    return fig


def body_axis(series, i):
    """x_b in F0 coordinates: the first row of R_b = R_x(yaw) R_y(pitch) R_z(roll)."""
    th, ps = series["pitch_b[rad]"][i], series["roll_b[rad]"][i]
    return np.array([math.cos(th) * math.cos(ps), math.cos(th) * math.sin(ps), -math.sin(th)])


def flight_animation(series, case, path, body_length, head_to_com, frames=80):
    """GIF of the body (a segment along x_b, head marked) moving in the x0-z0 plane."""
    from matplotlib.animation import FuncAnimation, PillowWriter

    x, z = series["x_b[m]"], series["z_b[m]"]
    t = series["t[s]"]
    idx = np.linspace(0, len(t) - 1, min(frames, len(t))).astype(int)
    fig, ax = plt.subplots(figsize=(5.0, 5.0))
    pad = 1.5 * body_length
    ax.set_xlim(z.min() - pad, z.max() + pad)
    ax.set_ylim(x.min() - pad, x.max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("z_b [m]")
    ax.set_ylabel("x_b [m] (up)")
    ax.grid(True, alpha=0.3)
    trail, = ax.plot([], [], color="0.6", lw=0.8)
    body, = ax.plot([], [], color="tab:blue", lw=3)
    head, = ax.plot([], [], "o", color="tab:red", ms=4)
    label = ax.set_title("")

    def draw(k):
        i = idx[k]
        e = body_axis(series, i)
        hx, hz = x[i] + head_to_com * e[0], z[i] + head_to_com * e[2]
        tx, tz = x[i] - (body_length - head_to_com) * e[0], z[i] - (body_length - head_to_com) * e[2]
        trail.set_data(z[: i + 1], x[: i + 1])
        body.set_data([tz, hz], [tx, hx])
        head.set_data([hz], [hx])
        label.set_text(f"{case}  t = {t[i] * 1e3:.0f} ms" if case else f"t = {t[i] * 1e3:.0f} ms")
        return trail, body, head, label

    FuncAnimation(fig, draw, frames=len(idx), blit=False).save(path, writer=PillowWriter(fps=15))
    plt.close(fig)
    return path


# ----------------------------------------------------------------- input ---

def split_name(column):
    """'lift[N]' -> ('lift', 'N'); a column without unit gets ''."""
    name, bracket, unit = column.partition("[")
    return (name, unit.rstrip("]")) if bracket else (column, "")


def axis_label(quantity, unit):
    return f"{quantity} [{unit}]" if unit else quantity


def display(column):
    """(factor, plotting unit) for a column; unknown units are left as they are."""
    unit = split_name(column)[1]
    return DISPLAY_UNITS.get(unit, (1.0, unit))


def read_table(path):
    """Read a CSV file into (header, rows); each row is (line number, fields)."""
    try:
        with open(path, newline="", encoding="utf-8-sig") as f:
            reader = csv.reader(f)
            lines = [(reader.line_num, row) for row in reader if row]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise PlotError(f"{path}: {e}") from e
    if not lines:
        raise PlotError(f"{path}: file is empty")
    header = [name.strip() for name in lines[0][1]]
    duplicates = sorted({name for name in header if header.count(name) > 1})
    if duplicates:
        raise PlotError(f"{path}: duplicate column {duplicates[0]}")
    rows = lines[1:]
    if not rows:
        raise PlotError(f"{path}: no data rows")
    for line, fields in rows:
        if len(fields) != len(header):
            raise PlotError(
                f"{path}:{line}: expected {len(header)} fields, got {len(fields)}")
    return header, rows


def numeric_columns(path, header, rows, columns):
    """Parse the named columns of ``rows`` into float arrays."""
    arrays = {}
    for column in columns:
        index = header.index(column)
        values = []
        for line, fields in rows:
            try:
                values.append(float(fields[index]))
            except ValueError:
                raise PlotError(f"{path}:{line}: non-numeric value "
                                f"{fields[index]!r} in column {column}") from None
        arrays[column] = np.array(values)
    return arrays


def require_column(path, header, column):
    if column not in header:
        raise PlotError(f"{path}: missing column {column}")


def read_timeseries(path):
    header, rows = read_table(path)
    require_column(path, header, "t[s]")
    return numeric_columns(path, header, rows, header)


def finite_number(value):
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value))


def read_summary(path):
    """Return (case name or None, numeric results, averaging window or None).

    The averaging window is looked up in "results" and, failing that, at the
    top level of the summary. Null or non-finite results count as absent.
    """
    if not path.exists():
        return None, {}, None
    try:
        summary = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise PlotError(f"{path}: {e}") from e
    if not isinstance(summary, dict):
        raise PlotError(f"{path}: expected a JSON object")
    results = summary.get("results", {})
    if not isinstance(results, dict):
        raise PlotError(f"{path}: \"results\" is not an object")

    case = summary.get("case")
    name = case.get("name") if isinstance(case, dict) else None
    name = str(name) if name is not None else None

    numbers = {}
    for key in ("mean_lift[N]", "mean_lift[mg]", "mean_power[W]"):
        value = results.get(key)
        if value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise PlotError(f"{path}: results.{key} is not a number")
        if math.isfinite(value):
            numbers[key] = float(value)
    if "mean_lift[N]" not in numbers and "mean_lift[mg]" in numbers:
        numbers["mean_lift[N]"] = numbers["mean_lift[mg]"] * 1e-6 * STANDARD_GRAVITY

    window = results.get("averaging_window[s]", summary.get("averaging_window[s]"))
    if window is not None:
        if not (isinstance(window, list) and len(window) == 2
                and all(finite_number(v) for v in window)):
            raise PlotError(f"{path}: averaging_window[s] is not [t0, t1]")
        window = (float(window[0]), float(window[1]))
    return name, numbers, window


def vehicle_geometry(path):
    """(body length, head-to-CoM) from a vehicle summary's derived values, or None."""
    try:
        derived = json.loads(path.read_text())["case"]["derived"]
        return float(derived["body_length[m]"]), float(derived["head_to_com[m]"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def read_sweep(path):
    """Return (varied columns, arrays of the ok rows) from sweep.csv."""
    header, rows = read_table(path)
    first_result = next((i for i, c in enumerate(header) if c in SWEEP_RESULT_COLUMNS),
                        len(header))
    varied = header[:first_result]
    if not varied:
        raise PlotError(f"{path}: no varied columns before the result columns")
    kind = "mav" if "final_x_b[m]" in header else "wing"
    panels = [p for p in SWEEP_PANELS[kind] if p[0] in header]
    require_column(path, header, SWEEP_PANELS[kind][0][0])
    if "status" in header:
        status = header.index("status")
        rows = [(line, fields) for line, fields in rows
                if fields[status].strip() == "ok"]
        if not rows:
            raise PlotError(f"{path}: no row with status ok")
    wanted = [*varied, *(p[0] for p in panels)]
    return varied, numeric_columns(path, header, rows, wanted), panels


# ------------------------------------------------------------------ plots ---

def draw_panel(ax, panel, series, results, window):
    t_ms = series["t[s]"] * DISPLAY_UNITS["s"][0]
    columns = panel.present(series)
    factor, unit = display(columns[0])
    for column in columns:
        style = {"color": "black", "lw": 1.8} if column == panel.total else {"lw": 1.2}
        ax.plot(t_ms, series[column] * display(column)[0],
                label=split_name(column)[0], **style)
    mean = results.get(panel.mean)
    if mean is not None:
        ax.axhline(mean * factor, color="tab:red", ls="--", lw=1.2,
                   label=f"mean {panel.quantity} = {mean * factor:.3g} {unit}")
        if window is not None:
            t0, t1 = (t * DISPLAY_UNITS["s"][0] for t in window)
            ax.axvspan(t0, t1, color="0.5", alpha=0.12, lw=0, label="averaging window")
    ax.set_ylabel(axis_label(panel.quantity, unit))
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))


def timeseries_figure(figure, series, case, results, window):
    panels = [panel for panel in figure.panels if panel.present(series)]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, squeeze=False,
                             figsize=(9.0, 1.0 + 3.0 * len(panels)))
    for ax, panel in zip(axes[:, 0], panels):
        draw_panel(ax, panel, series, results, window)
    axes[-1, 0].set_xlabel("t [ms]")
    fig.suptitle(f"{figure.title} — {case}" if case else figure.title)
    fig.tight_layout()
    return fig


def sweep_groups(varied, data):
    """Yield (label, row indices sorted by the first varied column) for each
    distinct combination of the other varied columns."""
    groups = {}
    x = data[varied[0]]
    others = [data[c] for c in varied[1:]]
    for i in range(len(x)):  # (with one varied column every row is in the one group ())
        groups.setdefault(tuple(col[i] for col in others), []).append(i)
    for key in sorted(groups):
        label = ", ".join(f"{v:g}" for v in key)
        yield label, sorted(groups[key], key=lambda i: x[i])


def sweep_figure(varied, data, results):
    fig, axes = plt.subplots(len(results), 1, sharex=True, squeeze=False,
                             figsize=(9.0, 1.0 + 3.0 * len(results)))
    x = data[varied[0]]
    for ax, (column, factor, unit) in zip(axes[:, 0], results):
        for label, rows in sweep_groups(varied, data):
            ax.plot(x[rows], data[column][rows] * factor, "o-", ms=4, label=label or None)
        ax.set_ylabel(axis_label(split_name(column)[0], unit))
        ax.grid(True, alpha=0.3)
    if len(varied) > 1:
        title = ", ".join(axis_label(*split_name(c)) for c in varied[1:])
        axes[0, 0].legend(title=title, fontsize="small", title_fontsize="small",
                          loc="upper left", bbox_to_anchor=(1.01, 1.0))
    axes[-1, 0].set_xlabel(axis_label(*split_name(varied[0])))
    fig.suptitle(f"Sweep over {split_name(varied[0])[0]}")
    fig.tight_layout()
    return fig


VTK_NUMPY = {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "Int32": "<i4",
             "UInt8": "u1", "UInt64": "<u8", "UInt32": "<u4"}
STATUS_COLOURS = {0: "#d9d9d9", 1: "#4c72b0", 2: "#dd8452"}  # hidden, active, fringe


def read_vtu_arrays(path):
    """Points, cell node lists and cell fields of a .vtu written by flapsim (base64 binary
    DataArrays with UInt64 headers, or ascii)."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        raise PlotError(f"{path}: cannot read: {e}") from e
    header = np.dtype("<u8" if root.get("header_type", "UInt32") == "UInt64" else "<u4")

    def values(da):
        dtype = np.dtype(VTK_NUMPY.get(da.get("type"), "<f8"))
        text = (da.text or "").strip()
        if da.get("format") == "ascii":
            return np.array(text.split(), dtype=dtype)
        raw = base64.b64decode(text)
        size = int(np.frombuffer(raw[:header.itemsize], dtype=header)[0])
        return np.frombuffer(raw[header.itemsize:header.itemsize + size], dtype=dtype)

    piece = root.find("UnstructuredGrid/Piece")
    if piece is None:
        raise PlotError(f"{path}: no UnstructuredGrid piece")
    arrays = {da.get("Name"): values(da) for da in piece.iter("DataArray")}
    for key in ("Points", "connectivity", "offsets", "status"):
        if key not in arrays:
            raise PlotError(f"{path}: no '{key}' array")
    return arrays["Points"].reshape(-1, 3), arrays["connectivity"], arrays["offsets"], arrays


def read_pvd(path):
    """(time, file) entries of a .pvd collection."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        raise PlotError(f"{path}: cannot read: {e}") from e
    return [(float(d.get("timestep")), path.parent / d.get("file")) for d in root.iter("DataSet")]


def assembly_counts_figure(path):
    header, rows = read_table(path)
    data = numeric_columns(path, header, rows, header)
    t = data["t[s]"]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for column in header:
        if column.startswith(("hidden_", "fringe_")):
            ax1.plot(t, data[column], marker="o", label=column.split("[")[0])
    ax1.set_ylabel("cells")
    ax1.legend(fontsize=8)
    ax1.set_title("overset assembly")
    ax2.plot(t, 1e3 * data["assembly_time[s]"], marker="o", label="total")
    ax2.plot(t, 1e3 * data["cut_time[s]"], marker="o", label="hole cut")
    ax2.plot(t, 1e3 * data["donor_time[s]"], marker="o", label="donors + stencils")
    ax2.set_ylabel("time [ms]")
    ax2.set_xlabel("t [s]")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    return fig


def assembly_figure(blocks, k, t):
    """One panel per block at assembly k, its cells coloured by status (holes in grey)."""
    from matplotlib.collections import PolyCollection
    from matplotlib.patches import Patch as LegendPatch

    n = len(blocks)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 4.4), squeeze=False)
    for ax, (name, entries) in zip(axes[0], blocks):
        points, conn, offsets, arrays = read_vtu_arrays(entries[k][1])
        status = arrays["status"].astype(int)
        starts = np.concatenate(([0], offsets[:-1]))
        polys = [points[conn[a:b], :2] for a, b in zip(starts, offsets)]
        colours = [STATUS_COLOURS.get(v, "k") for v in status]
        ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="k", linewidths=0.05))
        lo, hi = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_title(f"{name}: {np.sum(status == 0)} hidden, {np.sum(status == 2)} fringe", fontsize=9)
    axes[0][0].set_ylabel("y [m]")
    fig.legend(handles=[LegendPatch(color=STATUS_COLOURS[s], label=lab)
                        for s, lab in ((0, "hidden"), (1, "active"), (2, "fringe"))],
               loc="lower center", ncol=3, fontsize=8)
    fig.suptitle(f"overset cell status at t = {t:g} s")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    return fig


def overset_plots(run_dir, out_dir):
    yield save(assembly_counts_figure(run_dir / "assembly.csv"), out_dir / "assembly_counts.png")
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
        names = list(summary["results"]["blocks"].keys())
        dims = {n: summary["results"]["blocks"][n]["dimension"] for n in names}
    except (OSError, KeyError, ValueError) as e:
        raise PlotError(f"{run_dir / 'summary.json'}: no block list: {e}") from e
    if any(d != 2 for d in dims.values()):
        return  # 3D: open the .pvd series in ParaView
    blocks = [(n, read_pvd(run_dir / f"{n}.pvd")) for n in names]
    steps = min(len(e) for _, e in blocks)
    for k in range(steps):
        yield save(assembly_figure(blocks, k, blocks[0][1][k][0]), out_dir / f"assembly_{k:05d}.png")


def residuals_figure(path):
    header, rows = read_table(path)
    data = numeric_columns(path, header, rows, header)
    x = data[header[0]]
    fig, ax = plt.subplots(figsize=(7, 4))
    for column in ("momentum_x[1]", "momentum_y[1]", "momentum_z[1]", "continuity[1]"):
        if column in data and np.any(data[column] > 0):
            ax.semilogy(x, np.where(data[column] > 0, data[column], np.nan), label=column.split("[")[0])
    ax.set_xlabel(header[0])
    ax.set_ylabel("normalised residual")
    ax.set_title("residuals (last outer iteration)" if header[0] == "step" else "residuals")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def forces_figure(path):
    header, rows = read_table(path)
    data = numeric_columns(path, header, rows, header)
    t = data["time[s]"]
    columns = [c for c in header if c.endswith(("_cd[1]", "_cl[1]")) or "_total_f" in c]
    if not columns or len(t) < 2:
        return None
    fig, ax = plt.subplots(figsize=(7, 4))
    for c in columns:
        if "_total_fz" in c and not np.any(data[c]):
            continue
        ax.plot(t, data[c], label=c)
    ax.set_xlabel("t [s]")
    ax.set_title("forces on the wall patches")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def flow_field_figure(blocks, k):
    """Velocity magnitude and pressure of every 2D block at output k (hidden cells left out)."""
    from matplotlib.collections import PolyCollection

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), squeeze=False)
    lo = np.array([np.inf, np.inf])
    hi = -lo
    collections = {"speed": [], "pressure": []}
    for name, entries in blocks:
        points, conn, offsets, arrays = read_vtu_arrays(entries[k][1])
        keep = arrays["status"].astype(int) != 0
        starts = np.concatenate(([0], offsets[:-1]))
        polys = [points[conn[a:b], :2] for a, b, m in zip(starts, offsets, keep) if m]
        speed = np.linalg.norm(arrays["velocity"].reshape(-1, 3), axis=1)[keep]
        collections["speed"].append((polys, speed))
        collections["pressure"].append((polys, arrays["pressure"][keep]))
        lo = np.minimum(lo, points[:, :2].min(axis=0))
        hi = np.maximum(hi, points[:, :2].max(axis=0))
    for ax, (key, label) in zip(axes[0], (("speed", "|u| [m/s]"), ("pressure", "p [Pa]"))):
        values = np.concatenate([v for _, v in collections[key]])
        vmin, vmax = float(values.min()), float(values.max())
        for polys, v in collections[key]:
            pc = PolyCollection(polys, array=v, cmap="viridis", edgecolors="face", linewidths=0.2)
            pc.set_clim(vmin, vmax if vmax > vmin else vmin + 1e-30)
            ax.add_collection(pc)
        fig.colorbar(pc, ax=ax, label=label, shrink=0.8)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    fig.suptitle(f"flow at t = {blocks[0][1][k][0]:g} s" if blocks[0][1][k][0] else "flow")
    fig.tight_layout()
    return fig


def flow_plots(run_dir, out_dir):
    yield save(residuals_figure(run_dir / "residuals.csv"), out_dir / "residuals.png")
    fig = forces_figure(run_dir / "forces.csv")
    if fig is not None:
        yield save(fig, out_dir / "forces.png")
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
        names = [b["name"] for b in summary["blocks"]]
        dimension = summary["dimension"]
    except (OSError, KeyError, ValueError, TypeError) as e:
        raise PlotError(f"{run_dir / 'summary.json'}: no block list: {e}") from e
    if dimension != 2:
        return  # 3D: open the .pvd series in ParaView
    blocks = [(n, read_pvd(run_dir / f"{n}.pvd")) for n in names]
    last = min(len(e) for _, e in blocks) - 1
    yield save(flow_field_figure(blocks, last), out_dir / "flow.png")


def section_figure(series, results, window):
    """A coupled section run (flapsim fsi): angles, fluid loads, hinge moment, power."""
    t = series["t[s]"]
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axes[0].plot(t, np.degrees(series["theta[rad]"]), label="pitch theta")
    if np.any(series["phi[rad]"]):
        axes[0].plot(t, np.degrees(series["phi[rad]"]), label="flap phi (stroke)")
    axes[0].set_ylabel("angle [deg]")
    axes[1].plot(t, series["lift[N/m]"], label="lift (CFD)", color="C0")
    axes[1].plot(t, series["drag[N/m]"], label="drag (CFD)", color="C1")
    if "qs_lift[N/m]" in series:  # the QS loads along the same motion (Figs. 2.9-2.10)
        axes[1].plot(t, series["qs_lift[N/m]"], "--", label="lift (QS)", color="C0")
        axes[1].plot(t, series["qs_drag[N/m]"], "--", label="drag (QS)", color="C1")
    axes[1].set_ylabel("force [N/m]")
    axes[2].plot(t, series["tau_hinge[N*m/m]"], label="fluid moment about the hinge (CFD)", color="C2")
    if "qs_tau_hinge[N*m/m]" in series:
        axes[2].plot(t, series["qs_tau_hinge[N*m/m]"], "--", label="the same, QS", color="C2")
    if np.any(series["tau_actuator[N*m/m]"]):
        axes[2].plot(t, series["tau_actuator[N*m/m]"], label="pitch actuator")
    axes[2].set_ylabel("moment [N*m/m]")
    axes[3].plot(t, series["power[W/m]"], label="drive power")
    axes[3].set_ylabel("power [W/m]")
    axes[3].set_xlabel("t [s]")
    for ax, key in zip(axes, (None, "mean_lift[N/m]", None, "mean_power[W/m]")):
        if key == "mean_lift[N/m]" and "qs_mean_lift[N/m]" in results:
            ax.axhline(results["qs_mean_lift[N/m]"], color="C0", ls=":", lw=0.8,
                       label=f"QS cycle mean {results['qs_mean_lift[N/m]']:.4g}")
        if window is not None:
            ax.axvspan(window[0], window[1], color="0.92", zorder=0)
        if key is not None and key in results:
            ax.axhline(results[key], color="k", ls="--", lw=0.8, label=f"cycle mean {results[key]:.4g}")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle("wing section coupled to the flow (per unit span)")
    fig.tight_layout()
    return fig


def wing_fsi_figure(series, results, window):
    """A 3D wing coupled to the flow (flapsim fsi with `wing:`): angles, lift and drag, the
    moment about the pitch axis, drive power; the QS loads along the same motion dashed."""
    t = series["t[s]"]
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    axes[0].plot(t, np.degrees(series["theta[rad]"]), label="pitch theta")
    axes[0].plot(t, np.degrees(series["phi[rad]"]), label="flap phi")
    axes[0].set_ylabel("angle [deg]")
    for col, qs_col, name, color in (("lift[N]", "qs_lift[N]", "lift", "C0"), ("drag[N]", "qs_drag[N]", "drag", "C1")):
        axes[1].plot(t, 1e3 * series[col], label=f"{name} (CFD)", color=color)
        if qs_col in series:
            axes[1].plot(t, 1e3 * series[qs_col], "--", label=f"{name} (QS)", color=color)
    axes[1].set_ylabel("force [mN]")
    axes[2].plot(t, 1e6 * series["tau_aero_pitch[N*m]"], label="fluid moment about the pitch axis (CFD)", color="C2")
    if "qs_tau_aero_pitch[N*m]" in series:
        axes[2].plot(t, 1e6 * series["qs_tau_aero_pitch[N*m]"], "--", label="the same, QS", color="C2")
    axes[2].plot(t, 1e6 * series["tau_hinge[N*m]"], label="hinge spring", color="C3")
    axes[2].set_ylabel("moment [uN*m]")
    axes[3].plot(t, 1e3 * series["power[W]"], label="drive power")
    axes[3].set_ylabel("power [mW]")
    axes[3].set_xlabel("t [s]")
    for ax, key, scale in zip(axes, (None, "mean_lift[N]", None, "mean_power[W]"), (1, 1e3, 1, 1e3)):
        if key == "mean_lift[N]" and "qs_mean_lift[N]" in results:
            ax.axhline(scale * results["qs_mean_lift[N]"], color="C0", ls=":", lw=0.8,
                       label=f"QS cycle mean {results['qs_mean_lift[mg]']:.4g} mg")
        if window is not None:
            ax.axvspan(window[0], window[1], color="0.92", zorder=0)
        if key is not None and key in results:
            label = f"cycle mean {results['mean_lift[mg]']:.4g} mg" if key == "mean_lift[N]" else \
                f"cycle mean {scale * results[key]:.4g}"
            ax.axhline(scale * results[key], color="k", ls="--", lw=0.8, label=label)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle("3D wing coupled to the flow")
    fig.tight_layout()
    return fig


def coupling_figure(series):
    t = series["t[s]"]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, series["subiterations[1]"], ".", ms=3)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("flow steps per time step")
    ax.set_title("coupling sub-iterations")
    fig.tight_layout()
    return fig


def fsi_plots(run_dir, out_dir):
    series = read_timeseries(run_dir / "timeseries.csv")
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
        results = summary.get("results", {})
    except (OSError, ValueError) as e:
        raise PlotError(f"{run_dir / 'summary.json'}: {e}") from e
    window = results.get("averaging_window[s]")
    if "lift[N]" in series:
        yield save(wing_fsi_figure(series, results, window), out_dir / "wing.png")
    else:
        yield save(section_figure(series, results, window), out_dir / "section.png")
    if np.any(series["subiterations[1]"] > 1):
        yield save(coupling_figure(series), out_dir / "coupling.png")
    yield save(residuals_figure(run_dir / "residuals.csv"), out_dir / "residuals.png")
    names = sorted(p.stem for p in run_dir.glob("*.pvd"))
    if names:
        blocks = [(n, read_pvd(run_dir / f"{n}.pvd")) for n in names]
        last = min(len(e) for _, e in blocks) - 1
        if last >= 0:
            yield save(flow_field_figure(blocks, last), out_dir / "flow.png")


def calibration_figure(name, series, summary):
    """A calibration's data against the QS loads with the start and the fitted coefficients."""
    channels = [c[:-len("_data")] for c in (split_name(k)[0] for k in series) if c.endswith("_data")]
    results = summary.get("results", {})
    fits = {c["channel"]: c for c in results.get("channels", []) if c.get("history") == name}
    t = series["t[s]"]
    fig, axes = plt.subplots(len(channels), 1, figsize=(8, 2.6 * len(channels) + 0.6), sharex=True, squeeze=False)
    for ax, ch in zip(axes[:, 0], channels):
        unit = next(split_name(k)[1] for k in series if split_name(k)[0] == ch + "_data")
        ax.plot(t, series[f"{ch}_data[{unit}]"], color="k", lw=1.2, label="data")
        ax.plot(t, series[f"{ch}_start[{unit}]"], ":", color="C1", label="QS, start coefficients")
        ax.plot(t, series[f"{ch}_fit[{unit}]"], "--", color="C0", label="QS, fitted coefficients")
        f = fits.get(ch)
        if f is not None:
            ax.set_title(f"{ch}: rms error {f['relative_rms_error_start[%]']:.3g} % -> "
                         f"{f['relative_rms_error[%]']:.3g} % of the data's rms", fontsize=9)
        ax.set_ylabel(f"{ch.replace('_', ' ')} [{unit}]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1, 0].set_xlabel("t [s]")
    params = results.get("parameters", {})
    text = ", ".join(f"{k} {v['value']:.4g}±{v['std_error']:.2g}" for k, v in params.items())
    fig.suptitle(f"QS calibration on {name}\n" + "\n".join(textwrap.wrap(text, 110)), fontsize=9)
    fig.tight_layout()
    return fig


def calibration_plots(run_dir, out_dir):
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
    except (OSError, ValueError) as e:
        raise PlotError(f"{run_dir / 'summary.json'}: {e}") from e
    for h in summary.get("results", {}).get("histories", []):
        series = read_timeseries(run_dir / h["file"])
        stem = Path(h["file"]).stem
        yield save(calibration_figure(h["name"], series, summary), out_dir / f"calibration_{stem[len('fit_'):]}.png")


def _number_or_none(text):
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def optimize_figure(header, rows, maximize):
    """Objective per evaluation (feasible filled, infeasible or failed hollow), the best
    feasible so far, and each variable's path."""
    col = {name: i for i, name in enumerate(header)}
    objective = next(name for name in header if name.startswith("objective:"))
    variables = header[1:col[objective]]
    evals, values, feasible = [], [], []
    for line, fields in rows:
        evals.append(int(fields[col["evaluation[1]"]]))
        values.append(_number_or_none(fields[col[objective]]))
        feasible.append(fields[col["feasible"]] == "1")
    fig, axes = plt.subplots(1 + len(variables), 1, sharex=True,
                             figsize=(7, 2.6 * (1 + len(variables))), squeeze=False)
    ax = axes[0][0]
    ok = [(e, v) for e, v, f in zip(evals, values, feasible) if f and v is not None]
    bad = [(e, v) for e, v, f in zip(evals, values, feasible) if not f and v is not None]
    if ok:
        ax.plot(*zip(*ok), "o", color="C0", label="feasible")
    if bad:
        ax.plot(*zip(*bad), "o", mfc="none", color="C3", label="infeasible")
    best, best_line = None, []
    for e, v, f in zip(evals, values, feasible):
        if f and v is not None and (best is None or (v > best if maximize else v < best)):
            best = v
        best_line.append(best)
    ax.step(evals, [b if b is not None else float("nan") for b in best_line], where="post",
            color="k", lw=1, label="best so far")
    ax.set_ylabel(objective[len("objective:"):].replace("_", " "))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    for k, name in enumerate(variables):
        a = axes[k + 1][0]
        factor, unit = display(name)
        path = [_number_or_none(f[col[name]]) for _, f in rows]
        a.plot(evals, [float("nan") if v is None else factor * v for v in path], ".-", color="C2")
        a.set_ylabel(axis_label(split_name(name)[0], unit))
        a.grid(alpha=0.3)
    axes[-1][0].set_xlabel("evaluation")
    fig.suptitle("Design optimisation")
    fig.tight_layout()
    return fig


def optimize_plots(run_dir, out_dir):
    header, rows = read_table(run_dir / "optimize.csv")
    try:
        summary = json.loads((run_dir / "summary.json").read_text())
        maximize = "maximize" in summary.get("objective", {})
    except (OSError, ValueError) as e:
        raise PlotError(f"{run_dir / 'summary.json'}: {e}") from e
    yield save(optimize_figure(header, rows, maximize), out_dir / "optimize.png")


def save(fig, path):
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def make_plots(run_dir, out_dir):
    """Read RUN_DIR, then write its figures into out_dir; yield each path."""
    timeseries_csv = run_dir / "timeseries.csv"
    sweep_csv = run_dir / "sweep.csv"
    if (run_dir / "assembly.csv").is_file():
        out_dir.mkdir(parents=True, exist_ok=True)
        yield from overset_plots(run_dir, out_dir)
        return
    if (run_dir / "optimize.csv").is_file():
        out_dir.mkdir(parents=True, exist_ok=True)
        yield from optimize_plots(run_dir, out_dir)
        return
    if (run_dir / "preset.yaml").is_file():
        out_dir.mkdir(parents=True, exist_ok=True)
        yield from calibration_plots(run_dir, out_dir)
        return
    if (run_dir / "residuals.csv").is_file() and timeseries_csv.is_file():
        out_dir.mkdir(parents=True, exist_ok=True)
        yield from fsi_plots(run_dir, out_dir)
        return
    if (run_dir / "residuals.csv").is_file():
        out_dir.mkdir(parents=True, exist_ok=True)
        yield from flow_plots(run_dir, out_dir)
        return
    if not (timeseries_csv.is_file() or sweep_csv.is_file()):
        raise PlotError(f"{run_dir}: none of timeseries.csv, sweep.csv, assembly.csv, residuals.csv, preset.yaml, optimize.csv found")

    series = sweep = None
    if timeseries_csv.is_file():
        series = read_timeseries(timeseries_csv)
        case, results, window = read_summary(run_dir / "summary.json")
    if sweep_csv.is_file():
        sweep = read_sweep(sweep_csv)

    out_dir.mkdir(parents=True, exist_ok=True)
    if series is not None:
        for figure in TIMESERIES_FIGURES:
            if figure.wanted(series):
                fig = timeseries_figure(figure, series, case, results, window)
                yield save(fig, out_dir / figure.filename)
        if "x_b[m]" in series and "z_b[m]" in series:
            yield save(path_figure(series, case), out_dir / "path.png")
            geometry = vehicle_geometry(run_dir / "summary.json")
            if geometry is not None and "pitch_b[rad]" in series:
                yield flight_animation(series, case, out_dir / "flight.gif", *geometry)
    if sweep is not None:
        yield save(sweep_figure(*sweep), out_dir / "sweep.png")


def main(argv=None):
    parser = argparse.ArgumentParser(description="Plot a flapsim run or sweep.")
    parser.add_argument("run_dir", type=Path, metavar="RUN_DIR")
    parser.add_argument("--out", type=Path, metavar="DIR",
                        help="output folder (default: RUN_DIR/plots)")
    args = parser.parse_args(argv)
    try:
        for path in make_plots(args.run_dir, args.out or args.run_dir / "plots"):
            print(path)
    except (PlotError, OSError) as e:
        print(f"flapsim plot: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
