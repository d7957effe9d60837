#!/usr/bin/env python3
"""Campbell diagram of the seed blade from the CSV of `examples/campbell/src/main.rs`.

Frequency (Hz, rotating frame) against rotor speed (rad/s): one marker per mode and speed,
coloured by the mode's kind (flap, lag, torsion, axial); dashed per-rev lines 1/rev to 8/rev
(f = n Omega / 2 pi); the seed's operating speed, 206 rad/s, marked. Where a per-rev line crosses
a mode at the operating speed, that harmonic of the rotor speed would drive the mode at resonance.

    cargo run --release -p campbell -- results/campbell.csv
    .venv/bin/python examples/campbell_plot.py [results/campbell.csv] [-o results/campbell.png]
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

OPERATING_SPEED = 206.0  # rad/s, the seed's full speed
PER_REV = range(1, 9)
KINDS = {  # drawing order and colour
    "flap": ("tab:blue", "o"),
    "lag": ("tab:orange", "s"),
    "torsion": ("tab:green", "D"),
    "axial": ("tab:red", "^"),
}


def read(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        rows = [
            {
                "omega": float(r["omega_rad_s"]),
                "mode": int(r["mode"]),
                "frequency": float(r["frequency_hz"]),
                "damping": float(r["damping_ratio"]),
                "kind": r["kind"],
            }
            for r in csv.DictReader(fh)
        ]
    if not rows:
        raise SystemExit(f"{path}: no rows")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="?", type=Path, default=Path("results/campbell.csv"))
    parser.add_argument("-o", "--output", type=Path, default=None,
                        help="PNG to write (default: campbell.png next to the CSV)")
    args = parser.parse_args()
    out = args.output or args.csv.with_suffix(".png")
    rows = read(args.csv)

    omega_max = max(r["omega"] for r in rows)
    f_max = max(r["frequency"] for r in rows)
    top = 1.05 * f_max

    fig, ax = plt.subplots(figsize=(9, 7))
    # Per-rev lines, labelled where they leave the plot (top or right edge).
    for n in PER_REV:
        end = min(omega_max, 2 * math.pi * top / n)
        ax.plot([0, end], [0, n * end / (2 * math.pi)], ls="--", color="0.55", lw=0.8, zorder=1)
        f_end = n * end / (2 * math.pi)
        # clear of the markers at the last speed (a marker is some 4 points across)
        ax.annotate(f"{n}/rev", (end, f_end), xytext=(7, 0) if end >= omega_max else (3, 2), textcoords="offset points",
                    fontsize=8, color="0.35", ha="left" if end >= omega_max else "center",
                    va="bottom" if end < omega_max else "center")
    kinds = [k for k in KINDS if any(r["kind"] == k for r in rows)]
    kinds += sorted({r["kind"] for r in rows} - set(KINDS))
    for kind in kinds:
        color, marker = KINDS.get(kind, ("tab:gray", "x"))
        sel = [r for r in rows if r["kind"] == kind]
        ax.scatter([r["omega"] for r in sel], [r["frequency"] for r in sel], s=18, marker=marker,
                   color=color, edgecolors="none", label=kind, zorder=3)
    ax.axvline(OPERATING_SPEED, color="k", ls=":", lw=1.2, zorder=2,
               label=f"operating speed {OPERATING_SPEED:g} rad/s ({OPERATING_SPEED * 30 / math.pi:.0f} rpm)")

    ax.set_xlim(0, omega_max * 1.11)
    ax.set_ylim(0, top)
    ax.set_xlabel("rotor speed  $\\Omega$ [rad/s]")
    ax.set_ylabel("natural frequency, rotating frame [Hz]")
    n_modes = max(r["mode"] for r in rows)
    ax.set_title(f"Campbell diagram of the seed blade: the lowest {n_modes} modes at each speed\n"
                 "(default mesh; dashed: 1/rev to 8/rev; branches enter and leave the set at the top)",
                 fontsize=11)
    ax.grid(True, alpha=0.25)
    # Below the axes: every corner of the diagram holds markers.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=len(kinds) + 1, fontsize=9,
              frameon=False, title="mode kind (by kinetic energy)", title_fontsize=9)
    # Secondary axis in rpm.
    sec = ax.secondary_xaxis("top", functions=(lambda w: w * 30 / math.pi, lambda r: r * math.pi / 30))
    sec.set_xlabel("rotor speed [rpm]")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130)
    plt.close(fig)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
