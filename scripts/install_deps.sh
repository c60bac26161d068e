#!/usr/bin/env bash
# Install what a fresh Debian machine lacks to build, test and plot.
# Idempotent; needs root (or sudo). Used by the README's quick start and by .ci/run.
set -euo pipefail

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi

HOST_PKGS=(
  build-essential cmake pkg-config      # host build
  check libsubunit-dev                  # C unit tests
  libeigen3-dev                         # independent matrix references (tests only)
  libinih-dev                           # scenario INI parser
  python3 python3-matplotlib python3-numpy  # plots and reports
  python3-cmaes                         # the gain tuner's CMA-ES (tools/smc_tune.py)
  python3-scipy                         # identification (tools/smc_identify.py)
  libxml2-utils                         # xmllint: module/airframe XML against Paparazzi's DTDs
  clang libclang-rt-14-dev              # libFuzzer harnesses
  valgrind                              # instruction counts (smc_bench)
  gcc-arm-linux-gnueabihf g++-arm-linux-gnueabihf binutils-arm-linux-gnueabihf  # Cortex-A8 target
  qemu-user-static                      # run the target tests under emulation
  slurm-wlm munge                       # Monte Carlo shards on Slurm (scripts/mc_slurm.sh, its CTest)
  # real Paparazzi build (make ppz-build: ground generators, ardrone2 firmware)
  ocaml ocaml-findlib ocamlbuild libxml-light-ocaml-dev libocamlnet-ocaml-dev libocamlnet-ssl-ocaml-dev
  libglib2.0-dev libpcre3-dev patch file gcc-arm-linux-gnueabi g++-arm-linux-gnueabi
  libgsl-dev libsdl1.2-dev              # NPS simulator (JSBSim is built from ../shared/vendor)
  python3-lxml                          # pprzlink's Python library (NPS flight logger)
)
# check for armhf comes through Debian multiarch.
ARM_PKGS=(check:armhf libsubunit-dev:armhf)

missing=()
for p in "${HOST_PKGS[@]}" "${ARM_PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
if ! dpkg --print-foreign-architectures | grep -qx armhf; then
  $SUDO dpkg --add-architecture armhf
fi
$SUDO apt-get update
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y "${HOST_PKGS[@]}" "${ARM_PKGS[@]}"
