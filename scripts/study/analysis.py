"""The numbers of the rolling-missile study, from the solver's tables alone.

Every function takes what the solver wrote (forces.csv of a dual-time run, statics.csv of its
sequential statics: docs/unsteady.md) and returns plain numbers, so that report.py prints them
and tests can recompute them. Coefficients are those of forces.csv: body axes of the
non-rolling frame, moments about the moment centre (half a body length from the nose).
"""
import csv
import math

COEFFICIENTS = ["CA", "CN", "CY", "Cl", "Cm", "Cn"]


def read_table(path):
    """A CSV table as {column: [float, ...]} in file order."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        columns = {name: [] for name in header}
        for row in reader:
            if not row:
                continue
            for name, value in zip(header, row):
                columns[name].append(float(value))
    if not columns or not next(iter(columns.values())):
        raise ValueError(f"{path}: no rows")
    return columns


def read_csv_rows(path):
    """A CSV table as a list of {column: text} rows."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def rows(table):
    return len(next(iter(table.values())))


def mean(values):
    return sum(values) / len(values)


def last_period(table, period_steps):
    """The rows of the table's last whole period (its last `period_steps` rows): the roll
    average of a dual-time run is over its last revolution (or its schedule's period)."""
    n = rows(table)
    if n < period_steps:
        raise ValueError(f"{n} rows: less than one period of {period_steps} steps")
    return {k: v[n - period_steps:] for k, v in table.items()}


def roll_averages(table, names=COEFFICIENTS):
    """Means of `names` over the table's rows: equally spaced samples of a period (a dual-time
    run's last period, or the statics every k steps of one), for which the mean is the
    periodic trapezoid rule."""
    return {c: mean(table[c]) for c in names}


def period_change(table, period_steps, skip_steps=0):
    """The largest change of any coefficient between the last period and the one before, over
    the rows after the first `skip_steps` of the earlier period (the start from the freestream
    disturbs the first steps only): how periodic the run is."""
    n = rows(table)
    if n < 2 * period_steps:
        return math.nan
    worst = 0.0
    for c in COEFFICIENTS:
        v = table[c]
        for i in range(n - period_steps + skip_steps, n):
            worst = max(worst, abs(v[i] - v[i - period_steps]))
    return worst


def free_roll_rate(table, revolutions):
    """The settled rate of a free-roll run (forces.csv with phi_deg and time in seconds): the
    mean rate (revolutions / time) over its last `revolutions` whole revolutions of roll, the
    same over the revolution before them (is it settled?), the ripple (max - min of
    roll_rate_hz) in the window, and the window's rows."""
    phi, t = table["phi_deg"], table["time"]
    end = len(phi) - 1

    def first_row_after(angle):
        return next(i for i in range(len(phi)) if phi[i] >= angle)

    if phi[end] - phi[0] < 360.0 * (revolutions + 1):
        raise ValueError(f"the free roll turned {phi[end] - phi[0]:.0f} deg: less than "
                         f"{revolutions + 1} revolutions")
    start = first_row_after(phi[end] - 360.0 * revolutions)
    before = first_row_after(phi[start] - 360.0)

    def rate(a, b):
        return (phi[b] - phi[a]) / 360.0 / (t[b] - t[a])

    window = {k: v[start:] for k, v in table.items()}
    ripple = max(window["roll_rate_hz"]) - min(window["roll_rate_hz"])
    return {"rate_hz": rate(start, end), "previous_rate_hz": rate(before, start),
            "ripple_hz": ripple, "first_step": int(table["step"][start]), "rows": window}


def linear_fit(x, y):
    """Least-squares y = a + b x: {slope, intercept, r2, slope_error, intercept_error} (standard
    errors from the residual variance, n - 2 degrees of freedom; nan with 2 points)."""
    n = len(x)
    if n < 2 or n != len(y):
        raise ValueError("linear_fit needs at least two (x, y) pairs")
    mx, my = mean(x), mean(y)
    sxx = sum((a - mx) ** 2 for a in x)
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    slope = sxy / sxx
    intercept = my - slope * mx
    residual = sum((b - intercept - slope * a) ** 2 for a, b in zip(x, y))
    total = sum((b - my) ** 2 for b in y)
    r2 = 1.0 - residual / total if total > 0 else 1.0
    if n > 2:
        s2 = residual / (n - 2)
        slope_error = math.sqrt(s2 / sxx)
        intercept_error = math.sqrt(s2 * (1.0 / n + mx * mx / sxx))
    else:
        slope_error = intercept_error = math.nan
    return {"slope": slope, "intercept": intercept, "r2": r2, "slope_error": slope_error,
            "intercept_error": intercept_error}


