/* The benchmark bicycle's linearised mass matrix from the installed whipple kernels, against
 * the published value: M of Meijaard, Papadopoulos, Ruina and Schwab (2007), Proc. R. Soc. A
 * 463:1955-1982, for the benchmark parameters (the kernels' defaults); the same numbers as
 * tests/data/meijaard2007_benchmark.json. C99, nothing but the C header. */
#include "whipple.h"

#include <math.h>
#include <stdio.h>

int main(void) {
  /* Published to 14 decimals; column-major as the kernel writes it (M is symmetric). */
  const double published[4] = {80.81722, 2.31941332208709, 2.31941332208709, 0.29784188199686};
  double M[4];
  /* The parameter terms of the defaults, computed once, as the header's contract asks. */
  double terms[WHIPPLE_NTERMS_STORAGE_];
  int i, failures = 0, rc;
  if ((rc = whipple_parameter_terms(whipple_p_defaults, terms)) != 0) {
    printf("whipple_parameter_terms returned %d\n", rc);
    return 1;
  }
  rc = whipple_benchmark_matrices(0.0, whipple_q_defaults, whipple_u_defaults, NULL, whipple_inputs_defaults,
                                  whipple_p_defaults, terms, M, NULL, NULL, NULL);
  if (rc != 0) {
    printf("whipple_benchmark_matrices returned %d\n", rc);
    return 1;
  }
  for (i = 0; i < 4; ++i) {
    /* The repository's benchmark test holds these to 1e-12 as well. */
    const int ok = fabs(M[i] - published[i]) < 1e-12;
    printf("M[%d] = %.14f, published %.14f%s\n", i, M[i], published[i], ok ? "" : "  MISMATCH");
    failures += !ok;
  }
  printf("%s: %s with %d parameters\n", failures ? "FAILED" : "ok", whipple_model_name, WHIPPLE_NP);
  return failures ? 1 : 0;
}
