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
 * @file tests/golden/golden_hashes.c
 * @brief The hash table of the golden vectors (golden_hashes.h).
 *
 * Text format, one item per line ('#' starts a comment):
 *   cases N            words W            inputs HHHHHHHH (FNV-1a 32)
 *   file SHA256HEX     (of the golden file; the last line, added by golden_regen.cmake)
 *   LAW FIELD N HHHHHHHHHHHHHHHH   (FNV-1a 64 of FIELD's words over LAW's N cases)
 */

#include "golden_hashes.h"

#include <inttypes.h>
#include <string.h>

#define FNV64_INIT 0xcbf29ce484222325ull
#define FNV64_PRIME 0x100000001b3ull

typedef char golden_fields_match[(sizeof(struct golden_rec) == 46u * 4u && GOLDEN_FIELDS == 17u) ? 1 : -1];

static const char *const law_names[SMC_LAW_COUNT] = {
  [SMC_LAW_SMC] = "smc",           [SMC_LAW_NTSMC] = "ntsmc",     [SMC_LAW_SVNTSMC] = "svntsmc",
  [SMC_LAW_SVNTSMC_FA] = "svntsmc_fa", [SMC_LAW_NTSMC_DOB] = "ntsmc_dob", [SMC_LAW_SVNTSMC_DOB] = "svntsmc_dob",
  [SMC_LAW_SMC_DOB] = "smc_dob",   [SMC_LAW_ISMC] = "ismc",       [SMC_LAW_INTSMC] = "intsmc",
};

const char *golden_law_name(enum smc_law law)
{
  return ((unsigned)law < (unsigned)SMC_LAW_COUNT && law_names[law] != NULL) ? law_names[law] : "?";
}

static uint64_t fnv64_word(uint64_t h, uint32_t w)
{
  for (int b = 0; b < 4; b++) { /* little-endian: the byte order of the golden file */
    h ^= (uint64_t)((w >> (8 * b)) & 0xffu);
    h *= FNV64_PRIME;
  }
  return h;
}

void golden_table_of(const struct golden_rec *recs, uint32_t input_hash, struct golden_table *t)
{
  memset(t, 0, sizeof *t);
  t->n_cases = GOLDEN_CASES;
  t->words = GOLDEN_WORDS;
  t->input_hash = input_hash;
  for (unsigned l = 0; l < SMC_LAW_COUNT; l++) {
    for (unsigned f = 0; f < GOLDEN_FIELDS; f++) {
      t->law[l].field[f] = FNV64_INIT;
    }
  }
  for (uint32_t k = 0; k < GOLDEN_CASES; k++) {
    struct golden_group *g = &t->law[golden_case_law(k)];
    uint32_t w[GOLDEN_WORDS];
    memcpy(w, &recs[k], sizeof w);
    g->cases++;
    for (unsigned f = 0; f < GOLDEN_FIELDS; f++) {
      for (size_t j = 0; j < golden_fields[f].count; j++) {
        g->field[f] = fnv64_word(g->field[f], w[golden_fields[f].offset + j]);
      }
    }
  }
}

int golden_table_write(const struct golden_table *t, FILE *fp)
{
  fprintf(fp, "# Golden vectors of the core (tests/golden, docs/PERFORMANCE.md section 5) as hashes.\n"
              "# Written by golden_gen --hashes on the x86-64 host; checked by test_golden on the host\n"
              "# and on the Cortex-A8 (bit-identical), and against the golden file the build writes.\n"
              "# Regenerate only when the core's arithmetic changes on purpose:\n"
              "#   cmake --build build --target golden-regen\n");
  fprintf(fp, "cases %" PRIu32 "\nwords %" PRIu32 "\ninputs %08" PRIx32 "\n", t->n_cases, t->words, t->input_hash);
  fprintf(fp, "# law field cases fnv1a64(the field's little-endian words over the law's cases, in case order)\n");
  for (unsigned l = 0; l < SMC_LAW_COUNT; l++) {
    for (unsigned f = 0; f < GOLDEN_FIELDS; f++) {
      fprintf(fp, "%s %s %" PRIu32 " %016" PRIx64 "\n", golden_law_name((enum smc_law)l), golden_fields[f].name,
              t->law[l].cases, t->law[l].field[f]);
    }
  }
  return (fflush(fp) != 0 || ferror(fp)) ? -1 : 0;
}

