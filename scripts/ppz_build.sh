#!/usr/bin/env bash
# Build a real Paparazzi firmware and NPS simulator with the SMC modules.
#
#   scripts/ppz_build.sh [AIRCRAFT...]        (make ppz-build)
#
# Paparazzi tree: $PAPARAZZI_HOME when set (a user's full checkout), else
# build-ppz/paparazzi, extracted from the vendored build subset in
# ../shared/vendor/ (never into the source tree). Ivy (C and OCaml) and
# JSBSim 1.1.14 (libJSBSim, static) are built from the vendored archives into
# build-ppz/prefix; each step leaves a stamp, so a second run reuses it.
# Then: the modules are installed with the project's own installer, a
# conf/conf.xml with the project's aircraft is written, Paparazzi's ground
# steps run, and for each aircraft `ap.compile` and `nps.compile` (Paparazzi's
# own Makefiles and warning flags).
#
# Environment: PPZ_TARGETS ("ap nps", default) restricts the targets;
# JOBS (2) the parallel jobs of the JSBSim build; VENDOR (../shared/vendor).
set -euo pipefail

SRC=$(cd "$(dirname "$0")/.." && pwd)
. "$SRC/scripts/ppz_env.sh"

VENDOR=${VENDOR:-$SRC/../shared/vendor}
JOBS=${JOBS:-2}
PPZ_TARGETS=${PPZ_TARGETS:-ap nps}
AIRCRAFTS=("$@")
[ ${#AIRCRAFTS[@]} -gt 0 ] || AIRCRAFTS=("${PPZ_AIRCRAFTS[@]}")

log() { echo "ppz_build: $*"; }
die() { echo "ppz_build: error: $*" >&2; exit 1; }
need_archive() {
  [ -f "$VENDOR/$1" ] || die "vendored archive $VENDOR/$1 is missing (VENDOR=$VENDOR)"
}
# time_step NAME CMD...: run CMD, print how long it took
time_step() {
  local name=$1 t0 t1
  shift
  t0=$(date +%s)
  "$@"
  t1=$(date +%s)
  log "$name: $((t1 - t0)) s"
}

extract_paparazzi() {
  [ -f "$PPZ_BUILD/paparazzi.stamp" ] && return 0
  need_archive "$PPZ_ARCHIVE"
  rm -rf "$PAPARAZZI_HOME"
  mkdir -p "$PAPARAZZI_HOME"
  tar -xzf "$VENDOR/$PPZ_ARCHIVE" -C "$PAPARAZZI_HOME"
  touch "$PPZ_BUILD/paparazzi.stamp"
}

# fresh_source ARCHIVE DIR: DIR (under build-ppz/src) extracted anew from ARCHIVE
fresh_source() {
  need_archive "$1"
  rm -rf "$PPZ_BUILD/src/$2" && mkdir -p "$PPZ_BUILD/src"
  tar -xzf "$VENDOR/$1" -C "$PPZ_BUILD/src"
  [ -d "$PPZ_BUILD/src/$2" ] || die "$VENDOR/$1 has no top directory $2"
}

build_ivy_c() {
  [ -f "$PPZ_PREFIX/ivy-c.stamp" ] && return 0
  local d="$PPZ_BUILD/src/ivy-c"
  fresh_source ivy-c-4fe8d4c.tar.gz ivy-c
  # static libraries only (PIC): nothing to find at run time
  make -C "$d/src" PREFIX="$PPZ_PREFIX" libivy.a libglibivy.a pkgconf >"$d/build.log" 2>&1 ||
    { tail -20 "$d/build.log"; die "ivy-c build failed (log $d/build.log)"; }
  mkdir -p "$PPZ_PREFIX/lib/pkgconfig" "$PPZ_PREFIX/include/Ivy"
  cp "$d/src/libivy.a" "$d/src/libglibivy.a" "$PPZ_PREFIX/lib/"
  cp "$d"/src/*.h "$PPZ_PREFIX/include/Ivy/"
  # static libs: their pcre dependency goes into Libs, not Libs.private
  for pc in ivy-c ivy-glib; do
    sed -e 's/^Libs.private:/Libs.extra:/' "$d/src/$pc.pc" |
      awk '/^Libs:/{l=$0; next} /^Libs.extra:/{sub(/^Libs.extra:/, ""); print l $0; next} {print}' \
      >"$PPZ_PREFIX/lib/pkgconfig/$pc.pc"
  done
  touch "$PPZ_PREFIX/ivy-c.stamp"
}

build_ivy_ocaml() {
  [ -f "$PPZ_PREFIX/ivy-ocaml.stamp" ] && return 0
  local d="$PPZ_BUILD/src/ivy-ocaml"
  fresh_source ivy-ocaml-1.3.1.tar.gz ivy-ocaml
  # OCaml >= 4.10 strings are immutable (safe-string): the project's patch
  patch -d "$d" -p1 <"$SRC/scripts/patches/ivy-ocaml-safe-string.patch" >/dev/null
  mkdir -p "$PPZ_OCAMLPATH"
  make -C "$d" ivy glibivy >"$d/build.log" 2>&1 ||
    { tail -20 "$d/build.log"; die "ivy-ocaml build failed (log $d/build.log)"; }
  local f
  for f in ivy glibivy; do
    ocamlfind remove -destdir "$PPZ_OCAMLPATH" "$f" >/dev/null 2>&1 || true
  done
  make -C "$d" install IVY_INST_FILES="$(cd "$d" && ls ivy*.cm* ivy*.mli ivy-ocaml.* libivy-ocaml.a dllivy-ocaml.so 2>/dev/null | tr '\n' ' ')" \
    GLIBIVY_INST_FILES="$(cd "$d" && ls glibIvy*.cm* glibIvy.mli glibivy-ocaml.* libglibivy-ocaml.a dllglibivy-ocaml.so 2>/dev/null | tr '\n' ' ')" \
    TKIVY_INST_FILES="" OCAMLFINDFLAGS="-destdir $PPZ_OCAMLPATH -ldconf ignore" >>"$d/build.log" 2>&1 || true
  ocamlfind remove -destdir "$PPZ_OCAMLPATH" tkivy >/dev/null 2>&1 || true  # empty: no Tk
  ocamlfind query ivy glibivy >/dev/null 2>&1 ||
    { tail -20 "$d/build.log"; die "ivy-ocaml install failed (log $d/build.log)"; }
  touch "$PPZ_PREFIX/ivy-ocaml.stamp"
}

build_jsbsim() {
  [ -f "$PPZ_PREFIX/jsbsim.stamp" ] && return 0
  need_archive jsbsim-1.1.14.tar.gz
  local s="$PPZ_BUILD/src/jsbsim-1.1.14" b="$PPZ_BUILD/src/jsbsim-build"
  if [ ! -f "$s/CMakeLists.txt" ]; then
    mkdir -p "$PPZ_BUILD/src"
    tar -xzf "$VENDOR/jsbsim-1.1.14.tar.gz" -C "$PPZ_BUILD/src"
  fi
  mkdir -p "$b"
  cmake -S "$s" -B "$b" -DCMAKE_BUILD_TYPE=Release -DBUILD_DOCS=OFF -DBUILD_PYTHON_MODULE=OFF \
    -DBUILD_SHARED_LIBS=OFF -DCMAKE_INSTALL_PREFIX="$PPZ_PREFIX" >"$b/cfg.log" 2>&1 ||
    { tail -20 "$b/cfg.log"; die "JSBSim configure failed (log $b/cfg.log)"; }
  cmake --build "$b" --target libJSBSim -j "$JOBS" >"$b/build.log" 2>&1 ||
    { tail -20 "$b/build.log"; die "JSBSim build failed (log $b/build.log)"; }
  # install the library, headers and pkg-config file only (no JSBSim executable)
  cmake -DCMAKE_INSTALL_COMPONENT=devel -P "$b/src/cmake_install.cmake" >"$b/install.log" 2>&1 ||
    { tail -20 "$b/install.log"; die "JSBSim install failed (log $b/install.log)"; }
  mkdir -p "$PPZ_PREFIX/lib/pkgconfig"
  cp "$b/JSBSim.pc" "$PPZ_PREFIX/lib/pkgconfig/"
  pkg-config --exists JSBSim || die "JSBSim.pc not found after install in $PPZ_PREFIX"
  touch "$PPZ_PREFIX/jsbsim.stamp"
}

# conf/conf.xml: the project's aircraft (ids from ppz_env.sh)
# user_aircraft CONF " OURS " "IDS": the <aircraft> entries of CONF that are
# not the project's (name not in OURS, not an smc_ardrone2_nps_ variant);
# one whose ac_id clashes with ours is dropped with a warning
user_aircraft() {
  /usr/bin/python3 - "$@" <<'PY'
import sys
import xml.etree.ElementTree as ET
conf, ours, ids = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
try:
    root = ET.parse(conf).getroot()
except ET.ParseError as e:
    sys.exit("ppz_build: error: %s is not well-formed XML (%s): fix or remove it" % (conf, e))
for ac in root.findall("aircraft"):
    name = ac.get("name", "")
    if name in ours or name.startswith("smc_ardrone2_nps_"):
        continue
    if ac.get("ac_id") in ids:
        print("ppz_build: warning: aircraft %s of %s dropped: its ac_id %s is one of the project's (%s-%s)"
              % (name, conf, ac.get("ac_id"), ids[0], ids[-1]), file=sys.stderr)
        continue
    ac.tail = "\n"
    print("  " + ET.tostring(ac, encoding="unicode").strip())
PY
}

write_conf() {
  local conf="$PAPARAZZI_HOME/conf/conf.xml" i
  if [ -f "$conf" ] && ! grep -q "written by the SMC module's ppz_build" "$conf"; then
    cp "$conf" "$conf.before-smc"
    log "kept the existing conf.xml as conf.xml.before-smc"
  fi
  if [ -n "${FLIGHT_PLAN:-}" ]; then
    [ -f "$FLIGHT_PLAN" ] || die "FLIGHT_PLAN=$FLIGHT_PLAN: no such file"
    cp "$FLIGHT_PLAN" "$PAPARAZZI_HOME/conf/flight_plans/user_$(basename "$FLIGHT_PLAN")"
  fi
  local ours ids=() keep=""
  ours=" ${PPZ_AIRCRAFT_ALL[*]} "
  for i in "${!PPZ_AIRCRAFT_ALL[@]}"; do ids+=($((PPZ_AC_ID0 + i))); done
  # a user's own aircraft in conf.xml are kept (ours are rewritten)
  [ -f "$conf" ] && keep=$(user_aircraft "$conf" "$ours" "${ids[*]}")
  {
    echo '<!-- written by the SMC module'"'"'s ppz_build.sh: the project'"'"'s aircraft, then the user'"'"'s -->'
    echo '<conf>'
    for i in "${!PPZ_AIRCRAFT_ALL[@]}"; do
      ppz_aircraft_entry "${PPZ_AIRCRAFT_ALL[$i]}" $((PPZ_AC_ID0 + i))
    done
    [ -z "$keep" ] || echo "$keep"
    echo '</conf>'
  } >"$conf.tmp"
  # unchanged: keep its date (Paparazzi regenerates every aircraft's files otherwise)
  if cmp -s "$conf.tmp" "$conf"; then rm -f "$conf.tmp"; else mv "$conf.tmp" "$conf"; fi
}

ground() {
  local l="$PPZ_BUILD/logs/ground.log"
  make -C "$PAPARAZZI_HOME" conf libpprz generators static_h >"$l" 2>&1 ||
    { tail -30 "$l"; die "Paparazzi ground steps failed (log $l)"; }
}

compile_ac() {
  local ac=$1 tgt=$2 l="$PPZ_BUILD/logs/$1.$2.log" dir="$PAPARAZZI_HOME/var/aircrafts/$1/$2" key
  # Paparazzi's generated headers (modules.h) survive an airframe change and
  # then name modules it no longer links: a changed airframe builds afresh
  key=$(sha1sum <"$PAPARAZZI_HOME/conf/airframes/$ac.xml" | cut -d' ' -f1)
  [ "$(cat "$dir/smc_airframe.sha1" 2>/dev/null)" = "$key" ] || rm -rf "$dir"
  make -C "$PAPARAZZI_HOME" AIRCRAFT="$ac" "$tgt.compile" >"$l" 2>&1 ||
    { grep -E "error|Error" "$l" | head -20; die "$ac $tgt.compile failed (log $l)"; }
  echo "$key" >"$dir/smc_airframe.sha1"
  # Paparazzi's own warning flags; the SMC sources must be clean under them
  if grep -E "(smc_|stabilization_attitude_smc)[a-z_]*\.[ch]:[0-9]+:[0-9]+: warning:" "$l"; then
    die "$ac $tgt.compile: warnings in the SMC sources (log $l)"
  fi
}

main() {
  mkdir -p "$PPZ_BUILD/logs" "$PPZ_PREFIX"
  if [ "$PPZ_OWN_HOME" = 1 ]; then
    time_step "extract Paparazzi" extract_paparazzi
  fi
  [ -f "$PAPARAZZI_HOME/conf/Makefile.nps" ] ||
    die "PAPARAZZI_HOME=$PAPARAZZI_HOME is not a Paparazzi tree (no conf/Makefile.nps)"
  time_step "ivy-c" build_ivy_c
  time_step "ivy-ocaml" build_ivy_ocaml
  case " $PPZ_TARGETS " in *" nps "*) time_step "JSBSim" build_jsbsim ;; esac
  "$SRC/scripts/install_paparazzi.sh" "$PAPARAZZI_HOME" >"$PPZ_BUILD/logs/install.log" ||
    die "installing the modules failed (log $PPZ_BUILD/logs/install.log)"
  log "modules installed into $PAPARAZZI_HOME ($(tail -2 "$PPZ_BUILD/logs/install.log" | head -1))"
  write_conf
  time_step "ground steps" ground
  local ac tgt
  for ac in "${AIRCRAFTS[@]}"; do
    for tgt in $PPZ_TARGETS; do
      time_step "$ac $tgt.compile" compile_ac "$ac" "$tgt"
    done
  done
  for ac in "${AIRCRAFTS[@]}"; do
    for tgt in $PPZ_TARGETS; do
      case $tgt in
        ap) log "$ac: $(ls -l "$PAPARAZZI_HOME/var/aircrafts/$ac/ap/ap.elf" | awk '{print $5}') bytes ap.elf" ;;
        nps) log "$ac: $PAPARAZZI_HOME/var/aircrafts/$ac/nps/simsitl" ;;
      esac
    done
  done
}

main
