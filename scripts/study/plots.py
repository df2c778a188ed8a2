"""The rolling-missile report's plots (matplotlib, no display): each function writes one PNG
and returns its path. Inputs are analysis.read_table tables."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"CA": "$C_A$", "CN": "$C_N$", "CY": "$C_Y$", "Cl": "$C_l$", "Cm": "$C_m$",
          "Cn": "$C_n$"}


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _wrapped(phi):
    return [p % 360.0 for p in phi]


def _sorted_by_roll(phi, *columns):
    order = sorted(range(len(phi)), key=lambda i: phi[i] % 360.0)
    return [[phi[i] % 360.0 for i in order]] + [[c[i] for i in order] for c in columns]


def loads_against_roll(path, title, dynamic, static=None, coefficients=("CN", "CY", "Cl", "Cm", "Cn")):
    """The coefficients against the roll angle over the last period: dynamic (line) and the
    sequential statics (markers), with the canard deflection on the first panel."""
    fig, axes = plt.subplots(len(coefficients) + 1, 1, figsize=(7.5, 1.9 * (len(coefficients) + 1)),
                             sharex=True)
    phi = _wrapped(dynamic["phi_deg"])
    axes[0].plot(phi, dynamic["delta_deg"], ".", ms=3, color="tab:gray")
    axes[0].set_ylabel(r"$\delta$ (deg)")
    axes[0].set_title(title)
    for ax, c in zip(axes[1:], coefficients):
        ax.plot(phi, dynamic[c], ".", ms=3, label="dynamic")
        if static is not None:
            sp, sv = _sorted_by_roll(static["phi_deg"], static[c])
            ax.plot(sp, sv, "o-", ms=3.5, lw=0.8, mfc="none", label="sequential static")
        ax.set_ylabel(LABELS[c])
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=8, loc="best")
    axes[-1].set_xlabel(r"roll angle $\phi$ (deg)")
    axes[-1].set_xlim(0, 360)
    axes[-1].set_xticks(range(0, 361, 45))
    return _save(fig, path)


def rosettes(path, panels):
    """Crossflow-force rosettes, C_N against C_Y over a revolution: `panels` is a list of
    (title, [(label, table, style), ...]); the roll-averaged point of each curve is marked."""
    n = len(panels)
    cols = 2
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(9, 4.3 * rows), squeeze=False)
    for ax, (title, curves) in zip(axes.flat, panels):
        for label, table, style in curves:
            cy, cn = list(table["CY"]), list(table["CN"])
            ax.plot(cy + cy[:1], cn + cn[:1], style, ms=3, lw=1, label=label)
            ax.plot([sum(cy) / len(cy)], [sum(cn) / len(cn)], "k+", ms=9)
        ax.axvline(0.0, color="k", lw=0.5)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel(LABELS["CY"])
        ax.set_ylabel(LABELS["CN"])
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    return _save(fig, path)


def rate_sweep(path, points, fits, static_point=None, free_roll=None):
    """Roll-averaged C_l and C_n against p D / (2 V): `points` [(p, {Cl, Cn}, label)], `fits`
    {Cl: fit, Cn: fit} (analysis.linear_fit), the static point at p = 0 and the free-roll
    run's mean rate if given."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, c in zip(axes, ("Cl", "Cn")):
        p = [q for q, _, _ in points]
        ax.plot(p, [a[c] for _, a, _ in points], "o", label="dynamic, roll-averaged")
        for q, a, label in points:
            ax.annotate(label, (q, a[c]), textcoords="offset points", xytext=(4, 4), fontsize=7)
        lo = 0.0
        hi = max(p) * 1.15
        fit = fits[c]
        ax.plot([lo, hi], [fit["intercept"] + fit["slope"] * lo, fit["intercept"] + fit["slope"] * hi],
                "-", lw=1, label=f"fit: slope {fit['slope']:.4g}, $R^2$ {fit['r2']:.4f}")
        if static_point is not None:
            ax.plot([0.0], [static_point[c]], "s", mfc="none", label="static, roll-averaged")
        if free_roll is not None and c == "Cl":
            ax.plot([free_roll[0]], [free_roll[1]], "*", ms=10, label="free roll (1-DOF)")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xlabel(r"$pD/(2V_\infty)$")
        ax.set_ylabel(LABELS[c])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    return _save(fig, path)


def overshoot(path, title, dynamic, static, window, coefficients=("CN", "Cm")):
    """A zoom on the roll angles `window` (deg) where the canards stop: dynamic against
    static, and the deflection."""
    fig, axes = plt.subplots(len(coefficients) + 1, 1, figsize=(7, 2.2 * (len(coefficients) + 1)),
                             sharex=True)
    phi = _wrapped(dynamic["phi_deg"])
    keep = [i for i, p in enumerate(phi) if window[0] <= p <= window[1]]
    axes[0].plot([phi[i] for i in keep], [dynamic["delta_deg"][i] for i in keep], ".-", ms=3,
                 color="tab:gray")
    axes[0].set_ylabel(r"$\delta$ (deg)")
    axes[0].set_title(title)
    sp_all = _sorted_by_roll(static["phi_deg"], *[static[c] for c in coefficients])
    for k, (ax, c) in enumerate(zip(axes[1:], coefficients)):
        ax.plot([phi[i] for i in keep], [dynamic[c][i] for i in keep], ".-", ms=3, label="dynamic")
        sk = [j for j, p in enumerate(sp_all[0]) if window[0] - 10 <= p <= window[1] + 10]
        ax.plot([sp_all[0][j] for j in sk], [sp_all[k + 1][j] for j in sk], "o-", ms=4, lw=0.8,
                mfc="none", label="sequential static")
        ax.set_ylabel(LABELS[c])
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=8)
    axes[-1].set_xlabel(r"roll angle $\phi$ (deg)")
    axes[-1].set_xlim(*window)
    return _save(fig, path)
