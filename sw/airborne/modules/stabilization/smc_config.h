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
 * @file modules/stabilization/smc_config.h
 * @brief Parameters of the sliding-mode core (CONTROL_SPEC section 2), their
 *        defaults, and their validation (CONTROL_SPEC section 6).
 *
 * A parameter set is validated as a whole; an invalid set is refused with
 * an error code naming the first rule that failed: rules are checked in the
 * order of the enum below, each rule over axes 0, 1, 2 before the next rule
 * (the observer's rules, last in the enum, are checked where its comment says).
 */

#ifndef SMC_CONFIG_H
#define SMC_CONFIG_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdbool.h>
#include <stdint.h>
#include "smc_math.h"
#include "smc_defaults.h"

/** Number of controlled axes (roll, pitch, yaw). */
#define SMC_AXES 3

/** Default disturbance-observer gain L, 1/s, float (smc_params.def). */
#define SMC_DOB_L_DEFAULT (smc_params[SMC_PARAM_dob_L].def)
/** Default low-pass time constant of the estimate, s, float. */
#define SMC_DOB_TAU_DEFAULT (smc_params[SMC_PARAM_dob_tau].def)
/** Default clamp of the estimate, rad/s^2, float. */
#define SMC_DOB_MAX_DEFAULT (smc_params[SMC_PARAM_dob_max].def)

/** The three attitude laws of CONTROL_SPEC section 4, and one variant. */
enum smc_law {
  SMC_LAW_SMC = 0,        ///< conventional SMC, spec 4.1
  SMC_LAW_NTSMC = 1,      ///< nonsingular terminal SMC, spec 4.2
  SMC_LAW_SVNTSMC = 2,    ///< slope-varying NTSMC, spec 4.3 (the paper's)
  SMC_LAW_SVNTSMC_FA = 3, ///< SVNTSMC keeping the full switching authority
                          ///< k mu outside the 1/f factor (the variant spec
                          ///< 4.3 invites; not the paper's law)
  SMC_LAW_NTSMC_DOB = 4,   ///< NTSMC + per-axis disturbance observer (smc_dob.h)
  SMC_LAW_SVNTSMC_DOB = 5, ///< SVNTSMC + per-axis disturbance observer
  SMC_LAW_SMC_DOB = 6,     ///< SMC + per-axis disturbance observer
  SMC_LAW_ISMC = 7,        ///< incremental SMC: SMC surface, sensor-based increment (spec 4.7, smc_incr.h)
  SMC_LAW_INTSMC = 8,      ///< incremental NTSMC: NTSMC surface, sensor-based increment (spec 4.7)
  SMC_LAW_COUNT
};

/** Default law and switching function: the paper's NTSMC with tanh(sigma). */
#define SMC_DEFAULT_LAW SMC_LAW_NTSMC
#define SMC_DEFAULT_SWITCH SMC_SWITCH_TANH

/** True for the laws with a disturbance observer (4..6 of the enum). */
static inline bool smc_law_has_dob(enum smc_law law)
{
  return law >= SMC_LAW_NTSMC_DOB && law <= SMC_LAW_SMC_DOB;
}

/** True for the incremental laws (spec 4.7): the torque is the realised one
 *  plus an increment from the measured angular acceleration (smc_incr.h),
 *  not the model inversion of Eq. 8. */
static inline bool smc_law_is_incr(enum smc_law law)
{
  return law == SMC_LAW_ISMC || law == SMC_LAW_INTSMC;
}

/** The law whose surface and reaching law an observer law uses (itself otherwise). */
static inline enum smc_law smc_law_base(enum smc_law law)
{
  switch (law) {
    case SMC_LAW_NTSMC_DOB: return SMC_LAW_NTSMC;
    case SMC_LAW_SVNTSMC_DOB: return SMC_LAW_SVNTSMC;
    case SMC_LAW_SMC_DOB: return SMC_LAW_SMC;
    case SMC_LAW_ISMC: return SMC_LAW_SMC;
    case SMC_LAW_INTSMC: return SMC_LAW_NTSMC;
    default: return law;
  }
}

/** True for the laws with a slope function f(t) (spec 4.3): the two
 *  SVNTSMC laws and the observer law built on SVNTSMC. */
static inline bool smc_law_has_slope(enum smc_law law)
{
  return law == SMC_LAW_SVNTSMC || law == SMC_LAW_SVNTSMC_FA || law == SMC_LAW_SVNTSMC_DOB;
}

/** The ERR column of smc_params.def: CODE(X) is the code X, OWN the row's
 *  own code SMC_ERR_<AF> (generated). SMC_PARAM_ERR(err, af) is the code. */
#define SMC_PARAM_EAT(...)
#define SMC_PARAM_ERR(err, af) SMC_PARAM_ERR_##err(af)
#define SMC_PARAM_ERR_CODE(x) x SMC_PARAM_EAT
#define SMC_PARAM_ERR_OWN(af) SMC_ERR_##af
#define SMC_PARAM_ENUM_CODE(x) SMC_PARAM_EAT
#define SMC_PARAM_ENUM_OWN(af) SMC_ERR_##af,

/** Error codes; SMC_OK is 0, every refusal names the rule that failed. */
enum smc_err {
  SMC_OK = 0,
  SMC_ERR_NULL,             ///< a NULL pointer was passed
  SMC_ERR_LAW,              ///< law not one of enum smc_law
  SMC_ERR_SWITCH,           ///< switching function not one of enum smc_switch
  SMC_ERR_ALPHA,            ///< alpha must be an odd positive integer
  SMC_ERR_BETA,             ///< beta must be an odd positive integer
  SMC_ERR_ALPHA_BETA_ORDER, ///< alpha < beta < 2 alpha violated
  SMC_ERR_XI,               ///< xi must be finite and > 0
  SMC_ERR_MU,               ///< mu must be finite and > 0
  SMC_ERR_LAMBDA,           ///< lambda must be finite and > 0
  SMC_ERR_PHI_BL,           ///< boundary layer Phi must be finite and > 0
  SMC_ERR_TAU_F,            ///< tau_f must be finite and > 0
  SMC_ERR_F_MIN,            ///< 0 < f_min <= 1 violated
  SMC_ERR_F_MAX,            ///< 1 <= f_max (finite) violated
  SMC_ERR_MODEL_MASS,       ///< m must be finite and > 0
  SMC_ERR_MODEL_ARM,        ///< L must be finite and > 0
  SMC_ERR_MODEL_INERTIA,    ///< Jxx, Jyy, Jzz finite > 0, Jr finite >= 0
  SMC_ERR_MODEL_ROTOR,      ///< kT, kM must be finite and > 0
  SMC_ERR_MODEL_COM,        ///< c must be finite, g finite and >= 0
  SMC_ERR_DT,               ///< control period must be finite and > 0
  SMC_ERR_LIMITS,           ///< setpoint or sanity limits inconsistent
  SMC_ERR_ARM_THRESHOLD,    ///< arming threshold must be finite and > 0
  SMC_ERR_U_MAX,            ///< torque limits must be finite and > 0
  SMC_ERR_MIXER_MODE,       ///< mixer mode not one of enum smc_mixer_mode
  SMC_ERR_MIXER_THRUST,     ///< need 0 <= T_min < T_max (T_max may be +inf)
  SMC_ERR_MIXER_MAP,        ///< command map: full scale > 0 finite, cmd_min < cmd_max
  SMC_ERR_MIXER_SCALE,      ///< L, kT, kM give a non-finite mixer constant or rotor speed
  /* the observer's rules, appended so that the codes above keep their
   * numbers (telemetry); checked by smc_gains_validate() right after
   * SMC_ERR_F_MAX, and DOB_L_DT by smc_config_validate() right after DT */
  SMC_ERR_DOB_L,            ///< observer gain dob_L must be finite and > 0
  SMC_ERR_DOB_TAU,          ///< observer filter constant dob_tau must be finite and >= 0
  SMC_ERR_DOB_MAX,          ///< observer clamp dob_max must be finite and > 0
  SMC_ERR_DOB_L_DT,         ///< discrete observer unstable: need dob_L dt < 2
  /* the incremental laws' rules (spec 4.7), appended likewise; checked by
   * smc_gains_validate() after the observer's, WN_DT by
   * smc_gains_validate_dt() after DOB_L_DT */
  SMC_ERR_INCR_WN,          ///< filter natural frequency incr_wn must be finite and > 0
  SMC_ERR_INCR_ZETA,        ///< filter damping: need 0 < incr_zeta <= SMC_INCR_ZETA_MAX
  SMC_ERR_INCR_ACT_TAU,     ///< actuator model constant incr_act_tau must be finite and >= 0
  SMC_ERR_INCR_WN_DT,       ///< filter beyond the Nyquist frequency: need incr_wn dt < pi
  /* one code SMC_ERR_<AF> per row of smc_params.def whose ERR is OWN */
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, ...) SMC_PARAM_ENUM_##err(af)
#include "smc_params.def"
#undef SMC_PARAM
  SMC_ERR_COUNT
};

