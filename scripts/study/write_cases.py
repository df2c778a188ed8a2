#!/usr/bin/python3
"""Writes the case files of the rolling-missile study for one preset.

    write_cases.py STUDY_TOML PRESET OUT

From the study's definition (cases/rolling-missile/study.toml: presets, canard schedules,
runs) writes OUT/RUN/case.toml for every run and OUT/runs.mk, the make fragment the study's
Makefile includes (the runs, which have statics, their static spacing). A case file is
rewritten only when its text changes, so make redoes only what changed. Every key written is
documented in docs/case-file.md; the case itself is validated by the mesher and solver.
"""
import json
import os
import sys
import tomllib

# RM-1 at M 1.6, alpha 3 (../shared/reference/rolling-missile.md): what no preset changes.
MACH = 1.6
TEMPERATURE_K = 288.15
D_M = 0.08613           # the body diameter D in metres
FLOW = f"""\
[freestream]
mach = {MACH}
alpha_deg = 3.0
temperature_k = {TEMPERATURE_K}    # sea level: a = 340.29 m/s, V_inf = 544.5 m/s

[reference]
length = 1.0                         # D
length_m = {D_M}                   # D in metres: D / V_inf = 1.582e-4 s
area = 0.7853981633974483            # pi D^2 / 4
moment_centre = [10.0, 0.0, 0.0]     # half a body length from the nose
"""
# D / V_inf of FLOW (air, gamma 1.4, R 287.05): the reduced roll rate p D / (2 V) of the
# damping derivatives.
REFERENCE_TIME_S = D_M / (MACH * (1.4 * 287.05 * TEMPERATURE_K) ** 0.5)
TRAVEL_TIME_S = 1.0 / 150.0  # the actuator: -15 -> +15 deg in 6.67 ms (21 deg of roll at 8.75 Hz)


class StudyError(Exception):
    pass


def toml_value(v):
    """A TOML literal of a number, string, list or inline table."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return '"' + v + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {toml_value(x)}" for k, x in v.items()) + " }"
    raise StudyError(f"cannot write {v!r} as TOML")


def canard_section(schedule):
    lines = [
        "[motion.canards]",
        'components = ["canard_left", "canard_right"]',
        "hinge_point = [3.0, 0.0, 0.0]",
        "hinge_axis = [0.0, 1.0, 0.0]",
        "max_deg = 15.0",
    ]
    if "fixed_deg" in schedule:
        lines.append(f"fixed_deg = {toml_value(float(schedule['fixed_deg']))}")
    else:
        lines.append(f"travel_time_s = {toml_value(TRAVEL_TIME_S)}")
        if "period_revolutions" in schedule:
            lines.append(f"period_revolutions = {schedule['period_revolutions']}")
        lines.append("events = [")
        for e in schedule["events"]:
            lines.append(f"  {toml_value(e)},")
        lines.append("]")
    return "\n".join(lines) + "\n"


def case_text(name, title, preset_name, preset, schedule, frequency_hz, steps_per_revolution,
              snapshots, free_roll=None):
    p = preset
    revolutions = p["revolutions"] * schedule.get("period_revolutions", 1)
    roll = f"frequency_hz = {toml_value(float(frequency_hz))}"
    if free_roll:
        # A free roll: frequency_hz is the rate at t = 0, and steps_per_revolution and
        # revolutions count revolutions of that rate.
        revolutions = free_roll["revolutions"]
        roll += f"\nfree = true\ninertia_nd = {toml_value(float(free_roll['inertia_nd']))}"
    snapshot_every = max(1, round(steps_per_revolution * p["snapshot_every_deg"] / 360.0))
    surface = toml_value(p["body_surface"])
    text = f"""\
# RM-1 study, preset {preset_name}: {title}; {steps_per_revolution} steps a revolution.
# Written by scripts/study/write_cases.py from cases/rolling-missile/study.toml: do not edit.

[case]
name = "rm1-{name}"
dimension = 3

[geometry]
max_level = {p['body_level']}             # body and tails: cells of 32/2^{p['body_level']} D

[[geometry.part]]
shape = "missile"         # RM-1 (canards built at 0 deg, deflected by [motion.canards])
body = {surface}

[geometry.component.canard_left]
max_level = {p['canard_level']}

[geometry.component.canard_right]
max_level = {p['canard_level']}

[domain]
lo = [-22.0, -16.0, -16.0]
hi = [42.0, 16.0, 16.0]
root_cells = [2, 1, 1]    # cubes of 32 D

[[refine]]
kind = "cone"             # the bow shock
start = [-1.0, 0.0, 0.0]
end = [21.0, 0.0, 0.0]
start_radius = 1.5
end_radius = 16.0
cell_size = {toml_value(float(p['bow_shock_cell']))}

