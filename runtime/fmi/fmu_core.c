/* The FMU's model side: see fmu_core.h. */
#include "fmu_core.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FMU_SAVED_STATE_MAGIC 0x42444653u /* "BDFS": a saved state of this FMU */
#define FMU_MAX_SUBSTEPS 10000000.0

typedef struct fmu_saved_state {
  unsigned magic;
  fmu_mode mode;
  fmu_stepper st; /* the whole stepper, workspace included: a rollback repeats bit for bit */
  double inputs[FMU_NINPUTS_ALLOC];
  double substep;
  double last_successful_time;
} fmu_saved_state;

static const unsigned char fmu_tunable_init[FMU_NP > 0 ? FMU_NP : 1] = FMU_P_TUNABLE_INIT;

const char* fmu_mode_name(fmu_mode mode) {
  switch (mode) {
    case FMU_INSTANTIATED: return "Instantiated";
    case FMU_INITIALIZATION: return "Initialization Mode";
    case FMU_EVENT: return "Event Mode";
    case FMU_CONTINUOUS: return "Continuous-Time Mode";
    case FMU_STEP: return "Step Mode";
    case FMU_TERMINATED: return "Terminated";
    case FMU_FAILED: return "Error (an earlier call failed; reset or free the instance)";
  }
  return "unknown";
}

static void fmu_log(fmu_instance* f, fmu_status status, const char* format, va_list args) {
  char message[512];
  vsnprintf(message, sizeof message, format, args);
  if (f->log) f->log(f->log_data, status, "logStatusError", message);
}

fmu_status fmu_error(fmu_instance* f, const char* format, ...) {
  va_list args;
  va_start(args, format);
  fmu_log(f, FMU_ERROR, format, args);
  va_end(args);
  f->mode = FMU_FAILED;
  return FMU_ERROR;
}

fmu_status fmu_require(fmu_instance* f, const char* function, unsigned modes) {
  if ((unsigned)f->mode & modes) return FMU_OK;
  const fmu_mode was = f->mode;
  return fmu_error(f, "%s: not allowed in %s", function, fmu_mode_name(was));
}

/* The variable's name for messages. */
static const char* vr_name(unsigned vr, char* buf, size_t size) {
  if (vr == FMU_VR_TIME) return "time";
  if (vr >= FMU_VR_P && vr < FMU_VR_P + FMU_NP) return fmu_p_names[vr - FMU_VR_P];
  if (vr == FMU_VR_SUBSTEP) return "fmu_substep";
  if (vr >= FMU_VR_INPUT && vr < FMU_VR_INPUT + FMU_NINPUTS) return fmu_inputs_names[vr - FMU_VR_INPUT];
  if (vr >= FMU_VR_OUTPUT && vr < FMU_VR_OUTPUT + FMU_NOUTPUTS) return fmu_outputs_names[vr - FMU_VR_OUTPUT];
  if (vr >= FMU_VR_HEAD && vr < FMU_VR_HEAD + FMU_NHEAD) {
    snprintf(buf, size, "head motion %u", vr - FMU_VR_HEAD);
    return buf;
  }
  if (vr >= FMU_VR_STATE && vr < FMU_VR_STATE + FMU_NX) {
    const unsigned i = vr - FMU_VR_STATE;
    snprintf(buf, size, "%s", i < FMU_NQ ? fmu_q_names[i] : i < FMU_NQ + FMU_NU ? fmu_u_names[i - FMU_NQ]
                                                                                 : fmu_z_names[i - FMU_NQ - FMU_NU]);
    return buf;
  }
  if (vr >= FMU_VR_DERIVATIVE && vr < FMU_VR_END) {
    snprintf(buf, size, "derivative of state %u", vr - FMU_VR_DERIVATIVE);
    return buf;
  }
  return "?";
}

static void invalidate(fmu_instance* f) { f->xdot_valid = f->y_valid = f->head_valid = 0; }

/* What a stepper status means. */
static const char* stepper_problem(int status) {
  if (status > 0) return "a kernel computed a non-finite value";
  if (status == -1) return "the step's iteration matrix is singular";
  if (status == -2) return "an argument is not finite or out of range";
  if (status == -3) return "a quaternion has zero norm";
  return "unknown stepper status";
}

static void set_defaults(fmu_instance* f) {
  fmu_stepper_init(&f->st, NULL);
  for (int i = 0; i < FMU_NINPUTS; ++i) f->inputs[i] = fmu_inputs_defaults[i];
  f->substep = 1e-3;
  memcpy(f->tunable, fmu_tunable_init, sizeof f->tunable);
  f->last_successful_time = 0.0;
  invalidate(f);
  f->mode = FMU_INSTANTIATED;
}