/** Human-readable reason for an error code (never NULL). */
const char *smc_err_str(enum smc_err err);

/** The core's members of the rows of smc_params_setup.def (CFG column
 *  C(GROUP, MEMBER)): SMC_SP_DECL(GROUP, TYPE, CFG) over the table
 *  declares, in row order, each row's member of that group with the C type
 *  of its TYPE (DEG: float in rad, U32: uint32_t); the names and order are
 *  those the structs always had. */
#define SMC_SP_CTYPE_F32 float
#define SMC_SP_CTYPE_F32INF float
#define SMC_SP_CTYPE_DEG float
#define SMC_SP_CTYPE_U32 uint32_t
#define SMC_SP_GRPOF_C(grp, mem) grp
#define SMC_SP_GRPOF_NO none
#define SMC_SP_MEMOF_C(grp, mem) mem
#define SMC_SP_MEMOF_NO none
#define SMC_SP_DECL3(want, t, grp, mem) SMC_SP_DECL_##want##_##grp(t, mem)
#define SMC_SP_DECL2(want, t, grp, mem) SMC_SP_DECL3(want, t, grp, mem)
#define SMC_SP_DECL(want, type, cfg) SMC_SP_DECL2(want, SMC_SP_CTYPE_##type, SMC_SP_GRPOF_##cfg, SMC_SP_MEMOF_##cfg)
#define SMC_SP_DECL_model_model(t, mem) t mem;
#define SMC_SP_DECL_model_limits(t, mem)
#define SMC_SP_DECL_model_top(t, mem)
#define SMC_SP_DECL_model_none(t, mem)
#define SMC_SP_DECL_limits_model(t, mem)
#define SMC_SP_DECL_limits_limits(t, mem) t mem;
#define SMC_SP_DECL_limits_top(t, mem)
#define SMC_SP_DECL_limits_none(t, mem)
#define SMC_SP_DECL_top_model(t, mem)
#define SMC_SP_DECL_top_limits(t, mem)
#define SMC_SP_DECL_top_top(t, mem) t mem;
#define SMC_SP_DECL_top_none(t, mem)

