# Shared settings of scripts/ppz_build.sh and scripts/nps_test.sh (sourced).
# PAPARAZZI_HOME: a user's full Paparazzi checkout when set; otherwise the
# vendored tree extracted into build-ppz/paparazzi (PPZ_OWN_HOME=1).

PPZ_BUILD=${PPZ_BUILD:-$SRC/build-ppz}
PPZ_PREFIX=$PPZ_BUILD/prefix
PPZ_ARCHIVE=paparazzi-f19834aa-build-subset.tar.gz
if [ -n "${PAPARAZZI_HOME:-}" ]; then
  PPZ_OWN_HOME=0
else
  PPZ_OWN_HOME=1
  PAPARAZZI_HOME=$PPZ_BUILD/paparazzi
fi
PAPARAZZI_SRC=${PAPARAZZI_SRC:-$PAPARAZZI_HOME}
export PAPARAZZI_HOME PAPARAZZI_SRC

# the prefix of Ivy, ivy-ocaml and JSBSim comes first
PPZ_OCAMLPATH=$PPZ_PREFIX/lib/ocaml
export PKG_CONFIG_PATH=$PPZ_PREFIX/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
export OCAMLPATH=$PPZ_OCAMLPATH${OCAMLPATH:+:$OCAMLPATH}
export LIBRARY_PATH=$PPZ_PREFIX/lib${LIBRARY_PATH:+:$LIBRARY_PATH}
export CPATH=$PPZ_PREFIX/include${CPATH:+:$CPATH}
export CAML_LD_LIBRARY_PATH=$PPZ_OCAMLPATH/stublibs:$PPZ_OCAMLPATH/ivy:$PPZ_OCAMLPATH/glibivy${CAML_LD_LIBRARY_PATH:+:$CAML_LD_LIBRARY_PATH}

# The project's aircraft: name and airframe (conf/airframes/). The first two
# are built by ppz-build; the NPS comparison variants are written by nps_test.sh.
PPZ_AIRCRAFTS=(smc_testbed_ardrone2 smc_ardrone2)
PPZ_AC_ID0=31
# nps_test.sh appends its variants here before calling write_conf
PPZ_AIRCRAFT_ALL=("${PPZ_AIRCRAFTS[@]}" ${PPZ_EXTRA_AIRCRAFTS:-})

# FLIGHT_PLAN=path: a user's flight plan for the free-flight aircraft and its
# NPS variants (copied to conf/flight_plans/user_<name> by ppz_build.sh's
# write_conf: beside flight_plan.dtd, which plans name relatively); default
# the project's step plan
ppz_flight_plan() {
  if [ -n "${FLIGHT_PLAN:-}" ]; then
    echo "flight_plans/user_$(basename "$FLIGHT_PLAN")"
  else
    echo "flight_plans/smc_nps_steps.xml"
  fi
}

# ppz_aircraft_entry NAME AC_ID: one <aircraft> of conf/conf.xml
ppz_aircraft_entry() {
  local name=$1 id=$2 airframe fp tm
  airframe="airframes/$name.xml"
  fp="flight_plans/rotorcraft_basic.xml"
  tm="telemetry/smc_rotorcraft.xml"
  case $name in smc_ardrone2*) fp=$(ppz_flight_plan) ;; esac
  # the identification flight of scripts/nps_identify.sh: its plan, SMC_IDENT every tick
  case $name in *_ident_fly) fp="flight_plans/smc_nps_identify.xml"; tm="telemetry/smc_ident.xml" ;; esac
  cat <<EOF
  <aircraft name="$name" ac_id="$id"
   airframe="$airframe"
   radio="radios/dummy.xml"
   telemetry="$tm"
   flight_plan="$fp"
   settings="settings/rotorcraft_basic.xml settings/nps.xml"
   settings_modules=""
   gui_color="blue"/>
EOF
}
