#!/usr/bin/env python3
"""Draw Fig. 4 (tracking of the planned path by the hexarotor) from a tracking.csv.

    python3 scripts/plot_tracking.py <tracking.csv> <out_prefix>

Writes <out_prefix>.png and <out_prefix>.svg: for x, y, z and psi the reference (dashed red) and
the flown value (solid blue), and beside each its error (flown - reference; mm for positions,
deg for psi). Reads the columns t, x_ref, y_ref, z_ref, psi_ref, x, y, z, psi, ex, ey, ez, epsi
and, when present, saturated (steps at the rotor limits are shaded). Needs only Debian's
python3-numpy and python3-matplotlib (Agg backend) and the csv module.
"""

import csv
import math
import os
import sys

from debian_python import reexec_or_exit

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as exc:  # pragma: no cover - depends on the interpreter
    reexec_or_exit("plot_tracking", exc)

REQUIRED = ["t", "x_ref", "y_ref", "z_ref", "psi_ref", "x", "y", "z", "psi",
            "ex", "ey", "ez", "epsi"]


def read_columns(path):
    """The CSV as a dict of float arrays; exits with a message naming the file on bad input."""
    try:
        with open(path, newline="") as handle:
            reader = csv.reader(handle)
            header = next(reader, None)
            rows = [row for row in reader if row]
    except OSError as exc:
        sys.exit(f"plot_tracking: error: cannot read {path}: {exc.strerror}")
    if header is None:
        sys.exit(f"plot_tracking: error: {path} is empty")
    missing = [name for name in REQUIRED if name not in header]
    if missing:
        sys.exit(f"plot_tracking: error: {path} lacks the columns {', '.join(missing)}")
    if not rows:
        sys.exit(f"plot_tracking: error: {path} has a header but no rows")
    try:
        data = np.array([[float(v) for v in row] for row in rows])
    except ValueError as exc:
        sys.exit(f"plot_tracking: error: {path}: {exc}")
    if data.shape[1] != len(header):
        sys.exit(f"plot_tracking: error: {path}: rows have {data.shape[1]} fields, the header "
                 f"{len(header)}")
    return {name: data[:, i] for i, name in enumerate(header)}


def shade_saturated(ax, t, saturated):
    """Grey bands where the allocation saturated."""
    if saturated is None or not saturated.any():
        return
    edges = np.flatnonzero(np.diff(np.concatenate([[0], saturated.astype(int), [0]])))
    for start, stop in zip(edges[::2], edges[1::2]):
        ax.axvspan(t[start], t[min(stop, len(t) - 1)], color="0.85", lw=0, zorder=0)


def plot(columns, out_prefix):
    t = columns["t"]
    saturated = columns.get("saturated")
    saturated = saturated > 0.5 if saturated is not None else None
    channels = [("x", "x [m]", 1e3, "e_x [mm]"), ("y", "y [m]", 1e3, "e_y [mm]"),
                ("z", "z [m]", 1e3, "e_z [mm]"), ("psi", "psi [rad]", 180.0 / math.pi,
                                                  "e_psi [deg]")]
    fig, axes = plt.subplots(4, 2, figsize=(11, 9), sharex=True)
    for row, (name, label, scale, error_label) in enumerate(channels):
        ax_value, ax_error = axes[row]
        shade_saturated(ax_value, t, saturated)
        # Flown first, the dashed reference on top: both stay visible where they coincide.
        ax_value.plot(t, columns[name], "b-", lw=1.6, label="flown")
        ax_value.plot(t, columns[name + "_ref"], "r--", lw=1.2, label="reference")
        ax_value.set_ylabel(label)
        ax_value.grid(alpha=0.3)
        shade_saturated(ax_error, t, saturated)
        error = columns["e" + name] * scale
        ax_error.plot(t, error, "b-", lw=0.9)
        ax_error.set_ylabel(error_label)
        ax_error.grid(alpha=0.3)
        rms = float(np.sqrt(np.mean(error ** 2)))
        ax_error.set_title(f"RMS {rms:.3g}, max |.| {float(np.max(np.abs(error))):.3g}",
                           fontsize=9, loc="right")
    axes[0][0].legend(loc="best", fontsize=9)
    axes[-1][0].set_xlabel("t [s]")
    axes[-1][1].set_xlabel("t [s]")
    position_error = np.sqrt(columns["ex"] ** 2 + columns["ey"] ** 2 + columns["ez"] ** 2)
    title = (f"Tracking of the planned path: RMS position error "
             f"{1e3 * float(np.sqrt(np.mean(position_error ** 2))):.3g} mm, max "
             f"{1e3 * float(position_error.max()):.3g} mm")
    if saturated is not None:
        title += f", saturated rows {100.0 * float(saturated.mean()):.1f} %"
    fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    for ext in ("png", "svg"):
        # No date and fixed element ids in the SVG: the same tracking.csv gives the same file.
        with matplotlib.rc_context({"svg.hashsalt": "sacher"}):
            fig.savefig(f"{out_prefix}.{ext}", dpi=120,
                        metadata={"Date": None} if ext == "svg" else None)
    plt.close(fig)


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: python3 scripts/plot_tracking.py <tracking.csv> <out_prefix>")
    csv_path, out_prefix = argv[1], argv[2]
    out_dir = os.path.dirname(out_prefix)
    if out_dir and not os.path.isdir(out_dir):
        sys.exit(f"plot_tracking: error: output folder {out_dir} does not exist")
    plot(read_columns(csv_path), out_prefix)
    print(f"wrote {out_prefix}.png and {out_prefix}.svg")


if __name__ == "__main__":
    main(sys.argv)
