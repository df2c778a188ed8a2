#!/usr/bin/python3
"""The rolling-missile study's report, built from the runs' outputs alone.

    report.py STUDY REPORT

STUDY is out/PRESET of cases/rolling-missile (runs.json lists the runs; every run's
pipeline is in STUDY/RUN/out), REPORT the report folder (pictures.json there, from
pictures.py). Writes REPORT/report.md and report.html (the same content), the plots (PNG),
and tables.json: every table's numbers as printed, and the inputs they came from, for the test
that recomputes them (tests/study/check_report.py).

Our numbers sit beside the paper's (../shared/reference/rolling-missile.md, Tables 1 and 2);
the reconstructed RM-1 differs from the paper's airframe (nose, schedules), so they compare in
kind: signs, orderings, magnitudes.
"""
import html
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analysis  # noqa: E402
import plots  # noqa: E402

# The method paper's Table 1 (roll-averaged; moment centre at L/2; M 1.6, alpha 3): None where
# it gives no value.
PAPER_TABLE_1 = {
    "static, 8.75 Hz, schedule 0": [0.95, 0.37, 0.0015, None, None, None],
    "dynamic, 8.75 Hz, schedule 0": [0.95, 0.38, -0.035, 0.013, 0.18, -0.011],
    "dynamic, 17.5 Hz, schedule 0": [0.95, 0.38, -0.035, -0.020, 0.19, -0.25],
    "static, 8.75 Hz, schedule 1": [0.97, 0.62, 0.049, None, None, None],
    "dynamic, 8.75 Hz, schedule 1": [0.97, 0.62, 0.026, 0.013, 2.5, 0.38],
}
# Table 2, the experiment's 18 Hz schedule: C_N, C_Y, C_l, C_m, C_n.
PAPER_TABLE_2_COMPUTED = [0.55, 0.20, -0.034, -0.48, 1.46]
PAPER_TABLE_2_EXPERIMENT = ["0.45-0.61", "0.15-0.20", "-0.036-0.019", "-1.5-0.40", "0.93-1.5"]
C = analysis.COEFFICIENTS
TRAVEL_TIME_S = 1.0 / 150.0  # the canard actuator's full travel (study.toml)


