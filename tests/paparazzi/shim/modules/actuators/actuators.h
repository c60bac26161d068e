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
 * @file modules/actuators/actuators.h
 * @brief Test shim: the part of Paparazzi's actuators.h the SMC mixer uses,
 *        actuators_pprz[] (the PPRZ command of each actuator, servo order).
 */

#ifndef ACTUATORS_H
#define ACTUATORS_H

#include "std.h"
#include "generated/airframe.h"

#if ACTUATORS_NB
extern int16_t actuators_pprz[ACTUATORS_NB];
#endif

#endif /* ACTUATORS_H */
