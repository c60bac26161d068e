# Copyright (C) 2026 The SMC attitude module authors
# SPDX-License-Identifier: GPL-2.0-or-later
#
# What the Slurm front ends (scripts/mc_slurm.sh, tune_slurm.sh,
# nps_slurm.sh) share: sourced, not run.

# slurm_posint PROG OPT VALUE: exit 2 naming the option unless VALUE is a
# positive integer.
slurm_posint() {
  case $3 in
    ''|*[!0-9]*|0) echo "$1: $2 $3: expected a positive integer" >&2; exit 2 ;;
  esac
}

# slurm_need_sbatch PROG: exit 2 unless the Slurm client is installed.
slurm_need_sbatch() {
  command -v sbatch >/dev/null || { echo "$1: sbatch not found (Slurm client)" >&2; exit 2; }
}

# slurm_sbatch_base PARTITION TIME: the array SB, sbatch --parsable with the
# partition and time limit when given (empty: the cluster's defaults).
slurm_sbatch_base() {
  SB=(sbatch --parsable)
  if [ -n "$1" ]; then SB+=(--partition "$1"); fi
  if [ -n "$2" ]; then SB+=(--time "$2"); fi
}
