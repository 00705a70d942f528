/* main.c — the girder command line: a thin layer over libgirder that parses arguments, runs,
 * prints the error chain and maps failures to exit status (1 input, 2 numerical, 130 / 143
 * interrupted). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "girder/dist.h"
#include "girder/eigen_slepc.h"
#include "girder/error.h"
#include "girder/factor.h"
#include "girder/check.h"
#include "girder/info.h"
#include "girder/memory.h"
#include "girder/meshout.h"
#include "girder/progress.h"
#include "girder/resultdir.h"
#include "girder/run.h"
#include "girder/version.h"
#include "help.h"

typedef struct cli {
  const char *cmd;
  const char *deck;
  const char *out;
  const char *ordering;
  int threads; /* 0: the default */
  int quiet;
  int resume;
  int trace;
  int all; /* mesh --all */
  int ccx; /* mesh --ccx */
} cli;

static int trace; /* --trace: the error chain with source locations */

static int exit_code(int rc)
{
  switch (rc) {
  case GDR_ERR_SINGULAR:
  case GDR_ERR_NOT_CONVERGED:
  case GDR_ERR_NUMERIC:
    return 2;
  default:
    return 1;
  }
}

static int exit_status(int rc)
{
  if (trace) {
    gdr_error_print_trace(stderr);
  } else {
    gdr_error_print(stderr);
  }
  return exit_code(rc);
}

/* SIGINT / SIGTERM: the run's scratch goes, the previous results stay; exit 128 + signal. Only
 * async-signal-safe calls. */
static void on_signal(int sig)
{
  static const char msg_int[] = "girder: interrupted (SIGINT); earlier results are untouched\n";
  static const char msg_term[] = "girder: terminated (SIGTERM); earlier results are untouched\n";
  if (sig == SIGINT) {
    (void)!write(STDERR_FILENO, msg_int, sizeof msg_int - 1);
  } else {
    (void)!write(STDERR_FILENO, msg_term, sizeof msg_term - 1);
  }
  gdr_resultdir_abort_from_signal();
  _exit(128 + sig);
}

static void catch_signals(void)
{
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
}

/* the command as given, for run.json (malloc'd; NULL when out of memory) */
static char *command_line(int argc, char **argv)
{
  size_t n = 1;
  for (int i = 0; i < argc; i++) {
    n += strlen(argv[i]) + 1;
  }
  char *s = malloc(n);
  if (s) {
    s[0] = '\0';
    for (int i = 0; i < argc; i++) {
      strcat(s, argv[i]);
      if (i + 1 < argc) {
        strcat(s, " ");
      }
    }
  }
  return s;
}

/* the value of option argv[*i]; NULL with a message when it has none */
static const char *option_value(int argc, char **argv, int *i, const char *what)
{
  if (*i + 1 >= argc || (argv[*i + 1][0] == '-' && argv[*i + 1][1] != '\0')) {
    fprintf(stderr, "girder: %s needs a value: %s\n", argv[*i], what);
    return NULL;
  }
  return argv[++*i];
}

/* options of the command in argv[1]; which: the options it takes ("o", "ordering", ...) */
static int parse(int argc, char **argv, const char *which, cli *c)
{
  memset(c, 0, sizeof *c);
  c->cmd = argv[1];
  for (int i = 2; i < argc; i++) {
    const char *a = argv[i];
    const char *v = NULL;
    if (strcmp(a, "--trace") == 0) {
      c->trace = trace = 1;
    } else if (strcmp(a, "-o") == 0 && strstr(which, "o,")) {
      if (!(v = option_value(argc, argv, &i, "a directory or file name"))) {
        return 1;
      }
      c->out = v;
    } else if (strcmp(a, "--ordering") == 0 && strstr(which, "ordering,")) {
      if (!(v = option_value(argc, argv, &i, "auto, amd, metis or nesdis"))) {
        return 1;
      }
      c->ordering = v;
    } else if (strcmp(a, "--threads") == 0 && strstr(which, "threads,")) {
      if (!(v = option_value(argc, argv, &i, "a whole number from 1 to 8"))) {
        return 1;
      }
      char *end = NULL;
      long n = strtol(v, &end, 10);
      if (!end || *end || n < 1 || n > 8) {
        fprintf(stderr, "girder: --threads needs a whole number from 1 to 8, got '%s'\n", v);
        return 1;
      }
      c->threads = (int)n;
    } else if (strcmp(a, "--quiet") == 0 && strstr(which, "quiet,")) {
      c->quiet = 1;
    } else if (strcmp(a, "--resume") == 0 && strstr(which, "resume,")) {
      c->resume = 1;
    } else if (strcmp(a, "--all") == 0 && strstr(which, "all,")) {
      c->all = 1;
    } else if (strcmp(a, "--ccx") == 0 && strstr(which, "ccx,")) {
      c->ccx = 1;
    } else if (a[0] == '-' && a[1] != '\0') {
      fprintf(stderr, "girder: %s takes no option '%s' (girder --help lists them)\n", c->cmd, a);
      return 1;
    } else if (!c->deck) {
      c->deck = a;
    } else {
      fprintf(stderr, "girder: more than one deck given ('%s')\n", a);
      return 1;
    }
  }
  if (!c->deck) {
    fprintf(stderr, "girder: %s needs a deck (girder --help)\n", c->cmd);
    return 1;
  }
  if (c->out && c->out[0] == '\0') {
    fprintf(stderr, "girder: -o needs a name, got an empty one\n");
    return 1;
  }
  return 0;
}

