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
 * @file modules/stabilization/smc_nps_truth.c
 * @brief NPS only: telemetry of the attitude setpoint, the state estimate
 *        and the simulator's true attitude (SMC_NPS_TRUTH), for any
 *        stabilization, so the comparison flights (make nps-test) measure
 *        every controller against both.
 */

#include "modules/stabilization/smc_nps_truth.h"

#include "std.h"
#include "state.h"
#include "autopilot.h"
#include "mcu_periph/sys_time.h"
#include "firmwares/rotorcraft/stabilization.h"
#include "nps_fdm.h"
#include "nps_autopilot.h"

#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
#include "modules/datalink/telemetry.h"

#define SMC_NPS_TRUTH_NB_CMD 4

static void send_truth(struct transport_tx *trans, struct link_device *dev)
{
  struct FloatEulers sp = stab_sp_to_eulers_f(&stabilization.sp);
  struct FloatEulers *est = stateGetNedToBodyEulers_f();
  float t = get_sys_time_float();
  uint8_t in_flight = autopilot_in_flight() ? 1u : 0u;
  uint8_t motors_on = autopilot_get_motors_on() ? 1u : 0u;
  float att_sp[3] = { sp.phi, sp.theta, sp.psi };
  float att_est[3] = { est->phi, est->theta, est->psi };
  float att_true[3] = { (float)fdm.ltp_to_body_eulers.phi, (float)fdm.ltp_to_body_eulers.theta,
                        (float)fdm.ltp_to_body_eulers.psi };
  float rates_true[3] = { (float)fdm.body_ecef_rotvel.p, (float)fdm.body_ecef_rotvel.q,
                          (float)fdm.body_ecef_rotvel.r };
  float alt = (float)(-fdm.ltpprz_pos.z);
  float cmd[SMC_NPS_TRUTH_NB_CMD] = { 0.0f, 0.0f, 0.0f, 0.0f };
  for (int i = 0; i < SMC_NPS_TRUTH_NB_CMD && i < NPS_COMMANDS_NB; i++) {
    cmd[i] = (float)nps_autopilot.commands[i];
  }
  pprz_msg_send_SMC_NPS_TRUTH(trans, dev, AC_ID, &t, &in_flight, &motors_on, att_sp, att_est,
                              att_true, rates_true, &alt, cmd);
}
#endif

void smc_nps_truth_init(void)
{
#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_SMC_NPS_TRUTH, send_truth);
#endif
}
