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
 * @file modules/stabilization/smc_nps_run.h
 * @brief NPS only: run-time configuration of one simulated flight (law,
 *        gains, wind, gusts, gyro noise from the environment) and its record
 *        written by the simulator itself, so one build flies any campaign
 *        and flights run in parallel; see smc_nps_run.c.
 */

#ifndef SMC_NPS_RUN_H
#define SMC_NPS_RUN_H

/** Read the flight's environment (wind, gyro noise, record file). */
extern void smc_nps_run_init(void);

/** Apply the settings once, record one row, apply gusts, stop at the end time. */
extern void smc_nps_run_periodic(void);

/** Value of INDI-simple's compile-time define number i (the table
 *  smc_nps_indi_defines of smc_nps_run.c: filt_cutoff, ...) for this flight:
 *  the item of SMC_NPS_INDI of that name, else dflt (the airframe's value).
 *  Only the NPS variants of scripts/nps_variants.py route those defines here,
 *  so INDI-simple's filter and actuator-model knobs are tuned at run time. */
extern float smc_nps_indi_define(int i, float dflt);

#endif /* SMC_NPS_RUN_H */
