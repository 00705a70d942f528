/* sweep_partial.c — the partial results of a study (sweep_partial.h). */
#include "sweep_partial.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "girder/error.h"
#include "girder/timing.h"
#include "girder/version.h"

struct psg_partial {
  FILE *f;            /* step-<k>.cases, open for appending */
  double t_env;       /* when the envelope was last written [s] */
  char cases[4200];   /* its path */
  char env[4200];     /* step-<k>.envelope */
  char header[200];   /* the first line of both */
};

void psg_partial_found_free(psg_partial_found *f)
{
  for (long i = 0; f->rec && i < f->n; i++) {
    free(f->rec[i]);
  }
  free(f->rec);
  free(f->len);
  free(f->env);
  memset(f, 0, sizeof *f);
}

void psg_partial_close(psg_partial **p)
{
  if (p && *p) {
    if ((*p)->f) {
      fclose((*p)->f);
    }
    free(*p);
    *p = NULL;
  }
}

/* the file's header line checked against p's: 1 when it is, 0 when the file is empty or cut in
 * its header, an error when it is another deck's or step's */
static int header_ok(FILE *f, const psg_partial *p, const char *path)
{
  char line[sizeof p->header];
  if (!fgets(line, sizeof line, f) || !strchr(line, '\n')) {
    return 0;
  }
  GDR_CHECK(strcmp(line, p->header) == 0, GDR_ERR_ARG,
            "--resume: %s is not this study's partial result (its first line: %.120s)", path,
            line);
  return 1;
}

/* the complete records of the cases file into found; *end: the offset after the last */
static int read_cases(const psg_partial *p, psg_partial_found *found, long *end)
{
  FILE *f = fopen(p->cases, "rb");
  *end = 0;
  if (!f) {
    return 0;
  }
  int rc = header_ok(f, p, p->cases);
  long cap = 0;
  while (rc == 1) {
    *end = ftell(f);
    uint64_t len;
    if (fread(&len, sizeof len, 1, f) != 1 || len > ((uint64_t)1 << 40)) {
      break;
    }
    char *b = malloc((size_t)len + 1);
    if (!b || fread(b, 1, (size_t)len, f) != (size_t)len) {
      free(b);
      break;
    }
    if (found->n == cap) {
      cap = 2 * cap + 64;
      char **r = realloc(found->rec, sizeof *r * (size_t)cap);
      size_t *l = r ? realloc(found->len, sizeof *l * (size_t)cap) : NULL;
      if (r) {
        found->rec = r;
      }
      if (!r || !l) {
        free(b);
        fclose(f);
        GDR_CHECK(0, GDR_ERR_NOMEM, "out of memory for the partial results in %s", p->cases);
      }
      found->len = l;
    }
    found->rec[found->n] = b;
    found->len[found->n++] = (size_t)len;
  }
  fclose(f);
  GDR_CALL(rc < 0 ? rc : 0);
  return 0;
}

/* the saved envelope and the cases it covers (-1: none) */
static int read_env(const psg_partial *p, psg_partial_found *found, long *covers)
{
  *covers = -1;
  FILE *f = fopen(p->env, "rb");
  if (!f) {
    return 0;
  }
  int rc = header_ok(f, p, p->env);
  int64_t n;
  uint64_t len;
  if (rc == 1 && fread(&n, sizeof n, 1, f) == 1 && fread(&len, sizeof len, 1, f) == 1 &&
      len < ((uint64_t)1 << 40)) {
    found->env = malloc((size_t)len + 1);
    if (found->env && fread(found->env, 1, (size_t)len, f) == (size_t)len) {
      found->envlen = (size_t)len;
      *covers = (long)n;
    } else {
      free(found->env);
      found->env = NULL;
    }
  }
  fclose(f);
  GDR_CALL(rc < 0 ? rc : 0);
  return 0;
}

/* the cases to take: with an envelope only those it covers (and none when it covers others) */
static void take(psg_partial_found *found, int envelope, long covers)
{
  long n = found->n;
  if (envelope) {
    n = covers >= 0 && covers <= found->n ? covers : 0;
  }
  for (long i = n; i < found->n; i++) {
    free(found->rec[i]);
  }
  found->n = n;
  if (!envelope || n == 0) {
    free(found->env);
    found->env = NULL;
    found->envlen = 0;
  }
}

/* the offset after record n of the cases file (whose records are found's, all complete) */
static long offset_of(const psg_partial_found *found, long n)
{
  long off = 0;
  for (long i = 0; i < n; i++) {
    off += (long)(sizeof(uint64_t) + found->len[i]);
  }
  return off;
}

