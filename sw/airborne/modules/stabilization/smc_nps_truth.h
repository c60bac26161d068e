/*
 * Copyright (C) 2026 The SMC attitude module authors
 *
 * This file is part of paparazzi.
 *
 * paparazzi is free software; you can redistribute it and/or modify
 * it under the terms of the GNU General Public License as published by
 * the Free Software Foundation; either version 2, or (at your option)
 * any later version.
 *
 * paparazzi is distributed in the hope that it will be useful,
 * but WITHOUT ANY WARRANTY; without even the implied warranty of
 * MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the
 * GNU General Public License for more details.
 *
 * You should have received a copy of the GNU General Public License
 * along with paparazzi; see the file COPYING.  If not, see
 * <http://www.gnu.org/licenses/>.
 */

/**
 * @file modules/stabilization/smc_nps_truth.h
 * @brief NPS only: SMC_NPS_TRUTH telemetry (setpoint, estimate, simulator
 *        truth) for the comparison flights; see smc_nps_truth.c.
 */

#ifndef SMC_NPS_TRUTH_H
#define SMC_NPS_TRUTH_H

/** Register the SMC_NPS_TRUTH periodic message. */
extern void smc_nps_truth_init(void);

#endif /* SMC_NPS_TRUTH_H */
