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
 * @file sitl/sitl_scenario.h
 * @brief SITL scenario: every configuration key of the host simulator
 *        (docs/spec/SITL_INTERFACE.md "Keys"), its defaults, and a strict INI parser.
 *
 * Values are stored in the units of the keys (degrees for init.* angles,
 * wind.direction, ctrl.arm_threshold and the sensors/faults of physics; SI
 * otherwise) so that a scenario can be printed back exactly. The plant,
 * wind, aero, sensor and fault parts ARE physics' configuration structs
 * (sw/sitl/physics), with physics' defaults and validation. Keys whose default is "the plant's value"
 * (the controller's model copy ctrl.m ... ctrl.g, ctrl.T_max, ctrl.thrust)
 * hold NaN until set; sitl_scenario_resolve() replaces the NaNs by the
 * plant's values. A Monte Carlo driver that perturbs the plant but wants a
 * nominal controller calls sitl_scenario_resolve() BEFORE perturbing.
 *
 * The controller's defaults (gains, observer, slope function, arming
 * threshold, hold, T_min, law, switch) are the core's single definition
 * (smc_defaults.h, smc_config.h), not retyped here.
 *
 * Extension points (no edit of this file needed):
 *  - sitl_mc_keys.def: the [mc] section (Monte Carlo spreads), an X-macro
 *    list SITL_MC_KEY(name, default, lo, hi, unit, doc); each entry becomes
 *    a double field sc->mc.name and a key mc.name accepting lo <= v <= hi.
 *  - sitl_baseline_keys.def: SITL_BASELINE_KEY(section, name,
 *    default, lo, hi, unit, doc) -> field sc->bl.section_name, key
 *    section.name; each new section name is accepted.
 *
 * The scenario is plain data and its parsing, the lowest layer of the
 * simulator: it knows the controller registry only through the names run.law
 * accepts (sitl_law_names.h). Implementation: sitl_scenario.c (the key table) and
 * sitl_scenario_*.c, one concept per file (sitl_scenario_keys.h lists them).
 *
 * The parser never crashes on arbitrary input; every error is one line that
 * names the key (and file:line for files).
 */

#ifndef SITL_SCENARIO_H
#define SITL_SCENARIO_H

