/* run.c — the analysis driver: deck -> model -> each step through its procedure (procedure.h)
 * -> result directories, with a summary of sizes, phase times and peak memory. Data flows one
 * way; nothing is written before the whole deck has been read and checked, and the results go
 * into a scratch directory that replaces the output directory only when every step succeeded
 * (resultdir.h), with run.json (manifest.h) written last. In girder-mpi every rank runs the deck
 * (studies share their cases, dist.h) and rank 0 alone writes and reports; the ranks agree on
 * each step's status, so that a failure on one rank ends every rank with its message. */
#include "girder/run.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/time.h>

#include "girder/dist.h"
#include "girder/eigen_slepc.h"
#include "girder/error.h"
#include "girder/factor.h"
#include "girder/file.h"
#include "girder/manifest.h"
#include "girder/modal.h"
#include "girder/procedure.h"
#include "girder/resultdir.h"
#include "girder/sha256.h"
#include "girder/timing.h"
#include "girder/version.h"

gdr_run_opts gdr_run_opts_default(void)
{
  gdr_run_opts o;
  memset(&o, 0, sizeof o);
  o.outdir = NULL;
  o.solve = gdr_solve_opts_default();
  o.log = stdout;
  o.command_line = NULL;
  return o;
}

const char *gdr_run_default_outdir(const char *deck, char *buf, size_t len)
{
  const char *base = strrchr(deck, '/');
  base = base ? base + 1 : deck;
  size_t n = strlen(base);
  if (n > 4 && strcmp(base + n - 4, ".inp") == 0) {
    n -= 4;
  }
  snprintf(buf, len, "%.*s.out", (int)n, base);
  return buf;
}

static double epoch_now(void)
{
  struct timeval tv;
  gettimeofday(&tv, NULL);
  return (double)tv.tv_sec + 1e-6 * (double)tv.tv_usec;
}

/* Run step k through its procedure: files into root/step-<k> (the scratch), shown to the user
 * as shown/step-<k>. A frequency step's result goes to kept[k] while a later step takes its
 * modes. Rank 0 alone writes and reports (root NULL on the others); the ranks agree on the
 * status after the run and after the writing. */
static int run_step(const gdr_input *in, int k, const char *root, const char *shown,
                    const gdr_run_opts *opts, gdr_modal_result **kept)
{
  const gdr_model *model = in->model;
  const gdr_step *step = &model->steps[k];
  const gdr_procedure *p = gdr_procedure_of(in, k);
  GDR_CHECK(p, GDR_ERR_UNSUPPORTED,
            "%s:%d: step %d (%s): this procedure is not available in this build",
            model->files[step->src_file], step->src_line, k + 1, step->name);
  char stepdir[4400], shown_dir[4400], what[256];
  snprintf(stepdir, sizeof stepdir, "%s/step-%d", root ? root : "", k + 1);
  snprintf(shown_dir, sizeof shown_dir, "%s/step-%d", shown, k + 1);
  gdr_procedure_describe(in, k, what, sizeof what);
  if (opts->log) {
    fprintf(opts->log, "step %d (%s): %s\n", k + 1, step->name, what);
    fflush(opts->log);
  }
  gdr_step_ctx ctx = {in, k, &opts->solve, (const gdr_modal_result *const *)kept, opts->log};
  void *result = NULL;
  int rc = 0;
  char phase[300];
  snprintf(phase, sizeof phase, "step %d (%s)", k + 1, step->name);
  gdr_progress_begin(opts->solve.progress, phase, 0);
  rc = p->run(&ctx, &result);
  if (rc < 0) {
    gdr_error_push(rc, __func__, __FILE__, __LINE__, "step %d (%s), %s", k + 1, step->name,
                   p->title);
  }
  GDR_CALL_GOTO(rc, done, gdr_dist_agree(rc));
  double t_write = 0.0;
  if (root) {
    GDR_CALL_GOTO(rc, written, gdr_file_mkdir(stepdir, NULL));
    snprintf(phase, sizeof phase, "step %d (%s): writing the results", k + 1, step->name);
    gdr_progress_begin(opts->solve.progress, phase, 0);
    double t0 = gdr_timing_now();
    GDR_CALL_MSG_GOTO(rc, written, p->write(&ctx, result, stepdir), "step %d (%s), %s", k + 1,
                      step->name, p->title);
    t_write = gdr_timing_now() - t0;
    gdr_progress_end(opts->solve.progress);
  }
written:
  GDR_CALL_GOTO(rc, done, gdr_dist_agree(rc));
  if (opts->log) {
    p->report(&ctx, result, t_write, shown_dir, opts->log);
  }
  if (step->kind == GDR_STEP_FREQUENCY && gdr_procedure_modes_needed(in, k, k)) {
    kept[k] = result;
    result = NULL;
  }
done:
  gdr_progress_end(opts->solve.progress);
  p->destroy(&result);
  return rc;
}

static const char *ordering_name(int o)
{
  switch (o) {
  case GDR_ORDER_AMD:
    return "amd";
  case GDR_ORDER_METIS:
    return "metis";
  case GDR_ORDER_NESDIS:
    return "nesdis";
  default:
    return "auto";
  }
}