[[refine]]
kind = "shell"            # the canard-vortex path, at every roll angle
start = [2.5, 0.0, 0.0]
end = [22.0, 0.0, 0.0]
inner_radius = 0.5
outer_radius = 1.6
cell_size = {toml_value(float(p['vortex_cell']))}

{FLOW}
[motion.roll]
{roll}

{canard_section(schedule)}
[time]
mode = "unsteady"
scheme = "bdf2"
steps_per_revolution = {steps_per_revolution}
revolutions = {revolutions}
inner_cycles = {p['inner_cycles']}
inner_residual_drop = {toml_value(float(p['inner_residual_drop']))}
inner_loads_window = 3        # a step ends once its loads settle (docs/unsteady.md)
inner_loads_tolerance = 1e-4
predictor = "linear"          # 2 Q^n - Q^(n-1): fewer inner cycles on RM-1 (cases/rm1-roll)

[time.static]
cycles = {p['static_cycles']}
residual_drop = {toml_value(float(p['static_residual_drop']))}

[output]
folder = "out"
vtk_every = {snapshot_every}
vtk_volume = {toml_value(bool(snapshots))}
restart_every = {snapshot_every}
"""
    return text


def write_file(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def schedule_name(study, run):
    for name, s in study["schedules"].items():
        if s is run["schedule"]:
            return name
    raise StudyError(f"run {run['name']}: its schedule is not in the study")


def write_if_changed(path, text):
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return False
    except FileNotFoundError:
        pass
    write_file(path, text)
    return True


def expand_runs(study, preset_name):
    """The runs of a preset: (name, title, schedule, frequency, steps a revolution, statics,
    snapshots, roles)."""
    preset = study["presets"][preset_name]
    runs = []
    for r in study["runs"]:
        schedule = study["schedules"].get(r["schedule"])
        if schedule is None:
            raise StudyError(f"run {r['name']}: no schedule '{r['schedule']}'")
        roles = [k for k in ("rate_sweep", "time_step_study") if r.get(k, False)]
        spr = preset["steps_per_revolution"]
        if not r.get("time_step_study", False):
            runs.append(dict(name=r["name"], title=r["title"], schedule=schedule,
                             frequency_hz=r["frequency_hz"], steps_per_revolution=spr,
                             statics=r.get("statics", False), snapshots=r.get("snapshots", False),
                             roles=roles, base=r["name"], free_roll=r.get("free_roll")))
            continue
        steps = preset["time_step_study"]
        if spr not in steps:
            raise StudyError(f"preset {preset_name}: time_step_study {steps} must hold its "
                             f"steps_per_revolution {spr} (the run with the statics)")
        for n in steps:
            runs.append(dict(name=f"{r['name']}-{n}", title=f"{r['title']}, {360.0 / n:.3g} deg a step",
                             schedule=schedule, frequency_hz=r["frequency_hz"],
                             steps_per_revolution=n, statics=r.get("statics", False) and n == spr,
                             snapshots=False, roles=roles, base=r["name"], free_roll=None))
    return preset, runs


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    study_file, preset_name, out = argv[1:]
    with open(study_file, "rb") as f:
        study = tomllib.load(f)
    if preset_name not in study["presets"]:
        raise StudyError(f"PRESET={preset_name}: one of {', '.join(study['presets'])}")
    preset, runs = expand_runs(study, preset_name)
    changed = 0
    for r in runs:
        text = case_text(r["name"], r["title"], preset_name, preset, r["schedule"],
                         r["frequency_hz"], r["steps_per_revolution"], r["snapshots"],
                         r["free_roll"])
        changed += write_if_changed(os.path.join(out, r["name"], "case.toml"), text)
    mk = [
        f"# The runs of preset {preset_name}, written by scripts/study/write_cases.py: do not edit.",
        f"STUDY_RUNS := {' '.join(r['name'] for r in runs)}",
        f"STUDY_STATIC_RUNS := {' '.join(r['name'] for r in runs if r['statics'])}",
        f"STUDY_STATIC_EVERY := {preset['static_every']}",
    ]
    # Always rewritten (make remakes it when study.toml or this script is newer).
    write_file(os.path.join(out, "runs.mk"), "\n".join(mk) + "\n")
    listing = [{k: v for k, v in r.items() if k != "schedule"}
               | {"schedule": schedule_name(study, r),
                  "period_revolutions": r["schedule"].get("period_revolutions", 1)}
               for r in runs]
    write_file(os.path.join(out, "runs.json"),
               json.dumps({"preset": preset_name, "description": preset["description"],
                           "reference_time_s": REFERENCE_TIME_S,
                           "settings": preset, "runs": listing}, indent=1) + "\n")
    print(f"study {preset_name}: {len(runs)} runs in {out} ({changed} case files written)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv))
    except (StudyError, KeyError, tomllib.TOMLDecodeError) as e:
        print(f"write_cases.py: error: {e}", file=sys.stderr)
        sys.exit(1)
