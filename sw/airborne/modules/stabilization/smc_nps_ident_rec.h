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
 * @file modules/stabilization/smc_nps_ident_rec.h
 * @brief NPS only: the identification manoeuvre's record at the control
 *        rate, written by the simulator itself (SMC_NPS_IDENT_RECORD), so no
 *        tick is lost to the telemetry link; see smc_nps_ident_rec.c.
 */

#ifndef SMC_NPS_IDENT_REC_H
#define SMC_NPS_IDENT_REC_H

#include "modules/stabilization/stabilization_smc_ident.h"

/**
 * Called by stabilization_smc_ident_run() at the end of every control tick
 * (a weak reference there: absent on the real aircraft). rec is the last
 * complete tick (its realised torques included), now is the tick just run.
 */
extern void smc_nps_ident_record(const struct SmcIdentRecord *rec, uint32_t now);

#endif /* SMC_NPS_IDENT_REC_H */
