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
 * @file sitl/sitl_scenario.c
 * @brief Scenario defaults, key table and strict INI parsing (inih).
 *
 * One table describes every key: section, name, type, field offset, range
 * and documentation; the parser, the printer and the key reference all read
 * it, so they cannot disagree. inih does the lexing; the line counting is
 * ours (this build of inih does not pass line numbers to the handler): a
 * custom reader counts the lines it hands to inih, and truncates overlong
 * lines itself so that a line number always means the physical line.
 */

#include "sitl_scenario.h"

#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "sitl_controller.h"
#include "sitl_law_sets.h"
#include "sitl_sim.h" /* SITL_DT */
#include "smc_units.h"

/* ------------------------------------------------------------------ */
/* References                                                          */
/* ------------------------------------------------------------------ */

void sitl_ref_eval(const struct sitl_ref *r, double t, double *x, double *xdot, double *xddot)
{
  double a = r->amp_deg * SMC_DEG2RAD_D;
  double vx = 0.0, vd = 0.0, vdd = 0.0;
  switch (r->kind) {
    case SITL_REF_CONST:
      vx = a;
      break;
    case SITL_REF_STEP:
      vx = (t >= r->param) ? a : 0.0;
      break;
    case SITL_REF_SINE: {
      double w = 2.0 * SMC_PI_D * r->param;
      vx = a * sin(w * t);
      vd = a * w * cos(w * t);
      vdd = -a * w * w * sin(w * t);
      break;
    }
  }
  *x = vx;
  *xdot = vd;
  *xddot = vdd;
}

/** Why a text is not a usable number (parse_number). */
enum num_why {
  NUM_OK = 0,
  NUM_SYNTAX,   ///< not one decimal number
  NUM_TINY,     ///< nonzero but below the smallest normal double (subnormal or 0)
  NUM_HUGE      ///< beyond the largest double
};

/* Strict number: the whole (whitespace-trimmed) text is one finite normal
 * (or zero) double, or "inf"/"+inf" when allow_inf. */
static enum num_why parse_number(const char *s, bool allow_inf, double *out)
{
  char *end = NULL;
  double v;
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (*s == '\0') {
    return NUM_SYNTAX;
  }
  if (allow_inf && (strcmp(s, "inf") == 0 || strcmp(s, "+inf") == 0)) {
    *out = INFINITY;
    return NUM_OK;
  }
  /* strtod accepts hex floats, "nan", "infinity": refuse anything non-decimal. */
  for (const char *p = s; *p != '\0'; p++) {
    if (strchr("0123456789+-.eE \t", *p) == NULL) {
      return NUM_SYNTAX;
    }
  }
  errno = 0;
  v = strtod(s, &end);
  if (end == s) {
    return NUM_SYNTAX;
  }
  while (*end == ' ' || *end == '\t') {
    end++;
  }
  if (*end != '\0') {
    return NUM_SYNTAX;
  }
  /* ERANGE: overflow (+-HUGE_VAL) or underflow (a subnormal or 0 for a
   * nonzero text); an exact subnormal is refused the same way. */
  if (errno == ERANGE || !isfinite(v) || (v != 0.0 && !isnormal(v))) {
    return (isinf(v) || fabs(v) >= 1.0) ? NUM_HUGE : NUM_TINY;
  }
  *out = v;
  return NUM_OK;
}

static bool parse_double(const char *s, bool allow_inf, double *out)
{
  return parse_number(s, allow_inf, out) == NUM_OK;
}

/* Strict integer (decimal, optional sign) within [lo, hi]. */
static bool parse_int(const char *s, long long lo, long long hi, long long *out)
{
  char *end = NULL;
  long long v;
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (*s == '\0') {
    return false;
  }
  for (const char *p = s; *p != '\0'; p++) {
    if (strchr("0123456789+- \t", *p) == NULL) {
      return false;
    }
  }
  errno = 0;
  v = strtoll(s, &end, 10);
  if (end == s || errno == ERANGE) {
    return false;
  }
  while (*end == ' ' || *end == '\t') {
    end++;
  }
  if (*end != '\0' || v < lo || v > hi) {
    return false;
  }
  *out = v;
  return true;
}

/* Unsigned 64-bit decimal (run.seed). */
static bool parse_u64(const char *s, uint64_t *out)
{
  uint64_t v = 0;
  bool any = false;
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (*s == '+') {
    s++;
  }
  for (; *s >= '0' && *s <= '9'; s++) {
    uint64_t d = (uint64_t)(*s - '0');
    if (v > (UINT64_MAX - d) / 10u) {
      return false;
    }
    v = v * 10u + d;
    any = true;
  }
  while (*s == ' ' || *s == '\t') {
    s++;
  }
  if (!any || *s != '\0') {
    return false;
  }
  *out = v;
  return true;
}

int sitl_ref_parse(struct sitl_ref *r, const char *text, char *err, size_t errlen)
{
  char buf[128];
  char *colon, *at;
  double a = 0.0, p = 0.0;
  size_t n = strlen(text);
  if (n >= sizeof buf) {
    snprintf(err, errlen, "reference too long");
    return 1;
  }
  memcpy(buf, text, n + 1);
  colon = strchr(buf, ':');
  if (colon == NULL) {
    snprintf(err, errlen, "expected const:A, step:A@T0 or sine:A@F");
    return 1;
  }
  *colon = '\0';
  at = strchr(colon + 1, '@');
  if (strcmp(buf, "const") == 0) {
    if (at != NULL || !parse_double(colon + 1, false, &a)) {
      snprintf(err, errlen, "const:A needs one finite number A (deg)");
      return 1;
    }
    r->kind = SITL_REF_CONST;
  } else if (strcmp(buf, "step") == 0 || strcmp(buf, "sine") == 0) {
    bool step = (buf[1] == 't');
    if (at == NULL) {
      snprintf(err, errlen, step ? "step:A@T0 needs '@T0'" : "sine:A@F needs '@F'");
      return 1;
    }
    *at = '\0';
    if (!parse_double(colon + 1, false, &a) || !parse_double(at + 1, false, &p)) {
      snprintf(err, errlen, step ? "step:A@T0 needs finite numbers A (deg) and T0 (s)"
                                 : "sine:A@F needs finite numbers A (deg) and F (Hz)");
      return 1;
    }
    if (step && p < 0.0) {
      snprintf(err, errlen, "step time T0 must be >= 0");
      return 1;
    }
    if (!step && (p < 0.0 || p > 250.0)) {
      snprintf(err, errlen, "sine frequency F must be in [0, 250] Hz (Nyquist at 500 Hz)");
      return 1;
    }
    r->kind = step ? SITL_REF_STEP : SITL_REF_SINE;
  } else {
    snprintf(err, errlen, "unknown reference kind (expected const, step or sine)");
    return 1;
  }
  if (fabs(a) > 180.0) {
    snprintf(err, errlen, "amplitude must be within +-180 deg");
    return 1;
  }
  r->amp_deg = a;
  r->param = p;
  return 0;
}

static void fmt_double(double v, char *buf, size_t len);

void sitl_ref_format(const struct sitl_ref *r, char *buf, size_t len)
{
  char a[40], p[40];
  switch (r->kind) {
    case SITL_REF_STEP:
      fmt_double(r->amp_deg, a, sizeof a);
      fmt_double(r->param, p, sizeof p);
      snprintf(buf, len, "step:%s@%s", a, p);
      break;
    case SITL_REF_SINE:
      fmt_double(r->amp_deg, a, sizeof a);
      fmt_double(r->param, p, sizeof p);
      snprintf(buf, len, "sine:%s@%s", a, p);
      break;
    case SITL_REF_CONST:
    default:
      fmt_double(r->amp_deg, a, sizeof a);
      snprintf(buf, len, "const:%s", a);
      break;
  }
}

/* ------------------------------------------------------------------ */
/* Key table                                                           */
/* ------------------------------------------------------------------ */

