#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""The identified vehicle model (tools/smc_identify.py --out model.json) as
inputs of the gain design rule (tools/smc_design.py --model) and of a SITL
scenario's controller model (ctrl.* keys).

model.json: top-level keys Jxx, Jyy, Jzz (kg m^2, about the centre of mass,
as the SITL's plant.J* keys), c (m), motor_tau (s), d_x, d_y, d_z (N m),
each {"value": v, "stderr": e}; "mass" (kg, given to the identification).
"""

import json
import math

#: model.json keys that are design inputs (smc_design.vehicle_defaults names).
DESIGN_KEYS = ("Jxx", "Jyy", "Jzz", "c", "motor_tau")
#: every estimated key of model.json.
MODEL_KEYS = DESIGN_KEYS + ("d_x", "d_y", "d_z")


class ModelError(ValueError):
    """A model file the design cannot use (names the file, the key and the value)."""


def _entry(path, doc, key):
    e = doc.get(key)
    if not isinstance(e, dict) or "value" not in e or "stderr" not in e:
        raise ModelError('%s: key %s missing or not {"value": v, "stderr": e}' % (path, key))
    v, s = e["value"], e["stderr"]
    for name, x in (("value", v), ("stderr", s)):
        if not isinstance(x, (int, float)) or isinstance(x, bool) or not math.isfinite(x):
            raise ModelError("%s: %s.%s = %r: not a finite number" % (path, key, name, x))
    if s < 0:
        raise ModelError("%s: %s.stderr = %r: must be >= 0" % (path, key, s))
    return float(v), float(s)


def load(path):
    """{key: (value, stderr)} of every MODEL_KEYS entry of model.json, checked."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except json.JSONDecodeError as e:
        raise ModelError("%s: not JSON (%s)" % (path, e))
    if not isinstance(doc, dict):
        raise ModelError("%s: not a JSON object" % path)
    out = {k: _entry(path, doc, k) for k in MODEL_KEYS}
    for k in ("Jxx", "Jyy", "Jzz"):
        if out[k][0] <= 0:
            raise ModelError("%s: %s = %g: an inertia must be > 0" % (path, k, out[k][0]))
    if out["motor_tau"][0] < 0:
        raise ModelError("%s: motor_tau = %g: must be >= 0" % (path, out["motor_tau"][0]))
    if isinstance(doc.get("mass"), (int, float)):
        out["m"] = (float(doc["mass"]), 0.0)
    return out


def design_inputs(model, v, min_tau=1e-3):
    """Put the model's values into the design inputs v (in place): inertias,
    CoM offset, rotor lag (at least min_tau: the rule divides by it), mass if
    the model has one. The uncertainty budget (J_spread, ...) stays the
    user's: the model replaces the nominal values, not the margins."""
    for k in DESIGN_KEYS + ("m",):
        if k in model:
            v[k] = model[k][0]
    v["motor_tau"] = max(v["motor_tau"], min_tau)
    return v


def ctrl_lines(model):
    """The [ctrl] keys of the controller's model from model.json."""
    out = ["[ctrl]"]
    for k in ("Jxx", "Jyy", "Jzz", "c"):
        out.append("%s = %.6g" % (k, model[k][0]))
    return "\n".join(out)


def plant_lines(model):
    """The [plant] keys of the identified vehicle (the SITL check of the
    design flies the new gains on the model: docs/TUNING.md section 1, step 4)."""
    out = ["[plant]"]
    for k in ("Jxx", "Jyy", "Jzz", "c", "motor_tau"):
        out.append("%s = %.6g" % (k, model[k][0]))
    return "\n".join(out)


#: airframe defines of the controller's model (smc_airframe_defaults.h) per model.json key.
AIRFRAME_DEFINES = (("JXX", "Jxx"), ("JYY", "Jyy"), ("JZZ", "Jzz"), ("COM_OFFSET", "c"))


def with_airframe_model(block, model):
    """The STABILIZATION_SMC <section> block with the model's defines added."""
    lines = ['    <define name="%s" value="%.6g"/>' % (d, model[k][0]) for d, k in AIRFRAME_DEFINES]
    if "m" in model:
        lines.append('    <define name="MASS" value="%.6g"/>' % model["m"][0])
    head, tail = block.rsplit("  </section>", 1)
    return head + "    <!-- model: tools/smc_identify.py -->\n" + "\n".join(lines) + "\n  </section>" + tail
