#!/usr/bin/env python3
# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
"""tools/smc_identify.py and the --model hook of tools/smc_design.py:
the lag formulas against an independent ODE integration, identification of a
known rig from conf/sitl/identify.ini (noisy sensors, wind), the refusal of
an unexcited axis (exit 2, earlier model kept), the Paparazzi .data reader on
the same flight, and the design hook's checks.
usage: test_smc_identify.py TOOLS_DIR SMC_SITL CONF_SITL WORK_DIR"""

import json
import math
import os
import subprocess
import sys

import numpy as np
from scipy import integrate

TOOLS, SITL, CONF, WORK = sys.argv[1:5]
sys.path.insert(0, TOOLS)
import smc_identify  # noqa: E402
import vehicle_model  # noqa: E402

os.makedirs(WORK, exist_ok=True)
PY = sys.executable
failures = []


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        failures.append(msg)


def run(cmd):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)


# 1. Interval means of the lags against solve_ivp on random held inputs.
rng = np.random.default_rng(3)
dt, tau = 0.002, 0.017
u = rng.uniform(0.05, 0.4, 40)
got_lin = smc_identify.lagged_means(u, tau, dt)
got_rot = smc_identify.rotor_means(u[None, :], tau, dt)[0]
x, w = u[0], math.sqrt(u[0])
ref_lin, ref_rot = [], []
for n in range(u.size):
    f = lambda t, y, n=n: [(u[n] - y[0]) / tau, (math.sqrt(u[n]) - y[1]) / tau, y[0], y[1] ** 2]
    s = integrate.solve_ivp(f, (0, dt), [x, w, 0.0, 0.0], rtol=1e-12, atol=1e-14)
    x, w = s.y[0, -1], s.y[1, -1]
    ref_lin.append(s.y[2, -1] / dt)
    ref_rot.append(s.y[3, -1] / dt)
check(np.max(np.abs(got_lin - ref_lin)) < 1e-10, "first-order lag interval means = ODE (%.2g)"
      % np.max(np.abs(got_lin - ref_lin)))
check(np.max(np.abs(got_rot - ref_rot)) < 1e-7, "rotor-speed lag thrust means = ODE (%.2g, Simpson)"
      % np.max(np.abs(got_rot - ref_rot)))

# 1b. The delayed lag (a transport delay of 1.3 ticks, as NPS's half tick and
# more) against solve_ivp over the pieces where the delayed held input is constant.
D = 1.3 * dt
got_del = smc_identify.lagged_means(u, tau, dt, D)
x, ref_del = u[0], []
for n in range(u.size):
    acc, t0 = 0.0, n * dt
    for lo, hi in ((t0, t0 + 0.3 * dt), (t0 + 0.3 * dt, t0 + dt)):
        j = max(int(math.floor((lo + 1e-12 * dt - D) / dt + 1e-9)), 0)   # the input held on [lo, hi)
        s = integrate.solve_ivp(lambda t, y, j=j: [(u[j] - y[0]) / tau, y[0]], (lo, hi), [x, 0.0],
                                rtol=1e-12, atol=1e-14)
        x, acc = s.y[0, -1], acc + s.y[1, -1]
    ref_del.append(acc / dt)
check(np.max(np.abs(got_del - ref_del)) < 1e-10, "delayed first-order lag interval means = ODE (%.2g)"
      % np.max(np.abs(got_del - ref_del)))
shifted = 0.7 * np.concatenate([u[:1], u[:-1]]) + 0.3 * np.concatenate([u[:1], u[:1], u[:-2]])
check(np.max(np.abs(smc_identify.lagged_means(u, 0.0, dt, D) - shifted)) < 1e-12,
      "delay without lag: 0.7 u[n-1] + 0.3 u[n-2] for 1.3 ticks")

# 2. A rig the controller does not know: identified within 3 %.
truth = {"Jxx": 2.6e-3, "Jyy": 1.3e-3, "Jzz": 6.1e-3, "motor_tau": 0.012, "c": 0.04}
ini = os.path.join(CONF, "identify.ini")
log = os.path.join(WORK, "ident.csv")
sets = sum((["--set", "plant.%s=%g" % kv] for kv in truth.items()), [])
p = run([SITL, "--scenario", ini, "--out", log, "--quiet"] + sets)
check(p.returncode == 0, "smc_sitl identify.ini completes (%s)" % p.stderr.strip())
model_path = os.path.join(WORK, "model.json")
p = run([PY, os.path.join(TOOLS, "smc_identify.py"), log, "--mass", "0.42", "--out", model_path])
check(p.returncode == 0, "smc_identify exit 0 (%s)" % p.stderr.strip())
m = vehicle_model.load(model_path)
for k, v in truth.items():
    e = (m[k][0] - v) / v
    check(abs(e) < 0.03 and m[k][1] > 0, "%s = %.5g +- %.2g, truth %.5g (error %.2f %%)" % (k, m[k][0], m[k][1], v, 100 * e))
with open(model_path) as f:
    doc = json.load(f)
check(all(set(doc[k]) == {"value", "stderr"} for k in vehicle_model.MODEL_KEYS), "model.json entries {value, stderr}")

