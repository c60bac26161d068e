#!/bin/sh
# Validate every XML file under conf/ against the Paparazzi DTD of its kind:
#   conf/modules/*.xml   -> $PAPARAZZI_HOME/conf/modules/module.dtd
#   conf/airframes/*.xml -> $PAPARAZZI_HOME/conf/airframes/airframe.dtd
#   conf/settings/*.xml  -> $PAPARAZZI_HOME/conf/settings/settings.dtd
#   conf/flight_plans/*.xml, conf/telemetry/*.xml -> flight_plans/flight_plan.dtd,
#       telemetry/telemetry.dtd when PAPARAZZI_HOME has them (a full tree),
#       else well-formedness only (the shared partial home has no such DTD)
#   conf/messages/*.xml  -> well-formed, every message with a distinct name and id
# (elsewhere: by root element, module / airframe / settings).
#   check_xml.sh REPO_ROOT
# PAPARAZZI_HOME comes from the environment at test time; default the shared
# partial home beside the repository: REPO_ROOT/../shared/paparazzi.
set -u
REPO=$1
PH=${PAPARAZZI_HOME:-$REPO/../shared/paparazzi}
if ! command -v xmllint >/dev/null 2>&1; then
  echo "FAIL: xmllint not found (Debian package libxml2-utils)"
  exit 1
fi
for kind in modules/module airframes/airframe settings/settings; do
  if [ ! -f "$PH/conf/$kind.dtd" ]; then
    echo "FAIL: $PH/conf/$kind.dtd not found: set PAPARAZZI_HOME to a Paparazzi tree (or the shared partial home with the DTDs)"
    exit 1
  fi
done
status=0
n=0
for f in $(find "$REPO/conf" -name '*.xml' | sort); do
  case "$f" in
    */conf/modules/*) dtd=modules/module ;;
    */conf/airframes/*) dtd=airframes/airframe ;;
    */conf/settings/*) dtd=settings/settings ;;
    */conf/flight_plans/*|*/conf/telemetry/*)
      case "$f" in */conf/flight_plans/*) dtd=flight_plans/flight_plan ;; *) dtd=telemetry/telemetry ;; esac
      if [ ! -f "$PH/conf/$dtd.dtd" ]; then
        if xmllint --noout "$f"; then
          echo "ok   $f (well-formed; no $dtd.dtd in $PH)"
        else
          echo "FAIL $f (not well-formed)"; status=1
        fi
        n=$((n + 1))
        continue
      fi ;;
    */conf/messages/*)
      nm=$(xmllint --xpath 'count(//message)' "$f" 2>/dev/null || echo 0)
      ids=$(xmllint --xpath '//message/@id' "$f" 2>/dev/null | tr ' ' '\n' | grep -c . || true)
      uids=$(xmllint --xpath '//message/@id' "$f" 2>/dev/null | tr ' ' '\n' | grep . | sort -u | wc -l)
      unames=$(xmllint --xpath '//message/@name' "$f" 2>/dev/null | tr ' ' '\n' | grep . | sort -u | wc -l)
      if [ "$nm" -gt 0 ] && [ "$ids" -eq "$nm" ] && [ "$uids" -eq "$nm" ] && [ "$unames" -eq "$nm" ]; then
        echo "ok   $f ($nm messages, distinct names and ids)"
      else
        echo "FAIL $f: $nm messages, $uids distinct ids, $unames distinct names"; status=1
      fi
      n=$((n + 1))
      continue ;;
    *)
      root=$(xmllint --xpath 'name(/*)' "$f" 2>/dev/null)
      case "$root" in
        module) dtd=modules/module ;;
        airframe) dtd=airframes/airframe ;;
        settings) dtd=settings/settings ;;
        *) echo "FAIL: $f: unknown kind of XML (root element '$root')"; status=1; continue ;;
      esac ;;
  esac
  dir=$(dirname "$PH/conf/$dtd.dtd")
  if xmllint --noout --path "$dir" --dtdvalid "$PH/conf/$dtd.dtd" "$f"; then
    echo "ok   $f ($dtd.dtd)"
  else
    echo "FAIL $f ($dtd.dtd)"
    status=1
  fi
  n=$((n + 1))
done
if [ $n -eq 0 ]; then
  echo "FAIL: no XML under $REPO/conf"
  exit 1
fi
echo "$n XML files checked against $PH"
exit $status