fmu_instance* fmu_create(fmu_kind kind, fmu_log_fn log, void* log_data) {
  fmu_instance* f = (fmu_instance*)calloc(1, sizeof(fmu_instance));
  if (!f) {
    if (log) log(log_data, FMU_ERROR, "logStatusError", "instantiate: out of memory");
    return NULL;
  }
  f->kind = kind;
  f->log = log;
  f->log_data = log_data;
  set_defaults(f);
  return f;
}

void fmu_destroy(fmu_instance* f) { free(f); }

fmu_status fmu_reset(fmu_instance* f) {
  set_defaults(f);
  return FMU_OK;
}

fmu_status fmu_enter_initialization(fmu_instance* f, const char* function, double start_time) {
  if (fmu_require(f, function, FMU_INSTANTIATED)) return FMU_ERROR;
  if (!isfinite(start_time)) return fmu_error(f, "%s: start time %g is not finite", function, start_time);
  f->st.t = start_time;
  invalidate(f);
  f->mode = FMU_INITIALIZATION;
  return FMU_OK;
}

fmu_status fmu_exit_initialization(fmu_instance* f, const char* function) {
  if (fmu_require(f, function, FMU_INITIALIZATION)) return FMU_ERROR;
  /* The start state as set: checked, and its quaternions scaled to unit norm. */
  double x[FMU_NX];
  memcpy(x, f->st.x, sizeof x);
  const int status = fmu_stepper_reset(&f->st, f->st.t, x);
  if (status != 0)
    return fmu_error(f, "%s: the start state is not valid: %s (stepper status %d)", function,
                     stepper_problem(status), status);
  invalidate(f);
  f->last_successful_time = f->st.t;
  f->mode = f->kind == FMU_CO_SIMULATION ? FMU_STEP : FMU_EVENT;
  return FMU_OK;
}

fmu_status fmu_terminate(fmu_instance* f, const char* function) {
  if (fmu_require(f, function, FMU_EVENT | FMU_CONTINUOUS | FMU_STEP)) return FMU_ERROR;
  f->mode = FMU_TERMINATED;
  return FMU_OK;
}

static fmu_status compute_rates(fmu_instance* f, const char* function) {
  if (f->xdot_valid) return FMU_OK;
  const int status = fmu_stepper_rates(&f->st, f->st.t, f->st.x, f->inputs, f->xdot);
  if (status != 0)
    return fmu_error(f, "%s: the right-hand side at t = %.17g failed: %s (stepper status %d)", function, f->st.t,
                     stepper_problem(status), status);
  f->xdot_valid = 1;
  return FMU_OK;
}

static fmu_status compute_outputs(fmu_instance* f, const char* function) {
  if (f->y_valid) return FMU_OK;
  const int status = fmu_stepper_outputs(&f->st, f->inputs, f->y);
  if (status != 0)
    return fmu_error(f, "%s: the outputs at t = %.17g failed: %s (status %d)", function, f->st.t,
                     stepper_problem(status), status);
  f->y_valid = 1;
  return FMU_OK;
}

static fmu_status compute_head(fmu_instance* f, const char* function) {
#if FMU_NHEAD > 0
  if (f->head_valid) return FMU_OK;
  if (compute_rates(f, function)) return FMU_ERROR;
  const double* x = f->st.x;
  /* compute_rates went through the stepper, which brought its parameter terms up to date
     with st.p (see "Parameter terms" in the model's header): the head motion reads them. */
  const int status = fmu_head_motion(f->st.t, x, x + FMU_NQ, x + FMU_NQ + FMU_NU, f->inputs, f->st.p,
                                     f->st.terms_, f->xdot + FMU_NQ, f->head);
  if (status != 0)
    return fmu_error(f, "%s: the head motion at t = %.17g failed: %s (status %d)", function, f->st.t,
                     stepper_problem(status), status);
  f->head_valid = 1;
#else
  (void)f;
  (void)function;
#endif
  return FMU_OK;
}