#ifdef __cplusplus
extern "C" {
#endif

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "sitl_physics.h" /* plant, wind, aero, sensor and fault configurations */
#include "smc_math.h"     /* enum smc_switch */
#include "smc_units.h"     /* SMC_DEG2RAD_D, SMC_PI_D */
#include "smc_mixer.h"    /* enum smc_mixer_mode, smc_config.h, smc_defaults.h */

/** Control period of the simulator, s: the core's default period (500 Hz);
 *  run.duration counts N = round(duration / SITL_DT) ticks. */
#define SITL_DT SMC_DEFAULT_DT

/** Longest accepted run.law name (including the NUL). */
#define SITL_LAW_NAME_MAX 32

/** Reference kinds (docs/spec/SITL_INTERFACE.md "References"). */
enum sitl_ref_kind {
  SITL_REF_CONST = 0, ///< const:A   -> A
  SITL_REF_STEP = 1,  ///< step:A@T0 -> 0 for t < T0, A for t >= T0
  SITL_REF_SINE = 2   ///< sine:A@F  -> A sin(2 pi F t), analytic derivatives
};

/** One axis reference; amplitude in degrees, as written in the file. */
struct sitl_ref {
  enum sitl_ref_kind kind;
  double amp_deg; ///< A, deg
  double param;   ///< T0 (s) for step, F (Hz) for sine, unused for const
};

/** Evaluate a reference at t: angle (rad), rate (rad/s), acceleration (rad/s^2).
 *  Inline: the run loop evaluates three a tick. */
static inline void sitl_ref_eval(const struct sitl_ref *r, double t, double *x, double *xdot, double *xddot)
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

/** Parse "const:A", "step:A@T0" or "sine:A@F"; 0 ok, nonzero on error (message in err). */
int sitl_ref_parse(struct sitl_ref *r, const char *text, char *err, size_t errlen);

/** Format a reference back into its text form. */
void sitl_ref_format(const struct sitl_ref *r, char *buf, size_t len);

/** [run] */
struct sitl_run_config {
  char law[SITL_LAW_NAME_MAX]; ///< run.law: a name of the controller registry (sitl_law_names.h)
  enum smc_switch sw;          ///< run.switch: sign or tanh
  double duration;             ///< run.duration, s
  uint64_t seed;               ///< run.seed
  int substeps;                ///< run.substeps, RK4 steps per control tick (>= 1)
};

/** [init] (degrees, deg/s) */
struct sitl_init_config {
  double phi, theta, psi;
  double phidot, thetadot, psidot;
};

/** Axis-indexed gain: all-axes value plus optional per-axis override (NaN = unset). */
struct sitl_gain3 {
  double all;     ///< ctrl.NAME
  double axis[3]; ///< ctrl.NAME_phi, NAME_theta, NAME_psi (NaN: use all)
};

/** A scenario member per row of smc_params.def: AXIS rows a struct
 *  sitl_gain3 (ODD rows hold integers), ONE rows a double. */
#define SITL_CTRL_MEMBER_AXIS(name) struct sitl_gain3 name;
#define SITL_CTRL_MEMBER_ONE(name) double name;

/** A scenario member per row of smc_params_setup.def with a key: its C type. */
#define SITL_CTRL_CTYPE_F32 double
#define SITL_CTRL_CTYPE_F32INF double
#define SITL_CTRL_CTYPE_DEG double
#define SITL_CTRL_CTYPE_U32 unsigned
#define SITL_CTRL_CTYPE_MIXER enum smc_mixer_mode
#define SITL_CTRL_SETUP_DEF(type, name) SITL_CTRL_CTYPE_##type name;
#define SITL_CTRL_SETUP_PLANT(type, name) SITL_CTRL_CTYPE_##type name;
#define SITL_CTRL_SETUP_OWN(type, name) SITL_CTRL_CTYPE_##type name;
#define SITL_CTRL_SETUP_NO(type, name)

/** [ctrl] */
struct sitl_ctrl_config {
  /* the gains, one member per row of smc_params.def (ctrl.incr_act_tau:
   * NaN = plant.motor_tau, the row's SCEN PLANT) */
#define SMC_PARAM(name, af, axes, ...) SITL_CTRL_MEMBER_##axes(name)
#include "smc_params.def"
#undef SMC_PARAM
  /* the shared parameters with a key, one member per row of
   * smc_params_setup.def whose SCEN is not NO, in the key's unit (DEG: deg):
   * arm_threshold, hold_ticks, T_min, T_max (NaN = plant.T_max, may be inf),
   * thrust (NaN = ctrl.m ctrl.g), mixer, the model copy m ... g (NaN = the
   * plant's value) */
#define SMC_SETUP(name, af, type, unit, def, lo, hi, bounds, err, cfg, mix, scen, ...) SITL_CTRL_SETUP_##scen(type, name)
#include "smc_params_setup.def"
#undef SMC_SETUP
};

/** Faults implemented by the run loop (keys fault.missed_*). */
struct sitl_loop_faults {
  unsigned missed_ticks; ///< fault.missed_ticks: control ticks skipped (previous command held)
  double missed_t;       ///< fault.missed_t: first skipped tick, s
};

/** [mc]: Monte Carlo spreads, generated from sitl_mc_keys.def. */
struct sitl_mc_config {
#define SITL_MC_KEY(name, def, lo, hi, unit, doc) double name;
#include "sitl_mc_keys.def"
#undef SITL_MC_KEY
};

/** Baseline controllers' keys, generated from sitl_baseline_keys.def. */
struct sitl_baseline_config {
#define SITL_BASELINE_KEY(section, name, def, lo, hi, unit, doc) double section##_##name;
#include "sitl_baseline_keys.def"
#undef SITL_BASELINE_KEY
};

/** [ident]: the identification manoeuvre (smc_ident.h; docs/SITL.md section 3, "Identification"). */
struct sitl_ident_config {
  int enable;       ///< ident.enable: 1 = fly the manoeuvre from ident.start
  double start;     ///< ident.start: time it starts, s
  double amp[3];    ///< ident.amp (+ _phi, _theta, _psi): PRBS torque per axis, N m (0 skips the axis)
  int bit_ticks;    ///< ident.bit_ticks: ticks per PRBS bit
  int bits;         ///< ident.bits: PRBS bits per axis
  int rest_ticks;   ///< ident.rest_ticks: plain hold before each axis and after the last, ticks
  double angle_max; ///< ident.angle_max: abort bound on the attitude, deg
  double rate_max;  ///< ident.rate_max: abort bound on the body rates, deg/s
};

/** [law.NAME] sections (sitl_law_sections.h): "SECTION.KEY=VALUE" per law, in file order. */
#define SITL_LAW_SETS_MAX 128
/** Prefix of a law-scoped section: [law.NAME]. */
#define SITL_LAW_SECTION_PREFIX "law."
#define SITL_LAW_SET_LEN 80
struct sitl_law_sets {
  unsigned n;                                   ///< assignments recorded
  char law[SITL_LAW_SETS_MAX][SITL_LAW_NAME_MAX]; ///< NAME of the section
  char kv[SITL_LAW_SETS_MAX][SITL_LAW_SET_LEN];   ///< the assignment, --set syntax
};

/** A whole scenario. Plain data: copy it by assignment. */
struct sitl_scenario {
  struct sitl_run_config run;
  struct sitl_plant_config plant;     ///< [plant] (physics' struct; SI)
  struct sitl_init_config init;
  struct sitl_ref ref[3];             ///< [ref] phi, theta, psi
  struct sitl_ctrl_config ctrl;       ///< [ctrl]
  struct sitl_wind_config wind;       ///< [wind] (physics' struct, units of the keys)
  struct sitl_aero_config aero;       ///< [aero] (physics' struct)
  struct sitl_sensors_config sensors; ///< [sensors] (physics' struct, deg, deg/s)
  struct sitl_faults fault;           ///< [fault] (physics' struct) ...
  struct sitl_loop_faults loop_fault; ///< ... and fault.missed_* (the run loop's)
  struct sitl_mc_config mc;           ///< [mc]
  struct sitl_baseline_config bl;     ///< [pid], [indi], ...
  struct sitl_ident_config ident;     ///< [ident]
  struct sitl_law_sets law_sets; ///< [law.NAME] sections, applied by the run loop
};

/** Capacity of struct sitl_sources (checked against the key table at build time). */
#define SITL_MAX_KEYS 256
/** A key's value is its default (sitl_sources.line). */
#define SITL_SRC_DEFAULT 0
/** A key's value came from --set (sitl_sources.line). */
#define SITL_SRC_SET (-1)
/** A key's value came from the running law's [law.NAME] section (sitl_law_sections_apply). */
#define SITL_SRC_LAW (-2)

/**
 * Where each key's value came from, so that a refusal after loading can say
 * "FILE:LINE" or "--set" (docs/SITL.md "Bad input"). Kept beside the
 * scenario, not in it, so that copying a scenario stays cheap.
 */
struct sitl_sources {
  const char *file;        ///< the scenario file (the caller's string), NULL if none
  int line[SITL_MAX_KEYS]; ///< per key: line (> 0), SITL_SRC_SET or SITL_SRC_DEFAULT
};

/** Every key at its default, no file. */
void sitl_sources_init(struct sitl_sources *src);

/**
 * "FILE:LINE", "--set" or "default" for key (written "section.name"); a ctrl
 * model key left at the plant's value reads "plant.NAME, FILE:LINE" (or
 * "plant.NAME, default"). "?" for an unknown key. src may be NULL ("").
 */
void sitl_sources_where(const struct sitl_sources *src, const char *key, char *buf, size_t len);

/**
 * The value key ("section.name") takes in sc, as --print-scenario prints it
 * (a ctrl model key left at the plant's value prints the plant's value).
 * 0 = ok, nonzero for an unknown key.
 */
int sitl_scenario_value(const struct sitl_scenario *sc, const char *key, char *buf, size_t len);

/**
 * "KEY = VALUE (WHERE)" for one key, the way every refusal names a key.
 * WHERE is omitted when src is NULL.
 */
void sitl_scenario_describe(const struct sitl_scenario *sc, const struct sitl_sources *src,
                            const char *key, char *buf, size_t len);

/** Fill every key with its default (documented in docs/SITL.md). */
void sitl_scenario_defaults(struct sitl_scenario *sc);

/**
 * Apply an INI file on top of *sc. 0 = ok; nonzero = error, err holds
 * "FILE:LINE: message naming the key" (or "FILE: cannot open: reason").
 * On error *sc may be partly updated.
 */
int sitl_scenario_load_file(struct sitl_scenario *sc, const char *path, char *err, size_t errlen);

/**
 * sitl_scenario_load_file recording in src (may be NULL) the line each key
 * was read from. A directory or a read error is refused ("FILE: is a
 * directory", "FILE: read error: reason"), never taken for an empty file.
 */
int sitl_scenario_load_file_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *path,
                                char *err, size_t errlen);

