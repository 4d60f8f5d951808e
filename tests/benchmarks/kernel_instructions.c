/* The kernels whose instruction counts callgrind_kernels.sh reports, each called N times (the
 * first argument, default 1000; a second argument "stepper": the steppers' steps alone) at
 * one state, so that callgrind's inclusive count of each function divided by N is its cost
 * a call: the no-slip bicycle's M and f (whipple_dynamics); for the tyred bicycle and the
 * motorcycle the fused Jacobians, the step terms and M and f (<m>_step_jacobians,
 * <m>_step_terms, <m>_dynamics) and the C stepper's step (<m>_stepper_step: its kernels,
 * the parameter check, LU and solves); each model's parameter-terms kernel (counted on its
 * own: once per parameter set, not per call); and with SYMPY_MF SymPy's C code of the same
 * M and f (tests/benchmarks/sympy_whipple_mf.py).
 *
 * Compiles against generated/ of this tree (the kernels take `terms`: KERNELS_TAKE_TERMS)
 * or of a tree before the parameter terms, for a before/after in one run. The state: the
 * models' defaults, with the no-slip bicycle leaned, steered and rolling and the tyred ones
 * rolling (5 m/s, the motorcycle 15 m/s) with roll rate and steer, so every branch of the
 * tyre forces is taken as in a simulation. */
#include "bicycle_relax.h"
#include "bicycle_relax_stepper.h"
#include "motorcycle.h"
#include "motorcycle_stepper.h"
#include "whipple.h"

#include <stdio.h>
#include <stdlib.h>

#ifdef SYMPY_MF
void sympy_whipple_mf(const double* x, const double* p, double* M, double* f);
#endif

/* Volatile sinks: the compiler may not drop a call whose results are never read. */
static volatile double sink;

static void whipple(int n) {
  double q[WHIPPLE_NQ], u[WHIPPLE_NU], in[WHIPPLE_NINPUTS], M[WHIPPLE_NU * WHIPPLE_NU], f[WHIPPLE_NU];
  int i;
  for (i = 0; i < WHIPPLE_NQ; ++i) q[i] = whipple_q_defaults[i];
  for (i = 0; i < WHIPPLE_NU; ++i) u[i] = 0.5 + 0.1 * i;
  for (i = 0; i < WHIPPLE_NINPUTS; ++i) in[i] = 0.2;
  q[WHIPPLE_Q_ROLL] = 0.1;
  q[WHIPPLE_Q_STEER] = 0.2;
  q[WHIPPLE_Q_PITCH] = 0.31;
#ifdef KERNELS_TAKE_TERMS
  double terms[WHIPPLE_NTERMS_STORAGE_];
  for (i = 0; i < n; ++i) whipple_parameter_terms(whipple_p_defaults, terms);
  for (i = 0; i < n; ++i) whipple_dynamics(0.0, q, u, NULL, in, whipple_p_defaults, terms, M, f);
#else
  for (i = 0; i < n; ++i) whipple_dynamics(0.0, q, u, NULL, in, whipple_p_defaults, M, f);
#endif
  sink = M[7] + f[3];
#ifdef SYMPY_MF
  {
    /* SymPy's order (sympy_whipple_mf.py): q2 q4 q5 u1..u6 and 27 constants, at generic
       values of the same magnitudes (straight-line code: only sin, cos and sqrt depend on
       the values). */
    double x[9], p[27];
    for (i = 0; i < 9; ++i) x[i] = 0.1 + 0.07 * i;
    for (i = 0; i < 27; ++i) p[i] = 0.3 + 0.05 * i;
    for (i = 0; i < n; ++i) sympy_whipple_mf(x, p, M, f);
    sink = M[7] + f[3];
  }
#endif
}

/* The tyred bicycle and the motorcycle have one layout (the same topology, 9 speeds, 4
   relaxation states): one body for both, written out for each prefix. The state: rolling
   forward at V, wheels spinning to match, some roll rate and steer, so every branch of the
   tyre forces is taken as in a simulation. */