fmu_status fmu_get_real(fmu_instance* f, const char* function, const unsigned* vr, size_t nvr, double* values) {
  if (fmu_require(f, function,
                  FMU_INITIALIZATION | FMU_EVENT | FMU_CONTINUOUS | FMU_STEP | FMU_TERMINATED | FMU_FAILED))
    return FMU_ERROR;
  if (nvr > 0 && (!vr || !values))
    return fmu_error(f, "%s: %s is NULL with %zu value references", function, !vr ? "the value reference array"
                                                                                  : "the value array", nvr);
  for (size_t k = 0; k < nvr; ++k)
    if (vr[k] >= FMU_VR_END)
      return fmu_error(f, "%s: value reference %u (element %zu) does not exist (0 to %u)", function, vr[k], k,
                       FMU_VR_END - 1);
  for (size_t k = 0; k < nvr; ++k) {
    const unsigned r = vr[k];
    if (r == FMU_VR_TIME) values[k] = f->st.t;
    else if (r >= FMU_VR_P && r < FMU_VR_P + FMU_NP) values[k] = f->st.p[r - FMU_VR_P];
    else if (r == FMU_VR_SUBSTEP) values[k] = f->substep;
    else if (r >= FMU_VR_INPUT && r < FMU_VR_INPUT + FMU_NINPUTS) values[k] = f->inputs[r - FMU_VR_INPUT];
    else if (r >= FMU_VR_OUTPUT && r < FMU_VR_OUTPUT + FMU_NOUTPUTS) {
      if (compute_outputs(f, function)) return FMU_ERROR;
      values[k] = f->y[r - FMU_VR_OUTPUT];
    } else if (r >= FMU_VR_HEAD && r < FMU_VR_HEAD + FMU_NHEAD) {
      if (compute_head(f, function)) return FMU_ERROR;
      values[k] = f->head[r - FMU_VR_HEAD];
    } else if (r >= FMU_VR_STATE && r < FMU_VR_STATE + FMU_NX) values[k] = f->st.x[r - FMU_VR_STATE];
    else {
      if (compute_rates(f, function)) return FMU_ERROR;
      values[k] = f->xdot[r - FMU_VR_DERIVATIVE];
    }
  }
  return FMU_OK;
}

fmu_status fmu_set_real(fmu_instance* f, const char* function, const unsigned* vr, size_t nvr,
                        const double* values) {
  if (fmu_require(f, function, FMU_INSTANTIATED | FMU_INITIALIZATION | FMU_EVENT | FMU_CONTINUOUS | FMU_STEP))
    return FMU_ERROR;
  if (nvr > 0 && (!vr || !values))
    return fmu_error(f, "%s: %s is NULL with %zu value references", function, !vr ? "the value reference array"
                                                                                  : "the value array", nvr);
  /* Everything is checked before anything changes. */
  const int before_init = f->mode == FMU_INSTANTIATED || f->mode == FMU_INITIALIZATION;
  const int running = f->mode == FMU_EVENT || f->mode == FMU_STEP;
  char buf[64];
  for (size_t k = 0; k < nvr; ++k) {
    const unsigned r = vr[k];
    if (r >= FMU_VR_END)
      return fmu_error(f, "%s: value reference %u (element %zu) does not exist (0 to %u)", function, r, k,
                       FMU_VR_END - 1);
    const char* name = vr_name(r, buf, sizeof buf);
    if (!isfinite(values[k]))
      return fmu_error(f, "%s: %s (value reference %u) = %g is not finite", function, name, r, values[k]);
    int allowed;
    const char* rule;
    if (r >= FMU_VR_P && r < FMU_VR_P + FMU_NP) {
      const int tunable = f->tunable[r - FMU_VR_P];
      allowed = FMU_PARAMETERS_SETTABLE && (before_init || (tunable && running));
      rule = !FMU_PARAMETERS_SETTABLE ? "it is baked into the kernels (a constant)"
             : tunable ? "a tunable parameter is set before initialisation or in Event or Step Mode"
                       : "a fixed parameter is set only before initialisation ends";
    } else if (r == FMU_VR_SUBSTEP) {
      allowed = before_init || running;
      rule = "a tunable parameter is set before initialisation or in Event or Step Mode";
      if (allowed && !(values[k] > 0.0))
        return fmu_error(f, "%s: fmu_substep = %g: the substep must be positive", function, values[k]);
    } else if (r >= FMU_VR_INPUT && r < FMU_VR_INPUT + FMU_NINPUTS) {
      allowed = 1;
      rule = "";
    } else if (r >= FMU_VR_STATE && r < FMU_VR_STATE + FMU_NX) {
      allowed = before_init;
      rule = "a state's start value is set before initialisation ends (Model Exchange: SetContinuousStates)";
    } else {
      allowed = 0;
      rule = r == FMU_VR_TIME ? "time is the independent variable" : "it is calculated by the FMU";
    }
    if (!allowed)
      return fmu_error(f, "%s: %s (value reference %u) cannot be set in %s: %s", function, name, r,
                       fmu_mode_name(f->mode), rule);
  }
  for (size_t k = 0; k < nvr; ++k) {
    const unsigned r = vr[k];
    if (r >= FMU_VR_P && r < FMU_VR_P + FMU_NP) f->st.p[r - FMU_VR_P] = values[k];
    else if (r == FMU_VR_SUBSTEP) f->substep = values[k];
    else if (r >= FMU_VR_INPUT && r < FMU_VR_INPUT + FMU_NINPUTS) f->inputs[r - FMU_VR_INPUT] = values[k];
    else f->st.x[r - FMU_VR_STATE] = values[k];
  }
  if (nvr > 0) invalidate(f);
  return FMU_OK;
}

