#!/usr/bin/python3
"""Checks a built rolling-missile report (cases/rolling-missile, `make report`).

    check_report.py REPORT

- every image the report shows (report.md, report.html) and every animation frame exists and
  is a real PNG (or GIF): the signature, a decodable image of non-zero size, not one flat
  colour;
- every number of the tables equals what the solver's CSV files give, recomputed here
  independently of scripts/study/analysis.py (numpy): the roll averages of Tables 1 and 2 and of
  the static-against-dynamic check from the forces.csv / statics.csv rows tables.json names,
  the damping derivatives by numpy's least squares, and the printed text of each in report.md.
Exits 1 naming the first failures.
"""
import json
import math
import os
import re
import sys

import numpy as np
from matplotlib import image as mpimg

failures = []


def fail(message):
    failures.append(message)


def check_image(path):
    if not os.path.isfile(path):
        return fail(f"missing image {path}")
    with open(path, "rb") as f:
        head = f.read(8)
    if head.startswith(b"\x89PNG\r\n\x1a\n"):
        data = mpimg.imread(path)
    elif head[:6] in (b"GIF87a", b"GIF89a"):
        from PIL import Image
        with Image.open(path) as im:
            data = np.asarray(im.convert("RGB"), dtype=float)
    else:
        return fail(f"{path}: not a PNG or GIF")
    if data.ndim < 2 or data.shape[0] < 16 or data.shape[1] < 16:
        return fail(f"{path}: image of shape {data.shape}")
    if float(np.std(data)) == 0.0:
        fail(f"{path}: one flat colour")


def table(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def averages(source, rows_spec, names):
    t = table(source)
    if rows_spec != "all":
        n = int(rows_spec.split()[1])
        t = t[-n:]
    return [float(np.mean(t[c])) for c in names]


def close(a, b, what, tolerance=1e-12):
    if a is None or b is None:
        if a is not b:
            fail(f"{what}: {a} against {b}")
        return
    if not abs(a - b) <= tolerance * max(1.0, abs(b)):
        fail(f"{what}: {a!r} in the report, {b!r} from the CSV files")


def fmt(v, digits=4):  # report.py's number format, to find the printed text
    return f"{v:.{digits}g}" if abs(v) >= 1e-3 or v == 0 else f"{v:.2e}"


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    report = argv[1]
    md_path = os.path.join(report, "report.md")
    with open(md_path) as f:
        md = f.read()
    with open(os.path.join(report, "report.html")) as f:
        page = f.read()
    with open(os.path.join(report, "tables.json")) as f:
        tables = json.load(f)

    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    if len(images) < 10:
        fail(f"only {len(images)} images in report.md")
    for name in images:
        check_image(os.path.join(report, name))
        if f"src='{name}'" not in page:
            fail(f"{name} is in report.md but not in report.html")
    for p in tables.get("pictures", {}).get("pictures", []):
        for frame in p.get("frames", []):
            check_image(os.path.join(report, frame))
        if p.get("gif"):
            check_image(os.path.join(report, p["gif"]))
    names = ["CA", "CN", "CY", "Cl", "Cm", "Cn"]

    for row in tables["table_1"]:
        ours = averages(row["source"], row["rows"], names)
        for c, a, b in zip(names, row["ours"], ours):
            close(a, b, f"Table 1, {row['case']}, {c}")
            if f"| {fmt(b)} (" not in md and f" {fmt(b)} (" not in md:
                fail(f"Table 1, {row['case']}, {c}: {fmt(b)} not printed in report.md")
    t2 = tables["table_2"]
    for c, a, b in zip(t2["names"], t2["ours"], averages(t2["source"], t2["rows"], t2["names"])):
        close(a, b, f"Table 2, {c}")
        if f"| {fmt(b)} " not in md:
            fail(f"Table 2, {c}: {fmt(b)} not printed in report.md")
    by_case = {r["run"] + r["kind"]: r for r in tables["table_1"]}
    for row in tables["static_against_dynamic"]:
        s = by_case[row["run"] + "static"]["ours"]
        d = by_case[row["run"] + "dynamic"]["ours"]
        close(row["CN_relative"], abs(d[1] - s[1]) / abs(s[1]), f"{row['run']} C_N static against dynamic")
        close(row["CA_relative"], abs(d[0] - s[0]) / abs(s[0]), f"{row['run']} C_A static against dynamic")
        if f"{100 * row['CN_relative']:.2f}%" not in md:
            fail(f"{row['run']}: the C_N difference is not printed")

    sweep = tables["rate_sweep"]
    p = np.array([math.pi * f * sweep["reference_time_s"] for f in sweep["frequency_hz"]])
    for c in ("Cl", "Cn"):
        values = [averages(src, f"last {n}", [c])[0] for src, n in zip(sweep["sources"], sweep["periods"])]
        for a, b in zip(sweep[c], values):
            close(a, b, f"rate sweep {c}")
        slope, intercept = np.polyfit(p, values, 1)
        close(sweep["fit"][c]["slope"], float(slope), f"C_{c[1]}p", 1e-9)
        close(sweep["fit"][c]["intercept"], float(intercept), f"{c} fit intercept", 1e-9)
        if f"| {fmt(float(slope))} |" not in md:
            fail(f"the {c} slope {fmt(float(slope))} is not printed in report.md")
    fit = sweep["fit"]["Cl"]
    zero_hz = -fit["intercept"] / fit["slope"] / (math.pi * sweep["reference_time_s"])
    close(sweep["fit"]["free_roll_hz"], zero_hz, "free-roll rate of the fit", 1e-9)
    if f"{zero_hz:.2f} Hz" not in md:
        fail(f"the free-roll rate {zero_hz:.2f} Hz is not printed")

    free = tables.get("free_roll")
    if free:  # the mean rate over whole revolutions, from phi_deg and time
        t = table(free["source"])
        start = int(np.argmax(t["step"] >= free["first_step"]))
        rate = (t["phi_deg"][-1] - t["phi_deg"][start]) / 360.0 / (t["time"][-1] - t["time"][start])
        close(free["rate_hz"], float(rate), "free-roll rate", 1e-12)
        if f"{rate:.3f} Hz" not in md:
            fail(f"the free-roll rate {rate:.3f} Hz is not printed")
        close(free["relative_difference"], (rate - zero_hz) / zero_hz, "free roll against the fit", 1e-9)

    if failures:
        for m in failures[:20]:
            print(f"check_report: FAIL: {m}")
        print(f"check_report: {len(failures)} failures")
        return 1
    print(f"check_report: {len(images)} images and every table number check out ({report})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
