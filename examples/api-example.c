/* examples/api-example.c - solve the nondimensional simplified problem
 * (alpha0 = 0.5, beta0 = 2) through the public API and print lam = P_H/P
 * with its error estimate.  Uses only <impcontact.h>; exits nonzero on any
 * failure.
 *
 *   cc -std=c11 api-example.c $(pkg-config --cflags --libs impcontact) -o api-example
 */
#include <stdio.h>
#include <stdlib.h>

#include <impcontact.h>

static const char scene_text[] =
    "# nondimensional simplified problem (published: lam = 1.77027555755)\n"
    "[model]\n"
    "alpha0 = 0.5\n"
    "beta0  = 2\n"
    "[solver]\n"
    "tol = 1e-9\n";

int main(void) {
  ic_scene *sc = NULL;
  ic_result *r = NULL;
  double lam, est;
  int st, rc = EXIT_FAILURE;

  st = ic_scene_new(&sc);
  if (st != IC_OK) {
    fprintf(stderr, "api-example: %s\n", ic_strerror(st));
    return EXIT_FAILURE;
  }
  st = ic_scene_read_string(sc, scene_text, "<example>");
  if (st != IC_OK) {
    fprintf(stderr, "api-example: %s\n", ic_scene_message(sc));
    goto out;
  }

  st = ic_solve(sc, &r); /* r is allocated even on failure (except IC_ENOMEM) */
  if (st != IC_OK) {
    fprintf(stderr, "api-example: %s (%s)\n", ic_result_message(r), ic_strerror(st));
    goto out;
  }

  if ((st = ic_result_get(r, "lam", &lam)) != IC_OK ||
      (st = ic_result_get(r, "error_estimate.lam", &est)) != IC_OK) {
    fprintf(stderr, "api-example: %s\n", ic_strerror(st));
    goto out;
  }
  printf("impcontact %s\n", ic_version());
  printf("lam = P_H/P = %.12f  (estimated relative error %.2g)\n", lam, est);
  for (size_t i = 0; i < ic_result_warning_count(r); i++)
    fprintf(stderr, "api-example: warning: %s\n", ic_result_warning(r, i));
  rc = EXIT_SUCCESS;

out:
  ic_result_free(r); /* both accept NULL */
  ic_scene_free(sc);
  return rc;
}