fmu_status fmu_do_step(fmu_instance* f, const char* function, double current_time, double h) {
  if (f->kind != FMU_CO_SIMULATION)
    return fmu_error(f, "%s: this instance is Model Exchange, not Co-Simulation", function);
  if (fmu_require(f, function, FMU_STEP)) return FMU_ERROR;
  if (!isfinite(h) || !(h > 0.0))
    return fmu_error(f, "%s: communication step size %g must be finite and positive", function, h);
  if (!isfinite(current_time) ||
      fabs(current_time - f->st.t) > 1e-9 * (fabs(f->st.t) > 1.0 ? fabs(f->st.t) : 1.0))
    return fmu_error(f, "%s: current communication point %.17g is not the FMU's time %.17g", function,
                     current_time, f->st.t);
  const double ratio = h / f->substep;
  if (!(ratio <= FMU_MAX_SUBSTEPS))
    return fmu_error(f, "%s: step %g with substep %g needs more than %.0f substeps", function, h, f->substep,
                     FMU_MAX_SUBSTEPS);
  /* ceil, forgiving the round-off of a step that is a whole number of substeps. */
  long n = (long)ceil(ratio * (1.0 - 1e-12));
  if (n < 1) n = 1;
  const double hs = h / (double)n;
  f->backup_t = f->st.t;
  memcpy(f->backup_x, f->st.x, sizeof f->backup_x);
  for (long k = 0; k < n; ++k) {
    const int status = fmu_stepper_step(&f->st, hs, f->inputs);
    if (status != 0) {
      const double t_fail = f->st.t;
      f->last_successful_time = f->backup_t;
      f->st.t = f->backup_t;
      memcpy(f->st.x, f->backup_x, sizeof f->backup_x);
      invalidate(f);
      return fmu_error(f,
                       "%s: substep %ld of %ld (h = %g) from t = %.17g failed: %s (stepper status %d); the state "
                       "is that at t = %.17g",
                       function, k + 1, n, hs, t_fail, stepper_problem(status), status, f->backup_t);
    }
  }
  invalidate(f);
  f->last_successful_time = f->st.t;
  return FMU_OK;
}

fmu_status fmu_set_time(fmu_instance* f, const char* function, double t) {
  if (f->kind != FMU_MODEL_EXCHANGE)
    return fmu_error(f, "%s: this instance is Co-Simulation, not Model Exchange", function);
  if (fmu_require(f, function, FMU_EVENT | FMU_CONTINUOUS)) return FMU_ERROR;
  if (!isfinite(t)) return fmu_error(f, "%s: time %g is not finite", function, t);
  f->st.t = t;
  invalidate(f);
  return FMU_OK;
}

static fmu_status check_states_call(fmu_instance* f, const char* function, const void* x, size_t nx,
                                    unsigned modes) {
  if (f->kind != FMU_MODEL_EXCHANGE)
    return fmu_error(f, "%s: this instance is Co-Simulation, not Model Exchange", function);
  if (fmu_require(f, function, modes)) return FMU_ERROR;
  if (!x) return fmu_error(f, "%s: the array is NULL", function);
  if (nx != FMU_NX) return fmu_error(f, "%s: %zu states given, the model has %d", function, nx, FMU_NX);
  return FMU_OK;
}

fmu_status fmu_set_states(fmu_instance* f, const char* function, const double* x, size_t nx) {
  if (check_states_call(f, function, x, nx, FMU_CONTINUOUS | FMU_EVENT)) return FMU_ERROR;
  char buf[64];
  for (size_t i = 0; i < nx; ++i)
    if (!isfinite(x[i]))
      return fmu_error(f, "%s: state %s = %g is not finite", function,
                       vr_name((unsigned)(FMU_VR_STATE + i), buf, sizeof buf), x[i]);
  memcpy(f->st.x, x, sizeof f->st.x);
  invalidate(f);
  return FMU_OK;
}

