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
 * @file modules/stabilization/stabilization_attitude_smc.c
 * @brief Glue between Paparazzi's rotorcraft stabilization and the
 *        sliding-mode core: setpoint and state in, torques scaled to
 *        commands out, reference model, arming, settings and telemetry.
 *
 * Per tick (stabilization_attitude_run, PERIODIC_FREQUENCY):
 *  1. commanded attitude from stab_sp_to_eulers_f(sp), clamped to the
 *     command limits (CONTROL_SPEC 6), yaw wrapped;
 *  2. on ground (in_flight false; in test-bed mode: motors off, since the
 *     rig never takes off): the laws are re-entered every tick and the
 *     reference model is held at rest on the measured attitude, so nothing
 *     accumulates before take-off;
 *  3. with the reference model on, a commanded step larger than
 *     arm_threshold on an axis re-arms that axis (smc_arm_axis): the law
 *     sees a smooth x_d, so the core's own step detection cannot fire, but
 *     SVNTSMC must still restart its slope function on every command step
 *     (CONTROL_SPEC 4.3). With it off, the raw setpoint goes to the core,
 *     which arms on its steps itself;
 *  4. smc_step() with the measured body rates (the core converts them to
 *     Euler rates, CONTROL_SPEC 1) and the Omr estimate of the SMC mixer,
 *     after handing the core the torques the mixer realised last tick
 *     (smc_feedback); then the core's safe request is pushed to the mixer
 *     (smc_motor_mixing_set_safe): the mixer never reads this module;
 *  5. cmd[axis] = u / u_max * MAX_PPRZ, rounded, clamped.
 */

#include "generated/airframe.h"

#include "modules/stabilization/stabilization_attitude_smc.h"
#include "modules/stabilization/smc_airframe_defaults.h"
#include "modules/stabilization/smc_math.h"

#include "std.h"
#include "paparazzi.h"
#include "state.h"
#include "autopilot.h"

#include <math.h>
#include <string.h>

/* The actuator interface, one way: this glue reads the SMC mixer's
 * realised outputs and pushes its safe request to it; the mixer includes no
 * stabilization header (PX4's rate controller gets its saturation status
 * the same way, through a setter). */
#if defined(USE_SMC_MOTOR_MIXING) && USE_SMC_MOTOR_MIXING
#include "modules/actuators/smc_motor_mixing.h"
/** Omr estimate of the SMC mixer's last tick, for the gyroscopic terms. */
static float mixer_omr(void) { return smc_motor_mixing_get_omr(); }
/** The torques the SMC mixer realised last tick: the observer laws' actuator feedback. */
static bool mixer_realised(float u[SMC_AXES]) { return smc_motor_mixing_get_torques(u); }
/** The core's safe request, for the mixer's next tick (its safe thrust). */
static void mixer_set_safe(bool safe) { smc_motor_mixing_set_safe(safe); }
#else
/* stock mixer: no rotor-speed estimate, the gyroscopic terms use Omr = 0 */
static float mixer_omr(void) { return 0.0f; }
/* no realised torques: the core takes its own clamped command as realised */
static bool mixer_realised(float u[SMC_AXES]) { (void)u; return false; }
/* the stock mixer has no safe thrust to switch to */
static void mixer_set_safe(bool safe) { (void)safe; }
#endif

#ifndef PERIODIC_FREQUENCY
#error "PERIODIC_FREQUENCY (the control rate) must be defined"
#endif

/* The identification manoeuvre (module stabilization_smc_ident, docs/TUNING.md
 * section 1): its excitation is added to the law's torques after the step. */
#if defined(USE_STABILIZATION_SMC_IDENT) && USE_STABILIZATION_SMC_IDENT
#include "modules/stabilization/stabilization_smc_ident.h"
static void ident_run(struct StabilizationSmc *s, bool active)
{
  float u_real[SMC_AXES];
  const bool have = mixer_realised(u_real);
  stabilization_smc_ident_run(s->in.att, s->in.rates, s->out.u, have ? u_real : NULL, active);
}
#else
static void ident_run(struct StabilizationSmc *s, bool active) { (void)s; (void)active; }
#endif

struct StabilizationSmc stabilization_smc;

