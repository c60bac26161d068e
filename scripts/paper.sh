#!/bin/sh
# The main job (README, `make paper`): run the paper's experiment
# (conf/sitl/paper.ini) with NTSMC and with SVNTSMC, write logs, JSON
# summaries and PNG plots (the paper's Figs. 3-6) to OUT, and print a
# side-by-side table of the metrics; then a sensitivity sweep of the same
# scenario over the disturbance scale and the switching function; then every
# law with the paper's gains and with its tuned gains (conf/sitl/tuned.ini,
# docs/TUNING.md) side by side: logs, summaries, plots_tuned/, metrics_tuned.md.
#
# usage: scripts/paper.sh [BUILD_DIR] [OUT_DIR]      (defaults: build out)
#        PYTHON=/usr/bin/python3 (a Python with matplotlib and numpy)
set -eu
BUILD=${1:-build}
OUT=${2:-out}
HERE=$(cd "$(dirname "$0")/.." && pwd)
SITL=$BUILD/sw/sitl/smc_sitl
export SMC_SITL="$SITL" # the tools read the simulator's facts from its --describe
SCEN=$HERE/conf/sitl/paper.ini
if [ -z "${PYTHON:-}" ]; then
  for p in python3 /usr/bin/python3; do
    if $p -c 'import matplotlib, numpy' >/dev/null 2>&1; then PYTHON=$p; break; fi
  done
fi
: "${PYTHON:?no Python with matplotlib and numpy found (set PYTHON=...)}"
if [ ! -x "$SITL" ]; then
  echo "paper.sh: $SITL not found: build first (make)" >&2
  exit 2
fi
mkdir -p "$OUT/logs" "$OUT/summaries" "$OUT/plots" "$OUT/sweep"

# run LAW TAG [--set ...]: one run; exit 1 (diverged) is a result, 2 is an error.
run() {
  law=$1; tag=$2; shift 2
  rc=0
  "$SITL" --scenario "${RUN_SCEN:-$SCEN}" --set run.law="$law" "$@" \
    --out "$OUT/logs/$tag.csv" --summary "$OUT/summaries/$tag.json" 2>"$OUT/logs/$tag.err" || rc=$?
  if [ "$rc" -eq 2 ]; then cat "$OUT/logs/$tag.err" >&2; exit 2; fi
  if [ "$rc" -eq 1 ]; then echo "  $tag: $(cat "$OUT/logs/$tag.err")"; fi
}

echo "== paper scenario ($SCEN): NTSMC vs SVNTSMC"
run ntsmc paper_ntsmc
run svntsmc paper_svntsmc
# The title states the disturbance scale: the scenario's aero.cd_area over
# physics' default 0.025 m^2 (the sweep below scales both coefficients alike).
"$SITL" --scenario "$SCEN" --print-scenario >"$OUT/logs/paper_resolved.ini"
# KEY of [SECTION] in a resolved scenario FILE (default: the paper scenario's).
key() { awk -F' = ' -v s="[$1]" -v k="$2" '$0 == s {in_s = 1; next} /^\[/ {in_s = 0} in_s && $1 == k {print $2}' \
  "${3:-$OUT/logs/paper_resolved.ini}"; }
# The plot title of a resolved scenario FILE: wind, gust and disturbance scale.
scenario_title() {
  local scale
  scale=$(awk "BEGIN{printf \"%.3g\", $(key aero cd_area "$1") / 0.025}")
  echo "$(key wind speed "$1") m/s wind + $(key wind gust_amp "$1") m/s gust, disturbance scale $scale x physics' aero defaults, roll step 10 deg"
}
title="Paper scenario: $(scenario_title "$OUT/logs/paper_resolved.ini")"
"$PYTHON" "$HERE/tools/plot_sitl.py" --out "$OUT/plots" --title "$title" --scenario "$OUT/logs/paper_resolved.ini" \
  "$OUT/logs/paper_ntsmc.csv=NTSMC" "$OUT/logs/paper_svntsmc.csv=SVNTSMC" >/dev/null
