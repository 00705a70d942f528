/* test_determinism.c — the same deck gives byte-identical result files with 1, 2 and 3 worker
 * threads (--threads): the reference bridge's passage with static correction (threaded
 * correction solves, their stresses and the envelope), a VBI sweep (threaded cases) and a lorry
 * stream (its envelope, and its lorries on the threads with ENVELOPE=NO). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../testutil.h"

static char *slurp(const char *path, size_t *n)
{
  FILE *f = fopen(path, "rb");
  ck_assert_msg(f != NULL, "cannot open %s", path);
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = malloc((size_t)len + 1);
  ck_assert_int_eq(fread(buf, 1, (size_t)len, f), (size_t)len);
  fclose(f);
  *n = (size_t)len;
  return buf;
}

/* every file of the step directory of run 1 equals the one of run k (run.json aside) */
static void same_files(const char *a, const char *b, const char *const *names)
{
  for (int i = 0; names[i]; i++) {
    char pa[1024], pb[1024];
    snprintf(pa, sizeof pa, "%s/%s", a, names[i]);
    snprintf(pb, sizeof pb, "%s/%s", b, names[i]);
    size_t na = 0, nb = 0;
    char *x = slurp(pa, &na), *y = slurp(pb, &nb);
    ck_assert_msg(na == nb && memcmp(x, y, na) == 0, "%s differs from %s", pb, pa);
    free(x);
    free(y);
  }
}

static void run_threads(const char *deck, const char *tag, const char *const *files)
{
  const char *dir = tu_scratch_dir(tag);
  char first[600];
  for (int t = 1; t <= 3; t++) {
    char out[600], args[1400];
    snprintf(out, sizeof out, "%s/t%d", dir, t);
    snprintf(args, sizeof args, "run %s -o %s --threads %d", deck, out, t);
    char *log = NULL;
    int st = tu_run_girder(args, &log);
    ck_assert_msg(st == 0, "girder %s: exit %d\n%s", args, st, log);
    free(log);
    if (t == 1) {
      snprintf(first, sizeof first, "%s", out);
    } else {
      same_files(first, out, files);
    }
  }
  printf("verification: %s: byte-identical results with 1, 2 and 3 worker threads\n", deck);
}

START_TEST(test_passage_threads)
{
  /* the reference bridge: 201 correction fields, more than three 64-column chunks */
  static const char *const files[] = {"step-1/frequencies.csv", "step-2/monitors.csv",
                                      "step-2/extremes.csv",    "step-2/envelope.vtu",
                                      "step-2/frame-8.vtu",     NULL};
  run_threads("input/box40.inp", "det-passage", files);
}
END_TEST

START_TEST(test_sweep_threads)
{
  static const char *const files[] = {"step-1/sweep.csv", "step-1/sweep_stats.csv", NULL};
  run_threads("input/verification/vbi-sweep.inp", "det-sweep", files);
}
END_TEST

/* a lorry stream: the envelope's threads (step 2) and, with ENVELOPE=NO, lorries crossing on
 * the threads (step 4), folded in lorry order */
START_TEST(test_traffic_threads)
{
  static const char *const files[] = {"step-2/lorries.csv",       "step-2/damage.csv",
                                      "step-2/envelope.vtu",      "step-2/damage_types.csv",
                                      "step-4/lorries.csv",       "step-4/fatigue.csv",
                                      "step-4/ranges_BF_MID.csv", "step-4/damage_types.csv",
                                      "step-4/traffic_stats.csv", NULL};
  run_threads("input/verification/traffic-vehicles.inp", "det-traffic", files);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("determinism");
  TCase *tc = tcase_create("threads");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_passage_threads);
  tcase_add_test(tc, test_sweep_threads);
  tcase_add_test(tc, test_traffic_threads);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}