/** Same for INI text (err reads "<string>:LINE: ..."). Never crashes on arbitrary bytes. */
int sitl_scenario_load_string(struct sitl_scenario *sc, const char *text, char *err, size_t errlen);

/**
 * INI text whose errors read "NAME:LINE: ..." and whose keys' lines go to
 * src (may be NULL): for a caller that edits a file's text before parsing
 * it (smc_mc takes out mc.laws) but wants messages against the file.
 */
int sitl_scenario_load_text_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *name,
                                const char *text, char *err, size_t errlen);

/**
 * The whole of a scenario file, NUL-terminated (heap; free() it), NUL bytes
 * read as spaces; NULL with "PATH: is a directory", "PATH: cannot open:
 * reason" or "PATH: read error after N bytes: reason" in err.
 */
char *sitl_scenario_read_text(const char *path, char *err, size_t errlen);

/** Apply one "section.key=value" override (the --set syntax). */
int sitl_scenario_set(struct sitl_scenario *sc, const char *assignment, char *err, size_t errlen);

/** sitl_scenario_set recording in src (may be NULL) that the key came from --set. */
int sitl_scenario_set_src(struct sitl_scenario *sc, struct sitl_sources *src, const char *assignment,
                          char *err, size_t errlen);

/** sitl_scenario_set_src recording the source as mark (SITL_SRC_SET or SITL_SRC_LAW). */
int sitl_scenario_set_marked(struct sitl_scenario *sc, struct sitl_sources *src, const char *assignment,
                             int mark, char *err, size_t errlen);