echo "plots: $OUT/plots/{angles,rates,sliding,thrusts,torques}.png"

# Sensitivity: disturbance scale (x physics' default aero coefficients) and switching function.
for sw in tanh sign; do
  for s in 0.02 0.05 0.1 0.2 1; do
    cd_area=$(awk "BEGIN{printf \"%.6g\", 0.025*$s}")
    k_flap=$(awk "BEGIN{printf \"%.6g\", 0.001*$s}")
    for law in smc ntsmc svntsmc svntsmc_fa; do
      rc=0
      "$SITL" --scenario "$SCEN" --set run.law=$law --set run.switch=$sw \
        --set aero.cd_area="$cd_area" --set aero.k_flap="$k_flap" \
        --summary "$OUT/sweep/${sw}_${s}_${law}.json" 2>/dev/null || rc=$?
      if [ "$rc" -eq 2 ]; then echo "paper.sh: sweep run failed" >&2; exit 2; fi
    done
  done
done

"$PYTHON" - "$OUT" <<'PY'
import json, os, sys
out = sys.argv[1]
def load(p):
    with open(p) as f:
        return json.load(f)
def fmt(v, nd=3):
    return "-" if v is None else ("%.*f" % (nd, v))
# roll disturbance at t = 0 (level, rest) of the paper scenario, from its log
with open(os.path.join(out, "logs/paper_ntsmc.csv")) as f:
    head = f.readline().strip().split(",")
    t0 = float(f.readline().split(",")[head.index("taud_x")])
runs = [("NTSMC", load(os.path.join(out, "summaries/paper_ntsmc.json"))),
        ("SVNTSMC", load(os.path.join(out, "summaries/paper_svntsmc.json")))]
rows = [("diverged", lambda d: ("yes, " + d["diverged_reason"]) if d["diverged"] else "no")]
for a in ("phi", "theta", "psi"):
    rows += [(a + " RMS error (deg)", lambda d, a=a: fmt(d[a]["rms_err_deg"])),
             (a + " max abs error after 1 s (deg)", lambda d, a=a: fmt(d[a]["max_err_after_1s_deg"]))]
rows += [("phi 2 % settling time (s)", lambda d: fmt(d["phi"]["settling_time_s"]) if d["phi"]["settling_time_s"] is not None else "not settled"),
         ("phi overshoot (%)", lambda d: fmt(d["phi"]["overshoot_pct"], 1)),
         ("control effort (N^2 m^2 s)", lambda d: "%.3e" % d["control_effort"]),
         ("chattering index (N m/s)", lambda d: fmt(d["chattering_index"], 4)),
         ("rotor saturation time (s)", lambda d: fmt(d["saturation_time_s"])),
         ("bad-input events", lambda d: str(d["bad_input_events"])),
         ("roll disturbance mean / max (N m)", lambda d: "%.4f / %.4f" % (d["phi"]["dist_mean_Nm"], d["phi"]["dist_max_abs_Nm"])),
         ("simulated time (s)", lambda d: fmt(d["t_end_s"], 2))]
lines = ["| metric | " + " | ".join(n for n, _ in runs) + " |", "|---|" + "---|" * len(runs)]
for name, f in rows:
    lines.append("| %s | %s |" % (name, " | ".join(f(d).replace("|", "\\|") for _, d in runs)))
table = "\n".join(lines)

sw_lines = ["| switch | disturbance scale | roll disturbance at t = 0 / max (N m) | SMC | NTSMC | SVNTSMC | SVNTSMC_FA (variant) |",
            "|---|---|---|---|---|---|---|"]
for sw in ("tanh", "sign"):
    for s in ("0.02", "0.05", "0.1", "0.2", "1"):
        cells = []
        for law in ("smc", "ntsmc", "svntsmc", "svntsmc_fa"):
            d = load(os.path.join(out, "sweep/%s_%s_%s.json" % (sw, s, law)))
            if d["diverged"]:
                cells.append("lost at %.2f s" % d["t_end_s"])
            else:
                cells.append("held, max err %.1f deg" % d["phi"]["max_err_after_1s_deg"])
        # roll disturbance of the NTSMC run (its own attitude and thrusts)
        d = load(os.path.join(out, "sweep/%s_%s_ntsmc.json" % (sw, s)))
        tau0 = float(s) / 0.02 * abs(t0)
        sw_lines.append("| %s | %s | %.4f / %.4f | %s |" % (sw, s, tau0, d["phi"]["dist_max_abs_Nm"], " | ".join(cells)))