fmu_status fmu_get_states(fmu_instance* f, const char* function, double* x, size_t nx) {
  if (check_states_call(f, function, x, nx,
                        FMU_INITIALIZATION | FMU_EVENT | FMU_CONTINUOUS | FMU_TERMINATED | FMU_FAILED))
    return FMU_ERROR;
  memcpy(x, f->st.x, sizeof f->st.x);
  return FMU_OK;
}

fmu_status fmu_get_derivatives(fmu_instance* f, const char* function, double* xdot, size_t nx) {
  if (check_states_call(f, function, xdot, nx,
                        FMU_INITIALIZATION | FMU_EVENT | FMU_CONTINUOUS | FMU_TERMINATED | FMU_FAILED))
    return FMU_ERROR;
  if (compute_rates(f, function)) return FMU_ERROR;
  memcpy(xdot, f->xdot, sizeof f->xdot);
  return FMU_OK;
}

fmu_status fmu_get_nominals(fmu_instance* f, const char* function, double* nominals, size_t nx) {
  if (check_states_call(f, function, nominals, nx,
                        FMU_INSTANTIATED | FMU_INITIALIZATION | FMU_EVENT | FMU_CONTINUOUS | FMU_TERMINATED |
                            FMU_FAILED))
    return FMU_ERROR;
  for (size_t i = 0; i < nx; ++i) nominals[i] = 1.0;
  return FMU_OK;
}

fmu_status fmu_get_state(fmu_instance* f, const char* function, void** state) {
  if (fmu_require(f, function,
                  FMU_INSTANTIATED | FMU_INITIALIZATION | FMU_EVENT | FMU_CONTINUOUS | FMU_STEP | FMU_TERMINATED |
                      FMU_FAILED))
    return FMU_ERROR;
  if (!state) return fmu_error(f, "%s: the pointer to the state is NULL", function);
  fmu_saved_state* s = (fmu_saved_state*)*state;
  if (s && s->magic != FMU_SAVED_STATE_MAGIC)
    return fmu_error(f, "%s: *FMUstate is neither NULL nor a state of this FMU", function);
  if (!s) {
    s = (fmu_saved_state*)calloc(1, sizeof(fmu_saved_state));
    if (!s) return fmu_error(f, "%s: out of memory", function);
  }
  s->magic = FMU_SAVED_STATE_MAGIC;
  /* A state saved in the failed mode is restored as the mode before the failure could not
   * be known: it is restored as running. */
  s->mode = f->mode == FMU_FAILED ? (f->kind == FMU_CO_SIMULATION ? FMU_STEP : FMU_EVENT) : f->mode;
  s->st = f->st;
  memcpy(s->inputs, f->inputs, sizeof s->inputs);
  s->substep = f->substep;
  s->last_successful_time = f->last_successful_time;
  *state = s;
  return FMU_OK;
}

fmu_status fmu_set_state(fmu_instance* f, const char* function, const void* state) {
  if (fmu_require(f, function,
                  FMU_INSTANTIATED | FMU_INITIALIZATION | FMU_EVENT | FMU_CONTINUOUS | FMU_STEP | FMU_TERMINATED |
                      FMU_FAILED))
    return FMU_ERROR;
  const fmu_saved_state* s = (const fmu_saved_state*)state;
  if (!s) return fmu_error(f, "%s: the state is NULL", function);
  if (s->magic != FMU_SAVED_STATE_MAGIC) return fmu_error(f, "%s: not a state of this FMU", function);
  f->mode = s->mode;
  f->st = s->st;
  memcpy(f->inputs, s->inputs, sizeof f->inputs);
  f->substep = s->substep;
  f->last_successful_time = s->last_successful_time;
  invalidate(f);
  return FMU_OK;
}

fmu_status fmu_free_state(fmu_instance* f, const char* function, void** state) {
  if (!state) return fmu_error(f, "%s: the pointer to the state is NULL", function);
  fmu_saved_state* s = (fmu_saved_state*)*state;
  if (!s) return FMU_OK; /* freeing nothing is allowed */
  if (s->magic != FMU_SAVED_STATE_MAGIC) return fmu_error(f, "%s: not a state of this FMU", function);
  s->magic = 0;
  free(s);
  *state = NULL;
  return FMU_OK;
}