def reduced_roll_rate(frequency_hz, reference_time_s):
    """p D / (2 V_inf) of a roll at `frequency_hz` (p = 2 pi f; D / V_inf = reference_time_s)."""
    return math.pi * frequency_hz * reference_time_s


def damping_derivatives(frequencies_hz, averages, reference_time_s):
    """C_lp and C_np: the slopes of the roll-averaged C_l and C_n against p D / (2 V), with the
    fits, and the free-roll rate where the fitted C_l is zero (Hz)."""
    p = [reduced_roll_rate(f, reference_time_s) for f in frequencies_hz]
    out = {}
    for c in ("Cl", "Cn"):
        out[c] = linear_fit(p, [a[c] for a in averages])
    fit = out["Cl"]
    zero_p = -fit["intercept"] / fit["slope"] if fit["slope"] != 0 else math.nan
    out["free_roll_hz"] = zero_p / (math.pi * reference_time_s)
    return out


def periodic_interpolate(phi, value, at):
    """A sampled periodic (360 deg) function at angle `at`, linear between samples."""
    pairs = sorted((p % 360.0, v) for p, v in zip(phi, value))
    xs = [p for p, _ in pairs]
    vs = [v for _, v in pairs]
    a = at % 360.0
    for i in range(len(xs)):
        x0, v0 = xs[i - 1], vs[i - 1]
        x1, v1 = xs[i], vs[i]
        if i == 0:
            x0 -= 360.0
            if a > xs[-1]:
                a -= 360.0
        if x0 <= a <= x1:
            return v0 + (v1 - v0) * (a - x0) / (x1 - x0) if x1 > x0 else v1
    return vs[-1]


def overshoot(dynamic, static, coefficient, from_deg, to_deg, ramp_deg):
    """Where the canards stop abruptly (at `from_deg`, after a ramp of `ramp_deg` of roll): how
    far the dynamic `coefficient` goes beyond the static one in the direction the static one
    moved over the ramp, over the dynamic rows with roll angle (mod 360) in [from_deg, to_deg],
    the statics interpolated periodically. Returns {phi_deg, difference (dynamic - static
    there), beyond (the largest direction x difference: > 0 an overshoot, < 0 the dynamic
    still behind the static everywhere), direction (+1 or -1), static, dynamic, static_range
    (the static coefficient's range over the revolution, the scale)}."""
    before = periodic_interpolate(static["phi_deg"], static[coefficient], from_deg - ramp_deg)
    after = periodic_interpolate(static["phi_deg"], static[coefficient], from_deg)
    direction = 1.0 if after >= before else -1.0
    best = None
    for phi, value in zip(dynamic["phi_deg"], dynamic[coefficient]):
        a = phi % 360.0
        if not from_deg <= a <= to_deg:
            continue
        s = periodic_interpolate(static["phi_deg"], static[coefficient], a)
        d = value - s
        if best is None or direction * d > best["beyond"]:
            best = {"phi_deg": a, "difference": d, "beyond": direction * d, "static": s,
                    "dynamic": value}
    if best is None:
        raise ValueError(f"no dynamic row in [{from_deg}, {to_deg}] deg")
    best["direction"] = direction
    best["static_range"] = max(static[coefficient]) - min(static[coefficient])
    return best


def canard_stops(phi, delta, tolerance=1e-6):
    """Roll angles (mod 360) where the canards come to rest after travelling: the first sample
    of each hold that follows a ramp."""
    stops = []
    for i in range(1, len(delta) - 1):
        moving_before = abs(delta[i] - delta[i - 1]) > tolerance
        still_after = abs(delta[i + 1] - delta[i]) <= tolerance
        if moving_before and still_after:
            stops.append(phi[i] % 360.0)
    return stops


def relative_difference(a, b):
    """|a - b| / |b| (b the static reference)."""
    return abs(a - b) / abs(b) if b != 0 else math.inf