#ifdef KERNELS_TAKE_TERMS
#define TERMS_ARG terms,
#define TERMS_DECL(P, PREFIX) \
  double terms[PREFIX##_NTERMS_STORAGE_]; \
  for (i = 0; i < n; ++i) P##_parameter_terms(P##_p_defaults, terms);
#else
#define TERMS_ARG
#define TERMS_DECL(P, PREFIX)
#endif
#define TYRED_KERNELS(P, PREFIX, V)                                                                      \
  static void P##_kernels(int n) {                                                                     \
    enum { NQ = PREFIX##_NQ, NU = PREFIX##_NU, NZ = PREFIX##_NZ, NX = NQ + NU + NZ };                   \
    double q[NQ], u[NU], z[NZ], in[PREFIX##_NINPUTS] = {0}, a[NU];                                      \
    static double kq[NQ * NQ], ku[NQ * NU], fx[NU * NX], gx[NZ * NX], maq[NU * NQ];                   \
    double M[NU * NU], f[NU], qd[NQ], zd[NZ];                                                           \
    int i;                                                                                              \
    for (i = 0; i < NQ; ++i) q[i] = P##_q_defaults[i];                                                  \
    for (i = 0; i < NU; ++i) u[i] = P##_u_defaults[i];                                                  \
    for (i = 0; i < NZ; ++i) z[i] = 0.01;                                                               \
    for (i = 0; i < NU; ++i) a[i] = 0.1;                                                                \
    u[PREFIX##_U_VX] = V;                                                                               \
    u[PREFIX##_U_WX] = 0.3;                                                                             \
    u[PREFIX##_U_OMEGAR] = -(V) / P##_p_defaults[PREFIX##_P_RR];                                        \
    u[PREFIX##_U_OMEGAF] = -(V) / P##_p_defaults[PREFIX##_P_RF];                                        \
    q[PREFIX##_Q_DELTA] = 0.05;                                                                         \
    TERMS_DECL(P, PREFIX)                                                                               \
    for (i = 0; i < n; ++i) P##_step_jacobians(0.0, q, u, z, in, P##_p_defaults, TERMS_ARG a, kq, ku, fx, gx, maq); \
    for (i = 0; i < n; ++i) P##_step_terms(0.0, q, u, z, in, P##_p_defaults, TERMS_ARG M, f, qd, zd);  \
    for (i = 0; i < n; ++i) P##_dynamics(0.0, q, u, z, in, P##_p_defaults, TERMS_ARG M, f);            \
    sink = fx[40] + M[3] + qd[1] + zd[0];                                                               \
  }                                                                                                     \
  /* N steps of 1 ms of the C stepper from the same start (the stepper's API is the same before \
     and after the parameter terms). */                                                                 \
  static void P##_steps(int n) {                                                                       \
    static P##_stepper s;                                                                               \
    double x[PREFIX##_NX];                                                                              \
    int i;                                                                                              \
    P##_stepper_init(&s, NULL);                                                                         \
    for (i = 0; i < PREFIX##_NX; ++i) x[i] = s.x[i];                                                    \
    x[PREFIX##_NQ + PREFIX##_U_VX] = V;                                                                 \
    x[PREFIX##_NQ + PREFIX##_U_OMEGAR] = -(V) / P##_p_defaults[PREFIX##_P_RR];                          \
    x[PREFIX##_NQ + PREFIX##_U_OMEGAF] = -(V) / P##_p_defaults[PREFIX##_P_RF];                          \
    if (P##_stepper_reset(&s, 0.0, x) != 0) {                                                           \
      fprintf(stderr, #P " stepper reset failed\n");                                                    \
      exit(1);                                                                                          \
    }                                                                                                   \
    for (i = 0; i < n; ++i)                                                                             \
      if (P##_stepper_step(&s, 1e-3, NULL) != 0) {                                                      \
        fprintf(stderr, #P " stepper step %d failed\n", i);                                             \
        exit(1);                                                                                        \
      }                                                                                                 \
    sink = s.x[3];                                                                                      \
  }

TYRED_KERNELS(bicycle_relax, BICYCLE_RELAX, 5.0)
TYRED_KERNELS(motorcycle, MOTORCYCLE, 15.0)

int main(int argc, char** argv) {
  const int n = argc > 1 ? atoi(argv[1]) : 1000;
  if (n <= 0) {
    fprintf(stderr, "usage: kernel_instructions [calls > 0]\n");
    return 2;
  }
  /* The steppers alone in a process of their own ("stepper"): they call the kernels too. */
  if (argc > 2 && argv[2][0] == 's') {
    bicycle_relax_steps(n);
    motorcycle_steps(n);
  } else {
    whipple(n);
    bicycle_relax_kernels(n);
    motorcycle_kernels(n);
  }
  printf("%d calls of each kernel\n", n);
  return 0;
}