enum key_type {
  KT_DOUBLE,  ///< double in [lo, hi]
  KT_DOUBLE3, ///< double in [lo, hi] written to three consecutive doubles
  KT_INT,     ///< int (stored as int) in [lo, hi]
  KT_UINT,    ///< unsigned in [lo, hi]
  KT_ODD,     ///< odd integer stored as double in [lo, hi]
  KT_U64,     ///< uint64_t
  KT_LAW,     ///< registry name, char[SITL_LAW_NAME_MAX]
  KT_SWITCH,  ///< sign | tanh -> int
  KT_MODEL,   ///< paper | full -> enum sitl_plant_model
  KT_MIXER,   ///< testbed | flight -> int
  KT_REF      ///< struct sitl_ref
};

#define KF_LO_OPEN 1u ///< value must be > lo (else >= lo)
#define KF_INF 2u     ///< "inf" accepted
#define KF_PLANT 4u   ///< default NaN = the plant's value
#define KF_HI_OPEN 8u ///< value must be < hi

struct key_def {
  const char *section;
  const char *name;
  enum key_type type;
  size_t off;
  double lo, hi;
  unsigned flags;
  const char *unit;
  const char *doc;
};

#define OFF(field) offsetof(struct sitl_scenario, field)
#define BIG 1e300

