# NPS builds shared by scripts/nps_test.sh and scripts/nps_campaign.sh (sourced
# after scripts/ppz_env.sh). One build per controller: the SMC-family laws all
# fly smc_ardrone2's simsitl (make ppz-build; the law is chosen at run time by
# the module smc_nps_run), each stock controller its variant of the airframe.

SMC_CONFIG_H="$SRC/sw/airborne/modules/stabilization/smc_config.h"

# nps_law_names: the SMC-family laws of enum smc_law (the one registry), lower case
nps_law_names() {
  sed -n 's/^ *SMC_LAW_\([A-Z0-9_]*\) *= *[0-9]*,.*/\1/p' "$SMC_CONFIG_H" | tr 'A-Z' 'a-z' | tr '\n' ' '
}

# nps_law_number NAME: its enum smc_law value (exit 1 naming it when unknown)
nps_law_number() {
  local n
  n=$(sed -n "s/^ *SMC_LAW_$(echo "$1" | tr 'a-z' 'A-Z') *= *\([0-9]*\),.*/\1/p" "$SMC_CONFIG_H")
  [ -n "$n" ] || { echo "nps: '$1' is neither an enum smc_law name ($(nps_law_names)) nor a stock controller" >&2; return 1; }
  echo "$n"
}

nps_is_stock() { case $1 in int_quat|int_quat_i|indi_simple|indi) return 0 ;; esac; return 1; }

# nps_build_name CONTROLLER: the aircraft whose simsitl flies it
nps_build_name() { if nps_is_stock "$1"; then echo "smc_ardrone2_nps_$1"; else echo smc_ardrone2; fi; }

# nps_build_stock BASE_AIRFRAME LOG CONTROLLER...: write and build the stock
# variants whose airframe or module sources changed or whose simsitl is
# missing (PPZ_EXTRA_AIRCRAFTS must list them before ppz_env.sh)
nps_build_stock() {
  local base=$1 log=$2 c n tmp specs=() build=()
  shift 2
  for c in "$@"; do nps_is_stock "$c" && specs+=("smc_ardrone2_nps_$c:$c:0"); done
  [ ${#specs[@]} -gt 0 ] || return 0
  tmp=$(mktemp -d)
  "$PYTHON" "$SRC/scripts/nps_variants.py" "$base" "$tmp" "${specs[@]}" || { rm -rf "$tmp"; return 1; }
  for c in "${specs[@]}"; do
    n=${c%%:*}
    local af="$PAPARAZZI_HOME/conf/airframes/$n.xml" stamp="$PAPARAZZI_HOME/var/aircrafts/$n/nps/smc_build.stamp"
    if [ ! -x "$PAPARAZZI_HOME/var/aircrafts/$n/nps/simsitl" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$(nps_build_key "$tmp/$n.xml")" ]; then
      cp "$tmp/$n.xml" "$af"
      # a fresh aircraft directory: a generated modules.h was seen to survive
      # an airframe change (a stale module list, undeclared MODULE_*_ID)
      rm -rf "${PAPARAZZI_HOME:?}/var/aircrafts/$n"
      build+=("$n")
    fi
  done
  rm -rf "$tmp"
  [ ${#build[@]} -gt 0 ] || { echo "nps: stock builds up to date"; return 0; }
  local t0
  t0=$(date +%s)
  PPZ_TARGETS=nps "$SRC/scripts/ppz_build.sh" "${build[@]}" >"$log" 2>&1 ||
    { tail -20 "$log"; echo "nps: building ${build[*]} failed (log $log)" >&2; return 1; }
  for n in "${build[@]}"; do
    nps_build_key "$PAPARAZZI_HOME/conf/airframes/$n.xml" >"$PAPARAZZI_HOME/var/aircrafts/$n/nps/smc_build.stamp"
  done
  echo "nps: built ${build[*]} in $(( $(date +%s) - t0 )) s"
}

# nps_build_key AIRFRAME: what a stock build depends on of ours (its airframe,
# the flight plan compiled into it and the module sources it links), as one checksum
nps_build_key() {
  cat "$1" "${FLIGHT_PLAN:-$SRC/conf/flight_plans/smc_nps_steps.xml}" \
    "$SRC"/sw/airborne/modules/stabilization/*.[ch] "$SRC"/sw/airborne/modules/actuators/smc_*.[ch] \
    "$SRC"/conf/modules/*.xml | sha1sum | cut -d' ' -f1
}
