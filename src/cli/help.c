/* help.c — what girder says about itself: the usage text, `girder help` over the keyword
 * reference (keywords.h), and the man page girder.1 (the build writes it with
 * `girder help --man`), so that all three come from the same tables and words. */
#include "help.h"

#include <stdio.h>
#include <string.h>

#include "girder/keywords.h"
#include "girder/version.h"

void gdr_cli_usage(FILE *o)
{
  fprintf(o,
          "usage: girder run DECK [-o DIR] [--ordering auto|amd|metis|nesdis] [--threads N]\n"
          "                  [--resume] [--quiet] [--trace]\n"
          "       girder check DECK [--ordering O] [--trace]\n"
          "       girder info DECK [-o DIR] [--trace]\n"
          "       girder mesh DECK -o OUT.inp [--all | --ccx] [--trace]\n"
          "       girder help [KEYWORD | --markdown | --man]\n"
          "       girder --version | --help\n"
          "\n"
          "  DECK   an Abaqus-style input deck (.inp)\n"
          "  run    run every step; results in DIR/step-<k>/ and DIR/run.json, put in place of\n"
          "         an earlier DIR only when every step succeeded\n"
          "  check  read and validate the whole deck, print the model, its vehicles and the\n"
          "         plan of the run (sizes, estimated time and memory per step); writes nothing\n"
          "  info   model summary; for *BOX GIRDER decks the section properties, also written\n"
          "         to DIR/section.csv\n"
          "  mesh   write the expanded model as a plain deck with standard keywords only;\n"
          "         --all adds girder's own cards (vehicles, roads, passages) so that girder\n"
          "         runs it to the same results, --ccx adds CalculiX's output requests on the\n"
          "         shell nodes (*NODE FILE, OUTPUT=2D; *EL FILE) and drops *STEP NAME=\n"
          "  help   the keyword reference: every keyword, or one (e.g. girder help PASSAGE);\n"
          "         --markdown prints docs/keywords.md, --man the man page's keyword section\n"
          "\n"
          "  -o DIR          output directory (default: <deck name without .inp>.out here)\n"
          "  --ordering O    fill-reducing ordering of the sparse Cholesky factor: auto (METIS\n"
          "                  for frequency steps, AMD for static ones), amd, metis or nesdis\n"
          "  --threads N     girder's worker threads, 1 to 8 (default 2): passage corrections\n"
          "                  and envelopes, sweep cases; results are identical for every N\n"
          "                  (BLAS and CHOLMOD run on one thread)\n"
          "  --resume        a study (*PASSAGE SWEEP, *TRAFFIC) that was stopped takes the cases\n"
          "                  it finished from DIR.partial/ and runs the others: the files are\n"
          "                  an uninterrupted run's; refused when DIR.partial/ is another deck's\n"
          "                  or was made under another --ordering or GIRDER_EIGEN* setting\n"
          "  --quiet         print nothing but warnings and errors\n"
          "  --trace         on an error, print every entry of the error chain with the\n"
          "                  function, source file and line that recorded it\n"
          "  --version       girder's version\n"
          "\n"
          "exit status: 0 success; 1 input error (deck, files, arguments); 2 numerical failure\n"
          "(singular stiffness, no convergence, non-finite results); 130 / 143 interrupted by\n"
          "SIGINT / SIGTERM (earlier results are left untouched)\n");
}

/* the man page: the usage in roff, then the keyword reference from the tables */
static void man_page(FILE *o)
{
  fprintf(o, ".TH GIRDER 1 \"\" \"girder %s\" \"girder manual\"\n", gdr_version());
  fprintf(o, ".SH NAME\ngirder \\- box girder bridges: modes, vehicles crossing, stresses\n"
             ".SH SYNOPSIS\n"
             ".B girder run\n.I DECK\n[\\-o DIR] [\\-\\-ordering O] [\\-\\-threads N] "
             "[\\-\\-resume] [\\-\\-quiet] [\\-\\-trace]\n.br\n"
             ".B girder check\n.I DECK\n[\\-\\-ordering O]\n.br\n"
             ".B girder info\n.I DECK\n[\\-o DIR]\n.br\n"
             ".B girder mesh\n.I DECK\n\\-o OUT.inp [\\-\\-all | \\-\\-ccx]\n.br\n"
             ".B girder help\n[KEYWORD | \\-\\-markdown | \\-\\-man]\n"
             ".SH DESCRIPTION\n"
             "girder reads an Abaqus-style input deck, builds (or reads) a shell model of a "
             "bridge, computes its modes, runs vehicles over it and writes results for ParaView "
             "and spreadsheets: DIR/step-k/ per step and DIR/run.json, the record of the run. "
             "A run writes into a scratch directory that replaces DIR only when every step "
             "succeeded.\n"
             ".SH OPTIONS\n"
             ".TP\n\\-o DIR\noutput directory (default: the deck's name without .inp, plus "
             ".out)\n"
             ".TP\n\\-\\-ordering O\nfill-reducing ordering: auto, amd, metis or nesdis\n"
             ".TP\n\\-\\-threads N\ngirder's worker threads, 1 to 8 (default 2); results "
             "are identical for every N\n"
             ".TP\n\\-\\-resume\na study that was stopped takes the cases it finished from "
             "DIR.partial/ and runs the others, to the files of an uninterrupted run\n"
             ".TP\n\\-\\-quiet\nprint nothing but warnings and errors\n"
             ".TP\n\\-\\-trace\non an error, every entry of the error chain with its "
             "function, source file and line\n"
             ".TP\n\\-\\-version\ngirder's version\n"
             ".SH EXIT STATUS\n0 success; 1 input error (deck, files, arguments); 2 numerical "
             "failure (singular stiffness, no convergence, non-finite results); 130 or 143 "
             "interrupted by SIGINT or SIGTERM.\n"
             ".SH KEYWORDS\n");
  gdr_keywords_man(o);
  fprintf(o, ".SH SEE ALSO\nccx(1), paraview(1)\n");
}

int gdr_cli_help(int argc, char **argv)
{
  if (argc < 3) {
    printf("girder reads these keywords (girder help KEYWORD for one):\n");
    for (int i = 0; i < gdr_keywords_count(); i++) {
      const gdr_keyword_spec *k = gdr_keywords_at(i);
      printf("  *%-18s %s\n", k->name, k->summary ? k->summary : "");
    }
    return 0;
  }
  if (strcmp(argv[2], "--markdown") == 0) {
    gdr_keywords_markdown(stdout);
    return 0;
  }
  if (strcmp(argv[2], "--man") == 0) {
    man_page(stdout);
    return 0;
  }
  char name[256] = "";
  for (int i = 2; i < argc; i++) { /* "help SHELL SECTION" as well as "help 'SHELL SECTION'" */
    snprintf(name + strlen(name), sizeof name - strlen(name), "%s%s", i > 2 ? " " : "", argv[i]);
  }
  const gdr_keyword_spec *k = gdr_keywords_find(name);
  if (!k) {
    fprintf(stderr, "girder: no keyword *%s (girder help lists them)\n", name[0] == '*' ? name + 1
                                                                                      : name);
    return 1;
  }
  gdr_keywords_print(k, stdout);
  return 0;
}
