#!/usr/bin/env python3
"""Summary of the NPS comparison flights (scripts/nps_test.sh).

    nps_summary.py OUT_DIR "SMC_LAWS" NAME:CONTROLLER:WIND ...

Reads OUT_DIR/logs/NAME.data (Paparazzi .data logs with SMC_NPS_TRUTH),
measures each flight from the first attitude step (|setpoint| > 5 deg in
roll or pitch, then unchanged for 1 s: the position hold of the take-off
also asks for more than 5 deg in a strong wind, but never holds it
constant) over the 44 s of steps: RMS roll and pitch error, the largest roll or
pitch error, and the RMS roll/pitch error over the "hold" samples (setpoint
unchanged for 2 s: the step response is over, wind and bias remain),
against the AHRS estimate and against JSBSim's true attitude,
and whether it crashed (no data, true height under 0.3 m or |roll|, |pitch|
over 60 deg from the first step to the end of the log, or the log ending
before the window does: a simulator killed mid-flight leaves a record cut
inside its last line, which is dropped, and the flight counts as crashed
with the reason saying where the log ends). Writes
OUT_DIR/summary.json, OUT_DIR/summary.md and OUT_DIR/<NAME>.png (roll,
pitch, yaw: setpoint, estimate, truth). Exit 1 if a flight of a law in
SMC_LAWS crashed.
"""
import json
import math
import os
import sys

STEP_DEG = 5.0      # setpoint magnitude that marks the first step
STEP_HELD_S = 1.0   # ... held unchanged this long (a step, not the take-off's position hold)
HOLD_S = 2.0        # a setpoint unchanged this long: the step response is over
WINDOW_S = 44.0     # the steps of smc_nps_steps.xml: 8 x 4 s roll/pitch, 2 x 6 s yaw
                    # (stage_time counts whole seconds: "until stage_time > 3" lasts 4 s)


def read_truth(path):
    """Rows of SMC_NPS_TRUTH: dict of lists (time, sp, est, true, alt)."""
    rows = {"t": [], "sp": [], "est": [], "true": [], "alt": [], "in_flight": []}
    if not os.path.isfile(path):
        return rows
    with open(path) as f:
        for line in f:
            p = line.split()
            # SMC_NPS_REC (module smc_nps_run) starts with the SMC_NPS_TRUTH fields
            if len(p) < 3 or p[2] not in ("SMC_NPS_TRUTH", "SMC_NPS_REC"):
                continue
            # a line is taken whole or not at all: a simulator killed while
            # writing leaves a last line cut anywhere (inside a vector, or a
            # number whose cut digits still parse): only whole lines count
            if not line.endswith("\n"):
                continue
            try:
                v = p[3:]
                sample = {"t": float(v[0]), "in_flight": int(v[1]),
                          "sp": [float(x) for x in v[3].split(",")],
                          "est": [float(x) for x in v[4].split(",")],
                          "true": [float(x) for x in v[5].split(",")],
                          "alt": float(v[7])}
            except (IndexError, ValueError):
                continue  # a truncated last line
            if any(len(sample[k]) != 3 for k in ("sp", "est", "true")):
                continue  # a vector cut short
            for k, x in sample.items():
                rows[k].append(x)
    return rows


def wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def window_start(rows):
    """Index of the first attitude step: roll or pitch setpoint over STEP_DEG, unchanged for STEP_HELD_S.

    None when there is none. An attitude step of the flight plan is a constant
    setpoint; the position hold of the take-off in a strong wind also asks for
    more than STEP_DEG, but its setpoint moves every tick.
    """
    t, sp = rows["t"], rows["sp"]
    for i, s in enumerate(sp):
        if max(abs(s[0]), abs(s[1])) * 180.0 / math.pi <= STEP_DEG:
            continue
        j = i
        while j < len(t) and t[j] < t[i] + STEP_HELD_S and max(abs(sp[j][k] - s[k]) for k in range(3)) < 1e-5:
            j += 1
        if j < len(t) and t[j] >= t[i] + STEP_HELD_S:
            return i
    return None


def hold_samples(rows, start, stop):
    """The "hold" samples of the window [start, stop): the setpoint has not moved
    (0.5 deg) for HOLD_S (the step's transient is over): what is left there is
    disturbance and bias."""
    deg = 180.0 / math.pi
    t = rows["t"]
    hold, last, prev = [], t[start], rows["sp"][start]
    for i in range(start, stop):
        if max(abs(wrap(rows["sp"][i][k] - prev[k])) for k in range(3)) * deg > 0.5:
            last = t[i]
        prev = rows["sp"][i]
        if t[i] - last > HOLD_S:
            hold.append(i)
    return hold