sweep = "\n".join(sw_lines)
text = ("## Paper scenario: NTSMC vs SVNTSMC\n\n" + table +
        "\n\n## Sensitivity: disturbance scale x physics' default aero coefficients, switching function\n\n" +
        "(1 = physics' defaults; the paper scenario is tanh at 0.02; 'max err' is the roll error after 1 s; "
        "SVNTSMC_FA is the variant keeping the switching authority k mu, docs/CONTROL.md, not the paper's law)\n\n" +
        sweep + "\n")
with open(os.path.join(out, "metrics.md"), "w") as f:
    f.write(text)
print()
print(text)
PY

# The paper's gains beside the tuned ones (docs/TUNING.md): every law on the
# paper scenario with its default gains (paper.ini) and with its tuned gains
# (conf/sitl/tuned.ini: the same scenario plus one [law.NAME] section per law).
TUNED=$HERE/conf/sitl/tuned.ini
LAWS="smc ntsmc svntsmc svntsmc_fa smc_dob ntsmc_dob svntsmc_dob pid indi ismc intsmc"
echo "== paper's gains vs tuned gains ($TUNED): every law"
for law in $LAWS; do
  RUN_SCEN=""
  run "$law" "gains_paper_$law"
  RUN_SCEN=$TUNED
  run "$law" "gains_tuned_$law"
done
RUN_SCEN=""
"$SITL" --scenario "$TUNED" --print-scenario >"$OUT/logs/tuned_resolved.ini"
"$PYTHON" "$HERE/tools/plot_sitl.py" --out "$OUT/plots_tuned" --scenario "$OUT/logs/tuned_resolved.ini" \
  --title "Tuned gains: $(scenario_title "$OUT/logs/tuned_resolved.ini")" \
  $(for law in $LAWS; do printf '%s ' "$OUT/logs/gains_tuned_$law.csv=$law"; done) >/dev/null
echo "plots: $OUT/plots_tuned/{angles,rates,sliding,thrusts,torques}.png"
"$PYTHON" - "$OUT" $LAWS <<'PY'
import json, os, sys
out, laws = sys.argv[1], sys.argv[2:]
def load(tag):
    with open(os.path.join(out, "summaries", tag + ".json")) as f:
        return json.load(f)
def cell(d, key):
    if key == "lost":
        return ("lost at %.2f s" % d["t_end_s"]) if d["diverged"] else "held"
    if key in ("rms", "max"):
        return "%.3f" % d["phi"]["rms_err_deg" if key == "rms" else "max_err_after_1s_deg"]
    return "%.4f" % d["chattering_index"]
lines = ["| law | paper gains: run | RMS roll (deg) | max roll err after 1 s (deg) | chattering (N m/s) "
         "| tuned gains: run | RMS roll (deg) | max roll err after 1 s (deg) | chattering (N m/s) |",
         "|---|---|---|---|---|---|---|---|---|"]
for law in laws:
    p, t = load("gains_paper_" + law), load("gains_tuned_" + law)
    lines.append("| %s | %s |" % (law, " | ".join(cell(d, k) for d in (p, t) for k in ("lost", "rms", "max", "chat"))))
text = ("## Paper's gains vs tuned gains (conf/sitl/tuned.ini), paper scenario, one run each\n\n" +
        "\n".join(lines) + "\n")
with open(os.path.join(out, "metrics_tuned.md"), "w") as f:
    f.write(text)
print()
print(text)
PY
echo "logs: $OUT/logs  summaries: $OUT/summaries  tables: $OUT/metrics.md $OUT/metrics_tuned.md"