/** The controller's model of the vehicle (CONTROL_SPEC section 2), SI
 *  units: the rows C(model, ...) of smc_params_setup.def, in row order
 *  (m, L, Jxx, Jyy, Jzz, Jr, kT, kM, c, g: mass kg, rotor arm m, inertias
 *  kg m^2, rotor inertia kg m^2 (0 disables the gyroscopic terms), thrust
 *  and drag-torque coefficients N s^2 and N m s^2, pivot to CoM along +z
 *  body m, gravity m/s^2). */
struct smc_model {
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, ...) SMC_SP_DECL(model, type, cfg)
#include "smc_params_setup.def"
#undef SMC_SETUP
};

/* ---- the gains' table (smc_params.def): members, defaults, ranges ---- */

/** WHERE column of smc_params.def and smc_params_setup.def: where a
 *  parameter applies (bits, or-ed). */
#define SMC_AT_CORE 1u   ///< the core's configuration (struct smc_config)
#define SMC_AT_MIXER 2u  ///< the mixer's configuration (struct smc_mixer_config)
#define SMC_AT_SCEN 4u   ///< a SITL scenario key ctrl.NAME
#define SMC_AT_AF 8u     ///< an airframe define STABILIZATION_SMC_<AF>
#define SMC_AT_GCS 16u   ///< a GCS setting (dl_setting of the module XML)

/** SMC_PARAM BOUNDS: closed (C) or open (O) at LO, then at HI. */
#define SMC_PB_CC 0u
#define SMC_PB_OC 1u ///< LO < v <= HI
#define SMC_PB_CO 2u ///< LO <= v < HI
#define SMC_PB_OO 3u ///< LO < v < HI

/** The C type of a TYPE of smc_params.def. */
#define SMC_PARAM_CTYPE_F32 float
#define SMC_PARAM_CTYPE_ODD int32_t
/** The members of struct smc_axis_gains: the AXIS rows, the ODD ones
 *  (int32_t) first, then the F32 ones (float), each in row order. */
