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
 * @brief The table of every scenario key: section, name, type, field of struct
 *        sitl_scenario (sitl_scenario.h), range and documentation
 *        (docs/spec/SITL_INTERFACE.md "Keys"), its lookups and the words of its
 *        enumerated values (declared in sitl_scenario_keys.h).
 */

#include "sitl_scenario.h"

#include <string.h>

#include "sitl_scenario_keys.h"

/** Where a key lives in struct sitl_scenario. */
#define OFF(field) offsetof(struct sitl_scenario, field)

const struct sitl_key_def sitl_keys[] = {
  /* run */
  {"run", "law", KT_LAW, OFF(run.law), 0, 0, 0, "", "control law: smc, ntsmc, svntsmc, svntsmc_fa, ntsmc_dob, svntsmc_dob, smc_dob, ismc, intsmc or a registered baseline"},
  {"run", "switch", KT_SWITCH, OFF(run.sw), 0, 0, 0, "", "switching function s(sigma): sign or tanh (tanh(sigma/ctrl.phi_bl))"},
  {"run", "duration", KT_DOUBLE, OFF(run.duration), 0, 3600, KF_LO_OPEN, "s", "simulated time; N = round(duration / 0.002) ticks"},
  {"run", "seed", KT_U64, OFF(run.seed), 0, 0, 0, "", "seeds every random source (turbulence, sensors)"},
  {"run", "substeps", KT_INT, OFF(run.substeps), 1, 1000, 0, "", "RK4 steps per control tick"},
  /* plant */
  {"plant", "model", KT_MODEL, OFF(plant.model), 0, 0, 0, "", "paper: CONTROL_SPEC Eq. 8; full: rigid body about the pivot"},
  {"plant", "m", KT_DOUBLE, OFF(plant.m), 0, SITL_KEY_BIG, KF_LO_OPEN, "kg", "mass"},
  {"plant", "L", KT_DOUBLE, OFF(plant.L), 0, SITL_KEY_BIG, KF_LO_OPEN, "m", "rotor arm (rotor to centre)"},
  {"plant", "Jxx", KT_DOUBLE, OFF(plant.Jxx), 0, SITL_KEY_BIG, KF_LO_OPEN, "kg m^2", "inertia about body x"},
  {"plant", "Jyy", KT_DOUBLE, OFF(plant.Jyy), 0, SITL_KEY_BIG, KF_LO_OPEN, "kg m^2", "inertia about body y"},
  {"plant", "Jzz", KT_DOUBLE, OFF(plant.Jzz), 0, SITL_KEY_BIG, KF_LO_OPEN, "kg m^2", "inertia about body z"},
  {"plant", "Jr", KT_DOUBLE, OFF(plant.Jr), 0, SITL_KEY_BIG, 0, "kg m^2", "rotor inertia (0: no gyroscopic term)"},
  {"plant", "kT", KT_DOUBLE, OFF(plant.kT), 0, SITL_KEY_BIG, KF_LO_OPEN, "N s^2", "thrust coefficient T = kT Omega^2"},
  {"plant", "kM", KT_DOUBLE, OFF(plant.kM), 0, SITL_KEY_BIG, KF_LO_OPEN, "N m s^2", "drag-torque coefficient M = kM Omega^2"},
  {"plant", "c", KT_DOUBLE, OFF(plant.c), -SITL_KEY_BIG, SITL_KEY_BIG, 0, "m", "pivot to CoM along +z body (CoM below pivot when > 0)"},
  {"plant", "g", KT_DOUBLE, OFF(plant.g), 0, SITL_KEY_BIG, 0, "m/s^2", "gravity"},
  {"plant", "motor_tau", KT_DOUBLE, OFF(plant.motor_tau), 0, 10, 0, "s", "first-order rotor-speed lag (0 = none)"},
  {"plant", "T_max", KT_DOUBLE, OFF(plant.T_max), 0, SITL_KEY_BIG, KF_LO_OPEN | KF_INF, "N", "per-rotor thrust limit of the plant (inf = none)"},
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
  /* ctrl gains: the rows of smc_params.def, the core's type, unit, range and
   * description; an AXIS row is the all-axes key then the per-axis overrides */
#define GAIN_KT_F32 KT_DOUBLE
#define GAIN_KT_ODD KT_ODD
#define GAIN_SCEN_DEF 0u
#define GAIN_SCEN_PLANT KF_PLANT
#define GAIN_FLAGS(bounds, scen) \
  ((((bounds) & SMC_PB_OC) ? KF_LO_OPEN : 0u) | (((bounds) & SMC_PB_CO) ? KF_HI_OPEN : 0u) | GAIN_SCEN_##scen)
#define GAIN_KEY(nm, field, type, lo, hi, fl, unit, doc) \
  {"ctrl", nm, GAIN_KT_##type, OFF(ctrl.field), (double)(lo), (double)(hi), fl, unit, doc},
#define GAIN_ROW_AXIS(nm, type, unit, lo, hi, fl, doc)                                     \
  GAIN_KEY(#nm, nm.all, type, lo, hi, fl, unit, doc " (all axes)")                          \
  GAIN_KEY(#nm "_phi", nm.axis[0], type, lo, hi, fl, unit, doc " (roll; overrides ctrl." #nm ")") \
  GAIN_KEY(#nm "_theta", nm.axis[1], type, lo, hi, fl, unit, doc " (pitch)")                \
  GAIN_KEY(#nm "_psi", nm.axis[2], type, lo, hi, fl, unit, doc " (yaw)")
#define GAIN_ROW_ONE(nm, type, unit, lo, hi, fl, doc) GAIN_KEY(#nm, nm, type, lo, hi, fl, unit, doc)
#define SMC_PARAM(name, af, axes, type, unit, def, lo, hi, bounds, err, scen, gmin, gmax, gstep, doc, where) \
  GAIN_ROW_##axes(name, type, unit, lo, hi, GAIN_FLAGS(bounds, scen), doc)
#include "smc_params.def"
#undef SMC_PARAM
  /* the shared parameters: the rows of smc_params_setup.def with a key, their
   * type, unit, range and description (a DEG row's key in deg) */
#define SETUP_KT_F32 KT_DOUBLE
#define SETUP_KT_F32INF KT_DOUBLE
#define SETUP_KT_DEG KT_DOUBLE
#define SETUP_KT_U32 KT_UINT
#define SETUP_KT_MIXER KT_MIXER
#define SETUP_KF_TYPE_F32 0u
#define SETUP_KF_TYPE_F32INF KF_INF
#define SETUP_KF_TYPE_DEG 0u
#define SETUP_KF_TYPE_U32 0u
#define SETUP_KF_TYPE_MIXER 0u
#define SETUP_KF_SCEN_DEF 0u
#define SETUP_KF_SCEN_PLANT KF_PLANT
#define SETUP_KF_SCEN_OWN KF_PLANT
/* the key's range in its unit; the words of a MIXER key have none */
#define SETUP_LIM_F32(x) ((double)(x))
#define SETUP_LIM_F32INF(x) ((double)(x))
#define SETUP_LIM_DEG(x) ((double)(x) * (180.0 / SMC_PI_D))
#define SETUP_LIM_U32(x) ((double)(x))
#define SETUP_LIM_MIXER(x) 0.0
#define SETUP_UNIT_F32(u) u
#define SETUP_UNIT_F32INF(u) u
#define SETUP_UNIT_DEG(u) "deg"
#define SETUP_UNIT_U32(u) u
#define SETUP_UNIT_MIXER(u) u
#define SETUP_FLAGS(type, bounds, scen)                                                              \
  ((((bounds) & SMC_PB_OC) ? KF_LO_OPEN : 0u) | (((bounds) & SMC_PB_CO) ? KF_HI_OPEN : 0u) | \
   SETUP_KF_TYPE_##type | SETUP_KF_SCEN_##scen)
#define SETUP_KEY(name, type, unit, lo, hi, bounds, scen, doc)                                         \
  {"ctrl", #name, SETUP_KT_##type, OFF(ctrl.name), SETUP_LIM_##type(lo), SETUP_LIM_##type(hi), \
   SETUP_FLAGS(type, bounds, scen), SETUP_UNIT_##type(unit), doc},
#define SETUP_KEY_DEF(name, type, unit, lo, hi, bounds, doc) SETUP_KEY(name, type, unit, lo, hi, bounds, DEF, doc)
#define SETUP_KEY_PLANT(name, type, unit, lo, hi, bounds, doc) \
  SETUP_KEY(name, type, unit, lo, hi, bounds, PLANT, doc " (default plant." #name ")")
#define SETUP_KEY_OWN(name, type, unit, lo, hi, bounds, doc) SETUP_KEY(name, type, unit, lo, hi, bounds, OWN, doc)
#define SETUP_KEY_NO(name, type, unit, lo, hi, bounds, doc)
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, doc, where) \
  SETUP_KEY_##scen(name, type, unit, lo, hi, bounds, doc)
#include "smc_params_setup.def"
#undef SMC_SETUP
  /* wind (physics: sitl_wind.h; validated there too) */
  {"wind", "speed", KT_DOUBLE, OFF(wind.speed), 0, 100, 0, "m/s", "mean wind speed (0 = no wind)"},
  {"wind", "direction", KT_DOUBLE, OFF(wind.direction), -360, 360, 0, "deg", "direction the wind blows FROM, clockwise from north (270: from the west, pushes toward +y = roll axis at psi = 0)"},
  {"wind", "turb_sigma", KT_DOUBLE, OFF(wind.turb_sigma), -1, 50, 0, "m/s", "Dryden intensity per component; -1 = MIL-HDBK-1797 low-altitude rule from wind.speed; 0 = off"},
  {"wind", "turb_L", KT_DOUBLE, OFF(wind.turb_L), -1, 1e5, 0, "m", "Dryden length scale L_u = L_v (L_w = L/2); -1 = MIL-HDBK-1797 rule from wind.turb_alt"},
  {"wind", "turb_alt", KT_DOUBLE, OFF(wind.turb_alt), 0, 1e4, KF_LO_OPEN, "m", "altitude of the MIL-HDBK-1797 rules"},
  {"wind", "gust_amp", KT_DOUBLE, OFF(wind.gust_amp), -100, 100, 0, "m/s", "1-cosine gust peak speed along the mean wind (0 = no gust)"},
  {"wind", "gust_start", KT_DOUBLE, OFF(wind.gust_start), 0, SITL_KEY_BIG, 0, "s", "gust start time"},
  {"wind", "gust_duration", KT_DOUBLE, OFF(wind.gust_duration), 0, SITL_KEY_BIG, KF_LO_OPEN, "s", "gust duration"},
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
  /* sensors, issue 23: gyro vibration at a rotor harmonic */
  {"sensors", "vib_amp", KT_DOUBLE, OFF(sensors.vib_amp), 0, 1e4, 0, "deg/s", "gyro vibration amplitude per axis: vib_amp sin(2 pi vib_hz t + vib_phase + k 120 deg) on p, q, r (0 = none)"},
  {"sensors", "vib_hz", KT_DOUBLE, OFF(sensors.vib_hz), 0, 1e5, 0, "Hz", "gyro vibration frequency (a rotor harmonic; sampled at 500 Hz, so above 250 Hz it aliases)"},
  {"sensors", "vib_phase", KT_DOUBLE, OFF(sensors.vib_phase), -360, 360, 0, "deg", "gyro vibration phase of p at t = 0 (q, r lag by 120, 240 deg)"},
  /* faults (physics: sitl_sensors.h; missed_* is the run loop's) */
  {"fault", "rotor", KT_INT, OFF(fault.rotor), 0, 4, 0, "", "failing rotor 1..4 (0 = none)"},
  {"fault", "rotor_eff", KT_DOUBLE, OFF(fault.rotor_eff), 0, 1, 0, "1", "remaining efficiency (thrust and drag torque) of that rotor"},
  {"fault", "rotor_t", KT_DOUBLE, OFF(fault.rotor_t), 0, SITL_KEY_BIG, 0, "s", "rotor fault onset"},
  {"fault", "gyro_step", KT_DOUBLE3, OFF(fault.gyro_step), -1e4, 1e4, 0, "deg/s", "gyro bias step, all three axes"},
  {"fault", "gyro_step_p", KT_DOUBLE, OFF(fault.gyro_step[0]), -1e4, 1e4, 0, "deg/s", "gyro bias step, p"},
  {"fault", "gyro_step_q", KT_DOUBLE, OFF(fault.gyro_step[1]), -1e4, 1e4, 0, "deg/s", "gyro bias step, q"},
  {"fault", "gyro_step_r", KT_DOUBLE, OFF(fault.gyro_step[2]), -1e4, 1e4, 0, "deg/s", "gyro bias step, r"},
  {"fault", "gyro_step_t", KT_DOUBLE, OFF(fault.gyro_step_t), 0, SITL_KEY_BIG, 0, "s", "gyro step onset"},
  {"fault", "stale_ticks", KT_INT, OFF(fault.stale_ticks), 0, 1e7, 0, "ticks", "sensor outputs frozen for this many ticks"},
  {"fault", "stale_t", KT_DOUBLE, OFF(fault.stale_t), 0, SITL_KEY_BIG, 0, "s", "stale-sensor onset"},
  {"fault", "spike_amp", KT_DOUBLE, OFF(fault.spike_amp), -1e7, 1e7, 0, "deg/s", "one-tick spike added to p, q, r (0 = none)"},
  {"fault", "spike_t", KT_DOUBLE, OFF(fault.spike_t), 0, SITL_KEY_BIG, 0, "s", "first spike"},
  {"fault", "spike_period", KT_DOUBLE, OFF(fault.spike_period), 0, SITL_KEY_BIG, 0, "s", "spike period (0 = a single spike)"},
  {"fault", "nan_ticks", KT_INT, OFF(fault.nan_ticks), 0, 1e7, 0, "ticks", "attitude estimate NaN for this many ticks"},
  {"fault", "nan_t", KT_DOUBLE, OFF(fault.nan_t), 0, SITL_KEY_BIG, 0, "s", "NaN-estimate onset"},
  {"fault", "missed_ticks", KT_UINT, OFF(loop_fault.missed_ticks), 0, 1e7, 0, "ticks", "control ticks skipped from fault.missed_t (previous command held)"},
  {"fault", "missed_t", KT_DOUBLE, OFF(loop_fault.missed_t), 0, SITL_KEY_BIG, 0, "s", "first skipped control tick"},
  /* fault, issue 23: rotor lag mismatch */
  {"fault", "lag_scale", KT_DOUBLE, OFF(fault.lag_scale), 0, 100, KF_LO_OPEN, "1", "the plant's rotors lag lag_scale x plant.motor_tau; every controller's model keeps plant.motor_tau (1 = no mismatch)"},
  /* ident: the identification manoeuvre (smc_ident.h; ranges are smc_ident_init's) */
  {"ident", "enable", KT_INT, OFF(ident.enable), 0, 1, 0, "", "1: fly the identification manoeuvre from ident.start"},
  {"ident", "start", KT_DOUBLE, OFF(ident.start), 0, SITL_KEY_BIG, 0, "s", "time the manoeuvre starts"},
  {"ident", "amp", KT_DOUBLE3, OFF(ident.amp), 0, 1, 0, "N m", "PRBS excitation torque, all three axes"},
  {"ident", "amp_phi", KT_DOUBLE, OFF(ident.amp[0]), 0, 1, 0, "N m", "PRBS excitation torque, roll (0 skips the axis)"},
  {"ident", "amp_theta", KT_DOUBLE, OFF(ident.amp[1]), 0, 1, 0, "N m", "PRBS excitation torque, pitch (0 skips the axis)"},
  {"ident", "amp_psi", KT_DOUBLE, OFF(ident.amp[2]), 0, 1, 0, "N m", "PRBS excitation torque, yaw (0 skips the axis)"},
  {"ident", "bit_ticks", KT_INT, OFF(ident.bit_ticks), 1, 1000, 0, "ticks", "control ticks per PRBS bit"},
  {"ident", "bits", KT_INT, OFF(ident.bits), 1, 508, 0, "", "PRBS bits per axis (the sequence's period is 127)"},
  {"ident", "rest_ticks", KT_INT, OFF(ident.rest_ticks), 0, 10000, 0, "ticks", "plain hold before each axis and after the last"},
  {"ident", "angle_max", KT_DOUBLE, OFF(ident.angle_max), 0.001, 68, 0, "deg", "abort to plain hold when |phi|, |theta| or |psi - psi at start| exceeds it"},
  {"ident", "rate_max", KT_DOUBLE, OFF(ident.rate_max), 0.001, 1145, 0, "deg/s", "abort to plain hold when |p|, |q| or |r| exceeds it"},
  /* mc */
#define SITL_MC_KEY(nm, def, lo, hi, unit, doc) {"mc", #nm, KT_DOUBLE, OFF(mc.nm), lo, hi, 0, unit, doc},
#include "sitl_mc_keys.def"
#undef SITL_MC_KEY
  /* baselines (pid, indi, ...) */
#define SITL_BASELINE_KEY(sec, nm, def, lo, hi, unit, doc) \
  {#sec, #nm, KT_DOUBLE, OFF(bl.sec##_##nm), lo, hi, 0, unit, doc},
#include "sitl_baseline_keys.def"
#undef SITL_BASELINE_KEY
};

const size_t sitl_nkeys = sizeof sitl_keys / sizeof sitl_keys[0];

/* The table can never outgrow struct sitl_sources (negative size otherwise). */
typedef char sitl_keys_fit_sources[(sizeof sitl_keys / sizeof sitl_keys[0] <= SITL_MAX_KEYS) ? 1 : -1];

bool sitl_key_section_known(const char *section)
{
  for (size_t i = 0; i < sitl_nkeys; i++) {
    if (strcmp(sitl_keys[i].section, section) == 0) {
      return true;
    }
  }
  return false;
}

const struct sitl_key_def *sitl_key_find(const char *section, const char *name)
{
  for (size_t i = 0; i < sitl_nkeys; i++) {
    if (strcmp(sitl_keys[i].section, section) == 0 && strcmp(sitl_keys[i].name, name) == 0) {
      return &sitl_keys[i];
    }
  }
  return NULL;
}

/* Key table entry of "section.name", or NULL. */
const struct sitl_key_def *sitl_key_find_dotted(const char *key)
{
  char sec[32];
  const char *dot = strchr(key, '.');
  size_t n = (dot != NULL) ? (size_t)(dot - key) : 0;
  if (n == 0 || n >= sizeof sec) {
    return NULL;
  }
  memcpy(sec, key, n);
  sec[n] = '\0';
  return sitl_key_find(sec, dot + 1);
}

const char *sitl_key_word_switch(int v)
{
  return (v == (int)SMC_SWITCH_SIGN) ? "sign" : "tanh";
}

const char *sitl_key_word_model(int v)
{
  return (v == (int)SITL_PLANT_FULL) ? "full" : "paper";
}

const char *sitl_key_word_mixer(int v)
{
  return (v == (int)SMC_MIXER_FLIGHT) ? "flight" : "testbed";
}