/** Torque (N m) to command: u / u_max * MAX_PPRZ, rounded, clamped. */
static int32_t torque_to_cmd(float u, float u_max)
{
  if (!isfinite(u) || !(u_max > 0.0f)) {
    return 0;
  }
  float c = u / u_max * (float)MAX_PPRZ;
  c = smc_clampf(c, -(float)MAX_PPRZ, (float)MAX_PPRZ);
  return (int32_t)((c >= 0.0f) ? (c + 0.5f) : (c - 0.5f));
}

#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
#include "modules/datalink/telemetry.h"

/* SMC_ATTITUDE (conf/messages/smc_messages.xml): the law's own message,
 * every field under its own name (docs/PAPARAZZI.md section 7) */
static void send_smc_attitude(struct transport_tx *trans, struct link_device *dev)
{
  struct StabilizationSmc *s = &stabilization_smc;
  float t = (float)s->ticks * s->ctrl.cfg.dt;
  uint8_t law = (uint8_t)s->ctrl.cfg.law;
  uint8_t active = s->in_flight;
  uint16_t status = (uint16_t)s->out.status;
  uint32_t bad = s->out.bad_input_count;
  int32_t cmd[4] = { s->cmd[0], s->cmd[1], s->cmd[2], s->thrust_cmd };
  pprz_msg_send_SMC_ATTITUDE(trans, dev, AC_ID, &t, &law, &active, &status, &bad,
                             s->sp_cmd, s->out.sp, s->in.att, s->in.rates, s->out.e,
                             s->out.sigma, s->out.f, s->out.u, cmd, s->out.dhat);
}

/* STAB_ATTITUDE (pprzlink's standard message, the one the stock INDI
 * controllers send and the GCS attitude page reads): the same tick in its
 * fields; what the SMC laws have no value for is a one-element zero, as
 * stabilization_indi_simple.c does */
static void send_stab_attitude(struct transport_tx *trans, struct link_device *dev)
{
  struct StabilizationSmc *s = &stabilization_smc;
  float zero = 0.0f;
  pprz_msg_send_STAB_ATTITUDE(trans, dev, AC_ID,
                              SMC_AXES, s->sp_cmd,     /* att des: commanded attitude */
                              SMC_AXES, s->in.att,     /* att: measured attitude */
                              SMC_AXES, s->out.sp,     /* att ref: x_d used by the law */
                              SMC_AXES, s->in.rates,   /* angular rate: p, q, r */
                              1, &zero, 1, &zero, 1, &zero, 1, &zero,
                              SMC_AXES, s->out.u);     /* u: torques u2..u4, N m */
}
#endif

/** The three per-axis airframe values STABILIZATION_SMC_<G>_PHI, _THETA, _PSI as floats. */
#define SMC_AF_AXES(G) { SMC_AF_F(STABILIZATION_SMC_##G##_PHI), SMC_AF_F(STABILIZATION_SMC_##G##_THETA), \
                         SMC_AF_F(STABILIZATION_SMC_##G##_PSI) }

/** An airframe value as a row's TYPE (smc_params.def). */
#define SMC_AF_AS_F32(x) SMC_AF_F(x)
#define SMC_AF_AS_ODD(x) ((int32_t)(x))
/** One row's airframe define(s) STABILIZATION_SMC_<AF>[_PHI, _THETA, _PSI] into g. */
#define SMC_AF_ROW_AXIS(name, af, type)                                   \
  g->axis[0].name = SMC_AF_AS_##type(STABILIZATION_SMC_##af##_PHI);       \
  g->axis[1].name = SMC_AF_AS_##type(STABILIZATION_SMC_##af##_THETA);     \
  g->axis[2].name = SMC_AF_AS_##type(STABILIZATION_SMC_##af##_PSI);
#define SMC_AF_ROW_ONE(name, af, type) g->name = SMC_AF_AS_##type(STABILIZATION_SMC_##af);

/** The airframe's gains (every row of smc_params.def) into g. */
static void airframe_gains(struct smc_gains *g)
{
#define SMC_PARAM(name, af, axes, type, ...) SMC_AF_ROW_##axes(name, af, type)
#include "smc_params.def"
#undef SMC_PARAM
}

/** An airframe value as a shared row's TYPE (smc_params_setup.def; a DEG
 *  row's define is in rad). */
#define SMC_AF_AS_DEG(x) SMC_AF_F(x)
#define SMC_AF_AS_U32(x) ((uint32_t)(x))
#define SMC_AF_EAT(...)
/** A core row's define STABILIZATION_SMC_<AF> into its member (CFG C(GROUP, MEMBER)). */
#define SMC_AF_SETUP_C(grp, mem) cfg->SMC_SP_PATH_##grp(mem) = SMC_AF_SETUP_VALUE
#define SMC_AF_SETUP_VALUE(define, type) SMC_AF_AS_##type(define);
#define SMC_AF_SETUP_NO SMC_AF_EAT

/** The airframe's shared core parameters (the rows of smc_params_setup.def
 *  that are the core's: the model, the arming threshold, the hold, the
 *  command limits) into cfg. */
static void airframe_setup(struct smc_config *cfg)
{
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg_col, ...) \
  SMC_AF_SETUP_##cfg_col(STABILIZATION_SMC_##af, type)
#include "smc_params_setup.def"
#undef SMC_SETUP
}

