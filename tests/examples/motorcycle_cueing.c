/* The motorcycle at 1 kHz in plain C99 with the rider-head cueing signals a motion platform's
 * washout filter reads after every step (generated/motorcycle/motorcycle_stepper.h: the
 * stepper and motorcycle_stepper_head_cues): no C++, no SUNDIALS, no heap.
 *
 * The motorcycle model with its generated defaults (the benchmark bicycle's parameters, head
 * point 0.7 m above the rear frame's mass centre), upright at 4.5 m/s, a steer torque of 2 N m
 * for 0.1 s from t = 0.5 s. Prints every 0.2 s the roll, the head's specific force across and
 * along the rider's up axis, the roll and yaw rates of the rear frame in its own axes, and the
 * head's height.
 *
 *   motorcycle_cueing [seconds]      (default 3 s)
 *
 * The start is the upright steady state at 4.5 m/s of the tyred bicycle (with its defaults the
 * motorcycle is the tyred bicycle term for term), as in bicycle_realtime.c; the program checks
 * it with the stepper's own right-hand side, and that the head then feels gravity only.
 */
#include "motorcycle_stepper.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  static motorcycle_stepper s; /* static, not on the stack */
  const double h = 1e-3;       /* 1 kHz */
  const double seconds = argc > 1 ? atof(argv[1]) : 3.0;
  const double pi = 3.14159265358979323846, deg = 180.0 / pi;
  double x[MOTORCYCLE_NX] = {0};
  double xdot[MOTORCYCLE_NX];
  double in[MOTORCYCLE_NINPUTS] = {0};
  double y[MOTORCYCLE_NOUTPUTS];
  double cue[MOTORCYCLE_HEAD_CUE_COUNT_];
  double residual = 0.0, g, f0, peak_fy = 0.0;
  int i, n, status;
  const int steps = (int)(seconds / h + 0.5);

  if (!(seconds > 0.0) || seconds > 3600.0) {
    fprintf(stderr, "motorcycle_cueing: the duration must be in (0, 3600] s, not '%s'\n", argv[1]);
    return 2;
  }
  x[MOTORCYCLE_Q_Z] = 0.29488277416924619;
  x[MOTORCYCLE_Q_QW] = 0.99999921868234198;
  x[MOTORCYCLE_Q_QY] = -0.0012500538810902482;
  x[MOTORCYCLE_NQ + MOTORCYCLE_U_VX] = 4.4999859362876489;
  x[MOTORCYCLE_NQ + MOTORCYCLE_U_VZ] = -0.011250476139609698;
  x[MOTORCYCLE_NQ + MOTORCYCLE_U_OMEGAR] = 14.999999999999998;
  x[MOTORCYCLE_NQ + MOTORCYCLE_U_OMEGAF] = 12.857142857142854;
  if ((status = motorcycle_stepper_init(&s, NULL)) != 0 || (status = motorcycle_stepper_reset(&s, 0.0, x)) != 0) {
    fprintf(stderr, "motorcycle_stepper set-up failed: status %d\n", status);
    return 1;
  }
  if ((status = motorcycle_stepper_rates(&s, 0.0, s.x, NULL, xdot)) != 0) {
    fprintf(stderr, "rates failed: status %d\n", status);
    return 1;
  }
  for (i = 0; i < MOTORCYCLE_NX; ++i)
    if (i != MOTORCYCLE_Q_X && i != MOTORCYCLE_Q_THETAR && i != MOTORCYCLE_Q_THETAF && fabs(xdot[i]) > residual)
      residual = fabs(xdot[i]);
  if ((status = motorcycle_stepper_head_cues(&s, NULL, cue)) != 0) {
    fprintf(stderr, "head cues failed: status %d\n", status);
    return 1;
  }
  g = s.p[MOTORCYCLE_P_G];
  f0 = sqrt(cue[MOTORCYCLE_HEAD_CUE_FX] * cue[MOTORCYCLE_HEAD_CUE_FX] +
            cue[MOTORCYCLE_HEAD_CUE_FY] * cue[MOTORCYCLE_HEAD_CUE_FY] +
            cue[MOTORCYCLE_HEAD_CUE_FZ] * cue[MOTORCYCLE_HEAD_CUE_FZ]);
  printf("motorcycle, plain-C ROS2 stepper at %.0f Hz: upright at %.2f m/s (largest steady rate %.1e); at the head "
         "|f| - g = %.1e m/s^2\n",
         1.0 / h, x[MOTORCYCLE_NQ + MOTORCYCLE_U_VX], residual, f0 - g);
  if (residual > 1e-9 || fabs(f0 - g) > 1e-9) {
    fprintf(stderr, "the start is not the steady state of these parameters\n");
    return 1;
  }
  printf("%6s %10s %12s %12s %14s %14s %10s\n", "t [s]", "roll [deg]", "f_y [m/s^2]", "f_z [m/s^2]",
         "w_x [deg/s]", "w_z [deg/s]", "head z [m]");
  for (n = 0; n <= steps; ++n) {
    /* The input of the coming step, sampled at its start (a zero-order hold). */
    in[MOTORCYCLE_INPUT_T_STEER] = (s.t >= 0.5 - 1e-9 && s.t < 0.6 - 1e-9) ? 2.0 : 0.0;
    /* What the platform reads now: the signals at s.t with the inputs that act from now on. */
    if ((status = motorcycle_stepper_head_cues(&s, in, cue)) != 0 ||
        (status = motorcycle_stepper_outputs(&s, in, y)) != 0) {
      fprintf(stderr, "cues failed at t = %g: status %d\n", s.t, status);
      return 1;
    }
    if (fabs(cue[MOTORCYCLE_HEAD_CUE_FY]) > peak_fy) peak_fy = fabs(cue[MOTORCYCLE_HEAD_CUE_FY]);
    if (n % 200 == 0)
      printf("%6.2f %10.4f %12.5f %12.5f %14.3f %14.3f %10.5f\n", s.t, y[MOTORCYCLE_OUTPUT_ROLL] * deg,
             cue[MOTORCYCLE_HEAD_CUE_FY], cue[MOTORCYCLE_HEAD_CUE_FZ], cue[MOTORCYCLE_HEAD_CUE_WX] * deg,
             cue[MOTORCYCLE_HEAD_CUE_WZ] * deg, cue[MOTORCYCLE_HEAD_CUE_Z]);
    if (n == steps) break;
    if ((status = motorcycle_stepper_step(&s, h, in)) != 0) {
      fprintf(stderr, "step %d failed at t = %g: status %d\n", n, s.t, status);
      return 1;
    }
  }
  printf("largest lateral specific force at the head %.3f m/s^2 (%.3f g)\n", peak_fy, peak_fy / g);
  return 0;
}
