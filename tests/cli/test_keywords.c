/* test_keywords.c — the keyword reference is the readers' own tables: docs/keywords.md equals
 * `girder help --markdown` byte for byte, every keyword girder reads has an entry with a
 * summary and every parameter a line of documentation, and `girder help KEYWORD` answers for
 * each. Regenerate the page with: build/girder help --markdown > docs/keywords.md */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "girder/keywords.h"
#include "../testutil.h"


START_TEST(test_page_matches_tables)
{
  char *out = NULL;
  ck_assert_int_eq(tu_run_girder("help --markdown", &out), 0);
  char *page = tu_read_file("docs/keywords.md", NULL);
  ck_assert_msg(strcmp(out, page) == 0,
                "docs/keywords.md is not what the tables give: regenerate it with "
                "build/girder help --markdown > docs/keywords.md");
  free(out);
  free(page);
}
END_TEST

START_TEST(test_every_entry_documented)
{
  int n = gdr_keywords_count();
  ck_assert_int_gt(n, 30);
  for (int i = 0; i < n; i++) {
    const gdr_keyword_spec *k = gdr_keywords_at(i);
    ck_assert_msg(k->summary && k->summary[0], "*%s has no summary", k->name);
    ck_assert_ptr_eq(gdr_keywords_find(k->name), k);
    for (const gdr_param_spec *p = k->params; p && p->name; p++) {
      ck_assert_msg(p->doc && p->doc[0], "*%s, %s has no documentation", k->name, p->name);
    }
    char args[128], *out = NULL;
    snprintf(args, sizeof args, "help '%s'", k->name);
    ck_assert_int_eq(tu_run_girder(args, &out), 0);
    ck_assert_msg(strncmp(out, "*", 1) == 0 && strstr(out, k->name), "girder %s: %s", args, out);
    free(out);
  }
  ck_assert_ptr_null(gdr_keywords_find("NO SUCH KEYWORD"));
  char *out = NULL;
  ck_assert_int_eq(tu_run_girder("help NOSUCH", &out), 1);
  free(out);
}
END_TEST

int main(void)
{
  Suite *s = suite_create("keywords");
  TCase *tc = tcase_create("reference");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_page_matches_tables);
  tcase_add_test(tc, test_every_entry_documented);
  suite_add_tcase(s, tc);
  Suite *all[] = {s, NULL};
  return tu_run_suites(all);
}
