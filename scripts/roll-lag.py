#!/usr/bin/python3
"""Shift and peak ratio of rolling-airframe loads against sequential-static ones.

    scripts/roll-lag.py --static static/forces.csv [--from DEG] [--csv table.csv] \\
        [--png loads.png] LABEL=dynamic/forces.csv ...

Every forces.csv is the solver's (one row a physical step, phi_deg the roll angle, the total
coefficients and one set per component, DESIGN.md). The static run samples a whole revolution
(periodic in 360 deg); every dynamic run is compared over its rows with phi_deg > --from
(default 180: the start is long gone).

For the total and for each group of components (body, canards, tails: the components whose
names begin so), and for C_N and C_Y, prints:
  - lag_deg: the shift d (by 0.1 deg, within +-30) that minimises
    sum (C_dyn(phi) - C_static(phi - d))^2, C_static interpolated periodically (linear). A
    positive lag means the dynamic loads reach a value d degrees of roll after the static ones
    (phi grows with time);
  - the rms difference before and after the shift;
  - peak_ratio: the dynamic coefficient's range over the static one's at the same roll angles.
With --png plots C_N and C_Y of the total and of the tails against the roll angle, static and
dynamic.
"""
import argparse
import csv
import math
import sys


def read_forces(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"roll-lag.py: {path}: no rows")
    return rows


def group_columns(header, group, coefficient):
    """The columns of `coefficient` summed for `group`: the total's own column, or every
    component column whose component name begins with the group's name."""
    if group == "total":
        return [coefficient]
    prefix = coefficient + "_"
    stem = group[:-1] if group.endswith("s") else group  # canards -> canard_left, ...
    return [h for h in header if h.startswith(prefix) and h[len(prefix):].startswith(stem)]


def series(rows, columns):
    return [sum(float(r[c]) for c in columns) for r in rows]


class Periodic:
    """A sampled periodic (360 deg) function of the roll angle, linear between samples."""

    def __init__(self, phi, value):
        pairs = sorted((p % 360.0, v) for p, v in zip(phi, value))
        self.phi = [p for p, _ in pairs]
        self.value = [v for _, v in pairs]

    def __call__(self, p):
        p %= 360.0
        phi, value = self.phi, self.value
        n = len(phi)
        # the bracketing samples, wrapping around 360
        lo = max((k for k in range(n) if phi[k] <= p), default=n - 1)
        hi = (lo + 1) % n
        a, b = phi[lo], phi[hi]
        span = (b - a) % 360.0 or 360.0
        w = ((p - a) % 360.0) / span
        return (1 - w) * value[lo] + w * value[hi]


def best_lag(static, phi, dynamic):
    best, lag = math.inf, 0.0
    for k in range(-300, 301):
        d = k / 10
        e = sum((c - static(p - d)) ** 2 for p, c in zip(phi, dynamic))
        if e < best:
            best, lag = e, d
    return lag, math.sqrt(best / len(phi))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="LABEL=forces.csv")
    ap.add_argument("--static", required=True, help="the sequential-static forces.csv")
    ap.add_argument("--from", dest="start", type=float, default=180.0,
                    help="compare the dynamic rows with phi_deg above this (deg)")
    ap.add_argument("--csv")
    ap.add_argument("--png")
    ap.add_argument("--title", default="Rolling loads against sequential-static ones")
    args = ap.parse_args()

    static_rows = read_forces(args.static)
    header = list(static_rows[0].keys())
    static_phi = [float(r["phi_deg"]) for r in static_rows]
    # A revolution at the statics' own spacing (the last sample one spacing short of 360).
    spacing = sorted(b - a for a, b in zip(static_phi, static_phi[1:]))[(len(static_phi) - 1) // 2]
    if max(static_phi) - min(static_phi) + spacing < 359:
        sys.exit(f"roll-lag.py: {args.static}: the static run spans {min(static_phi):.1f} to "
                 f"{max(static_phi):.1f} deg, not a revolution")
    groups = ["total"] + [g for g in ("body", "canards", "tails")
                          if group_columns(header, g, "CN")]
    table = []
    plots = []
    for run in args.runs:
        label, sep, path = run.partition("=")
        if not sep:
            sys.exit(f"roll-lag.py: '{run}' is not LABEL=forces.csv")
        rows = [r for r in read_forces(path) if float(r["phi_deg"]) > args.start]
        if len(rows) < 10:
            sys.exit(f"roll-lag.py: {path}: {len(rows)} rows beyond {args.start} deg, too few")
        phi = [float(r["phi_deg"]) for r in rows]
        for group in groups:
            for coefficient in ("CN", "CY"):
                columns = group_columns(header, group, coefficient)
                static = Periodic(static_phi, series(static_rows, columns))
                dynamic = series(rows, columns)
                lag, rms = best_lag(static, phi, dynamic)
                rms0 = math.sqrt(sum((c - static(p)) ** 2 for p, c in zip(phi, dynamic))
                                 / len(phi))
                static_here = [static(p) for p in phi]
                static_range = max(static_here) - min(static_here)
                dynamic_range = max(dynamic) - min(dynamic)
                table.append({"run": label, "group": group, "coefficient": coefficient,
                              "lag_deg": f"{lag:.1f}",
                              "peak_ratio": f"{dynamic_range / static_range:.4f}",
                              "static_range": f"{static_range:.5f}",
                              "dynamic_range": f"{dynamic_range:.5f}",
                              "rms_unshifted": f"{rms0:.5f}", "rms_shifted": f"{rms:.5f}"})
                if group in ("total", "tails"):
                    plots.append((label, group, coefficient, phi, dynamic, static))

    keys = list(table[0].keys())
    widths = [max(len(k), *(len(row[k]) for row in table)) for k in keys]
    print("  ".join(k.ljust(w) for k, w in zip(keys, widths)))
    for row in table:
        print("  ".join(row[k].ljust(w) for k, w in zip(keys, widths)))
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=keys)
            writer.writeheader()
            writer.writerows(table)
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        panels = [(g, c) for g in ("total", "tails") for c in ("CN", "CY")
                  if any(p[1] == g and p[2] == c for p in plots)]
        fig, axes = plt.subplots(len(panels) // 2, 2, figsize=(11, 3.6 * (len(panels) // 2)),
                                 squeeze=False)
        for ax, (group, coefficient) in zip(axes.flat, panels):
            fine = [k / 2 for k in range(721)]
            static = next(p[5] for p in plots if p[1] == group and p[2] == coefficient)
            ax.plot(fine, [static(p) for p in fine], "k-", lw=1.5, label="sequential static")
            for label, g, c, phi, dynamic, _ in plots:
                if g == group and c == coefficient:
                    ax.plot([p % 360 for p in phi], dynamic, ".", ms=3, label=label)
            ax.set_xlabel("roll angle (deg)")
            ax.set_ylabel(f"{coefficient} ({group})")
            ax.set_xlim(0, 360)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7)
        fig.suptitle(args.title)
        fig.tight_layout()
        fig.savefig(args.png, dpi=110)


if __name__ == "__main__":
    main()
