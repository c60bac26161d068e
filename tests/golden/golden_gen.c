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
 * @file tests/golden/golden_gen.c
 * @brief The golden file and its hash table.
 *
 *   golden_gen OUT.bin [--hashes TABLE.txt]   write GOLDEN_CASES records of this machine's outputs
 *                                             (and their table, golden_hashes.h)
 *   golden_gen --check IN.bin TABLE.txt       a golden file against the committed table
 *
 * The build writes <build>/tests/golden/golden_host.bin and CTest checks it
 * (golden_file); nothing of it is committed but the table.
 * File layout (little-endian): 8 bytes GOLDEN_MAGIC, then u32 version,
 * u32 case count, u32 words per record, u32 FNV-1a hash of all inputs,
 * then the records (struct golden_rec, word by word).
 * Exit 0 done (--check: identical), 1 an I/O error or a difference, 2 bad usage.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "golden_cases.h"
#include "golden_hashes.h"

static void put_u32(unsigned char *b, uint32_t v)
{
  for (int i = 0; i < 4; i++) {
    b[i] = (unsigned char)(v >> (8 * i));
  }
}

static uint32_t get_u32(const unsigned char *b)
{
  return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) | ((uint32_t)b[3] << 24);
}

static struct golden_rec recs[GOLDEN_CASES];

static int write_bin(const char *path, uint32_t hash)
{
  FILE *f = fopen(path, "wb");
  if (f == NULL) {
    perror(path);
    return 1;
  }
  unsigned char head[24] = GOLDEN_MAGIC;
  put_u32(head + 8, GOLDEN_VERSION);
  put_u32(head + 12, GOLDEN_CASES);
  put_u32(head + 16, GOLDEN_WORDS);
  put_u32(head + 20, hash);
  int ok = fwrite(head, 1, sizeof(head), f) == sizeof(head);
  unsigned char buf[GOLDEN_WORDS * 4u];
  for (uint32_t k = 0; k < GOLDEN_CASES && ok; k++) {
    golden_rec_to_bytes(&recs[k], buf);
    ok = fwrite(buf, 1, sizeof(buf), f) == sizeof(buf);
  }
  if (fclose(f) != 0 || !ok) {
    fprintf(stderr, "golden_gen: write error on %s\n", path);
    return 1;
  }
  return 0;
}

static int write_table(const char *path, uint32_t hash)
{
  static struct golden_table t;
  golden_table_of(recs, hash, &t);
  FILE *f = fopen(path, "w");
  if (f == NULL) {
    perror(path);
    return 1;
  }
  const int rc = golden_table_write(&t, f);
  if (fclose(f) != 0 || rc != 0) {
    fprintf(stderr, "golden_gen: write error on %s\n", path);
    return 1;
  }
  return 0;
}

/* Read a golden file's records into recs; 0, or 1 with the reason printed. */
static int read_bin(const char *path, uint32_t *hash)
{
  FILE *f = fopen(path, "rb");
  unsigned char head[24], buf[GOLDEN_WORDS * 4u];
  if (f == NULL) {
    perror(path);
    return 1;
  }
  int ok = fread(head, 1, sizeof head, f) == sizeof head && memcmp(head, GOLDEN_MAGIC, 8) == 0 &&
           get_u32(head + 8) == GOLDEN_VERSION && get_u32(head + 12) == GOLDEN_CASES &&
           get_u32(head + 16) == GOLDEN_WORDS;
  for (uint32_t k = 0; k < GOLDEN_CASES && ok; k++) {
    ok = fread(buf, 1, sizeof buf, f) == sizeof buf;
    golden_rec_from_bytes(buf, &recs[k]);
  }
  ok = ok && fgetc(f) == EOF;
  fclose(f);
  if (!ok) {
    fprintf(stderr, "golden_gen: %s: not a golden file of version %u (%u cases of %u words)\n", path,
            GOLDEN_VERSION, GOLDEN_CASES, GOLDEN_WORDS);
    return 1;
  }
  *hash = get_u32(head + 20);
  return 0;
}

static int check(const char *bin, const char *table)
{
  static struct golden_table want, got;
  char err[300];
  uint32_t hash;
  if (golden_table_read(table, &want, err, sizeof err) != 0) {
    fprintf(stderr, "golden_gen: %s\n", err);
    return 1;
  }
  if (read_bin(bin, &hash) != 0) {
    return 1;
  }
  golden_table_of(recs, hash, &got);
  const unsigned d = golden_table_compare(&want, &got, stdout);
  printf("golden_gen: %s %s %s\n", bin, d == 0 ? "matches" : "DIFFERS FROM", table);
  return d == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
  if (argc == 4 && strcmp(argv[1], "--check") == 0) {
    return check(argv[2], argv[3]);
  }
  if (!(argc == 2 || (argc == 4 && strcmp(argv[2], "--hashes") == 0)) || argv[1][0] == '-') {
    fprintf(stderr, "usage: golden_gen OUT.bin [--hashes TABLE.txt] | golden_gen --check IN.bin TABLE.txt\n");
    return 2;
  }
  uint32_t hash = GOLDEN_HASH_INIT;
  for (uint32_t k = 0; k < GOLDEN_CASES; k++) {
    golden_run_case(k, &recs[k], &hash);
  }
  if (write_bin(argv[1], hash) != 0 || (argc == 4 && write_table(argv[3], hash) != 0)) {
    return 1;
  }
  printf("golden_gen: %u cases, %u words each, input hash %08x -> %s%s%s\n", GOLDEN_CASES, GOLDEN_WORDS, hash,
         argv[1], argc == 4 ? " and " : "", argc == 4 ? argv[3] : "");
  return 0;
}
