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
 * @file sitl/sitl_scenario_keys.h
 * @brief Inside the scenario (not for its users): the key table that the
 *        parser, the printer, the sources and the key reference all read, so
 *        they cannot disagree, and the functions those files share.
 *
 * Files, each using only those before it: sitl_scenario.c (the table, its
 * lookups, the words of its enumerated values), sitl_scenario_number.c
 * (strict numbers, shortest round-trip formatting), sitl_scenario_defaults.c,
 * sitl_scenario_store.c (one key: parse, check the range, store; references),
 * sitl_scenario_print.c (values, INI, key reference, sources),
 * sitl_scenario_check.c (cross-key rules), sitl_law_sections.c ([law.NAME]),
 * sitl_scenario_load.c (INI text). This header includes no other scenario
 * header, so that the table sits at the bottom beside struct sitl_scenario.
 */

#ifndef SITL_SCENARIO_KEYS_H
#define SITL_SCENARIO_KEYS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct sitl_scenario; /* sitl_scenario.h */

/** How a key's text is parsed and stored. */
enum sitl_key_type {
  KT_DOUBLE,  ///< double in [lo, hi]
  KT_DOUBLE3, ///< double in [lo, hi] written to three consecutive doubles
  KT_INT,     ///< int (stored as int) in [lo, hi]
  KT_UINT,    ///< unsigned in [lo, hi]
  KT_ODD,     ///< odd integer stored as double in [lo, hi]
  KT_U64,     ///< uint64_t
  KT_LAW,     ///< registry name, char[SITL_LAW_NAME_MAX]
  KT_SWITCH,  ///< sign | tanh -> enum smc_switch
  KT_MODEL,   ///< paper | full -> enum sitl_plant_model
  KT_MIXER,   ///< testbed | flight -> enum smc_mixer_mode
  KT_REF      ///< struct sitl_ref
};

#define KF_LO_OPEN 1u ///< value must be > lo (else >= lo)
#define KF_INF 2u     ///< "inf" accepted
#define KF_PLANT 4u   ///< default NaN = the plant's value
#define KF_HI_OPEN 8u ///< value must be < hi

/** A bound that means "none" (printed as inf). */
#define SITL_KEY_BIG 1e300

/** One configuration key: where it lives in struct sitl_scenario and what it accepts. */
struct sitl_key_def {
  const char *section;
  const char *name;
  enum sitl_key_type type;
  size_t off; ///< offsetof(struct sitl_scenario, field)
  double lo, hi;
  unsigned flags;
  const char *unit;
  const char *doc;
};

/* sitl_scenario.c */
/** Every key, in --print-scenario order. */
extern const struct sitl_key_def sitl_keys[];
/** Number of entries of sitl_keys. */
extern const size_t sitl_nkeys;
/** True when some key has this section. */
bool sitl_key_section_known(const char *section);
/** The key section.name, or NULL. */
const struct sitl_key_def *sitl_key_find(const char *section, const char *name);
/** The key written "section.name", or NULL. */
const struct sitl_key_def *sitl_key_find_dotted(const char *key);
/** The word of a run.switch value (enum smc_switch): "sign" for SIGN, else "tanh". */
const char *sitl_key_word_switch(int v);
/** The word of a plant.model value (enum sitl_plant_model): "full" for FULL, else "paper". */
const char *sitl_key_word_model(int v);
/** The word of a ctrl.mixer value (enum smc_mixer_mode): "flight" for FLIGHT, else "testbed". */
const char *sitl_key_word_mixer(int v);

/* sitl_scenario_number.c */
/** Why a text is not a usable number (sitl_parse_number). */
enum sitl_num_why {
  NUM_OK = 0,
  NUM_SYNTAX, ///< not one decimal number
  NUM_TINY,   ///< nonzero but below the smallest normal double (subnormal or 0)
  NUM_HUGE    ///< beyond the largest double
};
/** Strict number: the whole (trimmed) text is one finite normal (or zero) double, or "inf" when allowed. */
enum sitl_num_why sitl_parse_number(const char *s, bool allow_inf, double *out);
/** sitl_parse_number() == NUM_OK. */
bool sitl_parse_double(const char *s, bool allow_inf, double *out);
/** Strict decimal integer (optional sign) within [lo, hi]. */
bool sitl_parse_int(const char *s, long long lo, long long hi, long long *out);
/** Unsigned 64-bit decimal (run.seed). */
bool sitl_parse_u64(const char *s, uint64_t *out);
/** Shortest of %.15g / %.16g / %.17g that reads back to the same double. */
void sitl_fmt_double(double v, char *buf, size_t len);

/* sitl_scenario_store.c */
/** sitl_scenario_set_kv giving the key's index in sitl_keys in *index. */
int sitl_scenario_set_kv_index(struct sitl_scenario *sc, const char *section, const char *key,
                               const char *value, char *err, size_t errlen, int *index);

/* sitl_scenario_print.c */
/** The key's value in sc as text ("" for an unset NaN). */
void sitl_key_value_text(const struct sitl_scenario *sc, const struct sitl_key_def *k, char *buf, size_t len);

#endif /* SITL_SCENARIO_KEYS_H */