def measure(rows):
    """The flight's metrics and whether it crashed (module docstring).

    A record cut short (a killed simulator) is a crashed flight whose reason
    says where it ends, never an exception: rows of unequal length (not
    written by read_truth) are cut to the shortest.
    """
    deg = 180.0 / math.pi
    keys = ("t", "sp", "est", "true", "alt")
    n = min(len(rows.get(k, [])) for k in keys)
    rows = {k: rows.get(k, [])[:n] for k in keys}
    t = rows["t"]
    start = window_start(rows)
    res = {"samples": len(t)}
    if start is None:
        res["crashed"] = True
        res["reason"] = "no attitude step reached" if t else "no data"
        return res
    stop = next((i for i in range(start, len(t)) if t[i] > t[start] + WINDOW_S), len(t))
    idx = range(start, stop)
    res["t_window_s"] = [round(t[start], 3), round(t[stop - 1], 3)]
    hold = hold_samples(rows, start, stop)
    for src in ("est", "true"):
        e = [[wrap(rows[src][i][k] - rows["sp"][i][k]) * deg for k in range(3)] for i in idx]
        eh = [[wrap(rows[src][i][k] - rows["sp"][i][k]) * deg for k in range(2)] for i in hold]
        n = len(e)
        sfx = "" if src == "est" else "_truth"
        res["rms_roll_deg" + sfx] = round(math.sqrt(sum(x[0] ** 2 for x in e) / n), 3)
        res["rms_pitch_deg" + sfx] = round(math.sqrt(sum(x[1] ** 2 for x in e) / n), 3)
        res["max_err_deg" + sfx] = round(max(max(abs(x[0]), abs(x[1])) for x in e), 3)
        res["max_yaw_err_deg" + sfx] = round(max(abs(x[2]) for x in e), 3)
        if eh:
            res["rms_hold_deg" + sfx] = round(math.sqrt(sum(x[0] ** 2 + x[1] ** 2 for x in eh) / (2 * len(eh))), 3)
    # a crash anywhere after the first step counts, not only in the window
    rest = range(start, len(t))
    low = min(rows["alt"][i] for i in rest)
    tilt = max(max(abs(rows["true"][i][0]), abs(rows["true"][i][1])) for i in rest) * deg
    res["min_alt_m"] = round(low, 3)
    res["max_tilt_deg"] = round(tilt, 2)
    reasons = []
    if low < 0.3:
        reasons.append("height %.2f m" % low)
    if tilt > 60.0:
        reasons.append("tilt %.0f deg" % tilt)
    if t[-1] - t[start] < WINDOW_S:
        reasons.append("log ends %.1f s after the first step" % (t[-1] - t[start]))
    res["crashed"] = bool(reasons)
    if reasons:
        res["reason"] = ", ".join(reasons)
    return res


def plot(rows, title, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    deg = 180.0 / math.pi
    fig, ax = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for k, lab in enumerate(("roll", "pitch", "yaw")):
        for src, style in (("sp", "k--"), ("est", "b-"), ("true", "r-")):
            ax[k].plot(rows["t"], [r[k] * deg for r in rows[src]], style, lw=1,
                       label={"sp": "setpoint", "est": "AHRS estimate", "true": "JSBSim truth"}[src])
        ax[k].set_ylabel(lab + " (deg)")
        ax[k].grid(True, alpha=0.3)
    ax[0].legend(loc="upper right", fontsize=8)
    ax[0].set_title(title)
    ax[2].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def table(flights):
    cols = ("law", "wind", "crashed", "rms_roll_deg", "rms_pitch_deg", "max_err_deg", "rms_hold_deg",
            "rms_roll_deg_truth", "rms_pitch_deg_truth", "max_err_deg_truth", "rms_hold_deg_truth",
            "max_yaw_err_deg")
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for f in flights:
        lines.append("| " + " | ".join(str(f.get(c, "-")) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def main(argv):
    if len(argv) < 4:
        sys.exit("usage: nps_summary.py OUT_DIR \"SMC_LAWS\" NAME:CONTROLLER:WIND ...")
    out, laws = argv[1], argv[2].split()
    flights = []
    for spec in argv[3:]:
        name, ctrl, wind = spec.split(":")
        rows = read_truth(os.path.join(out, "logs", name + ".data"))
        f = {"law": ctrl, "wind": float(wind) > 0, "wind_mps": float(wind), "aircraft": name}
        f.update(measure(rows))
        flights.append(f)
        if rows["t"]:
            plot(rows, "%s, %s" % (ctrl, "wind %g m/s + turbulence" % float(wind) if float(wind) > 0 else "no wind"),
                 os.path.join(out, name + ".png"))
    with open(os.path.join(out, "summary.json"), "w") as fh:
        json.dump({"flights": flights}, fh, indent=1)
    with open(os.path.join(out, "summary.md"), "w") as fh:
        fh.write(table(flights))
    sys.stdout.write(table(flights))
    bad = [f["aircraft"] for f in flights if f["law"] in laws and f["crashed"]]
    if bad:
        print("nps_summary: SMC-family flights crashed: " + ", ".join(bad), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