# 3. An axis without excitation is refused, naming it; the earlier model stays.
log0 = os.path.join(WORK, "noyaw.csv")
p = run([SITL, "--scenario", ini, "--out", log0, "--quiet", "--set", "ident.amp_psi=0"])
before = open(model_path).read()
p = run([PY, os.path.join(TOOLS, "smc_identify.py"), log0, "--mass", "0.42", "--out", model_path])
check(p.returncode == 2 and "axis yaw not excited" in p.stderr, "unexcited yaw refused: %s" % p.stderr.strip())
check(open(model_path).read() == before, "the earlier model.json is kept")
p = run([SITL, "--scenario", ini, "--out", log0, "--quiet", "--set", "ident.amp_psi=0.0002"])
p = run([PY, os.path.join(TOOLS, "smc_identify.py"), log0, "--mass", "0.42", "--out", model_path])
check(p.returncode == 2 and "yaw not excited enough" in p.stderr, "weakly excited yaw refused: %s" % p.stderr.strip())
p = run([SITL, "--scenario", ini, "--out", log0, "--quiet", "--set", "ident.enable=0"])
p = run([PY, os.path.join(TOOLS, "smc_identify.py"), log0, "--out", model_path])
check(p.returncode == 2 and "never ran" in p.stderr, "a log without the manoeuvre refused: %s" % p.stderr.strip())

# 4. The same flight as a Paparazzi .data log (SMC_IDENT fields): the linear-lag
# path, without rotor commands, within 6 % (its yaw bias: docs/TUNING.md 1).
d = np.genfromtxt(log, delimiter=",", names=True)
data = os.path.join(WORK, "flight.data")
with open(data, "w") as f:
    for r in d:
        f.write("%.4f 1 SMC_IDENT %.9g %d %d %g %g %g %g %g %g %g %g %g %g %g %g %g %g %g\n" % (
            r["t"] * 0.25 + 12.0, r["t"] + 3.0, r["ident_phase"], r["ident_axis"], r["exc_x"], r["exc_y"], r["exc_z"],
            r["u2"], r["u3"], r["u4"], r["ua2"], r["ua3"], r["ua4"], r["meas_p"], r["meas_q"], r["meas_r"],
            r["meas_phi"], r["meas_theta"], r["meas_psi"]))
        f.write("%.4f 1 ATTITUDE 0 0 0\n" % (r["t"] + 12.0))
mp, _ = smc_identify.identify(data, 0.42)
for k, v in truth.items():
    e = (mp[k][0] - v) / v
    check(abs(e) < 0.06, "Paparazzi log: %s = %.5g, truth %.5g (error %.2f %%)" % (k, mp[k][0], v, 100 * e))

# 5. smc_design --model: the model's values reach the design and the [ctrl] block.
p = run([PY, os.path.join(TOOLS, "smc_design.py"), "--model", model_path, "--format", "both"])
check(p.returncode == 0 and "Jxx = %.6g" % m["Jxx"][0] in p.stdout
      and '<define name="JZZ" value="%.6g"/>' % m["Jzz"][0] in p.stdout, "smc_design --model prints the model")
jp = m["Jxx"][0] + 0.42 * m["c"][0] ** 2
check("J' = %.4g" % jp in p.stdout, "design on J'x = Jxx + m c^2 = %.4g of the model" % jp)
bad = os.path.join(WORK, "bad.json")
with open(bad, "w") as f:
    json.dump(dict(doc, Jyy={"value": -1.0, "stderr": 0.0}), f)
p = run([PY, os.path.join(TOOLS, "smc_design.py"), "--model", bad])
check(p.returncode == 2 and "Jyy = -1" in p.stderr, "a negative inertia refused: %s" % p.stderr.strip())
with open(bad, "w") as f:
    json.dump({k: v for k, v in doc.items() if k != "motor_tau"}, f)
p = run([PY, os.path.join(TOOLS, "smc_design.py"), "--model", bad])
check(p.returncode == 2 and "motor_tau missing" in p.stderr, "a missing key refused: %s" % p.stderr.strip())

# 6. --free-flight (a free-flying vehicle: no gravity moment about the CoM):
# a rig with c = 0 is fitted without the stiffness, c reported as exactly 0,
# and an offset rig under --free-flight is not passed off as one (its
# pendulum moment lands in the inertias: the error shows).
free = dict(truth, c=0.0)
logf = os.path.join(WORK, "free.csv")
p = run([SITL, "--scenario", ini, "--out", logf, "--quiet"] + sum((["--set", "plant.%s=%g" % kv] for kv in free.items()), []))
check(p.returncode == 0, "smc_sitl identify.ini with c = 0 completes (%s)" % p.stderr.strip())
mf, _ = smc_identify.identify(logf, 0.42, free_flight=True)
check(mf["c"] == (0.0, 0.0), "free flight: c = 0 by the model (%r)" % (mf["c"],))
for k in ("Jxx", "Jyy", "Jzz", "motor_tau"):
    e = (mf[k][0] - free[k]) / free[k]
    check(abs(e) < 0.03, "free flight: %s = %.5g, truth %.5g (error %.2f %%)" % (k, mf[k][0], free[k], 100 * e))
try:
    mo, _ = smc_identify.identify(log, 0.42, free_flight=True)
    e = abs(mo["Jxx"][0] - truth["Jxx"]) / truth["Jxx"]
    check(e > 0.05, "the pivoted rig under --free-flight is visibly off (Jxx error %.1f %%)" % (100 * e))
except smc_identify.IdentError as ex:
    check(True, "the pivoted rig under --free-flight is refused (%s)" % ex)

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