/* the GIRDER_EIGEN override, or "deck" when each step's SOLVER= chooses */
static const char *eigen_name(int m)
{
  switch (m) {
  case GDR_EIGEN_STEP:
    return "deck";
  case GDR_EIGEN_BLOCK:
    return "block";
  case GDR_EIGEN_AUTO:
    return "auto";
  case GDR_EIGEN_SLEPC:
    return "slepc";
  default:
    return "arpack";
  }
}

static int write_manifest(const gdr_input *in, const gdr_run_opts *opts, const char *dir,
                          double t_start)
{
  gdr_manifest_info mi;
  memset(&mi, 0, sizeof mi);
  mi.version = gdr_version();
  mi.files = (const char *const *)in->deck->files;
  mi.nfiles = in->deck->nfiles;
  mi.command_line = opts->command_line;
  mi.ordering = ordering_name(opts->solve.factor.ordering);
  mi.threads = opts->solve.workers;
  mi.eigen = eigen_name(opts->solve.eigen_method);
  mi.t_start = t_start;
  mi.t_end = epoch_now();
  mi.exit_status = 0;
  GDR_CALL(gdr_manifest_write(dir, &mi));
  return 0;
}

static int run_steps(const gdr_input *in, const char *outdir, const gdr_run_opts *opts,
                     double t_start)
{
  const gdr_model *model = in->model;
  const int writer = gdr_dist_rank() == 0;
  gdr_resultdir *rd = NULL;
  gdr_modal_result **kept = calloc((size_t)model->nsteps, sizeof *kept);
  int rc = kept ? 0 : gdr_error_push(GDR_ERR_NOMEM, __func__, __FILE__, __LINE__, "out of memory");
  if (rc == 0 && writer) {
    rc = gdr_resultdir_begin(outdir, &rd);
  }
  GDR_CALL_GOTO(rc, done, gdr_dist_agree(rc));
  for (int k = 0; k < model->nsteps; k++) {
    GDR_CALL_GOTO(rc, done,
                  run_step(in, k, writer ? gdr_resultdir_path(rd) : NULL, outdir, opts, kept));
    /* modes no later step takes are memory (a factor of K is GBs on fine meshes) given back */
    for (int i = 0; i <= k; i++) {
      if (kept[i] && !gdr_procedure_modes_needed(in, i, k)) {
        gdr_modal_result_destroy(&kept[i]);
      }
    }
  }
  if (writer) {
    GDR_CALL_GOTO(rc, finished, write_manifest(in, opts, gdr_resultdir_path(rd), t_start));
    GDR_CALL_GOTO(rc, finished, gdr_resultdir_commit(&rd));
  }
finished:
  GDR_CALL_GOTO(rc, done, gdr_dist_agree(rc));
done:
  gdr_file_digests_clear();
  gdr_resultdir_abort(&rd);
  for (int k = 0; kept && k < model->nsteps; k++) {
    gdr_modal_result_destroy(&kept[k]);
  }
  free(kept);
  return rc;
}

/* girder-mpi with a deck that asks for the distributed frequency solve: the ranks but 0 drop
 * the deck and serve the solves (they do not return from here), and rank 0 runs the studies
 * alone */
static void slepc_or_studies(gdr_input **in, const gdr_solve_opts *so)
{
  if (gdr_dist_size() == 1) {
    return;
  }
  const gdr_model *model = (*in)->model;
  for (int k = 0; k < model->nsteps; k++) {
    if (model->steps[k].kind == GDR_STEP_FREQUENCY &&
        gdr_modal_eigen_method(&model->steps[k], so) == GDR_EIGEN_SLEPC) {
      if (gdr_dist_rank() != 0) {
        gdr_input_destroy(in);
      }
      gdr_slepc_serve();
      gdr_dist_set_alone();
      return;
    }
  }
}

/* The digest of a run's results: SHA-256 over each of the deck's files' path and SHA-256, in
 * the order read, and over the command line's and environment's settings that change results
 * (the ordering, the GIRDER_EIGEN* overrides; their defaults add nothing, so that a plain run's
 * digest is the deck's alone): a study resumed under other settings would mix two runs' cases. */
static int deck_digest(const gdr_deck *deck, const gdr_solve_opts *so, char hex[65])
{
  gdr_sha256 s;
  gdr_sha256_init(&s);
  for (int i = 0; i < deck->nfiles; i++) {
    char h[65];
    long long size = 0;
    GDR_CHECK(gdr_sha256_file(deck->files[i], h, &size) == 0, GDR_ERR_IO,
              "cannot read %s for its digest", deck->files[i]);
    gdr_sha256_update(&s, deck->files[i], strlen(deck->files[i]) + 1);
    gdr_sha256_update(&s, h, 64);
  }
  const gdr_solve_opts def = gdr_solve_opts_default();
  if (so->factor.ordering != def.factor.ordering || so->eigen_method != def.eigen_method ||
      so->eigen_block || so->eigen_nblocks || so->eigen_chunk) {
    char set[160];
    int n = snprintf(set, sizeof set, "ordering %d eigen %d block %d nblocks %d chunk %d",
                     so->factor.ordering, so->eigen_method, so->eigen_block, so->eigen_nblocks,
                     so->eigen_chunk);
    gdr_sha256_update(&s, set, (size_t)n + 1);
  }
  unsigned char d[32];
  gdr_sha256_final(&s, d);
  gdr_sha256_hex(d, hex);
  return 0;
}