/** Apply one key by parts (section, key, value); the primitive behind the three above. */
int sitl_scenario_set_kv(struct sitl_scenario *sc, const char *section, const char *key,
                         const char *value, char *err, size_t errlen);

/** Replace every "plant's value" NaN default (ctrl model copy, ctrl.T_max, ctrl.thrust). */
void sitl_scenario_resolve(struct sitl_scenario *sc);

/**
 * Cross-key checks that a single key cannot do (e.g. ctrl.T_min < ctrl.T_max,
 * a known run.law). 0 = ok; nonzero with a message naming the keys.
 */
int sitl_scenario_check(const struct sitl_scenario *sc, char *err, size_t errlen);

/** sitl_scenario_check whose messages give each key's value and source (src may be NULL). */
int sitl_scenario_check_src(const struct sitl_scenario *sc, const struct sitl_sources *src, char *err,
                            size_t errlen);

/**
 * The same rules on res, sc already resolved (sitl_scenario_resolve(), done
 * once by the caller); sc is the scenario as loaded, whose values and
 * sources the messages give ("default: plant.T_max").
 */
int sitl_scenario_check_resolved(const struct sitl_scenario *res, const struct sitl_scenario *sc,
                                 const struct sitl_sources *src, char *err, size_t errlen);

/** Print every key with its current value as an INI file (re-loadable). */
void sitl_scenario_write_ini(const struct sitl_scenario *sc, FILE *fp);

/** Copy a possibly hostile string for an error message: printable ASCII only, bounded. */
void sitl_scenario_sanitize(const char *in, char *out, size_t len);

/** Print the key reference (section.key, default, unit, meaning), one per line. */
void sitl_scenario_write_keys(FILE *fp);

#ifdef __cplusplus
}
#endif

#endif /* SITL_SCENARIO_H */
