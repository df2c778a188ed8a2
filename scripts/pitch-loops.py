#!/usr/bin/python3
"""Normal-force loops of pitching-airfoil runs (solver forces.csv files), compared at equal phase.

    scripts/pitch-loops.py --steps-per-cycle 72 --cycle 3 [--png loops.png] [--csv table.csv] \\
        LABEL=out/solve/forces.csv[:STEPS_PER_CYCLE] ...

Takes cycle `--cycle` (1-based) of every run: the rows of steps (cycle - 1) N + 1 .. cycle N,
N the run's steps a cycle (after the colon, else --steps-per-cycle). Every run's CN is
interpolated (periodic, linear in phase) at the first run's phases; prints, per run, the
largest |CN - CN_first| over the cycle and the phase where it occurs, and the mean CN, and
writes them to --csv. With --png (needs matplotlib) plots CN(alpha) of every run.
A run with fewer steps than the cycle asks for is an error.
"""
import argparse
import csv
import math
import sys


def read_cycle(path, steps_per_cycle, cycle):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    first = (cycle - 1) * steps_per_cycle + 1
    last = cycle * steps_per_cycle
    chosen = [r for r in rows if first <= int(r["step"]) <= last]
    if len(chosen) != steps_per_cycle:
        sys.exit(f"pitch-loops.py: {path}: cycle {cycle} needs steps {first}..{last}, "
                 f"found {len(chosen)} of them")
    # Phase of step s: 2 pi s / N (step 0 is phase 0; the motion is mean + amp sin(phase)).
    phase = [2 * math.pi * (int(r["step"]) - (cycle - 1) * steps_per_cycle) / steps_per_cycle
             for r in chosen]
    return phase, [float(r["alpha_deg"]) for r in chosen], [float(r["CN"]) for r in chosen]


def periodic_interpolate(phase, value, at):
    """Linear interpolation of a periodic sampled function (phases in (0, 2 pi]) at `at`."""
    n = len(phase)
    step = 2 * math.pi / n
    out = []
    for p in at:
        x = (p % (2 * math.pi)) / step  # sample k sits at x = k + 1 (phase (k + 1) step)
        k = int(math.floor(x)) - 1
        w = x - math.floor(x)
        a = value[k % n]
        b = value[(k + 1) % n]
        out.append((1 - w) * a + w * b)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="LABEL=forces.csv[:STEPS_PER_CYCLE]")
    ap.add_argument("--steps-per-cycle", type=int, required=True)
    ap.add_argument("--cycle", type=int, default=3)
    ap.add_argument("--png")
    ap.add_argument("--csv")
    ap.add_argument("--title", default="CN(alpha) loops")
    args = ap.parse_args()

    runs = []
    for spec in args.runs:
        if "=" not in spec:
            sys.exit(f"pitch-loops.py: {spec}: expected LABEL=forces.csv[:STEPS]")
        label, rest = spec.split("=", 1)
        path, n = rest, args.steps_per_cycle
        if ":" in rest:
            path, count = rest.rsplit(":", 1)
            n = int(count)
        runs.append((label, path, n) + read_cycle(path, n, args.cycle))

    _, _, _, phase0, _, cn0 = runs[0]
    table = []
    for label, path, n, phase, alpha, cn in runs:
        at = periodic_interpolate(phase, cn, phase0)
        diffs = [abs(a - b) for a, b in zip(at, cn0)]
        worst = max(range(len(diffs)), key=lambda i: diffs[i])
        row = {"run": label, "steps_per_cycle": n, "mean_CN": sum(cn) / len(cn),
               "max_abs_dCN": diffs[worst], "at_phase_deg": math.degrees(phase0[worst]),
               "CN_min": min(cn), "CN_max": max(cn)}
        table.append(row)
        print(f"{label:>24}: N {n:4d}  mean CN {row['mean_CN']:+.5f}  CN {row['CN_min']:+.4f} "
              f"to {row['CN_max']:+.4f}  max |CN - {runs[0][0]}| {row['max_abs_dCN']:.5f} "
              f"at phase {row['at_phase_deg']:.0f} deg")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
            w.writeheader()
            w.writerows(table)
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.8))
        for label, path, n, phase, alpha, cn in runs:
            ax.plot(alpha + alpha[:1], cn + cn[:1], marker="." if n <= 72 else None, lw=1.2,
                    label=f"{label} ({n} steps a cycle)")
        ax.set_xlabel("alpha (deg)")
        ax.set_ylabel("CN")
        ax.set_title(args.title)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.png, dpi=130)


if __name__ == "__main__":
    main()
