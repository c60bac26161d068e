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
 * @file tests/paparazzi/shim/modules/datalink/telemetry.h
 * @brief Test shim of the periodic-telemetry API and of the three pprzlink
 *        senders the SMC modules use (same argument lists as the generated
 *        pprzlink v2 headers). The shim records what is sent.
 */
#ifndef TELEMETRY_H
#define TELEMETRY_H

#include "std.h"

struct transport_tx { int unused; };
struct link_device { int unused; };

typedef void (*telemetry_cb)(struct transport_tx *trans, struct link_device *dev);

struct periodic_telemetry { uint8_t nb; };
extern struct periodic_telemetry pprz_telemetry;
#define DefaultPeriodic (&pprz_telemetry)

/* the ids of the generated pprzlink telemetry headers (messages.xml v1.0);
 * check_real_headers.sh compares them and the sender prototypes below with a
 * generated pprzlink when one is installed */
#define PPRZ_MSG_ID_MOTOR_MIXING 112
#define PPRZ_MSG_ID_STAB_ATTITUDE 216
/* the SMC modules' own messages (conf/messages/smc_messages.xml) */
#define PPRZ_MSG_ID_SMC_ATTITUDE 192
#define PPRZ_MSG_ID_SMC_MIXER 194
#define PPRZ_MSG_ID_SMC_IDENT 212

extern int8_t register_periodic_telemetry(struct periodic_telemetry *_pt, uint8_t _id, telemetry_cb _cb);

extern void pprz_msg_send_SMC_ATTITUDE(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, float *time, uint8_t *law, uint8_t *active, uint16_t *status, uint32_t *bad_input, float *att_cmd, float *att_ref, float *att, float *rates, float *err, float *sigma, float *slope, float *u, int32_t *cmd, float *dhat);
extern void pprz_msg_send_SMC_MIXER(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, uint8_t *flags, uint8_t *motors_on, float *thrust, float *u, float *omr, int16_t *motor_cmd, uint32_t *nb_saturation, uint32_t *nb_safe);
extern void pprz_msg_send_SMC_IDENT(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, float *time, uint8_t *phase, int8_t *axis, float *exc_x, float *exc_y, float *exc_z, float *u_x, float *u_y, float *u_z, float *ua_x, float *ua_y, float *ua_z, float *p, float *q, float *r, float *phi, float *theta, float *psi);
extern void pprz_msg_send_STAB_ATTITUDE(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id, uint8_t nb_att_des, float *att_des, uint8_t nb_att, float *att, uint8_t nb_att_ref, float *att_ref, uint8_t nb_angular_rate, float *angular_rate, uint8_t nb_angular_rate_ref, float *angular_rate_ref, uint8_t nb_angular_accel, float *angular_accel, uint8_t nb_angular_accel_ref, float *angular_accel_ref, uint8_t nb_angular_jerk_ref, float *angular_jerk_ref, uint8_t nb_u, float *u);
extern void pprz_msg_send_MOTOR_MIXING(struct transport_tx *trans, struct link_device *dev, uint8_t ac_id,
                                       uint8_t nb_values, int16_t *values);

/* ---- test hooks ---- */
/** Last SMC_IDENT: its 15 floats in order (exc_x .. psi); time; phase, axis. */
extern float shim_smc_ident_f[15];
extern float shim_smc_ident_time;
extern int shim_smc_ident_phase, shim_smc_ident_axis;
#define SHIM_MAX_CBS 8
/** Call every registered callback of message id; returns how many ran. */
extern int shim_telemetry_send(uint8_t id);
/** Last SMC_ATTITUDE: time, then the 8 float[3] arrays in order (att_cmd ..
 *  u) as 24 floats; law, active, status, bad_input; cmd[4]. */
extern float shim_smc_att_time;
extern float shim_smc_att_f[24];
extern uint32_t shim_smc_att_u[4];
extern int32_t shim_smc_att_cmd[4];
/** Last STAB_ATTITUDE: the nine array lengths, then the first three values
 *  of each array (a shorter array leaves the rest 0). */
extern uint8_t shim_stab_att_nb[9];
extern float shim_stab_att[9][3];
/** ... and dhat[3]. */
extern float shim_smc_att_dhat[3];
/** Last SMC_MIXER: thrust[4], u[4], omr as 9 floats; flags, motors_on,
 *  nb_saturation, nb_safe; motor_cmd[4]. */
extern float shim_smc_mix_f[9];
extern uint32_t shim_smc_mix_u[4];
extern int16_t shim_smc_mix_cmd[4];
extern int16_t shim_motor_mixing[8];
extern int shim_motor_mixing_nb;

#endif /* TELEMETRY_H */
