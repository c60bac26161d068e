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
 * @file sitl/sitl_law_sections.h
 * @brief Law-scoped keys: INI sections [law.NAME] whose lines
 *        "SECTION.KEY = VALUE" apply only when run.law is NAME.
 *
 * Why: the sliding-mode laws share the ctrl.* gain keys, so one Monte Carlo
 * campaign (mc.laws = smc,ntsmc,...) could not give every law its own tuned
 * gains (docs/TUNING.md). A [law.ntsmc] section holds NTSMC's gains; the run
 * loop applies it on top of the whole scenario (file, then --set) right
 * before it creates the controller, so run i of every law still flies the
 * same plant, wind and seed. Only controller sections are allowed (ctrl and
 * the baselines' sections such as pid and indi): a law-scoped plant, wind or
 * [mc] key would silently break the paired comparison.
 */

#ifndef SITL_LAW_SECTIONS_H
#define SITL_LAW_SECTIONS_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stddef.h>

struct sitl_scenario;
struct sitl_sources;

/**
 * Record "key = value" of section [law.NAME] (key is "SECTION.KEY"). The law
 * must be registered and the assignment must be accepted by the scenario
 * (checked on a copy); 0 = ok, else a message naming the section and key.
 */
int sitl_law_sections_add(struct sitl_scenario *sc, const char *section, const char *key, const char *value,
                      char *err, size_t errlen);

/**
 * Apply the assignments of the section of sc->run.law, in file order; 0 = ok.
 * src (may be NULL) records each key so applied as SITL_SRC_LAW, so that a
 * refusal names the [law.NAME] section as the key's source.
 */
int sitl_law_sections_apply(struct sitl_scenario *sc, struct sitl_sources *src, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif /* SITL_LAW_SECTIONS_H */