static int find_law(const char *name)
{
  for (int l = 0; l < (int)SMC_LAW_COUNT; l++) {
    if (strcmp(golden_law_name((enum smc_law)l), name) == 0) {
      return l;
    }
  }
  return -1;
}

static int find_field(const char *name)
{
  for (int f = 0; f < (int)GOLDEN_FIELDS; f++) {
    if (strcmp(golden_fields[f].name, name) == 0) {
      return f;
    }
  }
  return -1;
}

/* One line of the table into t; seen counts the law/field lines. 0, or -1. */
static int read_line(const char *line, struct golden_table *t, unsigned *seen)
{
  char a[40], b[80];
  unsigned long long h;
  unsigned n;
  if (sscanf(line, "cases %u", &n) == 1) {
    t->n_cases = n;
  } else if (sscanf(line, "words %u", &n) == 1) {
    t->words = n;
  } else if (sscanf(line, "inputs %x", &n) == 1) {
    t->input_hash = n;
  } else if (sscanf(line, "file %64s", b) == 1 && strlen(b) == 64u) {
    memcpy(t->file_sha256, b, 65);
  } else if (sscanf(line, "%39s %79s %u %llx", a, b, &n, &h) == 4 && find_law(a) >= 0 && find_field(b) >= 0) {
    struct golden_group *g = &t->law[find_law(a)];
    g->cases = n;
    g->field[find_field(b)] = (uint64_t)h;
    (*seen)++;
  } else {
    return -1;
  }
  return 0;
}

int golden_table_read(const char *path, struct golden_table *t, char *err, size_t errlen)
{
  FILE *f = fopen(path, "r");
  char line[256];
  unsigned seen = 0, lineno = 0;
  memset(t, 0, sizeof *t);
  if (f == NULL) {
    snprintf(err, errlen, "%s: cannot open", path);
    return -1;
  }
  while (fgets(line, sizeof line, f) != NULL) {
    lineno++;
    if (line[0] == '#' || line[0] == '\n') {
      continue;
    }
    if (read_line(line, t, &seen) != 0) {
      snprintf(err, errlen, "%s:%u: not a line of the golden table: %.60s", path, lineno, line);
      fclose(f);
      return -1;
    }
  }
  fclose(f);
  if (seen != SMC_LAW_COUNT * GOLDEN_FIELDS) {
    snprintf(err, errlen, "%s: %u law/field lines, want %u (every law and field once)", path, seen,
             (unsigned)(SMC_LAW_COUNT * GOLDEN_FIELDS));
    return -1;
  }
  return 0;
}

unsigned golden_table_compare(const struct golden_table *want, const struct golden_table *got, FILE *out)
{
  unsigned diff = 0;
  if (want->n_cases != got->n_cases || want->words != got->words) {
    fprintf(out, "golden: %u cases of %u words, the table has %u of %u: regenerate (golden-regen)\n",
            got->n_cases, got->words, want->n_cases, want->words);
    return 1;
  }
  if (want->input_hash != got->input_hash) {
    fprintf(out, "golden: inputs hash %08x, table %08x: the case generator is not bit-reproducible here, "
                 "or it changed\n", got->input_hash, want->input_hash);
    diff++;
  }
  for (unsigned l = 0; l < SMC_LAW_COUNT; l++) {
    const struct golden_group *w = &want->law[l], *g = &got->law[l];
    unsigned moved = 0;
    for (unsigned f = 0; f < GOLDEN_FIELDS; f++) {
      if (w->field[f] != g->field[f] || w->cases != g->cases) {
        if (moved == 0) {
          fprintf(out, "golden: law %s moved: %s", golden_law_name((enum smc_law)l), golden_fields[f].name);
        } else {
          fprintf(out, ", %s", golden_fields[f].name);
        }
        moved++;
      }
    }
    if (moved > 0) {
      fprintf(out, " (%u cases)\n", g->cases);
      diff += moved;
    }
  }
  return diff;
}