/* Rank 0 before the first step: the studies' partial results go to partial (DIR.partial/,
 * psg_partial); a run without --resume starts them again, one with --resume takes them when
 * they are this deck's and refuses them when they are another's. */
static int partial_prepare(const gdr_input *in, const char *partial, gdr_run_opts *opts)
{
  opts->solve.partial = partial;
  GDR_CALL(deck_digest(in->deck, &opts->solve, opts->solve.deck_sha256));
  struct stat st;
  const int there = stat(partial, &st) == 0;
  if (!opts->solve.resume) {
    if (there) {
      GDR_CALL(gdr_resultdir_remove_tree(partial));
    }
    return 0;
  }
  char path[4300], got[80] = "";
  snprintf(path, sizeof path, "%s/deck.sha256", partial);
  FILE *f = there ? fopen(path, "r") : NULL;
  if (!f) {
    if (opts->log) {
      fprintf(opts->log, "  --resume: no partial results in %s/: every case runs\n", partial);
    }
    return 0;
  }
  const int ok = fgets(got, sizeof got, f) != NULL;
  fclose(f);
  got[strcspn(got, "\n")] = '\0';
  GDR_CHECK(ok && strcmp(got, opts->solve.deck_sha256) == 0, GDR_ERR_ARG,
            "--resume: %s/ holds the partial results of another deck, or of this deck under "
            "another --ordering or GIRDER_EIGEN* setting (its digest %s, this run's %s): run "
            "without --resume to start again, or with the settings of the run before",
            partial, ok ? got : "unreadable", opts->solve.deck_sha256);
  if (opts->log) {
    fprintf(opts->log, "  --resume: the partial results in %s/ are this deck's\n", partial);
  }
  return 0;
}

int gdr_run_deck(const char *deck_path, const gdr_run_opts *opts_in)
{
  int rc = 0;
  gdr_input *in = NULL;
  char outbuf[4096];
  gdr_run_opts quiet = *opts_in, *opts = &quiet;
  if (gdr_dist_rank() != 0) { /* the other ranks of girder-mpi: neither log nor progress */
    quiet.log = NULL;
    quiet.solve.progress = NULL;
    gdr_warn_set_quiet(1);
  }
  const char *outdir = opts->outdir;
  if (!outdir) {
    outdir = gdr_run_default_outdir(deck_path, outbuf, sizeof outbuf);
  }
  const double t_start = epoch_now();
  double t0 = gdr_timing_now();
  rc = gdr_input_read(deck_path, &in);
  if (rc == 0 && in->model->nsteps == 0) {
    rc = gdr_error_push(GDR_ERR_PARSE, __func__, __FILE__, __LINE__,
                        "%s: the deck defines no *STEP, so there is nothing to run", deck_path);
  }
  if (rc == 0) {
    rc = gdr_modal_check_solvers(in->model, &opts->solve);
  }
  char partial[4200]; /* DIR.partial beside DIR (DIR/ names the same directory) */
  size_t nout = strlen(outdir);
  while (nout > 1 && outdir[nout - 1] == '/') {
    nout--;
  }
  snprintf(partial, sizeof partial, "%.*s.partial", (int)nout, outdir);
  if (rc == 0 && gdr_dist_rank() == 0) {
    rc = partial_prepare(in, partial, &quiet);
  }
  GDR_CALL_GOTO(rc, done, gdr_dist_agree(rc));
  slepc_or_studies(&in, &opts->solve);
  const gdr_model *model = in->model;
  double t_read = gdr_timing_now() - t0;
  if (opts->log) {
    fprintf(opts->log, "girder: %s\n", deck_path);
    if (model->heading[0]) {
      fprintf(opts->log, "  %s\n", model->heading);
    }
    fprintf(opts->log, "  model: %d nodes, %d elements, %d materials, %d steps (read in %.3f s)\n",
            model->nnodes, model->nelems, model->nmaterials, model->nsteps, t_read);
    if (gdr_dist_size() > 1) {
      fprintf(opts->log, "  studies over %d MPI ranks (rank 0 writes)\n", gdr_dist_size());
    }
  }
  GDR_CALL_GOTO(rc, done, run_steps(in, outdir, opts, t_start));
  if (opts->solve.partial) { /* the run is whole: its partial results are not needed */
    (void)gdr_resultdir_remove_tree(partial);
  }
  if (opts->log) {
    fprintf(opts->log, "  total %.3f s, peak memory %.1f MiB; results in %s/\n",
            gdr_timing_now() - t0, gdr_timing_peak_rss_mib(), outdir);
  }
done:
  gdr_input_destroy(&in);
  return rc;
}
