#!/bin/sh
# make install / scripts/install_paparazzi.sh: into a minimal fake Paparazzi
# tree (the marker files only) every module file lands at its matching path,
# byte for byte; a directory that is not a Paparazzi tree is refused with
# exit 2 and left untouched; --dry-run writes nothing.
#   test_install.sh REPO_ROOT
set -u
R=$1
S=$R/scripts/install_paparazzi.sh
T=$(mktemp -d "${TMPDIR:-/tmp}/smc_install_test.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# not a tree: refused, nothing written
mkdir -p "$T/not_pprz"
sh "$S" "$T/not_pprz" > "$T/out" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "non-Paparazzi dir: exit $rc, expected 2"
grep -q "is not a Paparazzi tree" "$T/out" || fail "no clear refusal message: $(cat "$T/out")"
[ -z "$(find "$T/not_pprz" -type f)" ] || fail "files written into a non-Paparazzi dir"
sh "$S" "$T/does_not_exist" > /dev/null 2>&1 && fail "missing dir accepted"
sh "$S" > /dev/null 2>&1 && fail "no argument accepted"

# a minimal tree
P=$T/pprz
mkdir -p "$P/sw/airborne/firmwares/rotorcraft/stabilization" "$P/sw/airborne/modules/actuators" \
         "$P/conf/modules" "$P/conf/airframes"
touch "$P/sw/airborne/firmwares/rotorcraft/stabilization.h" \
      "$P/sw/airborne/firmwares/rotorcraft/stabilization/stabilization_attitude.h" \
      "$P/conf/modules/module.dtd" "$P/conf/airframes/airframe.dtd"
before=$(find "$P" -type f | wc -l)
sh "$S" --dry-run "$P" > /dev/null || fail "dry run failed"
[ "$(find "$P" -type f | wc -l)" -eq "$before" ] || fail "dry run wrote files"

sh "$S" "$P" > "$T/out" || fail "install failed: $(cat "$T/out")"
n=0
for f in sw/airborne/modules/stabilization/stabilization_attitude_smc.c \
         sw/airborne/modules/stabilization/stabilization_attitude_smc.h \
         sw/airborne/modules/stabilization/smc_airframe_defaults.h \
         sw/airborne/modules/stabilization/smc_ref_model.c \
         sw/airborne/modules/stabilization/smc_controller.c \
         sw/airborne/modules/stabilization/smc_mixer.c \
         sw/airborne/modules/actuators/smc_motor_mixing.c \
         sw/airborne/modules/actuators/smc_motor_mixing.h \
         conf/modules/stabilization_smc.xml conf/modules/smc_motor_mixing.xml \
         conf/airframes/smc_testbed_ardrone2.xml; do
  cmp -s "$R/$f" "$P/$f" || fail "$f not installed at its matching path"
  n=$((n + 1))
done
# every source the module XML lists is installed
for src in $(grep -o '<file name="[a-z_0-9]*\.c"' "$R/conf/modules/stabilization_smc.xml" | sed 's/<file name="\(.*\)"/\1/'); do
  [ -f "$P/sw/airborne/modules/stabilization/$src" ] || fail "stabilization_smc.xml lists $src, not installed"
  n=$((n + 1))
done
for src in $(grep -o '<file name="[a-z_0-9]*\.c"' "$R/conf/modules/smc_motor_mixing.xml" | sed 's/<file name="\(.*\)"/\1/'); do
  [ -f "$P/sw/airborne/modules/actuators/$src" ] || fail "smc_motor_mixing.xml lists $src, not installed"
  n=$((n + 1))
done
# a second install is idempotent
sh "$S" "$P" > "$T/out2" || fail "re-install failed"
grep -q "^replace" "$T/out2" && fail "re-install replaced identical files"

# the modules' messages are merged into conf/messages.xml when the tree has
# pprzlink's definitions: kept stock messages, the three SMC ones, idempotent,
# an id clash refused naming both messages
ML=$P/sw/ext/pprzlink/message_definitions/v1.0
mkdir -p "$ML"
cat > "$ML/messages.xml" <<'XML'
<?xml version="1.0"?>
<!DOCTYPE protocol SYSTEM "messages.dtd">
<protocol>
  <msg_class name="telemetry" id="1">
    <message name="AUTOPILOT_VERSION" id="1"><field name="version" type="uint32"/></message>
  </msg_class>
</protocol>
XML
sh "$S" "$P" > "$T/out3" || fail "install with pprzlink messages failed: $(cat "$T/out3")"
M=$P/conf/messages.xml
for m in AUTOPILOT_VERSION SMC_ATTITUDE SMC_MIXER SMC_NPS_TRUTH; do
  [ "$(grep -c "name=\"$m\"" "$M")" -eq 1 ] || fail "$m not exactly once in the merged $M"
  n=$((n + 1))
done
grep -q '<!DOCTYPE protocol' "$M" || fail "merged messages.xml lost its DOCTYPE"
cp "$M" "$T/m1"
sh "$S" "$P" > /dev/null || fail "second install with messages failed"
cmp -s "$M" "$T/m1" || fail "merging twice changed conf/messages.xml"
sed 's/name="AUTOPILOT_VERSION" id="1"/name="AUTOPILOT_VERSION" id="192"/' "$T/m1" > "$M"
sh "$S" "$P" > "$T/out4" 2>&1 && fail "an id clash was accepted"
grep -q "id 192 of SMC_ATTITUDE is already AUTOPILOT_VERSION" "$T/out4" || fail "unclear id-clash refusal: $(cat "$T/out4")"
echo "OK: $n checks"