static int ordering_of(const char *o, int *out)
{
  static const struct {
    const char *name;
    int v;
  } t[] = {{"auto", GDR_ORDER_AUTO},
           {"amd", GDR_ORDER_AMD},
           {"metis", GDR_ORDER_METIS},
           {"nesdis", GDR_ORDER_NESDIS}};
  for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
    if (strcmp(o, t[i].name) == 0) {
      *out = t[i].v;
      return 0;
    }
  }
  fprintf(stderr, "girder: --ordering needs auto, amd, metis or nesdis, got '%s'\n", o);
  return 1;
}

static int cmd_run(int argc, char **argv)
{
  cli c;
  if (parse(argc, argv, "o,ordering,threads,quiet,resume,", &c) != 0) {
    return 1;
  }
  /* girder-mpi: MPI starts before the deck is read on every rank; every rank runs the deck
   * and shares its studies' cases (dist.h), or, for a deck with SOLVER=SLEPC, the ranks other
   * than 0 serve its solves (gdr_run_deck) */
  if (gdr_slepc_available() && gdr_slepc_init() < 0) {
    return exit_status(GDR_ERR_NUMERIC);
  }
  gdr_mem_tune();
  gdr_run_opts opts = gdr_run_opts_default();
  /* One BLAS thread: on two cores a second OpenBLAS thread and CHOLMOD's fixed team of four
   * made the reference run ~40 % slower (measured: README, Performance), and threaded BLAS
   * sums make the last digits depend on the thread count. --threads sets girder's own
   * workers, whose results do not depend on their number. */
  opts.solve.factor.nthreads = 1;
  gdr_solve_opts_from_env(&opts.solve); /* benchmark overrides: the library never reads them */
  opts.outdir = c.out;
  if (c.ordering && ordering_of(c.ordering, &opts.solve.factor.ordering) != 0) {
    return 1;
  }
  if (c.threads > 0) {
    opts.solve.workers = c.threads;
  }
  if (c.quiet) {
    opts.log = NULL;
  }
  opts.solve.resume = c.resume;
  gdr_factor_set_threads(opts.solve.factor.nthreads); /* before any BLAS call wakes a thread */
  gdr_progress *pr = NULL;
  if (!c.quiet && gdr_progress_create(stderr, isatty(STDERR_FILENO), &pr) == 0) {
    opts.solve.progress = pr;
  }
  char *cl = command_line(argc, argv);
  opts.command_line = cl;
  catch_signals();
  int rc = gdr_run_deck(c.deck, &opts);
  gdr_progress_destroy(&pr);
  free(cl);
  /* girder-mpi: every rank has a failure (the ranks agree on each step's status); rank 0 prints
   * it before any rank leaves, since the job ends when one rank exits with a failure */
  const int status = rc == 0 ? 0 : gdr_dist_rank() == 0 ? exit_status(rc) : exit_code(rc);
  fflush(stderr);
  gdr_dist_barrier();
  return status;
}

static int cmd_check(int argc, char **argv)
{
  cli c;
  if (parse(argc, argv, "ordering,", &c) != 0) {
    return 1;
  }
  gdr_solve_opts so = gdr_run_opts_default().solve;
  so.factor.nthreads = 1;
  gdr_solve_opts_from_env(&so);
  if (c.ordering && ordering_of(c.ordering, &so.factor.ordering) != 0) {
    return 1;
  }
  gdr_factor_set_threads(so.factor.nthreads);
  int rc = gdr_check_run(c.deck, &so, stdout);
  return rc < 0 ? exit_status(rc) : 0;
}

static int cmd_info_mesh(int argc, char **argv, int mesh)
{
  cli c;
  if (parse(argc, argv, mesh ? "o,all,ccx," : "o,", &c) != 0) {
    return 1;
  }
  if (mesh && !c.out) {
    fprintf(stderr, "girder: mesh needs -o OUT.inp\n");
    return 1;
  }
  if (c.all && c.ccx) {
    fprintf(stderr, "girder: mesh takes --all or --ccx, not both (CalculiX does not read "
                    "girder's own cards)\n");
    return 1;
  }
  gdr_meshout_opts mo = {.whole = c.all, .ccx = c.ccx};
  int rc = mesh ? gdr_meshout_run(c.deck, c.out, &mo, stdout) : gdr_info_run(c.deck, c.out, stdout);
  return rc < 0 ? exit_status(rc) : 0;
}

int main(int argc, char **argv)
{
  if (argc < 2) {
    gdr_cli_usage(stderr);
    return 1;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) {
    gdr_cli_usage(stdout);
    return 0;
  }
  if (strcmp(cmd, "--version") == 0) {
    printf("girder %s\n", gdr_version());
    return 0;
  }
  if (strcmp(cmd, "run") == 0) {
    return cmd_run(argc, argv);
  }
  if (strcmp(cmd, "check") == 0) {
    return cmd_check(argc, argv);
  }
  if (strcmp(cmd, "info") == 0 || strcmp(cmd, "mesh") == 0) {
    return cmd_info_mesh(argc, argv, strcmp(cmd, "mesh") == 0);
  }
  if (strcmp(cmd, "help") == 0) {
    return gdr_cli_help(argc, argv);
  }
  fprintf(stderr, "girder: unknown command '%s'\n", cmd);
  gdr_cli_usage(stderr);
  return 1;
}