static const struct key_def keys[] = {
  /* run */
  {"run", "law", KT_LAW, OFF(run.law), 0, 0, 0, "", "control law: smc, ntsmc, svntsmc, svntsmc_fa, ntsmc_dob, svntsmc_dob, smc_dob or a registered baseline"},
  {"run", "switch", KT_SWITCH, OFF(run.sw), 0, 0, 0, "", "switching function s(sigma): sign or tanh (tanh(sigma/ctrl.phi_bl))"},
  {"run", "duration", KT_DOUBLE, OFF(run.duration), 0, 3600, KF_LO_OPEN, "s", "simulated time; N = round(duration / 0.002) ticks"},
  {"run", "seed", KT_U64, OFF(run.seed), 0, 0, 0, "", "seeds every random source (turbulence, sensors)"},
  {"run", "substeps", KT_INT, OFF(run.substeps), 1, 1000, 0, "", "RK4 steps per control tick"},
  /* plant */
  {"plant", "model", KT_MODEL, OFF(plant.model), 0, 0, 0, "", "paper: CONTROL_SPEC Eq. 8; full: rigid body about the pivot"},
  {"plant", "m", KT_DOUBLE, OFF(plant.m), 0, BIG, KF_LO_OPEN, "kg", "mass"},
  {"plant", "L", KT_DOUBLE, OFF(plant.L), 0, BIG, KF_LO_OPEN, "m", "rotor arm (rotor to centre)"},
  {"plant", "Jxx", KT_DOUBLE, OFF(plant.Jxx), 0, BIG, KF_LO_OPEN, "kg m^2", "inertia about body x"},
  {"plant", "Jyy", KT_DOUBLE, OFF(plant.Jyy), 0, BIG, KF_LO_OPEN, "kg m^2", "inertia about body y"},
  {"plant", "Jzz", KT_DOUBLE, OFF(plant.Jzz), 0, BIG, KF_LO_OPEN, "kg m^2", "inertia about body z"},
  {"plant", "Jr", KT_DOUBLE, OFF(plant.Jr), 0, BIG, 0, "kg m^2", "rotor inertia (0: no gyroscopic term)"},
  {"plant", "kT", KT_DOUBLE, OFF(plant.kT), 0, BIG, KF_LO_OPEN, "N s^2", "thrust coefficient T = kT Omega^2"},
  {"plant", "kM", KT_DOUBLE, OFF(plant.kM), 0, BIG, KF_LO_OPEN, "N m s^2", "drag-torque coefficient M = kM Omega^2"},
  {"plant", "c", KT_DOUBLE, OFF(plant.c), -BIG, BIG, 0, "m", "pivot to CoM along +z body (CoM below pivot when > 0)"},
  {"plant", "g", KT_DOUBLE, OFF(plant.g), 0, BIG, 0, "m/s^2", "gravity"},
  {"plant", "motor_tau", KT_DOUBLE, OFF(plant.motor_tau), 0, 10, 0, "s", "first-order rotor-speed lag (0 = none)"},
  {"plant", "T_max", KT_DOUBLE, OFF(plant.T_max), 0, BIG, KF_LO_OPEN | KF_INF, "N", "per-rotor thrust limit of the plant (inf = none)"},
  /* init */
  {"init", "phi", KT_DOUBLE, OFF(init.phi), -90, 90, KF_LO_OPEN | KF_HI_OPEN, "deg", "initial roll"},
  {"init", "theta", KT_DOUBLE, OFF(init.theta), -90, 90, KF_LO_OPEN | KF_HI_OPEN, "deg", "initial pitch"},
  {"init", "psi", KT_DOUBLE, OFF(init.psi), -180, 180, 0, "deg", "initial yaw"},
  {"init", "phidot", KT_DOUBLE, OFF(init.phidot), -2000, 2000, 0, "deg/s", "initial roll rate (Euler)"},
  {"init", "thetadot", KT_DOUBLE, OFF(init.thetadot), -2000, 2000, 0, "deg/s", "initial pitch rate (Euler)"},
  {"init", "psidot", KT_DOUBLE, OFF(init.psidot), -2000, 2000, 0, "deg/s", "initial yaw rate (Euler)"},
  /* ref */
  {"ref", "phi", KT_REF, OFF(ref[0]), 0, 0, 0, "deg", "roll reference: const:A, step:A@T0 or sine:A@F"},
  {"ref", "theta", KT_REF, OFF(ref[1]), 0, 0, 0, "deg", "pitch reference"},
  {"ref", "psi", KT_REF, OFF(ref[2]), 0, 0, 0, "deg", "yaw reference"},
  /* ctrl gains: all-axes keys then per-axis overrides */
#define GAIN3(nm, type, lo, hi, fl, unit, doc)                                                 \
  {"ctrl", #nm, type, OFF(ctrl.nm.all), lo, hi, fl, unit, doc " (all axes)"},                  \
  {"ctrl", #nm "_phi", type, OFF(ctrl.nm.axis[0]), lo, hi, fl, unit, doc " (roll; overrides ctrl." #nm ")"}, \
  {"ctrl", #nm "_theta", type, OFF(ctrl.nm.axis[1]), lo, hi, fl, unit, doc " (pitch)"},        \
  {"ctrl", #nm "_psi", type, OFF(ctrl.nm.axis[2]), lo, hi, fl, unit, doc " (yaw)"}
  GAIN3(xi, KT_DOUBLE, -BIG, BIG, 0, "", "NTSMC surface gain xi"),
  GAIN3(mu, KT_DOUBLE, -BIG, BIG, 0, "", "switching gain mu"),
  GAIN3(alpha, KT_ODD, -1e6, 1e6, 0, "", "alpha, odd, alpha < beta < 2 alpha"),
  GAIN3(beta, KT_ODD, -1e6, 1e6, 0, "", "beta, odd"),
  GAIN3(lambda, KT_DOUBLE, -BIG, BIG, 0, "1/s", "SMC surface slope lambda"),
  GAIN3(dob_L, KT_DOUBLE, -BIG, BIG, 0, "1/s", "disturbance-observer gain L of the *_dob laws, L dt < 2"),
  GAIN3(dob_tau, KT_DOUBLE, -BIG, BIG, 0, "s", "low-pass time constant of the disturbance estimate (0: none)"),
  GAIN3(dob_max, KT_DOUBLE, -BIG, BIG, 0, "rad/s^2", "clamp of the disturbance estimate"),
#undef GAIN3
  {"ctrl", "phi_bl", KT_DOUBLE, OFF(ctrl.phi_bl), -BIG, BIG, 0, "", "boundary layer Phi of tanh(sigma/Phi)"},
  {"ctrl", "tau_f", KT_DOUBLE, OFF(ctrl.tau_f), -BIG, BIG, 0, "s", "SVNTSMC slope-function time constant"},
  {"ctrl", "f_min", KT_DOUBLE, OFF(ctrl.f_min), -BIG, BIG, 0, "", "SVNTSMC lower clamp of f0"},
  {"ctrl", "f_max", KT_DOUBLE, OFF(ctrl.f_max), -BIG, BIG, 0, "", "SVNTSMC upper clamp of f0 (f0 of a step from rest)"},
  {"ctrl", "arm_threshold", KT_DOUBLE, OFF(ctrl.arm_threshold), -BIG, BIG, 0, "deg", "setpoint step that re-arms an SVNTSMC axis"},
  {"ctrl", "hold_ticks", KT_UINT, OFF(ctrl.hold_ticks), 0, 1e6, 0, "ticks", "ticks the last valid command is held on bad input"},
  {"ctrl", "T_min", KT_DOUBLE, OFF(ctrl.T_min), 0, BIG, 0, "N", "minimum rotor thrust of the mixer"},
  {"ctrl", "T_max", KT_DOUBLE, OFF(ctrl.T_max), 0, BIG, KF_LO_OPEN | KF_INF | KF_PLANT, "N", "maximum rotor thrust of the mixer (default plant.T_max)"},
  {"ctrl", "thrust", KT_DOUBLE, OFF(ctrl.thrust), 0, BIG, KF_PLANT, "N", "flight-mode collective u1 (default ctrl.m * ctrl.g)"},
  {"ctrl", "mixer", KT_MIXER, OFF(ctrl.mixer), 0, 0, 0, "", "mixer mode: testbed (u1 = 4 (T_min - min ubar)) or flight (u1 = ctrl.thrust)"},
  {"ctrl", "m", KT_DOUBLE, OFF(ctrl.m), -BIG, BIG, KF_PLANT, "kg", "controller's model: mass (default plant.m)"},
  {"ctrl", "L", KT_DOUBLE, OFF(ctrl.L), -BIG, BIG, KF_PLANT, "m", "controller's model: arm"},
  {"ctrl", "Jxx", KT_DOUBLE, OFF(ctrl.Jxx), -BIG, BIG, KF_PLANT, "kg m^2", "controller's model: Jxx"},
  {"ctrl", "Jyy", KT_DOUBLE, OFF(ctrl.Jyy), -BIG, BIG, KF_PLANT, "kg m^2", "controller's model: Jyy"},
  {"ctrl", "Jzz", KT_DOUBLE, OFF(ctrl.Jzz), -BIG, BIG, KF_PLANT, "kg m^2", "controller's model: Jzz"},
  {"ctrl", "Jr", KT_DOUBLE, OFF(ctrl.Jr), -BIG, BIG, KF_PLANT, "kg m^2", "controller's model: Jr"},
  {"ctrl", "kT", KT_DOUBLE, OFF(ctrl.kT), -BIG, BIG, KF_PLANT, "N s^2", "controller's model: kT"},
  {"ctrl", "kM", KT_DOUBLE, OFF(ctrl.kM), -BIG, BIG, KF_PLANT, "N m s^2", "controller's model: kM"},
  {"ctrl", "c", KT_DOUBLE, OFF(ctrl.c), -BIG, BIG, KF_PLANT, "m", "controller's model: c"},
  {"ctrl", "g", KT_DOUBLE, OFF(ctrl.g), -BIG, BIG, KF_PLANT, "m/s^2", "controller's model: g"},
  /* wind (physics: sitl_wind.h; validated there too) */
  {"wind", "speed", KT_DOUBLE, OFF(wind.speed), 0, 100, 0, "m/s", "mean wind speed (0 = no wind)"},
  {"wind", "direction", KT_DOUBLE, OFF(wind.direction), -360, 360, 0, "deg", "direction the wind blows FROM, clockwise from north (270: from the west, pushes toward +y = roll axis at psi = 0)"},
  {"wind", "turb_sigma", KT_DOUBLE, OFF(wind.turb_sigma), -1, 50, 0, "m/s", "Dryden intensity per component; -1 = MIL-HDBK-1797 low-altitude rule from wind.speed; 0 = off"},
  {"wind", "turb_L", KT_DOUBLE, OFF(wind.turb_L), -1, 1e5, 0, "m", "Dryden length scale L_u = L_v (L_w = L/2); -1 = MIL-HDBK-1797 rule from wind.turb_alt"},
  {"wind", "turb_alt", KT_DOUBLE, OFF(wind.turb_alt), 0, 1e4, KF_LO_OPEN, "m", "altitude of the MIL-HDBK-1797 rules"},
  {"wind", "gust_amp", KT_DOUBLE, OFF(wind.gust_amp), -100, 100, 0, "m/s", "1-cosine gust peak speed along the mean wind (0 = no gust)"},
  {"wind", "gust_start", KT_DOUBLE, OFF(wind.gust_start), 0, BIG, 0, "s", "gust start time"},
  {"wind", "gust_duration", KT_DOUBLE, OFF(wind.gust_duration), 0, BIG, KF_LO_OPEN, "s", "gust duration"},
  /* aero (physics: sitl_aero.h) */
  {"aero", "rho", KT_DOUBLE, OFF(aero.rho), 0, 10, 0, "kg/m^3", "air density"},
  {"aero", "cd_area", KT_DOUBLE, OFF(aero.cd_area), 0, 10, 0, "m^2", "frame drag area Cd A"},
  {"aero", "cp_z", KT_DOUBLE, OFF(aero.cp_z), -10, 10, 0, "m", "centre of pressure along +z body from the pivot"},
  {"aero", "k_flap", KT_DOUBLE, OFF(aero.k_flap), 0, 1, 0, "N m/(N m/s)", "blade-flapping moment per N of thrust per m/s of in-plane airspeed"},
  {"aero", "k_rd", KT_DOUBLE, OFF(aero.k_rd), 0, 1, 0, "1/(m/s)", "rotor-drag force per N of thrust per m/s of in-plane airspeed (0: lumped in k_flap)"},
  {"aero", "z_hub", KT_DOUBLE, OFF(aero.z_hub), -10, 10, 0, "m", "rotor-plane offset along +z body from the pivot"},
  /* sensors (physics: sitl_sensors.h) */
  {"sensors", "gyro_noise", KT_DOUBLE, OFF(sensors.gyro_noise), 0, 1e4, 0, "deg/s", "gyro white-noise standard deviation per axis and sample"},
  {"sensors", "gyro_bias", KT_DOUBLE3, OFF(sensors.gyro_bias), -1e4, 1e4, 0, "deg/s", "gyro bias, all three axes"},
  {"sensors", "gyro_bias_p", KT_DOUBLE, OFF(sensors.gyro_bias[0]), -1e4, 1e4, 0, "deg/s", "gyro bias, p"},
  {"sensors", "gyro_bias_q", KT_DOUBLE, OFF(sensors.gyro_bias[1]), -1e4, 1e4, 0, "deg/s", "gyro bias, q"},
  {"sensors", "gyro_bias_r", KT_DOUBLE, OFF(sensors.gyro_bias[2]), -1e4, 1e4, 0, "deg/s", "gyro bias, r"},
  {"sensors", "att_noise", KT_DOUBLE, OFF(sensors.att_noise), 0, 90, 0, "deg", "attitude-estimate white-noise standard deviation per angle"},
  {"sensors", "delay", KT_INT, OFF(sensors.delay), 0, SITL_SENSORS_MAX_DELAY, 0, "ticks", "measurement delay"},
  /* faults (physics: sitl_sensors.h; missed_* is the run loop's) */
  {"fault", "rotor", KT_INT, OFF(fault.rotor), 0, 4, 0, "", "failing rotor 1..4 (0 = none)"},
  {"fault", "rotor_eff", KT_DOUBLE, OFF(fault.rotor_eff), 0, 1, 0, "1", "remaining efficiency (thrust and drag torque) of that rotor"},
  {"fault", "rotor_t", KT_DOUBLE, OFF(fault.rotor_t), 0, BIG, 0, "s", "rotor fault onset"},
  {"fault", "gyro_step", KT_DOUBLE3, OFF(fault.gyro_step), -1e4, 1e4, 0, "deg/s", "gyro bias step, all three axes"},
  {"fault", "gyro_step_p", KT_DOUBLE, OFF(fault.gyro_step[0]), -1e4, 1e4, 0, "deg/s", "gyro bias step, p"},
  {"fault", "gyro_step_q", KT_DOUBLE, OFF(fault.gyro_step[1]), -1e4, 1e4, 0, "deg/s", "gyro bias step, q"},
  {"fault", "gyro_step_r", KT_DOUBLE, OFF(fault.gyro_step[2]), -1e4, 1e4, 0, "deg/s", "gyro bias step, r"},
  {"fault", "gyro_step_t", KT_DOUBLE, OFF(fault.gyro_step_t), 0, BIG, 0, "s", "gyro step onset"},
  {"fault", "stale_ticks", KT_INT, OFF(fault.stale_ticks), 0, 1e7, 0, "ticks", "sensor outputs frozen for this many ticks"},
  {"fault", "stale_t", KT_DOUBLE, OFF(fault.stale_t), 0, BIG, 0, "s", "stale-sensor onset"},
  {"fault", "spike_amp", KT_DOUBLE, OFF(fault.spike_amp), -1e7, 1e7, 0, "deg/s", "one-tick spike added to p, q, r (0 = none)"},
  {"fault", "spike_t", KT_DOUBLE, OFF(fault.spike_t), 0, BIG, 0, "s", "first spike"},
  {"fault", "spike_period", KT_DOUBLE, OFF(fault.spike_period), 0, BIG, 0, "s", "spike period (0 = a single spike)"},
  {"fault", "nan_ticks", KT_INT, OFF(fault.nan_ticks), 0, 1e7, 0, "ticks", "attitude estimate NaN for this many ticks"},
  {"fault", "nan_t", KT_DOUBLE, OFF(fault.nan_t), 0, BIG, 0, "s", "NaN-estimate onset"},
  {"fault", "missed_ticks", KT_UINT, OFF(loop_fault.missed_ticks), 0, 1e7, 0, "ticks", "control ticks skipped from fault.missed_t (previous command held)"},
  {"fault", "missed_t", KT_DOUBLE, OFF(loop_fault.missed_t), 0, BIG, 0, "s", "first skipped control tick"},
  /* mc */
#define SITL_MC_KEY(nm, def, lo, hi, unit, doc) {"mc", #nm, KT_DOUBLE, OFF(mc.nm), lo, hi, 0, unit, doc},
#include "sitl_mc_keys.def"
#undef SITL_MC_KEY
#ifdef SITL_HAVE_BASELINE_KEYS
#define SITL_BASELINE_KEY(sec, nm, def, lo, hi, unit, doc) \
  {#sec, #nm, KT_DOUBLE, OFF(bl.sec##_##nm), lo, hi, 0, unit, doc},
#include "baselines/sitl_baseline_keys.def"
#undef SITL_BASELINE_KEY
#endif
};

#define NKEYS (sizeof keys / sizeof keys[0])

/** A float default of the core as the decimal it was written as (0.02f is
 *  0.0199999996 in double; 7 significant digits give back "0.02"). */
static double sitl_float_default(float f)
{
  char buf[32];
  snprintf(buf, sizeof buf, "%.7g", (double)f);
  return strtod(buf, NULL);
}

void sitl_scenario_defaults(struct sitl_scenario *sc)
{
  memset(sc, 0, sizeof *sc);
  snprintf(sc->run.law, sizeof sc->run.law, "%s", "ntsmc");
  sc->run.sw = 1; /* tanh, the paper's tanh(sigma) with Phi = 1 */
  sc->run.duration = 10.0;
  sc->run.seed = 1;
  sc->run.substeps = 4;

  /* CONTROL_SPEC section 2, and physics' defaults for the environment
   * (no wind, no sensor effect, no fault: the paper plant, ideal). */
  sitl_plant_params_default(&sc->plant);
  sitl_wind_config_default(&sc->wind);
  sitl_aero_config_default(&sc->aero);
  sitl_sensors_config_default(&sc->sensors);
  sitl_faults_default(&sc->fault);
  sc->loop_fault.missed_ticks = 0;
  sc->loop_fault.missed_t = 0.0;

  for (int i = 0; i < 3; i++) {
    sc->ref[i].kind = SITL_REF_CONST;
    sc->ref[i].amp_deg = 0.0;
    sc->ref[i].param = 0.0;
    sc->ctrl.xi.axis[i] = NAN;
    sc->ctrl.mu.axis[i] = NAN;
    sc->ctrl.alpha.axis[i] = NAN;
    sc->ctrl.beta.axis[i] = NAN;
    sc->ctrl.lambda.axis[i] = NAN;
    sc->ctrl.dob_L.axis[i] = NAN;
    sc->ctrl.dob_tau.axis[i] = NAN;
    sc->ctrl.dob_max.axis[i] = NAN;
  }
  sc->ctrl.xi.all = 0.5;
  sc->ctrl.mu.all = 6.0;
  sc->ctrl.alpha.all = 11.0;
  sc->ctrl.beta.all = 13.0;
  sc->ctrl.lambda.all = 5.0;
  sc->ctrl.phi_bl = 1.0;
  sc->ctrl.tau_f = 1.0;
  sc->ctrl.f_min = 0.1;
  sc->ctrl.f_max = 10.0;
  sc->ctrl.arm_threshold = 1.0;
  {
    struct smc_config core; /* the core's own bad-input hold (CONTROL_SPEC 6) */
    smc_config_default(&core);
    sc->ctrl.hold_ticks = core.hold_ticks;
    /* the observer's defaults are the core's (one definition) */
    sc->ctrl.dob_L.all = sitl_float_default(core.gains.axis[0].dob_L);
    sc->ctrl.dob_tau.all = sitl_float_default(core.gains.axis[0].dob_tau);
    sc->ctrl.dob_max.all = sitl_float_default(core.gains.axis[0].dob_max);
  }
  sc->ctrl.T_min = 0.096;
  sc->ctrl.T_max = NAN;
  sc->ctrl.thrust = NAN;
  sc->ctrl.mixer = 0;
  sc->ctrl.m = NAN;
  sc->ctrl.L = NAN;
  sc->ctrl.Jxx = NAN;
  sc->ctrl.Jyy = NAN;
  sc->ctrl.Jzz = NAN;
  sc->ctrl.Jr = NAN;
  sc->ctrl.kT = NAN;
  sc->ctrl.kM = NAN;
  sc->ctrl.c = NAN;
  sc->ctrl.g = NAN;

#define SITL_MC_KEY(nm, def, lo, hi, unit, doc) sc->mc.nm = (def);
#include "sitl_mc_keys.def"
#undef SITL_MC_KEY
#ifdef SITL_HAVE_BASELINE_KEYS
#define SITL_BASELINE_KEY(sec, nm, def, lo, hi, unit, doc) sc->bl.sec##_##nm = (def);
#include "baselines/sitl_baseline_keys.def"
#undef SITL_BASELINE_KEY
#endif

}

/* ------------------------------------------------------------------ */
/* Setting one key                                                     */
/* ------------------------------------------------------------------ */

static bool known_section(const char *section)
{
  for (size_t i = 0; i < NKEYS; i++) {
    if (strcmp(keys[i].section, section) == 0) {
      return true;
    }
  }
  return false;
}

static const struct key_def *find_key(const char *section, const char *name)
{
  for (size_t i = 0; i < NKEYS; i++) {
    if (strcmp(keys[i].section, section) == 0 && strcmp(keys[i].name, name) == 0) {
      return &keys[i];
    }
  }
  return NULL;
}

/* Print a possibly hostile string safely: printable ASCII only, bounded. */
static void sanitize(const char *in, char *out, size_t len)
{
  size_t j = 0;
  for (size_t i = 0; in[i] != '\0' && j + 1 < len; i++) {
    unsigned char ch = (unsigned char)in[i];
    out[j++] = (ch >= 0x20 && ch < 0x7f) ? (char)ch : '?';
    if (i >= 60) {
      if (j + 4 < len) {
        out[j++] = '.';
        out[j++] = '.';
        out[j++] = '.';
      }
      break;
    }
  }
  out[j] = '\0';
}

void sitl_scenario_sanitize(const char *in, char *out, size_t len)
{
  sanitize(in, out, len);
}

static bool in_range(const struct key_def *k, double v)
{
  if (isinf(v)) {
    return (k->flags & KF_INF) && v > 0;
  }
  if ((k->flags & KF_LO_OPEN) ? !(v > k->lo) : !(v >= k->lo)) {
    return false;
  }
  if ((k->flags & KF_HI_OPEN) ? !(v < k->hi) : !(v <= k->hi)) {
    return false;
  }
  return true;
}

static void range_text(const struct key_def *k, char *buf, size_t len)
{
  char lo[32], hi[32];
  if (k->lo <= -BIG) {
    snprintf(lo, sizeof lo, "-inf");
  } else {
    snprintf(lo, sizeof lo, "%g", k->lo);
  }
  if (k->hi >= BIG) {
    snprintf(hi, sizeof hi, "inf");
  } else {
    snprintf(hi, sizeof hi, "%g", k->hi);
  }
  snprintf(buf, len, "%s%s, %s%s%s", (k->flags & KF_LO_OPEN) ? "(" : "[", lo, hi,
           ((k->flags & KF_HI_OPEN) || k->hi >= BIG) && !(k->flags & KF_INF && k->hi >= BIG) ? ")" : "]",
           (k->flags & KF_INF) ? " or inf" : "");
}

/* sitl_scenario_set_kv, also giving the index of the key set in *index. */
/* Parse and store a numeric key (k->type double, int, uint, odd, u64) at dst. */
static int store_number(const struct key_def *k, char *dst, const char *vbuf, const char *kn, const char *sval,
                        char *err, size_t errlen)
{
  char why[160];
  switch (k->type) {
    case KT_DOUBLE:
    case KT_DOUBLE3: {
      double v;
      enum num_why nw = parse_number(vbuf, (k->flags & KF_INF) != 0, &v);
      if (nw == NUM_TINY) {
        snprintf(err, errlen, "%s: bad value '%s' (subnormal: nonzero but below the smallest normal "
                 "double 2.2e-308; write 0 or a normal number)", kn, sval);
        return 1;
      }
      if (nw == NUM_HUGE) {
        snprintf(err, errlen, "%s: bad value '%s' (beyond the largest double 1.8e308)", kn, sval);
        return 1;
      }
      if (nw != NUM_OK) {
        snprintf(err, errlen, "%s: bad value '%s' (expected a finite number%s)", kn, sval,
                 (k->flags & KF_INF) ? " or inf" : "");
        return 1;
      }
      if (!in_range(k, v)) {
        range_text(k, why, sizeof why);
        snprintf(err, errlen, "%s: value '%s' out of range %s", kn, sval, why);
        return 1;
      }
      memcpy(dst, &v, sizeof v);
      if (k->type == KT_DOUBLE3) {
        memcpy(dst + sizeof v, &v, sizeof v);
        memcpy(dst + 2 * sizeof v, &v, sizeof v);
      }
      return 0;
    }
    case KT_INT:
    case KT_UINT:
    case KT_ODD: {
      long long v;
      if (!parse_int(vbuf, (long long)k->lo, (long long)k->hi, &v)) {
        snprintf(err, errlen, "%s: bad value '%s' (expected an integer in [%.0f, %.0f])", kn,
                 sval, k->lo, k->hi);
        return 1;
      }
      if (k->type == KT_INT) {
        int iv = (int)v;
        memcpy(dst, &iv, sizeof iv);
      } else if (k->type == KT_UINT) {
        unsigned uv = (unsigned)v;
        memcpy(dst, &uv, sizeof uv);
      } else {
        /* Oddness and order are the core's rules (smc_config_validate). */
        double dv = (double)v;
        memcpy(dst, &dv, sizeof dv);
      }
      return 0;
    }
    case KT_U64: {
      uint64_t v;
      if (!parse_u64(vbuf, &v)) {
        snprintf(err, errlen, "%s: bad value '%s' (expected an unsigned integer)", kn, sval);
        return 1;
      }
      memcpy(dst, &v, sizeof v);
      return 0;
    }
    default:
      break;
  }
  snprintf(err, errlen, "%s: internal: not a numeric key", kn);
  return 1;
}

/* Parse and store a word key (law, switch, model, mixer, reference) at dst. */
static int store_word(const struct key_def *k, char *dst, const char *vbuf, const char *kn, const char *sval,
                      char *err, size_t errlen)
{
  char why[160];
  switch (k->type) {
    case KT_LAW: {
      char names[256];
      if (sitl_controller_find(vbuf) == NULL) {
        sitl_controller_names(names, sizeof names);
        snprintf(err, errlen, "%s: unknown law '%s' (valid: %s)", kn, sval, names);
        return 1;
      }
      if (strlen(vbuf) >= SITL_LAW_NAME_MAX) {
        snprintf(err, errlen, "%s: law name too long", kn);
        return 1;
      }
      memcpy(dst, vbuf, strlen(vbuf) + 1);
      return 0;
    }
    case KT_SWITCH: {
      int v;
      if (strcmp(vbuf, "sign") == 0) {
        v = 0;
      } else if (strcmp(vbuf, "tanh") == 0) {
        v = 1;
      } else {
        snprintf(err, errlen, "%s: bad value '%s' (expected sign or tanh)", kn, sval);
        return 1;
      }
      memcpy(dst, &v, sizeof v);
      return 0;
    }
    case KT_MODEL: {
      enum sitl_plant_model v;
      if (strcmp(vbuf, "paper") == 0) {
        v = SITL_PLANT_PAPER;
      } else if (strcmp(vbuf, "full") == 0) {
        v = SITL_PLANT_FULL;
      } else {
        snprintf(err, errlen, "%s: bad value '%s' (expected paper or full)", kn, sval);
        return 1;
      }
      memcpy(dst, &v, sizeof v);
      return 0;
    }
    case KT_MIXER: {
      int v;
      if (strcmp(vbuf, "testbed") == 0) {
        v = 0;
      } else if (strcmp(vbuf, "flight") == 0) {
        v = 1;
      } else {
        snprintf(err, errlen, "%s: bad value '%s' (expected testbed or flight)", kn, sval);
        return 1;
      }
      memcpy(dst, &v, sizeof v);
      return 0;
    }
    case KT_REF: {
      struct sitl_ref r;
      if (sitl_ref_parse(&r, vbuf, why, sizeof why) != 0) {
        snprintf(err, errlen, "%s: bad value '%s' (%s)", kn, sval, why);
        return 1;
      }
      memcpy(dst, &r, sizeof r);
      return 0;
    }
    default:
      break;
  }
  snprintf(err, errlen, "%s: internal: unknown key type", kn);
  return 1;
}

static int set_kv_at(struct sitl_scenario *sc, const char *section, const char *key, const char *value,
                     char *err, size_t errlen, int *index)
{
  char ssec[80], skey[80], sval[80];
  const struct key_def *k;
  char vbuf[256];
  size_t vn;

  if (sc == NULL || section == NULL || key == NULL || value == NULL) {
    snprintf(err, errlen, "internal: NULL argument");
    return 1;
  }
  sanitize(section, ssec, sizeof ssec);
  sanitize(key, skey, sizeof skey);
  if (!known_section(section)) {
    snprintf(err, errlen, "unknown section [%s] (key %s.%s)", ssec, ssec, skey);
    return 1;
  }
  k = find_key(section, key);
  if (k == NULL) {
    snprintf(err, errlen, "unknown key %s.%s", ssec, skey);
    return 1;
  }
  *index = (int)(k - keys);
  /* Trim; a '#' starts an inline comment (inih only knows ';'). */
  while (*value == ' ' || *value == '\t') {
    value++;
  }
  vn = strlen(value);
  if (vn >= sizeof vbuf) {
    snprintf(err, errlen, "%s.%s: value too long", ssec, skey);
    return 1;
  }
  memcpy(vbuf, value, vn + 1);
  {
    char *hash = strchr(vbuf, '#');
    if (hash != NULL) {
      *hash = '\0';
    }
    vn = strlen(vbuf);
    while (vn > 0 && (vbuf[vn - 1] == ' ' || vbuf[vn - 1] == '\t' || vbuf[vn - 1] == '\r')) {
      vbuf[--vn] = '\0';
    }
  }
  sanitize(vbuf, sval, sizeof sval);

  {
    char kn[168];
    snprintf(kn, sizeof kn, "%s.%s", ssec, skey);
    switch (k->type) {
      case KT_DOUBLE:
      case KT_DOUBLE3:
      case KT_INT:
      case KT_UINT:
      case KT_ODD:
      case KT_U64:
        return store_number(k, (char *)sc + k->off, vbuf, kn, sval, err, errlen);
      default:
        return store_word(k, (char *)sc + k->off, vbuf, kn, sval, err, errlen);
    }
  }
}

int sitl_scenario_set_kv(struct sitl_scenario *sc, const char *section, const char *key,
                         const char *value, char *err, size_t errlen)
{
  int index;
  return set_kv_at(sc, section, key, value, err, errlen, &index);
}

int sitl_scenario_set(struct sitl_scenario *sc, const char *assignment, char *err, size_t errlen)
{
  return sitl_scenario_set_src(sc, NULL, assignment, err, errlen);
}

int sitl_scenario_set_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *assignment,
                          char *err, size_t errlen)
{
  return sitl_scenario_set_marked(sc, src, assignment, SITL_SRC_SET, err, errlen);
}

int sitl_scenario_set_marked(struct sitl_scenario *sc, struct sitl_sources *src, const char *assignment,
                             int mark, char *err, size_t errlen)
{
  char buf[512];
  char sarg[80];
  char *dot, *eq;
  size_t n;
  if (assignment == NULL) {
    snprintf(err, errlen, "--set: missing argument (expected SECTION.KEY=VALUE)");
    return 1;
  }
  sanitize(assignment, sarg, sizeof sarg);
  n = strlen(assignment);
  if (n >= sizeof buf) {
    snprintf(err, errlen, "--set '%s': too long", sarg);
    return 1;
  }
  memcpy(buf, assignment, n + 1);
  eq = strchr(buf, '=');
  if (eq == NULL) {
    snprintf(err, errlen, "--set '%s': expected SECTION.KEY=VALUE (no '=')", sarg);
    return 1;
  }
  *eq = '\0';
  dot = strchr(buf, '.');
  if (dot == NULL || dot == buf || dot[1] == '\0') {
    snprintf(err, errlen, "--set '%s': expected SECTION.KEY=VALUE (no SECTION.KEY before '=')", sarg);
    return 1;
  }
  *dot = '\0';
  /* Trim whitespace around section, key and value. */
  {
    char *s = buf, *k = dot + 1, *v = eq + 1;
    size_t l;
    while (*s == ' ') {
      s++;
    }
    while (*k == ' ') {
      k++;
    }
    l = strlen(k);
    while (l > 0 && k[l - 1] == ' ') {
      k[--l] = '\0';
    }
    int index;
    if (set_kv_at(sc, s, k, v, err, errlen, &index) != 0) {
      char inner[400];
      snprintf(inner, sizeof inner, "%s", err);
      snprintf(err, errlen, "--set: %s", inner);
      return 1;
    }
    if (src != NULL) {
      src->line[index] = mark;
    }
  }
  return 0;
}

/* ------------------------------------------------------------------ */
/* Loading files and strings                                            */
/* ------------------------------------------------------------------ */

/** Line length we accept (inih's INI_MAX_LINE is 200 in this build). */
#define SITL_LINE_MAX 190

struct load_ctx {
  struct sitl_scenario *sc;
  const char *name;  ///< file name or "<string>"
  const char *text;  ///< the text (a file is read whole first: sitl_scenario_read_text)
  size_t pos;
  int line;          ///< physical line last handed to inih
  int long_line;     ///< first overlong line (0 = none)
  int cur_truncated; ///< the line last handed to inih was truncated
  int failed;        ///< line of the first handler error (0 = none)
  struct sitl_sources *src; ///< where to record each key's line, or NULL
  char *err;
  size_t errlen;
};

/* fgets-like reader: one physical line (truncated to SITL_LINE_MAX, rest
 * discarded and flagged), counted. */
static char *load_reader(char *str, int num, void *stream)
{
  struct load_ctx *c = stream;
  int cap = num - 2; /* room for '\n' and NUL */
  int n = 0;
  int ch;
  bool any = false, truncated = false;
  if (cap > SITL_LINE_MAX) {
    cap = SITL_LINE_MAX;
  }
  if (cap < 1) {
    return NULL;
  }
  for (;;) {
    ch = (unsigned char)c->text[c->pos];
    if (ch == '\0') {
      break;
    }
    c->pos++;
    any = true;
    if (ch == '\n') {
      break;
    }
    if (n < cap) {
      str[n++] = (char)ch;
    } else {
      truncated = true;
    }
  }
  if (!any) {
    return NULL;
  }
  c->line++;
  c->cur_truncated = truncated;
  if (truncated && c->long_line == 0) {
    c->long_line = c->line;
  }
  str[n++] = '\n';
  str[n] = '\0';
  return str;
}

static int load_handler(void *user, const char *section, const char *name, const char *value)
{
  struct load_ctx *c = user;
  char msg[400];
  if (c->failed) {
    return 1; /* keep only the first error */
  }
  if (value == NULL) {
    value = "";
  }
  if (c->cur_truncated) {
    snprintf(c->err, c->errlen, "%s:%d: line longer than %d characters", c->name, c->line, SITL_LINE_MAX);
    c->failed = c->line;
    return 0;
  }
  if (section[0] == '\0') {
    char skey[80];
    sanitize(name, skey, sizeof skey);
    snprintf(c->err, c->errlen, "%s:%d: key '%s' outside any [section]", c->name, c->line, skey);
    c->failed = c->line;
    return 0;
  }
  if (strncmp(section, SITL_LAW_SECTION_PREFIX, strlen(SITL_LAW_SECTION_PREFIX)) == 0) {
    if (sitl_law_sets_add(c->sc, section, name, value, msg, sizeof msg) != 0) {
      snprintf(c->err, c->errlen, "%s:%d: %s", c->name, c->line, msg);
      c->failed = c->line;
      return 0;
    }
  } else {
    int index;
    if (set_kv_at(c->sc, section, name, value, msg, sizeof msg, &index) != 0) {
      snprintf(c->err, c->errlen, "%s:%d: %s", c->name, c->line, msg);
      c->failed = c->line;
      return 0;
    }
    if (c->src != NULL) {
      c->src->line[index] = c->line;
    }
  }
  return 1;
}

static int load_common(struct load_ctx *c)
{
  int rc = ini_parse_stream(load_reader, c, load_handler, c);
  /* inih returns the line of its first error, ours included: a syntax
   * error on an earlier line than our first handler error wins. */
  if (c->failed && !(rc > 0 && rc < c->failed)) {
    return 1;
  }
  if (c->long_line != 0 && !(rc > 0 && rc < c->long_line)) {
    snprintf(c->err, c->errlen, "%s:%d: line longer than %d characters", c->name, c->long_line,
             SITL_LINE_MAX);
    return 1;
  }
  if (c->long_line != 0) {
    snprintf(c->err, c->errlen, "%s:%d: line longer than %d characters", c->name, c->long_line,
             SITL_LINE_MAX);
    return 1;
  }
  if (rc > 0) {
    snprintf(c->err, c->errlen, "%s:%d: syntax error (expected [section] or key = value)", c->name, rc);
    return 1;
  }
  if (rc != 0) {
    snprintf(c->err, c->errlen, "%s: parse error %d", c->name, rc);
    return 1;
  }
  return 0;
}

int sitl_scenario_load_file(struct sitl_scenario *sc, const char *path, char *err, size_t errlen)
{
  return sitl_scenario_load_file_src(sc, NULL, path, err, errlen);
}

int sitl_scenario_load_file_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *path,
                                char *err, size_t errlen)
{
  char *text;
  int rc;
  if (path == NULL) {
    snprintf(err, errlen, "no scenario file given");
    return 1;
  }
  text = sitl_scenario_read_text(path, err, errlen);
  if (text == NULL) {
    return 1;
  }
  rc = sitl_scenario_load_text_src(sc, src, path, text, err, errlen);
  free(text);
  return rc;
}

int sitl_scenario_load_string(struct sitl_scenario *sc, const char *text, char *err, size_t errlen)
{
  return sitl_scenario_load_text_src(sc, NULL, "<string>", text, err, errlen);
}

int sitl_scenario_load_text_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *name,
                                const char *text, char *err, size_t errlen)
{
  struct load_ctx c;
  memset(&c, 0, sizeof c);
  if (text == NULL || name == NULL) {
    snprintf(err, errlen, "%s: NULL text", name != NULL ? name : "<string>");
    return 1;
  }
  c.text = text;
  c.sc = sc;
  c.src = src;
  c.name = name;
  c.err = err;
  c.errlen = errlen;
  if (src != NULL) {
    src->file = name;
  }
  return load_common(&c);
}

/** Largest scenario file read (a scenario is a few KiB; /dev/zero is not one). */
#define SITL_SCENARIO_MAX_BYTES ((size_t)1 << 20)

char *sitl_scenario_read_text(const char *path, char *err, size_t errlen)
{
  struct stat st;
  size_t len;
  char *text;
  FILE *fp;
  bool bad;
  /* fopen(dir, "rb") succeeds on Linux and its first read fails: say what
   * it is rather than how reading it failed. */
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
    snprintf(err, errlen, "%s: is a directory (expected an INI scenario file)", path);
    return NULL;
  }
  fp = fopen(path, "rb");
  if (fp == NULL) {
    snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  text = malloc(SITL_SCENARIO_MAX_BYTES + 1u);
  if (text == NULL) {
    fclose(fp);
    snprintf(err, errlen, "%s: out of memory", path);
    return NULL;
  }
  errno = 0;
  len = fread(text, 1u, SITL_SCENARIO_MAX_BYTES + 1u, fp);
  bad = true;
  if (ferror(fp)) {
    /* A read error (EISDIR, EIO) is not the end of the file. */
    snprintf(err, errlen, "%s: read error after %zu bytes: %s", path, len, strerror(errno != 0 ? errno : EIO));
  } else if (len > SITL_SCENARIO_MAX_BYTES) {
    snprintf(err, errlen, "%s: larger than %zu bytes: not a scenario file", path, SITL_SCENARIO_MAX_BYTES);
  } else {
    bad = false;
  }
  fclose(fp);
  if (bad) {
    free(text);
    return NULL;
  }
  /* A NUL in a file must not end the text silently. */
  for (size_t i = 0; i < len; i++) {
    text[i] = (text[i] == '\0') ? ' ' : text[i];
  }
  text[len] = '\0';
  return text;
}

/* ------------------------------------------------------------------ */
/* Resolution, cross checks, printing                                  */
/* ------------------------------------------------------------------ */

void sitl_scenario_resolve(struct sitl_scenario *sc)
{
  struct sitl_ctrl_cfg *k = &sc->ctrl;
  const struct sitl_plant_params *p = &sc->plant;
#define INHERIT(f) if (isnan(k->f)) { k->f = p->f; }
  INHERIT(m)
  INHERIT(L)
  INHERIT(Jxx)
  INHERIT(Jyy)
  INHERIT(Jzz)
  INHERIT(Jr)
  INHERIT(kT)
  INHERIT(kM)
  INHERIT(c)
  INHERIT(g)
  INHERIT(T_max)
#undef INHERIT
  if (isnan(k->thrust)) {
    k->thrust = k->m * k->g;
  }
}

int sitl_scenario_check(const struct sitl_scenario *sc, char *err, size_t errlen)
{
  return sitl_scenario_check_src(sc, NULL, err, errlen);
}

/* A physics rule "KEY rule" (sitl_*_validate) as "KEY = VALUE (WHERE): rule". */
static void decorate_physics(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err,
                             size_t errlen)
{
  char key[64], what[160], rule[256];
  const char *sp = strchr(err, ' ');
  size_t n = (sp != NULL) ? (size_t)(sp - err) : 0;
  if (n == 0 || n >= sizeof key) {
    return;
  }
  memcpy(key, err, n);
  key[n] = '\0';
  if (sitl_scenario_value(sc, key, what, sizeof what) != 0) {
    return; /* not a key of ours (e.g. "dt"): leave the message as it is */
  }
  snprintf(rule, sizeof rule, "%s", sp + 1);
  sitl_scenario_describe(sc, src, key, what, sizeof what);
  snprintf(err, errlen, "%s: %s", what, rule);
}

int sitl_scenario_check_src(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err,
                            size_t errlen)
{
  struct sitl_scenario r = *sc;
  char names[256], a[160], b[160];
  sitl_scenario_resolve(&r);
  if (sitl_controller_find(r.run.law) == NULL) {
    sitl_controller_names(names, sizeof names);
    sitl_scenario_describe(sc, src, "run.law", a, sizeof a);
    snprintf(err, errlen, "%s: unknown law (valid: %s)", a, names);
    return 1;
  }
  if (!(r.ctrl.T_min < r.ctrl.T_max)) {
    sitl_scenario_describe(sc, src, "ctrl.T_min", a, sizeof a);
    sitl_scenario_describe(sc, src, "ctrl.T_max", b, sizeof b);
    snprintf(err, errlen, "%s must be below %s", a, b);
    return 1;
  }
  if (r.ctrl.mixer == 1 && !(r.ctrl.thrust >= 4.0 * r.ctrl.T_min && r.ctrl.thrust <= 4.0 * r.ctrl.T_max)) {
    sitl_scenario_describe(sc, src, "ctrl.thrust", a, sizeof a);
    snprintf(err, errlen, "%s must be within [4 ctrl.T_min, 4 ctrl.T_max] = [%g, %g] N in flight mode", a,
             4.0 * r.ctrl.T_min, 4.0 * r.ctrl.T_max);
    return 1;
  }
  /* Physics' own rules (messages name the keys). */
  if (sitl_plant_params_validate(&r.plant, err, errlen) != 0 ||
      sitl_wind_config_validate(&r.wind, err, errlen) != 0 ||
      sitl_aero_config_validate(&r.aero, err, errlen) != 0 ||
      sitl_sensors_config_validate(&r.sensors, err, errlen) != 0 ||
      sitl_faults_validate(&r.fault, err, errlen) != 0) {
    decorate_physics(sc, src, err, errlen);
    return 1;
  }
  /* The run loop's own count, N = round(duration / dt) (docs/spec/SITL_INTERFACE.md):
   * anything from dt / 2 on gives at least one tick. */
  if (llround(r.run.duration / SITL_DT) < 1) {
    sitl_scenario_describe(sc, src, "run.duration", a, sizeof a);
    snprintf(err, errlen, "%s gives N = round(duration / %g s) = 0 control ticks (need >= %g s)", a,
             SITL_DT, SITL_DT / 2.0);
    return 1;
  }
  return 0;
}

/* Shortest of %.15g / %.16g / %.17g that reads back to the same double. */
static void fmt_double(double v, char *buf, size_t len)
{
  for (int prec = 15; prec <= 17; prec++) {
    snprintf(buf, len, "%.*g", prec, v);
    if (strtod(buf, NULL) == v) {
      return;
    }
  }
}

static void write_value(const struct sitl_scenario *sc, const struct key_def *k, char *buf, size_t len)
{
  const char *base = (const char *)sc;
  switch (k->type) {
    case KT_DOUBLE:
    case KT_DOUBLE3:
    case KT_ODD: {
      double v;
      memcpy(&v, base + k->off, sizeof v);
      if (isnan(v)) {
        snprintf(buf, len, "%s", "");
      } else if (isinf(v)) {
        snprintf(buf, len, "inf");
      } else {
        fmt_double(v, buf, len);
      }
      break;
    }
    case KT_INT: {
      int v;
      memcpy(&v, base + k->off, sizeof v);
      snprintf(buf, len, "%d", v);
      break;
    }
    case KT_UINT: {
      unsigned v;
      memcpy(&v, base + k->off, sizeof v);
      snprintf(buf, len, "%u", v);
      break;
    }
    case KT_U64: {
      uint64_t v;
      memcpy(&v, base + k->off, sizeof v);
      snprintf(buf, len, "%llu", (unsigned long long)v);
      break;
    }
    case KT_LAW:
      snprintf(buf, len, "%s", base + k->off);
      break;
    case KT_SWITCH: {
      int v;
      memcpy(&v, base + k->off, sizeof v);
      snprintf(buf, len, "%s", v == 0 ? "sign" : "tanh");
      break;
    }
    case KT_MODEL: {
      enum sitl_plant_model v;
      memcpy(&v, base + k->off, sizeof v);
      snprintf(buf, len, "%s", v == SITL_PLANT_FULL ? "full" : "paper");
      break;
    }
    case KT_MIXER: {
      int v;
      memcpy(&v, base + k->off, sizeof v);
      snprintf(buf, len, "%s", v == 1 ? "flight" : "testbed");
      break;
    }
    case KT_REF: {
      struct sitl_ref r;
      memcpy(&r, base + k->off, sizeof r);
      sitl_ref_format(&r, buf, len);
      break;
    }
  }
}

/* True when section sec already appears in keys[0..i-1]. */
static bool section_seen_before(size_t i, const char *sec)
{
  for (size_t j = 0; j < i; j++) {
    if (strcmp(keys[j].section, sec) == 0) {
      return true;
    }
  }
  return false;
}

static void write_key_line(const struct sitl_scenario *sc, const struct key_def *k, FILE *fp)
{
  char val[128];
  write_value(sc, k, val, sizeof val);
  if (val[0] == '\0') {
    fprintf(fp, "; %s = (%s)\n", k->name, (k->flags & KF_PLANT) ? "plant's value" : "per-axis: ctrl value");
  } else {
    fprintf(fp, "%s = %s\n", k->name, val);
  }
}

/* One [section] per section name, in the order of first appearance, even
 * where the key table lists a section's keys in two places (the baselines'
 * per-axis keys follow their all-axes keys), so the output is a valid INI. */
void sitl_scenario_write_ini(const struct sitl_scenario *sc, FILE *fp)
{
  for (size_t i = 0; i < NKEYS; i++) {
    if (section_seen_before(i, keys[i].section)) {
      continue;
    }
    fprintf(fp, "%s[%s]\n", i == 0 ? "" : "\n", keys[i].section);
    for (size_t j = i; j < NKEYS; j++) {
      if (strcmp(keys[j].section, keys[i].section) == 0) {
        write_key_line(sc, &keys[j], fp);
      }
    }
  }
  sitl_law_sets_write(sc, fp);
}

void sitl_scenario_write_keys(FILE *fp)
{
  struct sitl_scenario d;
  char val[128];
  sitl_scenario_defaults(&d);
  for (size_t i = 0; i < NKEYS; i++) {
    write_value(&d, &keys[i], val, sizeof val);
    if (val[0] == '\0') {
      snprintf(val, sizeof val, "%s", (keys[i].flags & KF_PLANT) ? "plant's" : "ctrl value");
    }
    fprintf(fp, "%s.%s\t%s\t%s\t%s\n", keys[i].section, keys[i].name, val, keys[i].unit, keys[i].doc);
  }
}

/* ------------------------------------------------------------------ */
/* Where a key's value came from                                       */
/* ------------------------------------------------------------------ */

/* The table can never outgrow struct sitl_sources (negative size otherwise). */
typedef char sitl_keys_fit_sources[(NKEYS <= SITL_MAX_KEYS) ? 1 : -1];

void sitl_sources_init(struct sitl_sources *src)
{
  memset(src, 0, sizeof *src);
}

/* Key table entry of "section.name", or NULL. */
static const struct key_def *find_dotted(const char *key)
{
  char sec[32];
  const char *dot = strchr(key, '.');
  size_t n = (dot != NULL) ? (size_t)(dot - key) : 0;
  if (n == 0 || n >= sizeof sec) {
    return NULL;
  }
  memcpy(sec, key, n);
  sec[n] = '\0';
  return find_key(sec, dot + 1);
}

void sitl_sources_where(const struct sitl_sources *src, const char *key, char *buf, size_t len)
{
  const struct key_def *k = find_dotted(key);
  int line;
  if (src == NULL) {
    snprintf(buf, len, "%s", "");
    return;
  }
  if (k == NULL) {
    snprintf(buf, len, "?");
    return;
  }
  line = src->line[k - keys];
  if (line > 0) {
    snprintf(buf, len, "%s:%d", src->file != NULL ? src->file : "?", line);
  } else if (line == SITL_SRC_SET) {
    snprintf(buf, len, "--set");
  } else if (line == SITL_SRC_LAW) {
    snprintf(buf, len, "[law.NAME]"); /* sitl_scenario_describe names the law */
  } else if ((k->flags & KF_PLANT) && strcmp(k->name, "thrust") != 0) {
    /* Left at the plant's value: that value came from plant.NAME. */
    char pk[48], pw[160];
    snprintf(pk, sizeof pk, "plant.%s", k->name);
    sitl_sources_where(src, pk, pw, sizeof pw);
    snprintf(buf, len, "default: %s, %s", pk, pw);
  } else if (k->flags & KF_PLANT) {
    snprintf(buf, len, "default: ctrl.m * ctrl.g");
  } else {
    snprintf(buf, len, "default");
  }
}

int sitl_scenario_value(const struct sitl_scenario *sc, const char *key, char *buf, size_t len)
{
  const struct key_def *k = find_dotted(key);
  struct sitl_scenario r = *sc;
  if (k == NULL) {
    return 1;
  }
  sitl_scenario_resolve(&r);
  write_value(&r, k, buf, len);
  return 0;
}

void sitl_scenario_describe(const struct sitl_scenario *sc, const struct sitl_sources *src,
                            const char *key, char *buf, size_t len)
{
  char val[128], where[200];
  if (sitl_scenario_value(sc, key, val, sizeof val) != 0) {
    snprintf(val, sizeof val, "?");
  }
  if (val[0] == '\0') {
    snprintf(val, sizeof val, "(unset)");
  }
  const struct key_def *k = find_dotted(key);
  if (src != NULL && k != NULL && src->line[k - keys] == SITL_SRC_LAW) {
    snprintf(where, sizeof where, "[law.%s]", sc->run.law);
  } else {
    sitl_sources_where(src, key, where, sizeof where);
  }
  if (where[0] != '\0') {
    snprintf(buf, len, "%s = %s (%s)", key, val, where);
  } else {
    snprintf(buf, len, "%s = %s", key, val);
  }
}