#define SMC_PARAM_M_ODD_AXIS_ODD(n) int32_t n;
#define SMC_PARAM_M_ODD_AXIS_F32(n)
#define SMC_PARAM_M_ODD_ONE_F32(n)
#define SMC_PARAM_M_ODD_ONE_ODD(n)
#define SMC_PARAM_M_F32_AXIS_ODD(n)
#define SMC_PARAM_M_F32_AXIS_F32(n) float n;
#define SMC_PARAM_M_F32_ONE_F32(n)
#define SMC_PARAM_M_F32_ONE_ODD(n)
/** The scalar members of struct smc_gains: the ONE rows in row order (all F32). */
#define SMC_PARAM_M_ONE_AXIS(t, n)
#define SMC_PARAM_M_ONE_ONE(t, n) t n;

/** Gains of one axis (xi, mu, lambda, dob_L, dob_tau, dob_max as float,
 *  alpha, beta as int32_t, alpha first). */
struct smc_axis_gains {
#define SMC_PARAM(name, af, axes, type, ...) SMC_PARAM_M_ODD_##axes##_##type(name)
#include "smc_params.def"
#undef SMC_PARAM
#define SMC_PARAM(name, af, axes, type, ...) SMC_PARAM_M_F32_##axes##_##type(name)
#include "smc_params.def"
#undef SMC_PARAM
};

/** Gains of the three laws and of the slope function: the per-axis gains
 *  and the ONE rows (phi_bl, tau_f, f_min, f_max, incr_wn, incr_zeta,
 *  incr_act_tau). */
struct smc_gains {
  struct smc_axis_gains axis[SMC_AXES]; ///< roll, pitch, yaw
#define SMC_PARAM(name, af, axes, type, ...) SMC_PARAM_M_ONE_##axes(SMC_PARAM_CTYPE_##type, name)
#include "smc_params.def"
#undef SMC_PARAM
};

/** One row of smc_params.def per parameter: SMC_PARAM_alpha, ... */
enum smc_param_id {
#define SMC_PARAM(name, ...) SMC_PARAM_##name,
#include "smc_params.def"
#undef SMC_PARAM
  SMC_PARAM_COUNT
};

/** What the core keeps of a row: where the value is, its default and range. */
struct smc_param_def {
  uint16_t off;     ///< offset in struct smc_axis_gains (per_axis) or struct smc_gains
  uint8_t per_axis; ///< 1: an AXIS row (one value per axis)
  uint8_t is_odd;   ///< 1: TYPE ODD (int32_t, odd), 0: F32 (float)
  uint8_t bounds;   ///< SMC_PB_*
  uint8_t err;      ///< enum smc_err of a broken range
  uint8_t where;    ///< SMC_AT_* bits
  float def;        ///< default
  float lo, hi;     ///< range (hi = INFINITY: finite, no upper bound)
};

/** The rows, indexed by enum smc_param_id. */
extern const struct smc_param_def smc_params[SMC_PARAM_COUNT];

/** Parameter id's value on axis (0 for a ONE row) as a float (an ODD as its float). */
float smc_param_get(const struct smc_gains *g, enum smc_param_id id, int axis);
/** True when id's value on axis is inside its row's range (finite; odd for ODD). */
bool smc_param_ok(const struct smc_gains *g, enum smc_param_id id, int axis);
/** The rows whose code is in [first, last], in the order of their codes
 *  (rows of one code in row order), each over axes 0, 1, 2: SMC_OK or the
 *  first broken row's code. */
enum smc_err smc_params_check(const struct smc_gains *g, enum smc_err first, enum smc_err last);

/** Command limits and input sanity bounds (CONTROL_SPEC section 6). */
struct smc_limits {
  /* the rows C(limits, ...) of smc_params_setup.def: phi_min, phi_max,
   * theta_min, theta_max, the setpoint limits, rad */
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, ...) SMC_SP_DECL(limits, type, cfg)
#include "smc_params_setup.def"
#undef SMC_SETUP
  float angle_max;      ///< |phi| accepted from the estimator, rad (default pi)
  float theta_state_max; ///< |theta| accepted from the estimator, rad (< pi/2)
  float heading_max;    ///< |psi| and |psi_d| accepted, rad (wrapped inside)
  float sp_angle_max;   ///< |phi_d|, |theta_d| accepted before clamping, rad
  float rate_max;       ///< |p|,|q|,|r| and |xdot_d| accepted, rad/s
  float accel_max;      ///< |xddot_d| accepted, rad/s^2
  float omr_max;        ///< |Omr| estimate accepted, rad/s
};