static int mkdir_once(const char *dir)
{
  GDR_CHECK(mkdir(dir, 0777) == 0 || access(dir, W_OK) == 0, GDR_ERR_IO,
            "cannot make the directory %s for the partial results", dir);
  return 0;
}

/* deck.sha256, when the directory does not have it yet */
static int write_digest(const char *dir, const char *sha)
{
  char path[4300];
  snprintf(path, sizeof path, "%s/deck.sha256", dir);
  if (access(path, R_OK) == 0) {
    return 0;
  }
  FILE *f = fopen(path, "w");
  GDR_CHECK(f, GDR_ERR_IO, "cannot write %s", path);
  const int ok = fprintf(f, "%s\n", sha) > 0;
  GDR_CHECK(fclose(f) == 0 && ok, GDR_ERR_IO, "cannot write %s", path);
  return 0;
}

int psg_partial_open(const char *dir, const char *sha, int step, long ncase, size_t rec_size,
                     int resume, int envelope, psg_partial **out, psg_partial_found *found)
{
  memset(found, 0, sizeof *found);
  *out = NULL;
  psg_partial *p = calloc(1, sizeof *p);
  GDR_CHECK(p, GDR_ERR_NOMEM, "out of memory");
  snprintf(p->cases, sizeof p->cases, "%s/step-%d.cases", dir, step + 1);
  snprintf(p->env, sizeof p->env, "%s/step-%d.envelope", dir, step + 1);
  snprintf(p->header, sizeof p->header,
           "girder %s partial results, record %zu, deck %s, step %d, %ld cases\n", gdr_version(),
           rec_size, sha, step + 1, ncase);
  int rc = 0;
  long end = 0, covers = -1;
  if (resume) {
    GDR_CALL_GOTO(rc, fail, read_cases(p, found, &end));
    GDR_CALL_GOTO(rc, fail, read_env(p, found, &covers));
    take(found, envelope, covers);
  }
  GDR_CALL_GOTO(rc, fail, mkdir_once(dir));
  GDR_CALL_GOTO(rc, fail, write_digest(dir, sha));
  if (found->n > 0) { /* keep the records taken, drop any after them */
    end = (long)strlen(p->header) + offset_of(found, found->n);
    GDR_CHECK_GOTO(rc, fail, truncate(p->cases, end) == 0, GDR_ERR_IO, "cannot shorten %s",
                   p->cases);
    p->f = fopen(p->cases, "ab");
  } else {
    unlink(p->env);
    p->f = fopen(p->cases, "wb");
    if (p->f && fputs(p->header, p->f) < 0) {
      fclose(p->f);
      p->f = NULL;
    }
  }
  GDR_CHECK_GOTO(rc, fail, p->f, GDR_ERR_IO, "cannot write %s", p->cases);
  fflush(p->f);
  *out = p;
  return 0;
fail:
  psg_partial_found_free(found);
  psg_partial_close(&p);
  return rc;
}

int psg_partial_add(psg_partial *p, const void *rec, size_t n)
{
  const uint64_t len = n;
  GDR_CHECK(fwrite(&len, sizeof len, 1, p->f) == 1 && fwrite(rec, 1, n, p->f) == n &&
                fflush(p->f) == 0,
            GDR_ERR_IO, "cannot write %s", p->cases);
  return 0;
}

int psg_partial_envelope_due(const psg_partial *p)
{
  return p->t_env == 0.0 || gdr_timing_now() - p->t_env >= PSG_PARTIAL_ENV_INTERVAL;
}

int psg_partial_envelope(psg_partial *p, long ncases, const void *env, size_t n)
{
  char tmp[4300];
  snprintf(tmp, sizeof tmp, "%s.new", p->env);
  FILE *f = fopen(tmp, "wb");
  GDR_CHECK(f, GDR_ERR_IO, "cannot write %s", tmp);
  const int64_t c = ncases;
  const uint64_t len = n;
  int ok = fputs(p->header, f) >= 0 && fwrite(&c, sizeof c, 1, f) == 1 &&
           fwrite(&len, sizeof len, 1, f) == 1 && fwrite(env, 1, n, f) == n;
  ok = fclose(f) == 0 && ok;
  GDR_CHECK(ok && rename(tmp, p->env) == 0, GDR_ERR_IO, "cannot write %s", p->env);
  p->t_env = gdr_timing_now();
  return 0;
}
