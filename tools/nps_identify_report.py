#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The figures of make nps-identify (scripts/nps_identify.sh):

    nps_identify_report.py OUT_DIR

reads OUT_DIR/model.json (tools/smc_identify.py), OUT_DIR/truth.json (the
JSBSim model's values, scripts/nps_ident_variants.py home) and
OUT_DIR/summary.json (tools/ppz/nps_summary.py of the step flights) and
prints, and writes to OUT_DIR/report.md: the identified value of each key
against the truth (relative error for the inertias and motor_tau, absolute
for c and d_*), and per step metric (RMS roll and pitch error, on the
estimate and on the JSBSim truth) the ratio of the airframe designed from
the identified model to the one designed from the true model, against the
criterion (within 10 %). When the manoeuvre's record is there
(OUT_DIR/logs/smc_ardrone2_ident_fly.ident.data, SMC_NPS_IDENT_RECORD), also
the measured rates against JSBSim's (RMS difference and gain per axis, and
the tick shift that fits best) and the identification without the
transport delay (--max-delay-ticks 0), what NPS does as the identification
sees it. Exit 0 with the figures whatever they are; 2 when a file is
missing or malformed (naming it).
"""

import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import smc_identify  # noqa: E402

RECORD = os.path.join("logs", "smc_ardrone2_ident_fly.ident.data")

REL_KEYS = ("Jxx", "Jyy", "Jzz", "motor_tau")
ABS_KEYS = ("c", "d_x", "d_y", "d_z")
METRICS = ("rms_roll_deg", "rms_pitch_deg", "rms_roll_deg_truth", "rms_pitch_deg_truth", "max_err_deg_truth",
           "rms_hold_deg", "rms_hold_deg_truth")
LIMIT = 0.10


class ReportError(ValueError):
    """A missing or malformed input (names the file and the key)."""


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise ReportError("%s: %s" % (path, e))


def ident_table(model, truth):
    lines = ["| key | identified | +- | truth | error |", "|---|---|---|---|---|"]
    for k in REL_KEYS + ABS_KEYS:
        if k not in model or k not in truth:
            raise ReportError("key %s missing in model.json or truth.json" % k)
        v, s, t = model[k]["value"], model[k]["stderr"], truth[k]["value"]
        err = "%+.1f %%" % (100.0 * (v / t - 1.0)) if k in REL_KEYS and t != 0 else "%+.3g" % (v - t)
        lines.append("| %s | %.4g | %.2g | %.4g | %s |" % (k, v, s, t, err))
    r2 = model.get("fit_r2", {})
    lines += ["", "fit R^2: " + ", ".join("%s %.3f" % (a, r2[a]) for a in ("roll", "pitch", "yaw") if a in r2)]
    return lines


def step_table(flights):
    by = {f.get("law"): f for f in flights}
    if "model" not in by or "true" not in by:
        raise ReportError("summary.json lacks the flights 'model' and 'true'")
    m, t = by["model"], by["true"]
    lines = ["| metric | identified model | true model | ratio | within 10 % |", "|---|---|---|---|---|"]
    for k in METRICS:
        a, b = m.get(k), t.get(k)
        if not isinstance(a, (int, float)) or not isinstance(b, (int, float)) or b <= 0:
            lines.append("| %s | %s | %s | - | - |" % (k, a, b))
            continue
        r = a / b
        lines.append("| %s | %.3f | %.3f | %.3f | %s |" % (k, a, b, r, "yes" if r <= 1.0 + LIMIT else "NO"))
    for name in sorted(by):
        f = by[name]
        if f.get("crashed"):
            lines += ["", "flight %s crashed: %s" % (name, f.get("reason", ""))]
        if name not in ("model", "true"):
            lines += ["", "%s: RMS roll / pitch error (truth) %s / %s deg, hold %s deg" % (
                name, f.get("rms_roll_deg_truth"), f.get("rms_pitch_deg_truth"), f.get("rms_hold_deg_truth"))]
    return lines


def read_record(path):
    """{tick: fields} of SMC_IDENT and of SMC_NPS_IDENT_TRUTH in the record."""
    ident, truth = {}, {}
    with open(path) as f:
        for line in f:
            p = line.split()
            if len(p) > 3 and p[2] in ("SMC_IDENT", "SMC_NPS_IDENT_TRUTH"):
                (ident if p[2] == "SMC_IDENT" else truth)[p[3]] = [float(x) for x in p[3:]]
    return ident, truth


def nps_table(path, mass):
    """Measured against true rates while the manoeuvre runs, and the fit without delay."""
    ident, truth = read_record(path)
    keys = sorted(set(ident) & set(truth), key=float)
    if len(keys) < 100:
        raise ReportError("%s: %d ticks with SMC_IDENT and SMC_NPS_IDENT_TRUTH" % (path, len(keys)))
    a, b = np.array([ident[k] for k in keys]), np.array([truth[k] for k in keys])
    run = a[:, 1] == 1
    meas, true = a[:, 12:15], b[:, 1:4]
    lines = ["| axis | RMS measured - true, rad/s | gain measured / true | best shift, ticks |", "|---|---|---|---|"]
    for i, ax in enumerate(("p", "q", "r")):
        rms = {s: float(np.sqrt(np.mean((meas[run, i] - np.roll(true[:, i], s)[run]) ** 2))) for s in range(-3, 4)}
        gain = float(np.polyfit(true[run, i], meas[run, i], 1)[0])
        lines.append("| %s | %.4f | %.4f | %+d |" % (ax, rms[0], gain, min(rms, key=rms.get)))
    m0, _ = smc_identify.identify(path, mass, free_flight=True, max_delay_ticks=0.0)
    return lines, m0


def main(argv):
    if len(argv) != 2:
        print("usage: nps_identify_report.py OUT_DIR", file=sys.stderr)
        return 2
    out = argv[1]
    try:
        model, truth = load(os.path.join(out, "model.json")), load(os.path.join(out, "truth.json"))
        flights = load(os.path.join(out, "summary.json")).get("flights", [])
        lines = ["## Identified model against the JSBSim model", ""] + ident_table(model, truth)
        rec = os.path.join(out, RECORD)
        if os.path.isfile(rec):
            nps, m0 = nps_table(rec, truth.get("mass"))
            lines += ["", "## The record: measured rates against JSBSim's", ""] + nps
            lines += ["", "| key | error without the delay (--max-delay-ticks 0) |", "|---|---|"]
            lines += ["| %s | %+.1f %% |" % (k, 100.0 * (m0[k][0] / truth[k]["value"] - 1.0))
                      for k in ("Jxx", "Jyy", "Jzz", "motor_tau")]
        lines += ["", "## Step plan: designed from the identified model / from the true model", ""]
        lines += step_table(flights)
    except (ReportError, smc_identify.IdentError) as e:
        print("nps_identify_report: %s" % e, file=sys.stderr)
        return 2
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(text)
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