/** Everything a controller instance is configured with. */
struct smc_config {
  struct smc_model model;
  struct smc_gains gains;
  struct smc_limits limits;
  enum smc_law law;
  enum smc_switch sw;
  float dt;            ///< control period, s (0.002 at 500 Hz)
  /* the rows C(top, ...) of smc_params_setup.def: arm_threshold (setpoint
   * step that re-arms an SVNTSMC axis, rad), hold_ticks (ticks the last
   * valid command is held on bad input) */
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, ...) SMC_SP_DECL(top, type, cfg)
#include "smc_params_setup.def"
#undef SMC_SETUP
  float u_max[SMC_AXES]; ///< final torque clamp per axis, N m (safety net)
};

/* ---- the shared parameters' table (smc_params_setup.def) ---- */

/** One row of smc_params_setup.def per parameter: SMC_SETUP_m, ... */
enum smc_setup_id {
#define SMC_SETUP(name, ...) SMC_SETUP_##name,
#include "smc_params_setup.def"
#undef SMC_SETUP
  SMC_SETUP_COUNT
};

/** TYPE of smc_params_setup.def. */
enum smc_setup_type {
  SMC_ST_F32 = 0, ///< float, finite
  SMC_ST_F32INF,  ///< float, +inf allowed
  SMC_ST_DEG,     ///< float in rad (the SITL key in deg)
  SMC_ST_U32,     ///< uint32_t
  SMC_ST_MIXER    ///< enum smc_mixer_mode (smc_mixer.h)
};

/** Which struct a core row's member is in (CFG column C(GROUP, MEMBER)). */
enum smc_setup_group {
  SMC_SG_NONE = 0, ///< not the core's (CFG NO)
  SMC_SG_TOP,      ///< struct smc_config
  SMC_SG_MODEL,    ///< struct smc_model (smc_config.model)
  SMC_SG_LIMITS    ///< struct smc_limits (smc_config.limits)
};

/** The CFG column as a member path of struct smc_config: C(model, m) is model.m. */
#define SMC_SP_PATH_top(mem) mem
#define SMC_SP_PATH_model(mem) model.mem
#define SMC_SP_PATH_limits(mem) limits.mem

/** What the core keeps of a row of smc_params_setup.def. */
struct smc_setup_def {
  uint16_t off;  ///< offset of the member in its group's struct
  uint8_t group; ///< enum smc_setup_group
  uint8_t type;  ///< enum smc_setup_type
  uint8_t bounds; ///< SMC_PB_*
  uint8_t err;   ///< enum smc_err of a broken range; SMC_OK: the consumer's own rule (ERR NONE)
  uint8_t where; ///< SMC_AT_* bits
  float def;     ///< default (DEG: rad; U32, MIXER: the integer as a float)
  float lo, hi;  ///< range (+-INFINITY: finite, no bound; F32INF: hi +inf closed allows +inf)
};

/** The rows, indexed by enum smc_setup_id. */
extern const struct smc_setup_def smc_setup_params[SMC_SETUP_COUNT];

/** True when v is inside row id's range (finite unless F32INF; NaN never). */
bool smc_setup_ok(enum smc_setup_id id, float v);

/** The paper's test-bed model (CONTROL_SPEC section 2). */
void smc_model_default(struct smc_model *m);
/** The paper's gains (xi 0.5, mu 6, alpha 11, beta 13, lambda 5, Phi 1, tau_f 1, f 0.1..10)
 *  and the observer's (dob_L, dob_tau, dob_max), all from smc_defaults.h. */
void smc_gains_default(struct smc_gains *g);
/** The paper's command limits and the default sanity bounds. */
void smc_limits_default(struct smc_limits *l);
/** Complete default configuration: paper model, gains, limits, NTSMC, tanh, 500 Hz. */
void smc_config_default(struct smc_config *c);

/** Validate a gain set (spec section 6); SMC_OK or the first failed rule. */
enum smc_err smc_gains_validate(const struct smc_gains *g);
/** The rules that tie gains to the control period: dob_L dt < 2 on every
 *  axis, then incr_wn dt < pi. */
enum smc_err smc_gains_validate_dt(const struct smc_gains *g, float dt);
/** Validate a model. */
enum smc_err smc_model_validate(const struct smc_model *m);
/** Validate limits. */
enum smc_err smc_limits_validate(const struct smc_limits *l);
/** Validate a whole configuration (law, switch, model, gains, limits, dt, ...). */
enum smc_err smc_config_validate(const struct smc_config *c);

/** Row id's value in c as a float (a U32 as its float; 0 for a row that is
 *  not the core's). */
float smc_setup_get(const struct smc_config *c, enum smc_setup_id id);

#ifdef __cplusplus
}
#endif

#endif /* SMC_CONFIG_H */