/** The airframe's reference-model parameters (every SMC_REF_AXIS row of
 *  smc_params_ref.def: STABILIZATION_SMC_REF_<HEAD>P<TAIL>, ...Q..., ...R...)
 *  into ref. */
static void airframe_ref_params(struct smc_ref_config *ref)
{
#define SMC_REF_AXIS(name, head, tail, ...)                                  \
  ref->axis[0].name = SMC_AF_F(STABILIZATION_SMC_REF_##head##P##tail);      \
  ref->axis[1].name = SMC_AF_F(STABILIZATION_SMC_REF_##head##Q##tail);      \
  ref->axis[2].name = SMC_AF_F(STABILIZATION_SMC_REF_##head##R##tail);
#include "smc_params_ref.def"
#undef SMC_REF_AXIS
}

void stabilization_attitude_smc_airframe_config(struct smc_config *cfg,
    struct smc_ref_config *ref, float u_max[SMC_AXES])
{
  smc_config_default(cfg);

  airframe_setup(cfg); /* model, arm_threshold, hold_ticks, limits */
  airframe_gains(&cfg->gains);

  cfg->law = (enum smc_law)(STABILIZATION_SMC_LAW);
  cfg->sw = (enum smc_switch)(STABILIZATION_SMC_SWITCH);
  cfg->dt = 1.0f / SMC_AF_F(PERIODIC_FREQUENCY);

  u_max[0] = smc_af_u_max(SMC_AF_F(STABILIZATION_SMC_U_MAX_ROLL));
  u_max[1] = smc_af_u_max(SMC_AF_F(STABILIZATION_SMC_U_MAX_PITCH));
  u_max[2] = smc_af_u_max(SMC_AF_F(STABILIZATION_SMC_U_MAX_YAW));
  for (int i = 0; i < SMC_AXES; i++) {
    /* the core's final clamp is the torque that maps to MAX_PPRZ */
    cfg->u_max[i] = u_max[i];
  }
  airframe_ref_params(ref);
}

/** Restart the reference model at rest from the measured attitude. */
static void ref_restart_from_state(void)
{
  struct FloatEulers *att = stateGetNedToBodyEulers_f();
  const float x0[SMC_REF_AXES] = { att->phi, att->theta, att->psi };
  smc_ref_model_reset(&stabilization_smc.ref, x0);
}

void stabilization_attitude_init(void)
{
  struct StabilizationSmc *s = &stabilization_smc;
  struct smc_config cfg;
  struct smc_ref_config refp;

  memset(s, 0, sizeof(*s));
  stabilization_attitude_smc_airframe_config(&cfg, &refp, s->u_max);
  /* an invalid airframe configuration is refused: the core keeps sane default
   * fields but does not fly, every step is its safe command (zero torque,
   * SMC_STATUS_UNCONFIGURED, CONTROL_SPEC 6); the code is kept for telemetry. The
   * command scale s->u_max stays the (sanitised) airframe one, the one the
   * mixer inverts. */
  s->init_err = (int32_t)smc_init(&s->ctrl, &cfg);
  if (!smc_ref_model_init(&s->ref, &refp)) {
    /* invalid reference parameters: use the rows' defaults per axis
     * (smc_params_ref.def), and report it as a configuration error
     * (SMC_ERR_LIMITS) unless the core's came first */
    struct smc_ref_config d;
    smc_ref_config_default(&d);
    (void)smc_ref_model_init(&s->ref, &d);
    if (s->init_err == SMC_OK) {
      s->init_err = (int32_t)SMC_ERR_LIMITS;
    }
  }
  /* everything else starts at zero (memset above): no command, no error */
  for (int i = 0; i < SMC_AXES; i++) {
    s->out.f[i] = 1.0f;
  }
  s->use_ref = (STABILIZATION_SMC_USE_REF) ? 1u : 0u;
  s->testbed = (STABILIZATION_SMC_TESTBED) ? 1u : 0u;
  mixer_set_safe(stabilization_attitude_smc_safe()); /* not safe: nothing stepped yet */

#if defined(PERIODIC_TELEMETRY) && PERIODIC_TELEMETRY
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_SMC_ATTITUDE, send_smc_attitude);
  register_periodic_telemetry(DefaultPeriodic, PPRZ_MSG_ID_STAB_ATTITUDE, send_stab_attitude);
#endif
}

void stabilization_attitude_enter(void)
{
  /* arm every law from the state of the next tick (bumpless: the reference
   * starts where the vehicle is) */
  smc_enter(&stabilization_smc.ctrl);
  ref_restart_from_state();
  stabilization_smc.sp_cmd_prev_valid = false;
}

bool stabilization_attitude_smc_laws_active(bool in_flight, int32_t thrust_cmd)
{
  if (stabilization_smc.testbed) {
    /* The rig never takes off, and Paparazzi's in-flight detector watches the
     * thrust command, which the test-bed mixer ignores: the laws run
     * whenever the motors are on. */
    return autopilot_get_motors_on();
  }
  /* Flight: in_flight decides, and a collective at idle or below (motors
   * spinning on the ground, throttle cut) holds the laws as well. */
  const float u1 = (float)thrust_cmd / (float)MAX_PPRZ * SMC_AF_F(SMC_MOTOR_MIXING_THRUST_FULL);
  return in_flight && u1 >= SMC_AF_F(STABILIZATION_SMC_IN_FLIGHT_THRUST);
}

bool stabilization_attitude_smc_safe(void)
{
  return (stabilization_smc.out.status & SMC_STATUS_SAFE) != 0u;
}

/** Measured state, Omr and thrust into s->in / s->thrust_cmd; returns
 *  whether the laws run this tick (stabilization_attitude_smc_laws_active). */
static bool read_inputs(struct StabilizationSmc *s, bool in_flight, struct ThrustSetpoint *thrust)
{
  struct FloatEulers *att = stateGetNedToBodyEulers_f();
  struct FloatRates *rates = stateGetBodyRates_f();
  s->in.att[0] = att->phi;
  s->in.att[1] = att->theta;
  s->in.att[2] = att->psi;
  s->in.rates[0] = rates->p;
  s->in.rates[1] = rates->q;
  s->in.rates[2] = rates->r;
  s->in.omr = mixer_omr();
  int32_t th = th_sp_to_thrust_i(thrust, 0, THRUST_AXIS_Z);
  Bound(th, 0, MAX_PPRZ);
  s->thrust_cmd = th;
  const bool active = stabilization_attitude_smc_laws_active(in_flight, th);
  s->in_flight = active ? 1u : 0u;
  return active;
}

/** Step 1: the commanded attitude, clamped to the command limits
 *  (CONTROL_SPEC 6), yaw wrapped. A non-finite setpoint leaves s->sp_cmd
 *  as it was and returns false. */
static bool command_from_setpoint(struct StabilizationSmc *s, const float raw[SMC_AXES])
{
  const struct smc_limits *lim = &s->ctrl.cfg.limits;
  if (!smc_all_finite(raw, SMC_AXES)) {
    return false;
  }
  s->sp_cmd[0] = smc_clampf(raw[0], lim->phi_min, lim->phi_max);
  s->sp_cmd[1] = smc_clampf(raw[1], lim->theta_min, lim->theta_max);
  s->sp_cmd[2] = smc_wrap_pi(raw[2]);
  return true;
}

/** Step 3: re-arm every axis whose command moved by more than
 *  arm_threshold since the last tick (yaw the shortest way round). */
static void arm_axes_on_step(struct StabilizationSmc *s)
{
  for (int i = 0; i < SMC_AXES; i++) {
    float step = s->sp_cmd[i] - s->sp_cmd_prev[i];
    if (i == 2) {
      step = smc_wrap_pi(step);
    }
    if (fabsf(step) > s->ctrl.cfg.arm_threshold) {
      smc_arm_axis(&s->ctrl, i);
    }
  }
}

/** Steps 2-3: on ground the laws and the reference are held at rest; in
 *  flight with the reference model on, command steps re-arm their axes.
 *  A valid command is remembered for the next tick's step detection. */
static void arm_from_command(struct StabilizationSmc *s, bool active, bool sp_ok)
{
  if (!active) {
    smc_enter(&s->ctrl);
    ref_restart_from_state();
    s->sp_cmd_prev_valid = false;
  } else if (s->use_ref && sp_ok && s->sp_cmd_prev_valid) {
    arm_axes_on_step(s);
  }
  if (sp_ok) {
    for (int i = 0; i < SMC_AXES; i++) {
      s->sp_cmd_prev[i] = s->sp_cmd[i];
    }
    s->sp_cmd_prev_valid = active;
  }
}

/** The core's setpoint x_d = x, at rest (zero derivatives). */
static void setpoint_at_rest(struct smc_input *in, const float x[SMC_AXES])
{
  for (int i = 0; i < SMC_AXES; i++) {
    in->sp[i] = x[i];
    in->sp_dot[i] = 0.0f;
    in->sp_ddot[i] = 0.0f;
  }
}

/** The setpoint the core gets: the reference model's output in flight, its
 *  state at rest on ground, or the raw setpoint. */
static void core_setpoint(struct StabilizationSmc *s, bool active, bool sp_ok, const float raw[SMC_AXES])
{
  if (!sp_ok || !s->use_ref) {
    /* bypass, or a bad setpoint: the raw setpoint goes to the core as the
     * core alone would get it (a bad one makes it hold, then output its
     * safe command, and count the event, CONTROL_SPEC 6) */
    setpoint_at_rest(&s->in, raw);
  } else if (!active) {
    /* on ground the reference is held at rest on the measured attitude */
    setpoint_at_rest(&s->in, s->ref.x);
  } else {
    /* dt is the validated control period, so the step cannot refuse */
    (void)smc_ref_model_step(&s->ref, s->sp_cmd, s->ctrl.cfg.dt, s->in.sp, s->in.sp_dot, s->in.sp_ddot);
  }
}

/** Step 4: the mixer's realised torques handed to the core, the law's
 *  step, and the core's safe request pushed to the mixer. */
static void step_core(struct StabilizationSmc *s)
{
  float u_real[SMC_AXES];
  if (mixer_realised(u_real)) {
    (void)smc_feedback(&s->ctrl, u_real); /* non-finite: refused, the core uses its own command */
  }
  smc_step(&s->ctrl, &s->in, &s->out);
  mixer_set_safe(stabilization_attitude_smc_safe());
}

/** Step 5: torques to cmd[COMMAND_ROLL/PITCH/YAW], and the thrust. */
static void write_commands(struct StabilizationSmc *s, bool active, int32_t *cmd)
{
  for (int i = 0; i < SMC_AXES; i++) {
    /* held laws make no torque: on the ground the mixer must not raise the
     * collective to make one (stock stabilizations likewise reset there) */
    s->cmd[i] = active ? torque_to_cmd(s->out.u[i], s->u_max[i]) : 0;
  }
  cmd[COMMAND_ROLL] = s->cmd[0];
  cmd[COMMAND_PITCH] = s->cmd[1];
  cmd[COMMAND_YAW] = s->cmd[2];
  /* flight mode: the mixer turns it into u1; test-bed mode: the mixer
   * ignores it and uses the least collective of Eq. 38 */
  cmd[COMMAND_THRUST] = s->thrust_cmd;
}

void stabilization_attitude_run(bool in_flight, struct StabilizationSetpoint *sp,
                                struct ThrustSetpoint *thrust, int32_t *cmd)
{
  struct StabilizationSmc *s = &stabilization_smc;
  const struct FloatEulers sp_e = stab_sp_to_eulers_f(sp);
  const float raw[SMC_AXES] = { sp_e.phi, sp_e.theta, sp_e.psi };
  s->ticks++;

  const bool active = read_inputs(s, in_flight, thrust);
  const bool sp_ok = command_from_setpoint(s, raw);
  arm_from_command(s, active, sp_ok);
  core_setpoint(s, active, sp_ok, raw);
  step_core(s);
  ident_run(s, active);
  write_commands(s, active, cmd);
}

/* ------------------------------------------------------------------ */
/* dl_settings handlers                                                 */
/* ------------------------------------------------------------------ */

/** Record a refusal; the gains in force are untouched. */
static void setting_result(enum smc_err err)
{
  if (err != SMC_OK) {
    stabilization_smc.settings_refused++;
    stabilization_smc.last_setting_err = (int32_t)err;
  }
}

/** A setting that must be an integer in [lo, hi]: false if it is not. */
static bool integral_in(float v, int32_t lo, int32_t hi, int32_t *out)
{
  if (!isfinite(v) || v < (float)lo || v > (float)hi || floorf(v) != v) {
    return false;
  }
  *out = (int32_t)v;
  return true;
}

/** Largest integer a float setting holds exactly (2^24): an ODD row's bound here. */
#define SMC_SETTING_INT_MAX 16777216

/** Changes one gain (row id of smc_params.def, on axis) in a copy of the
 *  gain set, which the core validates whole (spec 6): a refused set leaves
 *  the old one in force. An ODD row's value must be an integer first. */
static void set_gain(enum smc_param_id id, int axis, float v)
{
  struct smc_gains g = stabilization_smc.ctrl.cfg.gains;
  const struct smc_param_def *p = &smc_params[id];
  char *at = (char *)(p->per_axis ? (void *)&g.axis[axis] : (void *)&g) + p->off;
  if (p->is_odd) {
    int32_t n = 0;
    if (!integral_in(v, 1, SMC_SETTING_INT_MAX, &n)) {
      setting_result((enum smc_err)p->err);
      return;
    }
    memcpy(at, &n, sizeof n);
  } else {
    memcpy(at, &v, sizeof v);
  }
  setting_result(smc_set_gains(&stabilization_smc.ctrl, &g));
}

void stabilization_attitude_smc_set_law(float v)
{
  int32_t n = 0;
  if (!integral_in(v, 0, SMC_LAW_COUNT - 1, &n)) {
    setting_result(SMC_ERR_LAW);
    return;
  }
  setting_result(smc_set_law(&stabilization_smc.ctrl, (enum smc_law)n, stabilization_smc.ctrl.cfg.sw));
}

void stabilization_attitude_smc_set_switch(float v)
{
  int32_t n = 0;
  if (!integral_in(v, 0, SMC_SWITCH_COUNT - 1, &n)) {
    setting_result(SMC_ERR_SWITCH);
    return;
  }
  setting_result(smc_set_law(&stabilization_smc.ctrl, stabilization_smc.ctrl.cfg.law, (enum smc_switch)n));
}

void stabilization_attitude_smc_set_use_ref(float v)
{
  int32_t n = 0;
  if (!integral_in(v, 0, 1, &n)) {
    setting_result(SMC_ERR_LIMITS);
    return;
  }
  if (n != (int32_t)stabilization_smc.use_ref) {
    /* bumpless: the reference restarts from the vehicle, the laws re-arm */
    ref_restart_from_state();
    smc_enter(&stabilization_smc.ctrl);
    stabilization_smc.sp_cmd_prev_valid = false;
  }
  stabilization_smc.use_ref = (uint8_t)n;
}

/* One handler per gain and axis: stabilization_attitude_smc_set_NAME[_phi,
 * _theta, _psi] for every row of smc_params.def (the dl_settings' handlers). */
#define SMC_SET_ROW_AXIS(name)                                                                    \
  void stabilization_attitude_smc_set_##name##_phi(float v) { set_gain(SMC_PARAM_##name, 0, v); }   \
  void stabilization_attitude_smc_set_##name##_theta(float v) { set_gain(SMC_PARAM_##name, 1, v); } \
  void stabilization_attitude_smc_set_##name##_psi(float v) { set_gain(SMC_PARAM_##name, 2, v); }
#define SMC_SET_ROW_ONE(name) \
  void stabilization_attitude_smc_set_##name(float v) { set_gain(SMC_PARAM_##name, 0, v); }
#define SMC_PARAM(name, af, axes, ...) SMC_SET_ROW_##axes(name)
#include "smc_params.def"
#undef SMC_PARAM