class Document:
    """Headings, paragraphs, tables and images, written as Markdown and as HTML."""

    def __init__(self):
        self.blocks = []

    def heading(self, level, text):
        self.blocks.append(("h", level, text))

    def paragraph(self, text):
        self.blocks.append(("p", text))

    def table(self, header, rows):
        self.blocks.append(("t", header, rows))

    def image(self, file, caption):
        self.blocks.append(("i", file, caption))

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2])
            elif b[0] == "p":
                out.append(b[1])
            elif b[0] == "t":
                out.append("| " + " | ".join(b[1]) + " |")
                out.append("| " + " | ".join("---" for _ in b[1]) + " |")
                out.extend("| " + " | ".join(r) + " |" for r in b[2])
            else:
                out.append(f"![{b[2]}]({b[1]})\n\n*{b[2]}*")
            out.append("")
        return "\n".join(out)

    def html(self, title):
        out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
               "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}"
               "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;"
               "padding:3px 8px;text-align:right}img{max-width:100%}</style></head><body>"]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{html.escape(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                text = html.escape(b[1])
                text = re.sub(r"`([^`]*)`", r"<code>\1</code>", text)
                text = re.sub(r"\*\*([^*]*)\*\*", r"<b>\1</b>", text)
                out.append(f"<p>{text}</p>")
            elif b[0] == "t":
                out.append("<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in b[1]) + "</tr>")
                out.extend("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in b[2])
                out.append("</table>")
            else:
                out.append(f"<figure><img src='{html.escape(b[1])}' alt='{html.escape(b[2])}'>"
                           f"<figcaption>{html.escape(b[2])}</figcaption></figure>")
        out.append("</body></html>")
        return "\n".join(out)


def fmt(v, digits=4):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.{digits}g}" if abs(v) >= 1e-3 or v == 0 else f"{v:.2e}"


class Run:
    """One run's tables: the dual-time forces, steps and (if any) statics."""

    def __init__(self, study, meta):
        self.meta = meta
        self.name = meta["name"]
        self.title = meta["title"]
        self.folder = os.path.join(study, self.name, "out")
        self.forces_path = os.path.join(self.folder, "solve", "forces.csv")
        self.forces = analysis.read_table(self.forces_path)
        self.steps = analysis.read_table(os.path.join(self.folder, "solve", "steps.csv"))
        self.free_roll = meta.get("free_roll")
        if self.free_roll:
            # A free roll has no period in steps: its last whole revolutions of roll angle.
            self.period = None
            self.settled = analysis.free_roll_rate(self.forces, self.free_roll["average_revolutions"])
            self.last = self.settled["rows"]
        else:
            self.period = meta["steps_per_revolution"] * meta["period_revolutions"]
            self.last = analysis.last_period(self.forces, self.period)
        self.averages = analysis.roll_averages(self.last)
        self.statics_path = os.path.join(self.folder, "statics.csv")
        self.statics = analysis.read_table(self.statics_path) if meta["statics"] else None
        self.static_averages = analysis.roll_averages(self.statics) if self.statics else None
        self.cells = cells_of(os.path.join(self.folder, "logs", "solve.log"))

    def figures(self):
        s = self.steps
        return {"cells": self.cells, "steps": analysis.rows(s),
                "inner_cycles": analysis.mean(s["inner_cycles"]),
                "seconds_per_step": analysis.mean(s["wall_s"]), "wall_s": sum(s["wall_s"]),
                "period_change": math.nan if self.period is None else analysis.period_change(
                    self.forces, self.period, skip_steps=max(1, self.period // 10))}

    def static_figures(self):
        if not self.statics:
            return None
        return {"solves": analysis.rows(self.statics), "cycles": analysis.mean(self.statics["cycles"]),
                "fewest_orders": min(self.statics["orders"]), "wall_s": sum(self.statics["wall_s"])}


def cells_of(log):
    with open(log) as f:
        for line in f:
            m = re.search(r"solver: (\d+) cells", line)
            if m:
                return int(m.group(1))
    return None


def table_one(doc, runs, tables):
    rows_spec = [
        ("static, 8.75 Hz, schedule 0", "schedule0-8.75hz", "static"),
        ("dynamic, 8.75 Hz, schedule 0", "schedule0-8.75hz", "dynamic"),
        ("dynamic, 17.5 Hz, schedule 0", "schedule0-17.5hz-every-second", "dynamic"),
        ("dynamic, 17.5 Hz, schedule 0", "schedule0-17.5hz-every", "dynamic"),
        ("static, 8.75 Hz, schedule 1", "schedule1-8.75hz", "static"),
        ("dynamic, 8.75 Hz, schedule 1", "schedule1-8.75hz", "dynamic"),
    ]
    rows, data = [], []
    for case, name, kind in rows_spec:
        run = runs[name]
        ours = run.static_averages if kind == "static" else run.averages
        paper = PAPER_TABLE_1[case]
        cells = []
        for c, p in zip(C, paper):
            v = ours[c]
            cells.append(f"{fmt(v)} ({fmt(p, 3)}, {'-' if p is None else f'{v - p:+.3g}'})")
        label = case if "17.5" not in case else f"{case} ({'events every second revolution' if 'second' in name else 'events every revolution'})"
        rows.append([label] + cells)
        data.append({"case": label, "run": name, "kind": kind,
                     "source": run.statics_path if kind == "static" else run.forces_path,
                     "rows": "all" if kind == "static" else f"last {run.period}",
                     "ours": [ours[c] for c in C], "paper": paper})
    doc.table(["case"] + [f"{c} ours (paper, difference)" for c in C], rows)
    tables["table_1"] = data


def static_against_dynamic(doc, runs, tables):
    rows, data = [], []
    for name in ("schedule0-8.75hz", "schedule1-8.75hz"):
        r = runs[name]
        dn = analysis.relative_difference(r.averages["CN"], r.static_averages["CN"])
        da = analysis.relative_difference(r.averages["CA"], r.static_averages["CA"])
        rows.append([r.title, fmt(r.static_averages["CN"]), fmt(r.averages["CN"]), f"{100 * dn:.2f}%",
                     "yes" if dn <= 0.03 else "no", fmt(r.static_averages["CA"]), fmt(r.averages["CA"]),
                     f"{100 * da:.2f}%", "yes" if da <= 0.01 else "no"])
        data.append({"run": name, "CN_static": r.static_averages["CN"], "CN_dynamic": r.averages["CN"],
                     "CN_relative": dn, "CA_static": r.static_averages["CA"], "CA_dynamic": r.averages["CA"],
                     "CA_relative": da})
    doc.table(["run", "C_N static", "C_N dynamic", "difference", "within 3%", "C_A static",
               "C_A dynamic", "difference", "within 1%"], rows)
    tables["static_against_dynamic"] = data
    # The ordering and signs of the small coefficients between the cases of Table 1.
    sentences = []
    for c in ("CY", "Cl", "Cn"):
        ours = {k: v for k, v in (("static 0", runs["schedule0-8.75hz"].static_averages[c]),
                                  ("dynamic 0", runs["schedule0-8.75hz"].averages[c]),
                                  ("static 1", runs["schedule1-8.75hz"].static_averages[c]),
                                  ("dynamic 1", runs["schedule1-8.75hz"].averages[c]))}
        paper = {"static 0": PAPER_TABLE_1["static, 8.75 Hz, schedule 0"][C.index(c)],
                 "dynamic 0": PAPER_TABLE_1["dynamic, 8.75 Hz, schedule 0"][C.index(c)],
                 "static 1": PAPER_TABLE_1["static, 8.75 Hz, schedule 1"][C.index(c)],
                 "dynamic 1": PAPER_TABLE_1["dynamic, 8.75 Hz, schedule 1"][C.index(c)]}
        signs = ", ".join(f"{k} {fmt(v)} ({'paper ' + fmt(paper[k], 3) if paper[k] is not None else 'paper -'})"
                          for k, v in ours.items())
        same = [k for k in ours if paper[k] is not None and math.copysign(1, ours[k]) == math.copysign(1, paper[k])]
        given = [k for k in ours if paper[k] is not None]
        sentences.append(f"**{c}**: {signs}. Same sign as the paper in {len(same)} of {len(given)} cases"
                         f"{'' if len(same) == len(given) else ' (' + ', '.join(k for k in given if k not in same) + ' differ)'}.")
    # The orderings the paper's Table 1 shows: dynamic against static C_Y (both schedules), and
    # schedule 0 from 8.75 to 17.5 Hz (C_l falls with the roll rate, C_n grows in size).
    s0, s1 = runs["schedule0-8.75hz"], runs["schedule1-8.75hz"]
    p1 = PAPER_TABLE_1
    for name, run, ps, pd in (("schedule 0", s0, p1["static, 8.75 Hz, schedule 0"], p1["dynamic, 8.75 Hz, schedule 0"]),
                              ("schedule 1", s1, p1["static, 8.75 Hz, schedule 1"], p1["dynamic, 8.75 Hz, schedule 1"])):
        ours = run.averages["CY"] - run.static_averages["CY"]
        paper = pd[2] - ps[2]
        sentences.append(f"**C_Y, dynamic minus static, {name}**: ours {ours:+.4f}, the paper's {paper:+.4f}: "
                         f"{'the same' if ours * paper > 0 else 'the opposite'} direction.")
    for c, word in (("Cl", "C_l"), ("Cn", "C_n")):
        base = s0.averages[c]
        paper = p1["dynamic, 17.5 Hz, schedule 0"][C.index(c)] - p1["dynamic, 8.75 Hz, schedule 0"][C.index(c)]
        parts = []
        for label, name in (("events every second revolution", "schedule0-17.5hz-every-second"),
                            ("every revolution", "schedule0-17.5hz-every")):
            parts.append(f"{runs[name].averages[c] - base:+.4f} ({label})")
        sentences.append(f"**{word}, schedule 0 from 8.75 to 17.5 Hz**: ours changes by {' and '.join(parts)}, "
                         f"the paper's by {paper:+.4f}.")
    for s in sentences:
        doc.paragraph(s)


def table_two(doc, runs, tables):
    r = runs["yaw-18hz"]
    names = ["CN", "CY", "Cl", "Cm", "Cn"]
    doc.table(["values"] + names,
              [["experiment (paper's ref. 14)"] + PAPER_TABLE_2_EXPERIMENT,
               ["computed (paper)"] + [fmt(v, 3) for v in PAPER_TABLE_2_COMPUTED],
               ["computed (ours, reconstructed schedule)"] + [fmt(r.averages[c]) for c in names]])
    tables["table_2"] = {"run": r.name, "source": r.forces_path, "rows": f"last {r.period}",
                         "ours": [r.averages[c] for c in names], "names": names}


def rate_sweep(doc, runs, report, tables, reference_time_s):
    sweep = sorted((r for r in runs.values() if "rate_sweep" in r.meta["roles"]),
                   key=lambda r: r.meta["frequency_hz"])
    f = [r.meta["frequency_hz"] for r in sweep]
    fit = analysis.damping_derivatives(f, [r.averages for r in sweep], reference_time_s)
    static = next((r.static_averages for r in sweep if r.static_averages), None)
    points = [(analysis.reduced_roll_rate(r.meta["frequency_hz"], reference_time_s), r.averages,
               f"{r.meta['frequency_hz']:g} Hz") for r in sweep]
    free = next((r for r in runs.values() if r.free_roll), None)
    free_point = None
    if free:
        free_point = (analysis.reduced_roll_rate(free.settled["rate_hz"], reference_time_s),
                      free.averages["Cl"])
    path = plots.rate_sweep(os.path.join(report, "rate_sweep.png"), points,
                            {"Cl": fit["Cl"], "Cn": fit["Cn"]}, static_point=static,
                            free_roll=free_point)
    rows = [[f"{r.meta['frequency_hz']:g}", fmt(p), fmt(r.averages["Cl"]), fmt(r.averages["Cn"])]
            for r, (p, _, _) in zip(sweep, points)]
    doc.table(["roll rate (Hz)", "pD/(2V)", "C_l (roll-averaged)", "C_n (roll-averaged)"], rows)
    doc.table(["derivative", "value", "standard error", "R^2"],
              [["C_lp = dC_l / d(pD/2V)", fmt(fit["Cl"]["slope"]), fmt(fit["Cl"]["slope_error"]), f"{fit['Cl']['r2']:.5f}"],
               ["C_np = dC_n / d(pD/2V)", fmt(fit["Cn"]["slope"]), fmt(fit["Cn"]["slope_error"]), f"{fit['Cn']['r2']:.5f}"]])
    linear = all(fit[c]["r2"] > 0.99 for c in ("Cl", "Cn"))
    doc.paragraph(f"The free-roll rate, where the fitted C_l is zero: **{fit['free_roll_hz']:.2f} Hz** "
                  f"(the paper: 10-15 Hz, from the fin cant). C_l and C_n are "
                  f"{'linear in the roll rate (R^2 > 0.99 for both)' if linear else 'not both linear within R^2 > 0.99 over the rates run'}.")
    if free:
        st = free.settled
        difference = (st["rate_hz"] - fit["free_roll_hz"]) / fit["free_roll_hz"]
        doc.table(["1-DOF free roll", "value"],
                  [["start", f"{free.meta['frequency_hz']:g} Hz, inertia_nd {free.free_roll['inertia_nd']:g}"],
                   ["mean rate over its last " f"{free.free_roll['average_revolutions']} revolutions", f"{st['rate_hz']:.3f} Hz"],
                   ["the revolution before", f"{st['previous_rate_hz']:.3f} Hz"],
                   ["rate ripple in that window (max - min)", f"{st['ripple_hz']:.3f} Hz"],
                   ["mean C_l in that window", fmt(free.averages["Cl"])],
                   ["the fit's zero crossing", f"{fit['free_roll_hz']:.3f} Hz"],
                   ["difference", f"{100 * difference:+.2f}% ({'within' if abs(difference) <= 0.02 else 'outside'} 2%)"]])
        tables["free_roll"] = {"run": free.name, "source": free.forces_path, **{k: v for k, v in st.items() if k != "rows"},
                               "fit_zero_hz": fit["free_roll_hz"], "relative_difference": difference}
    doc.image(os.path.basename(path), "Roll-averaged C_l and C_n against the roll rate, canards "
              "fixed at 0, with the linear fits; the square is the sequential statics' average (p = 0)"
              f"{', the star the free-roll run' if free else ''}.")
    tables["rate_sweep"] = {"runs": [r.name for r in sweep], "frequency_hz": f,
                            "sources": [r.forces_path for r in sweep],
                            "periods": [r.period for r in sweep],
                            "Cl": [r.averages["Cl"] for r in sweep], "Cn": [r.averages["Cn"] for r in sweep],
                            "fit": fit, "reference_time_s": reference_time_s}


def overshoot(doc, runs, report, tables):
    r = runs["schedule0-8.75hz"]
    stops = analysis.canard_stops(r.last["phi_deg"], r.last["delta_deg"])
    if not stops:
        doc.paragraph("No canard stop found in schedule 0's last revolution.")
        return
    stop = min(stops, key=lambda s: abs(s - 290.0))
    window = (stop - 30.0, stop + 60.0)
    ramp = 360.0 * r.meta["frequency_hz"] * TRAVEL_TIME_S  # a full travel, in degrees of roll
    found = {c: analysis.overshoot(r.last, r.statics, c, stop, stop + 45.0, ramp) for c in ("CN", "Cm")}
    path = plots.overshoot(os.path.join(report, "overshoot.png"),
                           f"Schedule 0, 8.75 Hz: the canards stop at {stop:.0f} deg", r.last, r.statics, window)
    doc.paragraph(f"Over the {ramp:.0f} deg of roll before the stop the static loads move one way; "
                  "'beyond' is how far the dynamic ones go past the static ones that way in the 45 deg "
                  "after the stop (> 0: an overshoot; < 0: still short of them), at its largest.")
    doc.table(["coefficient", "static moves", "beyond (largest)", "at roll (deg)",
               "dynamic - static there", "static there", "static range over the revolution",
               "beyond / range"],
              [[c, "up" if o["direction"] > 0 else "down", f"{o['beyond']:+.4g}", f"{o['phi_deg']:.0f}",
                f"{o['difference']:+.4g}", fmt(o["static"]), fmt(o["static_range"]),
                f"{100 * o['beyond'] / o['static_range']:+.1f}%"]
               for c, o in found.items()])
    doc.image(os.path.basename(path), f"Schedule 0 at 8.75 Hz around the canards' stop at {stop:.0f} deg "
              f"(-15 deg reached): dynamic against sequential-static C_N and C_m.")
    tables["overshoot"] = {"run": r.name, "stop_deg": stop, "stops": stops,
                           **{c: o for c, o in found.items()}}


def time_step_study(doc, runs, report, tables):
    study = sorted((r for r in runs.values() if "time_step_study" in r.meta["roles"]),
                   key=lambda r: r.meta["steps_per_revolution"])
    with_statics = next(r for r in study if r.statics)
    csv_path = os.path.join(report, "time_step_study.csv")
    png_path = os.path.join(report, "time_step_study.png")
    labels = [f"{360.0 / r.meta['steps_per_revolution']:.3g}deg={r.forces_path}" for r in study]
    # Every run's second revolution against the statics (roll-lag.py: the shift and peak ratio).
    subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "roll-lag.py"),
                    "--static", with_statics.statics_path, "--from", "360", "--csv", csv_path,
                    "--png", png_path, "--title", f"{study[0].meta['title'].split(',')[0]}: time-step study"]
                   + labels, check=True, stdout=subprocess.DEVNULL)
    lag = analysis.read_csv_rows(csv_path)
    rows = [[row["run"], row["group"], row["coefficient"], f"{float(row['lag_deg']):+.1f}",
             f"{float(row['peak_ratio']):.3f}"] for row in lag if row["group"] in ("total", "tails", "canards")]
    doc.table(["degrees a step", "group", "coefficient", "shift (deg; + is a lag)", "peak ratio"], rows)
    doc.image(os.path.basename(png_path), "The fixed-canard (15 deg) run at 8.75 Hz at several time "
              "steps against its sequential statics: the paper's Fig. 9 (C_N, C_Y of the total and the tails).")
    tables["time_step_study"] = {"runs": [r.name for r in study], "csv": csv_path}


def rosettes(doc, runs, report, tables):
    def dyn(name, label, style="-"):
        return (label, runs[name].last, style)

    def sta(name, label):
        return (label, runs[name].statics, "o--")

    fixed15 = next(r.name for r in runs.values() if "time_step_study" in r.meta["roles"] and r.statics)
    panels = [("Fixed canards", [dyn("fixed0-9hz", "0 deg, 9 Hz"), sta("fixed0-9hz", "0 deg, static"),
                                 dyn(fixed15, "15 deg, 8.75 Hz"), sta(fixed15, "15 deg, static")]),
              ("Schedule 0, 8.75 Hz", [dyn("schedule0-8.75hz", "dynamic"), sta("schedule0-8.75hz", "static")]),
              ("Schedule 1, 8.75 Hz", [dyn("schedule1-8.75hz", "dynamic"), sta("schedule1-8.75hz", "static")]),
              ("Schedule 0: roll rates", [dyn("schedule0-8.75hz", "8.75 Hz"),
                                          dyn("schedule0-17.5hz-every-second", "17.5 Hz, every 2nd rev."),
                                          dyn("schedule0-17.5hz-every", "17.5 Hz, every rev.")]),
              ("Yaw schedule, 18 Hz", [dyn("yaw-18hz", "dynamic")])]
    path = plots.rosettes(os.path.join(report, "rosettes.png"), panels)
    rows, data = [], []
    for name, label in (("fixed0-9hz", "canards 0, 9 Hz"), (fixed15, "canards 15, 8.75 Hz"),
                        ("schedule0-8.75hz", "schedule 0, 8.75 Hz"), ("schedule1-8.75hz", "schedule 1, 8.75 Hz")):
        t = runs[name].last
        cy0, cn0 = analysis.mean(t["CY"]), analysis.mean(t["CN"])
        radius = [math.hypot(y - cy0, n - cn0) for y, n in zip(t["CY"], t["CN"])]
        rows.append([label, fmt(cy0), fmt(cn0), fmt(min(radius)), fmt(max(radius)),
                     f"{min(radius) / max(radius):.3f}"])
        data.append({"run": name, "CY_mean": cy0, "CN_mean": cn0, "radius_min": min(radius),
                     "radius_max": max(radius)})
    doc.table(["run (dynamic, last revolution)", "C_Y mean", "C_N mean", "smallest radius",
               "largest radius", "smallest / largest (1: a circle)"], rows)
    doc.image(os.path.basename(path), "Crossflow-force rosettes: C_N against C_Y over a revolution "
              "(+: the roll average). With fixed canards the paper finds a circle, enlarged by the "
              "deflection; dithering favours a region, symmetric about the vertical for schedule 0.")
    tables["rosettes"] = data


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    study, report = argv[1:]
    with open(os.path.join(study, "runs.json")) as f:
        listing = json.load(f)
    runs = {m["name"]: Run(study, m) for m in listing["runs"]}
    os.makedirs(report, exist_ok=True)
    tables = {"preset": listing["preset"]}
    doc = Document()
    doc.heading(1, f"RM-1 rolling-missile study, preset {listing['preset']}")
    doc.paragraph(f"{listing['description']}. M 1.6, alpha 3 deg, inviscid; moment centre half a body "
                  "length from the nose; coefficients in the non-rolling body frame (D, pi D^2/4). "
                  "Built by `make -C cases/rolling-missile report PRESET="
                  f"{listing['preset']}` from the runs' outputs alone (docs/study.md).")

    doc.heading(2, "Roll-averaged loads (the paper's Table 1)")
    doc.paragraph("Each cell: ours (the paper's, ours minus the paper's). Dynamic: the mean over the "
                  "last period of the run; static: the mean of the sequential statics, equally spaced "
                  "over a revolution. The paper's RM-1 differs from our reconstruction (nose shape, "
                  "schedules): compare in kind.")
    table_one(doc, runs, tables)
    doc.heading(3, "Static against dynamic at 8.75 Hz")
    static_against_dynamic(doc, runs, tables)

    doc.heading(2, "Loads through the roll cycle")
    for name in ("schedule0-8.75hz", "schedule1-8.75hz", "schedule0-17.5hz-every-second",
                 "schedule0-17.5hz-every", "yaw-18hz"):
        r = runs[name]
        path = plots.loads_against_roll(os.path.join(report, f"loads_{name}.png"), r.title, r.last, r.statics)
        doc.image(os.path.basename(path), f"{r.title}: the loads and the canard deflection over the "
                  f"last period{', dynamic against sequential static' if r.statics else ''}.")

    doc.heading(2, "Overshoot where the canards stop")
    overshoot(doc, runs, report, tables)

    doc.heading(2, "Crossflow rosettes")
    rosettes(doc, runs, report, tables)

    doc.heading(2, "Yaw manoeuvre at 18 Hz (the paper's Table 2)")
    doc.paragraph("The experiment's schedule is reconstructed (study.toml): the canards push along "
                  "azimuth 60 deg (toward +y and +z), switching half a travel early.")
    table_two(doc, runs, tables)

    doc.heading(2, "Damping derivatives and free roll")
    rate_sweep(doc, runs, report, tables, listing["reference_time_s"])

    doc.heading(2, "Time-step study of the fixed-canard run (the paper's Fig. 9)")
    time_step_study(doc, runs, report, tables)

    doc.heading(2, "Pictures")
    pictures_file = os.path.join(report, "pictures.json")
    if os.path.exists(pictures_file):
        with open(pictures_file) as f:
            pictures = json.load(f)
        for p in pictures["pictures"]:
            doc.image(p["file"], p["caption"] + (f" Animated: {p['gif']}; frames in animation/."
                                                 if p.get("gif") else ""))
        tables["pictures"] = pictures
    else:
        doc.paragraph("No pictures: pictures.json is missing (run pictures.py).")

    doc.heading(2, "Meshes and runs")
    rows, figures = [], {}
    for r in runs.values():
        fig = r.figures()
        figures[r.name] = {"dynamic": fig, "statics": r.static_figures()}
        rows.append([r.name, str(fig["cells"]), str(fig["steps"]), f"{fig['inner_cycles']:.1f}",
                     f"{fig['seconds_per_step']:.2f}", f"{fig['wall_s']:.0f}", fmt(fig["period_change"], 3)])
    doc.table(["run", "cells", "steps", "inner cycles a step", "s a step", "wall (s)",
               "largest change from the period before"], rows)
    srows = [[name, str(f["statics"]["solves"]), f"{f['statics']['cycles']:.1f}",
              f"{f['statics']['fewest_orders']:.2f}", f"{f['statics']['wall_s']:.0f}"]
             for name, f in figures.items() if f["statics"]]
    doc.table(["run", "static solves", "cycles a solve", "fewest orders", "wall (s)"], srows)
    tables["figures"] = figures

    with open(os.path.join(report, "report.md"), "w") as f:
        f.write(doc.markdown())
    with open(os.path.join(report, "report.html"), "w") as f:
        f.write(doc.html(f"RM-1 study, preset {listing['preset']}"))
    with open(os.path.join(report, "tables.json"), "w") as f:
        json.dump(tables, f, indent=1)
    print(f"report: {os.path.join(report, 'report.md')} and report.html")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
