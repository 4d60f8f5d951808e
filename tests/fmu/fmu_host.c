/* A small FMU host, as a simulator would load the FMUs: it reads each unpacked FMU's
 * modelDescription.xml for the model identifier, GUID (instantiation token) and the value
 * references of the variables it uses (by name), dlopen()s the binary of binaries/<platform>/,
 * resolves the FMI functions with dlsym, sets parameters, start states and inputs, and steps.
 *
 *   fmu_host run FMI2_DIR FMI3_DIR [REFERENCE]   the checks below; REFERENCE (fmu_reference)
 *                                                gives the saddle pulse of the paper's Fig. 11
 *   fmu_host errors FMI2_DIR FMI3_DIR            every wrong call returns an error with a log
 *                                                message, none crashes
 *
 * It is compiled once per model, with the model's generated fmu_model.h and linked with the
 * model's native C stepper, the comparison of the Co-Simulation runs. */
#include "bikedyn_fmi2.h"
#include "bikedyn_fmi3.h"
#include "fmu_model.h"

#define FMU_NINPUTS_ALLOC (FMU_NINPUTS > 0 ? FMU_NINPUTS : 1)

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- modelDescription.xml: the few attributes a host needs ---- */
static char* read_text(const char* path) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char* s = (char*)malloc((size_t)n + 1);
  if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
    free(s);
    s = NULL;
  }
  if (s) s[n] = '\0';
  fclose(f);
  return s;
}

/* The value of attribute `attr` after `from` (copied into out). */
static int xml_attribute(const char* from, const char* attr, char* out, size_t size) {
  char key[128];
  snprintf(key, sizeof key, " %s=\"", attr);
  const char* a = strstr(from, key);
  if (!a) return 0;
  a += strlen(key);
  const char* e = strchr(a, '"');
  if (!e || (size_t)(e - a) >= size) return 0;
  memcpy(out, a, (size_t)(e - a));
  out[e - a] = '\0';
  return 1;
}

/* The value reference of the variable called `name`; -1 if there is none. */
static long xml_vr(const char* xml, const char* name) {
  char key[512];
  snprintf(key, sizeof key, " name=\"%s\"", name);
  const char* variables = strstr(xml, "<ModelVariables>"); /* not a unit of the same name */
  const char* v = variables ? strstr(variables, key) : NULL;
  if (!v) return -1;
  char value[32];
  if (!xml_attribute(v, "valueReference", value, sizeof value)) return -1;
  return strtol(value, NULL, 10);
}

typedef struct fmu_files {
  char* xml;
  char identifier[128];
  char token[128];
  void* library;
} fmu_files;

static int load(fmu_files* fl, const char* dir, int version) {
  char path[1024];
  snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
  fl->xml = read_text(path);
  if (!fl->xml) {
    fprintf(stderr, "cannot read %s\n", path);
    return 0;
  }
  const char* root = strstr(fl->xml, "<fmiModelDescription");
  if (!root || !xml_attribute(root, version == 2 ? "guid" : "instantiationToken", fl->token, sizeof fl->token) ||
      !xml_attribute(fl->xml, "modelIdentifier", fl->identifier, sizeof fl->identifier)) {
    fprintf(stderr, "%s: no GUID/instantiationToken or modelIdentifier\n", path);
    return 0;
  }
  snprintf(path, sizeof path, "%s/binaries/%s/%s.so", dir, version == 2 ? BIKEDYN_FMI2_PLATFORM : BIKEDYN_FMI3_PLATFORM,
           fl->identifier);
  fl->library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!fl->library) {
    fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
    return 0;
  }
  return 1;
}

static void unload(fmu_files* fl) {
  free(fl->xml);
  if (fl->library) dlclose(fl->library);
}

static int failures = 0;
#define CHECK(cond, ...)                        \
  do {                                          \
    if (!(cond)) {                              \
      ++failures;                               \
      fprintf(stderr, "FAILED (line %d): ", __LINE__); \
      fprintf(stderr, __VA_ARGS__);             \
      fprintf(stderr, "\n");                    \
    }                                           \
  } while (0)

static void* symbol(void* library, const char* name) {
  void* s = dlsym(library, name);
  if (!s) {
    fprintf(stderr, "FAILED: the FMU does not export %s\n", name);
    ++failures;
  }
  return s;
}

/* ---- FMI 2.0 functions and logger ---- */
typedef struct fmi2_api {
  fmi2InstantiateTYPE* instantiate;
  fmi2FreeInstanceTYPE* free_instance;
  fmi2SetupExperimentTYPE* setup_experiment;
  fmi2EnterInitializationModeTYPE* enter_init;
  fmi2ExitInitializationModeTYPE* exit_init;
  fmi2TerminateTYPE* terminate;
  fmi2ResetTYPE* reset;
  fmi2GetRealTYPE* get_real;
  fmi2SetRealTYPE* set_real;
  fmi2SetIntegerTYPE* set_integer;
  fmi2GetFMUstateTYPE* get_state;
  fmi2SetFMUstateTYPE* set_state;
  fmi2FreeFMUstateTYPE* free_state;
  fmi2SerializedFMUstateSizeTYPE* serialized_size;
  fmi2GetDirectionalDerivativeTYPE* directional_derivative;
  fmi2SetDebugLoggingTYPE* set_debug_logging;
  fmi2EnterEventModeTYPE* enter_event_mode;
  fmi2NewDiscreteStatesTYPE* new_discrete_states;
  fmi2EnterContinuousTimeModeTYPE* enter_continuous;
  fmi2CompletedIntegratorStepTYPE* completed_step;
  fmi2SetTimeTYPE* set_time;
  fmi2SetContinuousStatesTYPE* set_states;
  fmi2GetDerivativesTYPE* get_derivatives;
  fmi2GetContinuousStatesTYPE* get_states;
  fmi2DoStepTYPE* do_step;
  fmi2GetRealStatusTYPE* get_real_status;
  fmi2GetTypesPlatformTYPE* types_platform;
  fmi2GetVersionTYPE* version;
} fmi2_api;

static void resolve2(fmi2_api* a, void* lib) {
  a->instantiate = (fmi2InstantiateTYPE*)symbol(lib, "fmi2Instantiate");
  a->free_instance = (fmi2FreeInstanceTYPE*)symbol(lib, "fmi2FreeInstance");
  a->setup_experiment = (fmi2SetupExperimentTYPE*)symbol(lib, "fmi2SetupExperiment");
  a->enter_init = (fmi2EnterInitializationModeTYPE*)symbol(lib, "fmi2EnterInitializationMode");
  a->exit_init = (fmi2ExitInitializationModeTYPE*)symbol(lib, "fmi2ExitInitializationMode");
  a->terminate = (fmi2TerminateTYPE*)symbol(lib, "fmi2Terminate");
  a->reset = (fmi2ResetTYPE*)symbol(lib, "fmi2Reset");
  a->get_real = (fmi2GetRealTYPE*)symbol(lib, "fmi2GetReal");
  a->set_real = (fmi2SetRealTYPE*)symbol(lib, "fmi2SetReal");
  a->set_integer = (fmi2SetIntegerTYPE*)symbol(lib, "fmi2SetInteger");
  a->get_state = (fmi2GetFMUstateTYPE*)symbol(lib, "fmi2GetFMUstate");
  a->set_state = (fmi2SetFMUstateTYPE*)symbol(lib, "fmi2SetFMUstate");
  a->free_state = (fmi2FreeFMUstateTYPE*)symbol(lib, "fmi2FreeFMUstate");
  a->serialized_size = (fmi2SerializedFMUstateSizeTYPE*)symbol(lib, "fmi2SerializedFMUstateSize");
  a->directional_derivative = (fmi2GetDirectionalDerivativeTYPE*)symbol(lib, "fmi2GetDirectionalDerivative");
  a->set_debug_logging = (fmi2SetDebugLoggingTYPE*)symbol(lib, "fmi2SetDebugLogging");
  a->enter_event_mode = (fmi2EnterEventModeTYPE*)symbol(lib, "fmi2EnterEventMode");
  a->new_discrete_states = (fmi2NewDiscreteStatesTYPE*)symbol(lib, "fmi2NewDiscreteStates");
  a->enter_continuous = (fmi2EnterContinuousTimeModeTYPE*)symbol(lib, "fmi2EnterContinuousTimeMode");
  a->completed_step = (fmi2CompletedIntegratorStepTYPE*)symbol(lib, "fmi2CompletedIntegratorStep");
  a->set_time = (fmi2SetTimeTYPE*)symbol(lib, "fmi2SetTime");
  a->set_states = (fmi2SetContinuousStatesTYPE*)symbol(lib, "fmi2SetContinuousStates");
  a->get_derivatives = (fmi2GetDerivativesTYPE*)symbol(lib, "fmi2GetDerivatives");
  a->get_states = (fmi2GetContinuousStatesTYPE*)symbol(lib, "fmi2GetContinuousStates");
  a->do_step = (fmi2DoStepTYPE*)symbol(lib, "fmi2DoStep");
  a->get_real_status = (fmi2GetRealStatusTYPE*)symbol(lib, "fmi2GetRealStatus");
  a->types_platform = (fmi2GetTypesPlatformTYPE*)symbol(lib, "fmi2GetTypesPlatform");
  a->version = (fmi2GetVersionTYPE*)symbol(lib, "fmi2GetVersion");
}

/* Every message the FMUs log, the last one kept for the error-path checks. */
static int n_messages = 0;
static char last_message[1024];
static int print_messages = 1;

static void logger2(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                    fmi2String message, ...) {
  (void)env;
  va_list args;
  va_start(args, message);
  vsnprintf(last_message, sizeof last_message, message, args);
  va_end(args);
  ++n_messages;
  if (print_messages) printf("  [%s, status %d, %s] %s\n", instance, (int)status, category, last_message);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
  (void)env;
  snprintf(last_message, sizeof last_message, "%s", message);
  ++n_messages;
  if (print_messages) printf("  [fmi3, status %d, %s] %s\n", (int)status, category, last_message);
}

static const fmi2CallbackFunctions callbacks2 = {logger2, calloc, free, NULL, NULL};

/* ---- FMI 3.0 functions ---- */
typedef struct fmi3_api {
  fmi3InstantiateCoSimulationTYPE* instantiate;
  fmi3InstantiateModelExchangeTYPE* instantiate_me;
  fmi3FreeInstanceTYPE* free_instance;
  fmi3EnterInitializationModeTYPE* enter_init;
  fmi3ExitInitializationModeTYPE* exit_init;
  fmi3EnterEventModeTYPE* enter_event_mode;
  fmi3ResetTYPE* reset;
  fmi3GetFloat64TYPE* get;
  fmi3SetFloat64TYPE* set;
  fmi3GetInt32TYPE* get_int32;
  fmi3GetFMUStateTYPE* get_state;
  fmi3SetFMUStateTYPE* set_state;
  fmi3FreeFMUStateTYPE* free_state;
  fmi3DoStepTYPE* do_step;
  fmi3EnterStepModeTYPE* enter_step_mode;
  fmi3TerminateTYPE* terminate;
  fmi3GetVersionTYPE* version;
} fmi3_api;

static void resolve3(fmi3_api* a, void* lib) {
  a->instantiate = (fmi3InstantiateCoSimulationTYPE*)symbol(lib, "fmi3InstantiateCoSimulation");
  a->instantiate_me = (fmi3InstantiateModelExchangeTYPE*)symbol(lib, "fmi3InstantiateModelExchange");
  a->free_instance = (fmi3FreeInstanceTYPE*)symbol(lib, "fmi3FreeInstance");
  a->enter_init = (fmi3EnterInitializationModeTYPE*)symbol(lib, "fmi3EnterInitializationMode");
  a->exit_init = (fmi3ExitInitializationModeTYPE*)symbol(lib, "fmi3ExitInitializationMode");
  a->enter_event_mode = (fmi3EnterEventModeTYPE*)symbol(lib, "fmi3EnterEventMode");
  a->reset = (fmi3ResetTYPE*)symbol(lib, "fmi3Reset");
  a->get = (fmi3GetFloat64TYPE*)symbol(lib, "fmi3GetFloat64");
  a->set = (fmi3SetFloat64TYPE*)symbol(lib, "fmi3SetFloat64");
  a->get_int32 = (fmi3GetInt32TYPE*)symbol(lib, "fmi3GetInt32");
  a->get_state = (fmi3GetFMUStateTYPE*)symbol(lib, "fmi3GetFMUState");
  a->set_state = (fmi3SetFMUStateTYPE*)symbol(lib, "fmi3SetFMUState");
  a->free_state = (fmi3FreeFMUStateTYPE*)symbol(lib, "fmi3FreeFMUState");
  a->do_step = (fmi3DoStepTYPE*)symbol(lib, "fmi3DoStep");
  a->enter_step_mode = (fmi3EnterStepModeTYPE*)symbol(lib, "fmi3EnterStepMode");
  a->terminate = (fmi3TerminateTYPE*)symbol(lib, "fmi3Terminate");
  a->version = (fmi3GetVersionTYPE*)symbol(lib, "fmi3GetVersion");
}

/* ---- The scenario ---- */
typedef struct scenario {
  double p[FMU_NP];
  double x0[FMU_NX];
  int pulse_input; /* -1: no pulse */
  double amplitude, start, duration;
  double t_end;
  int n_samples;
  double *t, *roll, *steer_rate; /* the CVODE reference, if read */
} scenario;

static double pulse_at(const scenario* sc, double t) {
  return (sc->pulse_input >= 0 && t >= sc->start && t < sc->start + sc->duration) ? sc->amplitude : 0.0;
}

static void inputs_at(const scenario* sc, double t, double* in) {
  for (int i = 0; i < FMU_NINPUTS_ALLOC; ++i) in[i] = 0.0;
  if (sc->pulse_input >= 0) in[sc->pulse_input] = pulse_at(sc, t);
}

static int read_reference(scenario* sc, const char* path) {
  FILE* f = fopen(path, "r");
  if (!f) return 0;
  char word[16];
  int ok = 1, cap = 0;
  while (ok && fscanf(f, "%15s", word) == 1) {
    if (!strcmp(word, "p")) {
      for (int i = 0; i < FMU_NP; ++i) ok &= fscanf(f, "%lf", &sc->p[i]) == 1;
    } else if (!strcmp(word, "x0")) {
      for (int i = 0; i < FMU_NX; ++i) ok &= fscanf(f, "%lf", &sc->x0[i]) == 1;
    } else if (!strcmp(word, "pulse")) {
      ok &= fscanf(f, "%d %lf %lf %lf", &sc->pulse_input, &sc->amplitude, &sc->start, &sc->duration) == 4;
    } else if (!strcmp(word, "sample")) {
      if (sc->n_samples == cap) {
        cap = cap ? 2 * cap : 4096;
        sc->t = (double*)realloc(sc->t, (size_t)cap * sizeof(double));
        sc->roll = (double*)realloc(sc->roll, (size_t)cap * sizeof(double));
        sc->steer_rate = (double*)realloc(sc->steer_rate, (size_t)cap * sizeof(double));
      }
      ok &= fscanf(f, "%lf %lf %lf", &sc->t[sc->n_samples], &sc->roll[sc->n_samples],
                   &sc->steer_rate[sc->n_samples]) == 3;
      ++sc->n_samples;
    } else {
      ok = 0;
    }
  }
  fclose(f);
  if (ok && sc->n_samples > 0) sc->t_end = sc->t[sc->n_samples - 1];
  return ok;
}

/* The native stepper over the scenario with inputs held over windows of H (evaluated at the
 * window's midpoint), h = H / substeps: the states after every window into xs. */
static int native_run(const scenario* sc, double H, int substeps, int windows, double* xs) {
  fmu_stepper st;
  fmu_stepper_init(&st, sc->p);
  if (fmu_stepper_reset(&st, 0.0, sc->x0) != 0) return 0;
  double in[FMU_NINPUTS_ALLOC];
  for (int k = 0; k < windows; ++k) {
    inputs_at(sc, st.t + 0.5 * H, in);
    for (int s = 0; s < substeps; ++s)
      if (fmu_stepper_step(&st, H / substeps, in) != 0) return 0;
    memcpy(xs + (size_t)k * FMU_NX, st.x, sizeof st.x);
  }
  return 1;
}

static double max_abs_diff(const double* a, const double* b, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) {
    const double d = fabs(a[i] - b[i]);
    if (!(d <= m)) m = d; /* NaN shows */
  }
  return m;
}

typedef struct vrs {
  unsigned p[FMU_NP], in[FMU_NINPUTS_ALLOC], x[FMU_NX], roll, steer_rate, substep, head_f[3], head_w[3];
  int has_roll, has_head;
} vrs;

/* Value references by name, from modelDescription.xml; checked against the glue's numbering. */
static void find_vrs(const char* xml, vrs* v) {
  char name[256];
  for (int i = 0; i < FMU_NP; ++i) v->p[i] = (unsigned)xml_vr(xml, fmu_p_names[i]);
  for (int i = 0; i < FMU_NINPUTS; ++i) v->in[i] = (unsigned)xml_vr(xml, fmu_inputs_names[i]);
  for (int i = 0; i < FMU_NX; ++i) {
    const char* n = i < FMU_NQ ? fmu_q_names[i] : i < FMU_NQ + FMU_NU ? fmu_u_names[i - FMU_NQ]
                                                                      : fmu_z_names[i - FMU_NQ - FMU_NU];
    snprintf(name, sizeof name, "%s.%s", i < FMU_NQ ? "q" : i < FMU_NQ + FMU_NU ? "u" : "z", n);
    const long r = xml_vr(xml, name);
    CHECK(r == (long)(FMU_VR_STATE + i), "state %s: value reference %ld in the XML, %d in the glue", name, r,
          FMU_VR_STATE + i);
    v->x[i] = (unsigned)r;
  }
  for (int i = 0; i < FMU_NP; ++i)
    CHECK(v->p[i] == (unsigned)(FMU_VR_P + i), "parameter %s: value reference %u in the XML", fmu_p_names[i],
          v->p[i]);
  for (int i = 0; i < FMU_NINPUTS; ++i)
    CHECK(v->in[i] == (unsigned)(FMU_VR_INPUT + i), "input %s: value reference %u", fmu_inputs_names[i], v->in[i]);
  v->substep = (unsigned)xml_vr(xml, "fmu_substep");
  CHECK(v->substep == FMU_VR_SUBSTEP, "fmu_substep: value reference %u", v->substep);
  const long roll = xml_vr(xml, "roll"), rate = xml_vr(xml, "steer_rate");
  v->has_roll = roll >= 0 && rate >= 0;
  v->roll = (unsigned)roll;
  v->steer_rate = (unsigned)rate;
  const char* f[3] = {"head_fx", "head_fy", "head_fz"};
  const char* w[3] = {"head_wx", "head_wy", "head_wz"};
  v->has_head = 1;
  for (int i = 0; i < 3; ++i) {
    const long a = xml_vr(xml, f[i]), b = xml_vr(xml, w[i]);
    v->has_head &= a >= 0 && b >= 0;
    v->head_f[i] = (unsigned)a;
    v->head_w[i] = (unsigned)b;
  }
  CHECK(v->has_head == (FMU_NHEAD > 0), "head motion outputs in the XML: %d, in the glue: %d", v->has_head,
        FMU_NHEAD);
}

/* An FMI 2.0 instance set up for the scenario: parameters, start state, in Step Mode (CS) or
 * Continuous-Time Mode (ME). */
static fmi2Component start2(const fmi2_api* a, const fmu_files* fl, const vrs* v, const scenario* sc, fmi2Type type,
                            double substep) {
  fmi2Component c = a->instantiate("host", type, fl->token, "file:///nowhere", &callbacks2, fmi2False, fmi2False);
  if (!c) return NULL;
  /* Parameters baked into the kernels are constants: a host does not set them. */
  int ok = !FMU_PARAMETERS_SETTABLE || a->set_real(c, v->p, FMU_NP, sc->p) == fmi2OK;
  ok &= a->set_real(c, v->x, FMU_NX, sc->x0) == fmi2OK;
  ok &= a->set_real(c, &v->substep, 1, &substep) == fmi2OK;
  ok &= a->setup_experiment(c, fmi2False, 0.0, 0.0, fmi2True, sc->t_end) == fmi2OK;
  ok &= a->enter_init(c) == fmi2OK;
  ok &= a->exit_init(c) == fmi2OK;
  if (type == fmi2ModelExchange) {
    fmi2EventInfo info;
    ok &= a->new_discrete_states(c, &info) == fmi2OK;
    ok &= a->enter_continuous(c) == fmi2OK;
  }
  if (!ok) {
    a->free_instance(c);
    return NULL;
  }
  return c;
}

/* Co-Simulation over the scenario in windows of H: states after every window into xs, the
 * roll error against CVODE at the reference samples into *roll_error. */
static int cs2_run(const fmi2_api* a, fmi2Component c, const vrs* v, const scenario* sc, double H, int windows,
                   double* xs, double* roll_error) {
  double in[FMU_NINPUTS_ALLOC], t = 0.0;
  int sample = 0;
  *roll_error = 0.0;
  for (int k = 0; k < windows; ++k) {
    inputs_at(sc, t + 0.5 * H, in);
    if (FMU_NINPUTS > 0 && a->set_real(c, v->in, FMU_NINPUTS, in) != fmi2OK) return 0;
    if (a->do_step(c, t, H, fmi2True) != fmi2OK) return 0;
    t = (k + 1) * H;
    if (a->get_real(c, v->x, FMU_NX, xs + (size_t)k * FMU_NX) != fmi2OK) return 0;
    while (sample < sc->n_samples && sc->t[sample] < t - 1e-9) ++sample;
    if (v->has_roll && sample < sc->n_samples && fabs(sc->t[sample] - t) < 1e-9) {
      double roll;
      if (a->get_real(c, &v->roll, 1, &roll) != fmi2OK) return 0;
      const double e = fabs(roll - sc->roll[sample]);
      if (!(e <= *roll_error)) *roll_error = e;
    }
  }
  return 1;
}

static double peak_roll(const scenario* sc) {
  double m = 0;
  for (int k = 0; k < sc->n_samples; ++k)
    if (fabs(sc->roll[k]) > m) m = fabs(sc->roll[k]);
  return m;
}

/* The ModelStructure's dependencies (FMI 2.0, 1-based indices) against the FMU itself: at the
 * start state, each state and input not listed for an output or derivative is perturbed, and
 * that unknown must not change at all. */
static void check_dependencies(const fmi2_api* a, fmi2Component c, const char* xml) {
  const char* ms = strstr(xml, "<ModelStructure>");
  const char* end = ms ? strstr(ms, "<InitialUnknowns>") : NULL;
  CHECK(ms && end, "no ModelStructure");
  if (!ms || !end) return;
  double x[FMU_NX], in[FMU_NINPUTS_ALLOC] = {0};
  unsigned vr_in[FMU_NINPUTS_ALLOC];
  for (int i = 0; i < FMU_NINPUTS_ALLOC; ++i) vr_in[i] = (unsigned)(FMU_VR_INPUT + i);
  a->get_states(c, x, FMU_NX);
  if (FMU_NINPUTS > 0) a->get_real(c, vr_in, FMU_NINPUTS, in);
  int unknowns = 0, checked = 0;
  for (const char* u = strstr(ms, "<Unknown "); u && u < end; u = strstr(u + 1, "<Unknown ")) {
    char idx[16], deps[4096];
    if (!xml_attribute(u, "index", idx, sizeof idx)) continue;
    const char* close = strchr(u, '>');
    if (!xml_attribute(u, "dependencies", deps, sizeof deps) || strstr(u, "dependencies=") > close) continue;
    const unsigned vr = (unsigned)strtol(idx, NULL, 10) - 1;
    int listed[FMU_VR_END] = {0};
    for (char* p = deps; *p;) {
      char* q;
      const long k = strtol(p, &q, 10);
      if (q == p) break;
      if (k >= 1 && k <= FMU_VR_END) listed[k - 1] = 1;
      p = q;
    }
    double y0;
    a->set_states(c, x, FMU_NX);
    a->get_real(c, &vr, 1, &y0);
    ++unknowns;
    for (int j = 0; j < FMU_NX + FMU_NINPUTS; ++j) {
      const unsigned known = j < FMU_NX ? (unsigned)(FMU_VR_STATE + j) : (unsigned)(FMU_VR_INPUT + j - FMU_NX);
      if (listed[known]) continue;
      double xp[FMU_NX], inp[FMU_NINPUTS_ALLOC], y1;
      memcpy(xp, x, sizeof xp);
      memcpy(inp, in, sizeof inp);
      if (j < FMU_NX) xp[j] += 1e-3 * (1.0 + fabs(xp[j]));
      else inp[j - FMU_NX] += 1.0;
      a->set_states(c, xp, FMU_NX);
      if (FMU_NINPUTS > 0) a->set_real(c, vr_in, FMU_NINPUTS, inp);
      a->get_real(c, &vr, 1, &y1);
      ++checked;
      CHECK(y1 == y0, "value reference %u changes with the unlisted known %u (%.17g to %.17g)", vr, known, y0, y1);
    }
    a->set_states(c, x, FMU_NX);
    if (FMU_NINPUTS > 0) a->set_real(c, vr_in, FMU_NINPUTS, in);
  }
  printf("FMI 2.0 ME: the ModelStructure's dependencies of %d outputs and derivatives hold (%d unlisted "
         "states and inputs perturbed, none changed its unknown)\n", unknowns, checked);
  CHECK(unknowns == FMU_NOUTPUTS + FMU_NHEAD + FMU_NX, "%d unknowns with dependencies", unknowns);
}

static int run_checks(const char* dir2, const char* dir3, const char* reference) {
  fmu_files f2 = {0}, f3 = {0};
  if (!load(&f2, dir2, 2) || !load(&f3, dir3, 3)) return 1;
  fmi2_api a2;
  fmi3_api a3;
  resolve2(&a2, f2.library);
  resolve3(&a3, f3.library);
  if (failures) return 1;
  CHECK(!strcmp(a2.version(), "2.0") && !strcmp(a2.types_platform(), "default"), "fmi2GetVersion %s",
        a2.version());
  CHECK(!strcmp(a3.version(), "3.0"), "fmi3GetVersion %s", a3.version());
  vrs v2, v3;
  find_vrs(f2.xml, &v2);
  find_vrs(f3.xml, &v3);

  scenario sc;
  memset(&sc, 0, sizeof sc);
  sc.pulse_input = -1;
  memcpy(sc.p, fmu_p_defaults, sizeof sc.p);
  {
    fmu_stepper st;
    fmu_stepper_init(&st, NULL);
    memcpy(sc.x0, st.x, sizeof sc.x0);
  }
  sc.t_end = 1.0;
  /* Without a reference (the single wheel): rolling forward at 2 m/s, spinning to match
   * (radius 0.3 m), and falling sideways at 0.5 rad/s, so that every state moves. */
  for (int i = 0; i < FMU_NU; ++i) {
    if (!strcmp(fmu_u_names[i], "vx")) sc.x0[FMU_NQ + i] = 2.0;
    if (!strcmp(fmu_u_names[i], "wy")) sc.x0[FMU_NQ + i] = 2.0 / 0.3;
    if (!strcmp(fmu_u_names[i], "wx")) sc.x0[FMU_NQ + i] = 0.5;
  }
  if (reference && !read_reference(&sc, reference)) {
    fprintf(stderr, "cannot read the reference %s\n", reference);
    return 1;
  }
  const double h = 1e-3;
  const int n = (int)lround(sc.t_end / h);
  double* native = (double*)malloc(sizeof(double) * FMU_NX * (size_t)n);
  double* fmu = (double*)malloc(sizeof(double) * FMU_NX * (size_t)n);
  CHECK(native_run(&sc, h, 1, n, native), "the native stepper failed");

  /* 1. FMI 2.0 Co-Simulation, 1 ms communication steps, against the native stepper. */
  double roll_error = 0, d;
  fmi2Component c = start2(&a2, &f2, &v2, &sc, fmi2CoSimulation, 1e-3);
  CHECK(c != NULL, "FMI 2.0 CS set-up failed");
  if (c) {
    CHECK(cs2_run(&a2, c, &v2, &sc, h, n, fmu, &roll_error), "FMI 2.0 CS run failed: %s", last_message);
    d = max_abs_diff(native, fmu, FMU_NX * n);
    printf("FMI 2.0 CS, 1 ms steps, %d steps: largest state difference from the native C stepper %.3g\n", n, d);
    CHECK(d == 0.0, "FMI 2.0 CS differs from the native stepper by %.3g", d);
#ifdef fmu_stepper_head_cues
    {
      /* The head cueing outputs after the last step: the native stepper's head_cues at the same
       * state and inputs, bit for bit (the same kernels in the same order). */
      fmu_stepper st;
      double in[FMU_NINPUTS_ALLOC], native_cues[FMU_NHEAD], fmu_cues[FMU_NHEAD];
      unsigned vr[FMU_NHEAD];
      fmu_stepper_init(&st, sc.p);
      st.t = n * h;
      memcpy(st.x, native + (size_t)(n - 1) * FMU_NX, sizeof st.x);
      inputs_at(&sc, (n - 1) * h + 0.5 * h, in);
      CHECK(fmu_stepper_head_cues(&st, in, native_cues) == 0, "native head cues");
      for (int i = 0; i < FMU_NHEAD; ++i) vr[i] = (unsigned)(FMU_VR_HEAD + i);
      CHECK(a2.get_real(c, vr, FMU_NHEAD, fmu_cues) == fmi2OK, "fmi2GetReal of the head cues");
      d = max_abs_diff(native_cues, fmu_cues, FMU_NHEAD);
      printf("FMI 2.0 CS: the %d head cueing outputs after the last step differ from the native stepper's by %.3g "
             "(specific force %.6g, %.6g, %.6g m/s^2)\n",
             FMU_NHEAD, d, fmu_cues[0], fmu_cues[1], fmu_cues[2]);
      CHECK(d == 0.0, "head cues differ from the native stepper's by %.3g", d);
    }
#endif
    if (sc.n_samples > 0) {
      const double peak = peak_roll(&sc);
      printf("FMI 2.0 CS, 1 ms: roll error against CVODE (rtol 1e-11) %.3g = %.3g of the peak roll %.4g rad\n",
             roll_error, roll_error / peak, peak);
      /* The README's accuracy of the 1 kHz ROS2 step on this case: 1.2e-4 of the peak roll. */
      CHECK(roll_error < 1.2e-4 * peak, "roll error %.3g of the peak", roll_error / peak);
    }
    /* Rollback: from t = 0.5 s, 100 steps, back, the same 100 steps again: the same bits. */
    if (n >= 600) {
      fmi2FMUstate saved = NULL;
      fmi2Component r = start2(&a2, &f2, &v2, &sc, fmi2CoSimulation, 1e-3);
      double* first = (double*)malloc(sizeof(double) * FMU_NX * 100);
      double* second = (double*)malloc(sizeof(double) * FMU_NX * 100);
      double ignore;
      scenario late = sc;
      late.n_samples = 0;
      CHECK(r && cs2_run(&a2, r, &v2, &late, h, 500, fmu, &ignore), "run to 0.5 s");
      CHECK(a2.get_state(r, &saved) == fmi2OK && saved, "fmi2GetFMUstate");
      for (int k = 0; k < 100; ++k) {
        double in[FMU_NINPUTS_ALLOC];
        inputs_at(&sc, 0.5 + (k + 0.5) * h, in);
        if (FMU_NINPUTS > 0) a2.set_real(r, v2.in, FMU_NINPUTS, in);
        CHECK(a2.do_step(r, 0.5 + k * h, h, fmi2False) == fmi2OK, "step");
        a2.get_real(r, v2.x, FMU_NX, first + (size_t)k * FMU_NX);
      }
      CHECK(a2.set_state(r, saved) == fmi2OK, "fmi2SetFMUstate");
      for (int k = 0; k < 100; ++k) {
        double in[FMU_NINPUTS_ALLOC];
        inputs_at(&sc, 0.5 + (k + 0.5) * h, in);
        if (FMU_NINPUTS > 0) a2.set_real(r, v2.in, FMU_NINPUTS, in);
        CHECK(a2.do_step(r, 0.5 + k * h, h, fmi2False) == fmi2OK, "step after the rollback");
        a2.get_real(r, v2.x, FMU_NX, second + (size_t)k * FMU_NX);
      }
      d = max_abs_diff(first, second, FMU_NX * 100);
      printf("FMI 2.0 CS rollback: 100 steps repeated after fmi2SetFMUstate differ by %.3g\n", d);
      CHECK(d == 0.0, "the steps after the rollback differ by %.3g", d);
      d = max_abs_diff(second, native + (size_t)500 * FMU_NX, FMU_NX * 100);
      CHECK(d == 0.0, "the steps after the rollback differ from the native stepper by %.3g", d);
      CHECK(a2.free_state(r, &saved) == fmi2OK && saved == NULL, "fmi2FreeFMUstate");
      a2.free_instance(r);
      free(first);
      free(second);
    }
    a2.terminate(c);
    a2.free_instance(c);
  }

  /* 1b. Tunable parameters set with fmi2SetReal in Step Mode take effect at the next step
   * exactly as in a native stepper initialised with them (the kernels' parameter terms follow
   * the parameters): after 100 steps every tunable parameter is changed by 1 %, then 100 more
   * steps against a fresh stepper with the changed parameters from the state after step 100,
   * bit for bit; and the change does change the steps. */
  if (FMU_PARAMETERS_SETTABLE && n >= 200) {
    const unsigned char tun[FMU_NP] = FMU_P_TUNABLE_INIT;
    int ntun = 0;
    for (int i = 0; i < FMU_NP; ++i) ntun += tun[i] != 0;
    scenario quiet = sc;
    quiet.n_samples = 0;
    double ignore;
    fmu_stepper before;
    fmu_stepper_init(&before, sc.p);
    CHECK(fmu_stepper_reset(&before, 0.0, sc.x0) == 0, "native reset");
    for (int k = 0; k < 100; ++k) {
      double in[FMU_NINPUTS_ALLOC];
      inputs_at(&sc, k * h + 0.5 * h, in);
      CHECK(fmu_stepper_step(&before, h, in) == 0, "native step %d", k);
    }
    c = start2(&a2, &f2, &v2, &sc, fmi2CoSimulation, 1e-3);
    CHECK(c && cs2_run(&a2, c, &v2, &quiet, h, 100, fmu, &ignore), "FMI 2.0 CS, 100 steps before the change");
    CHECK(max_abs_diff(fmu + (size_t)99 * FMU_NX, before.x, FMU_NX) == 0.0, "the state after 100 steps");
    if (c && ntun > 0) {
      double p1[FMU_NP];
      memcpy(p1, sc.p, sizeof p1);
      for (int i = 0; i < FMU_NP; ++i)
        if (tun[i]) {
          const unsigned vr = FMU_VR_P + i;
          p1[i] = p1[i] != 0.0 ? 1.01 * p1[i] : 1e-3;
          CHECK(a2.set_real(c, &vr, 1, &p1[i]) == fmi2OK, "fmi2SetReal of the tunable %s", fmu_p_names[i]);
        }
      fmu_stepper fresh = before, unchanged = before;
      fmu_stepper_init(&fresh, p1);
      fresh.t = before.t;
      memcpy(fresh.x, before.x, sizeof fresh.x);
      double worst = 0.0, change = 0.0, xf[FMU_NX];
      for (int k = 100; k < 200; ++k) {
        double in[FMU_NINPUTS_ALLOC];
        inputs_at(&sc, k * h + 0.5 * h, in);
        if (FMU_NINPUTS > 0) a2.set_real(c, v2.in, FMU_NINPUTS, in);
        CHECK(a2.do_step(c, k * h, h, fmi2True) == fmi2OK, "FMI 2.0 CS step %d after the change", k);
        a2.get_real(c, v2.x, FMU_NX, xf);
        CHECK(fmu_stepper_step(&fresh, h, in) == 0 && fmu_stepper_step(&unchanged, h, in) == 0, "native step %d", k);
        worst = fmax(worst, max_abs_diff(xf, fresh.x, FMU_NX));
        change = fmax(change, max_abs_diff(fresh.x, unchanged.x, FMU_NX));
      }
      printf("FMI 2.0 CS, %d tunable parameters changed by 1 %% in Step Mode: 100 steps differ from a fresh native "
             "stepper with them by %.3g (from the unchanged parameters by %.3g)\n",
             ntun, worst, change);
      CHECK(worst == 0.0, "steps after fmi2SetReal of the tunable parameters differ from a fresh stepper by %.3g",
            worst);
      CHECK(change > 0.0, "changing the tunable parameters changed nothing");
    }
    if (c) a2.free_instance(c);
  }

  /* 2. Communication steps of 10 ms taken as 10 substeps of 1 ms: the native stepper with
   * the same inputs held over each 10 ms, to round-off (h = 10 ms / 10 may differ from 1 ms
   * in its last bit). */
  {
    const int windows = n / 10;
    double* nat10 = (double*)malloc(sizeof(double) * FMU_NX * (size_t)windows);
    double* fmu10 = (double*)malloc(sizeof(double) * FMU_NX * (size_t)windows);
    scenario quiet = sc;
    quiet.n_samples = 0;
    CHECK(native_run(&sc, 10 * h, 10, windows, nat10), "native, 10 substeps");
    c = start2(&a2, &f2, &v2, &sc, fmi2CoSimulation, 1e-3);
    CHECK(c && cs2_run(&a2, c, &v2, &quiet, 10 * h, windows, fmu10, &roll_error), "FMI 2.0 CS, 10 ms steps");
    double scale = 0;
    for (int i = 0; i < FMU_NX * windows; ++i) scale = fmax(scale, fabs(nat10[i]));
    d = max_abs_diff(nat10, fmu10, FMU_NX * windows);
    printf("FMI 2.0 CS, 10 ms steps of 10 substeps: largest state difference %.3g (largest state %.3g)\n", d,
           scale);
    CHECK(d <= 1e-12 * scale, "10 ms communication steps differ by %.3g", d);
    if (c) a2.free_instance(c);
    free(nat10);
    free(fmu10);
  }

  /* 3. FMI 3.0 Co-Simulation, 1 ms steps, against the native stepper. */
  {
    fmi3Instance i3 = a3.instantiate("host3", f3.token, NULL, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                     NULL, logger3, NULL);
    CHECK(i3 != NULL, "fmi3InstantiateCoSimulation");
    if (i3) {
      const double sub = 1e-3;
      int ok = !FMU_PARAMETERS_SETTABLE || a3.set(i3, v3.p, FMU_NP, sc.p, FMU_NP) == fmi3OK;
      ok &= a3.set(i3, v3.x, FMU_NX, sc.x0, FMU_NX) == fmi3OK;
      ok &= a3.set(i3, &v3.substep, 1, &sub, 1) == fmi3OK;
      ok &= a3.enter_init(i3, fmi3False, 0.0, 0.0, fmi3True, sc.t_end) == fmi3OK;
      ok &= a3.exit_init(i3) == fmi3OK;
      ok &= a3.enter_step_mode(i3) == fmi3OK;
      CHECK(ok, "FMI 3.0 set-up: %s", last_message);
      fmi3FMUState saved = NULL;
      for (int k = 0; k < n && ok; ++k) {
        double in[FMU_NINPUTS_ALLOC];
        inputs_at(&sc, k * h + 0.5 * h, in);
        if (FMU_NINPUTS > 0) ok &= a3.set(i3, v3.in, FMU_NINPUTS, in, FMU_NINPUTS) == fmi3OK;
        fmi3Boolean event, terminate, early;
        fmi3Float64 last;
        ok &= a3.do_step(i3, k * h, h, fmi3True, &event, &terminate, &early, &last) == fmi3OK;
        ok &= a3.get(i3, v3.x, FMU_NX, fmu + (size_t)k * FMU_NX, FMU_NX) == fmi3OK;
        if (k == n / 2) ok &= a3.get_state(i3, &saved) == fmi3OK;
      }
      CHECK(ok, "FMI 3.0 CS run: %s", last_message);
      d = max_abs_diff(native, fmu, FMU_NX * n);
      printf("FMI 3.0 CS, 1 ms steps: largest state difference from the native C stepper %.3g\n", d);
      CHECK(d == 0.0, "FMI 3.0 CS differs from the native stepper by %.3g", d);
      /* Rollback to the middle, then the second half again. */
      CHECK(a3.set_state(i3, saved) == fmi3OK, "fmi3SetFMUState");
      double x[FMU_NX];
      for (int k = n / 2 + 1; k < n && ok; ++k) {
        double in[FMU_NINPUTS_ALLOC];
        inputs_at(&sc, k * h + 0.5 * h, in);
        if (FMU_NINPUTS > 0) ok &= a3.set(i3, v3.in, FMU_NINPUTS, in, FMU_NINPUTS) == fmi3OK;
        fmi3Boolean event, terminate, early;
        fmi3Float64 last;
        ok &= a3.do_step(i3, k * h, h, fmi3True, &event, &terminate, &early, &last) == fmi3OK;
      }
      ok &= a3.get(i3, v3.x, FMU_NX, x, FMU_NX) == fmi3OK;
      d = max_abs_diff(x, native + (size_t)(n - 1) * FMU_NX, FMU_NX);
      printf("FMI 3.0 CS rollback to t = %g s and the second half again: final state differs by %.3g\n",
             (n / 2 + 1) * h, d);
      CHECK(ok && d == 0.0, "FMI 3.0 rollback: %.3g", d);
      CHECK(a3.free_state(i3, &saved) == fmi3OK && !saved, "fmi3FreeFMUState");
      CHECK(a3.terminate(i3) == fmi3OK, "fmi3Terminate");
      a3.free_instance(i3);
    }
  }

  /* 4. FMI 2.0 Model Exchange: the derivatives are the native right-hand side, and the host's
   * classical Runge-Kutta (4th order) at 0.1 ms follows CVODE. */
  {
    c = start2(&a2, &f2, &v2, &sc, fmi2ModelExchange, 1e-3);
    CHECK(c != NULL, "FMI 2.0 ME set-up: %s", last_message);
    if (c) {
      fmu_stepper st;
      fmu_stepper_init(&st, sc.p);
      double in[FMU_NINPUTS_ALLOC], xdot_native[FMU_NX], xdot[FMU_NX], x[FMU_NX];
      inputs_at(&sc, 0.0, in);
      CHECK(a2.get_states(c, x, FMU_NX) == fmi2OK, "fmi2GetContinuousStates");
      CHECK(fmu_stepper_rates(&st, 0.0, x, in, xdot_native) == 0, "native rates");
      CHECK(a2.get_derivatives(c, xdot, FMU_NX) == fmi2OK, "fmi2GetDerivatives");
      d = max_abs_diff(xdot, xdot_native, FMU_NX);
      printf("FMI 2.0 ME: derivatives at the start differ from the native right-hand side by %.3g\n", d);
      CHECK(d == 0.0, "ME derivatives differ by %.3g", d);
      check_dependencies(&a2, c, f2.xml);
      if (v2.has_head && sc.n_samples > 0) {
        /* Upright straight running (the reference's start; without a reference the start is the
         * generic moving state above, no steady state): the head feels gravity only (specific
         * force of size g, upwards), and turns not. */
        double fh[3], wh[3];
        CHECK(a2.get_real(c, v2.head_f, 3, fh) == fmi2OK && a2.get_real(c, v2.head_w, 3, wh) == fmi2OK,
              "head motion");
        double g = 0;
        for (int i = 0; i < FMU_NP; ++i)
          if (!strcmp(fmu_p_names[i], "g")) g = sc.p[i];
        const double fn = sqrt(fh[0] * fh[0] + fh[1] * fh[1] + fh[2] * fh[2]);
        printf("FMI 2.0 ME: head specific force (%.6g, %.6g, %.6g) m/s^2, |f| - g = %.3g; angular velocity "
               "(%.3g, %.3g, %.3g) rad/s\n",
               fh[0], fh[1], fh[2], fn - g, wh[0], wh[1], wh[2]);
        CHECK(fabs(fn - g) < 1e-9 && fh[2] > 0.99 * g, "head specific force %.17g against g = %.17g", fn, g);
        CHECK(fabs(wh[0]) + fabs(wh[1]) + fabs(wh[2]) < 1e-12, "head angular velocity at steady state");
      }
      if (sc.n_samples > 0) {
        const double hm = 1e-4;
        const long steps = lround(sc.t_end / hm);
        double k1[FMU_NX], k2[FMU_NX], k3[FMU_NX], k4[FMU_NX], xs[FMU_NX];
        double err = 0;
        int sample = 0, ok = 1;
        fmi2Boolean enter_event, terminate;
        /* The right-hand side through the FMU at (t, x). */
#define RATES(t_, x_, k_)                                                                        \
  ok &= a2.set_time(c, (t_)) == fmi2OK && a2.set_states(c, (x_), FMU_NX) == fmi2OK &&            \
        a2.get_derivatives(c, (k_), FMU_NX) == fmi2OK
        for (long s = 0; s < steps && ok; ++s) {
          const double t = s * hm;
          /* Inputs held over the step (the pulse edges fall on step boundaries). */
          inputs_at(&sc, t + 0.5 * hm, in);
          ok &= a2.set_real(c, v2.in, FMU_NINPUTS, in) == fmi2OK;
          RATES(t, x, k1);
          for (int i = 0; i < FMU_NX; ++i) xs[i] = x[i] + 0.5 * hm * k1[i];
          RATES(t + 0.5 * hm, xs, k2);
          for (int i = 0; i < FMU_NX; ++i) xs[i] = x[i] + 0.5 * hm * k2[i];
          RATES(t + 0.5 * hm, xs, k3);
          for (int i = 0; i < FMU_NX; ++i) xs[i] = x[i] + hm * k3[i];
          RATES(t + hm, xs, k4);
          for (int i = 0; i < FMU_NX; ++i) x[i] += hm / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
          ok &= a2.set_time(c, (s + 1) * hm) == fmi2OK && a2.set_states(c, x, FMU_NX) == fmi2OK;
          ok &= a2.completed_step(c, fmi2True, &enter_event, &terminate) == fmi2OK;
          const double tn = (s + 1) * hm;
          while (sample < sc.n_samples && sc.t[sample] < tn - 1e-9) ++sample;
          if (sample < sc.n_samples && fabs(sc.t[sample] - tn) < 1e-9) {
            double roll;
            ok &= a2.get_real(c, &v2.roll, 1, &roll) == fmi2OK;
            err = fmax(err, fabs(roll - sc.roll[sample]));
          }
        }
#undef RATES
        CHECK(ok, "FMI 2.0 ME run: %s", last_message);
        const double peak = peak_roll(&sc);
        printf("FMI 2.0 ME with the host's RK4 at 0.1 ms: roll error against CVODE %.3g = %.3g of the peak\n", err,
               err / peak);
        /* RK4 at 0.1 ms: an error of order (h omega)^4 with omega up to the 64 rad/s tyre
         * mode, far below CVODE's rtol 1e-11 times the state: 1e-8 of the peak allows
         * CVODE's own error. */
        CHECK(err < 1e-8 * peak, "ME roll error %.3g of the peak", err / peak);
      }
      a2.terminate(c);
      a2.free_instance(c);
    }
  }
  free(native);
  free(fmu);
  free(sc.t);
  free(sc.roll);
  free(sc.steer_rate);
  unload(&f2);
  unload(&f3);
  printf("%s: %d failure(s)\n", FMU_MODEL_IDENTIFIER, failures);
  return failures ? 1 : 0;
}

/* ---- Error paths: each wrong call returns an error status with a log message ---- */
static int cases = 0;
#define EXPECT_REFUSED(call, error_status, what)                                                        \
  do {                                                                                                  \
    const int before_ = n_messages;                                                                     \
    const int status_ = (int)(call);                                                                    \
    ++cases;                                                                                            \
    CHECK(status_ == (int)(error_status), "%s: status %d, expected %d", what, status_, (int)(error_status)); \
    CHECK(n_messages > before_, "%s: no log message", what);                                            \
    if (status_ == (int)(error_status) && n_messages > before_) printf("ok  %-58s %s\n", what, last_message); \
  } while (0)
#define EXPECT_NULL(call, what)                                                         \
  do {                                                                                  \
    const int before_ = n_messages;                                                     \
    void* p_ = (void*)(call);                                                           \
    ++cases;                                                                            \
    CHECK(p_ == NULL, "%s: an instance", what);                                         \
    CHECK(n_messages > before_, "%s: no log message", what);                            \
    if (!p_ && n_messages > before_) printf("ok  %-58s %s\n", what, last_message);      \
  } while (0)

static int error_checks(const char* dir2, const char* dir3) {
  fmu_files f2 = {0}, f3 = {0};
  if (!load(&f2, dir2, 2) || !load(&f3, dir3, 3)) return 1;
  fmi2_api a;
  fmi3_api b;
  resolve2(&a, f2.library);
  resolve3(&b, f3.library);
  if (failures) return 1;
  print_messages = 0;
  vrs v;
  find_vrs(f2.xml, &v);
  scenario sc;
  memset(&sc, 0, sizeof sc);
  memcpy(sc.p, fmu_p_defaults, sizeof sc.p);
  {
    fmu_stepper st;
    fmu_stepper_init(&st, NULL);
    memcpy(sc.x0, st.x, sizeof sc.x0);
  }
  sc.pulse_input = -1;
  sc.t_end = 1.0;
  const double nan = strtod("nan", NULL), inf = strtod("inf", NULL), one = 1.0;
  const unsigned bad_vr = FMU_VR_END + 7, out_vr = FMU_VR_OUTPUT, time_vr = FMU_VR_TIME;
  const unsigned fixed_vr = FMU_VR_P; /* the first parameter */
  fmi2Component c;

  /* Instantiation. */
  EXPECT_NULL(a.instantiate("host", fmi2CoSimulation, "{wrong}", NULL, &callbacks2, 0, 0), "fmi2Instantiate, wrong GUID");
  EXPECT_NULL(a.instantiate(NULL, fmi2CoSimulation, f2.token, NULL, &callbacks2, 0, 0), "fmi2Instantiate, NULL name");
  EXPECT_NULL(a.instantiate("host", (fmi2Type)7, f2.token, NULL, &callbacks2, 0, 0), "fmi2Instantiate, fmuType 7");
  ++cases;
  CHECK(a.instantiate("host", fmi2CoSimulation, f2.token, NULL, NULL, 0, 0) == NULL, "fmi2Instantiate, NULL callbacks");
  /* A NULL instance: an error, nobody to log to, no crash. */
  ++cases;
  CHECK(a.do_step(NULL, 0.0, 1e-3, 0) == fmi2Error && a.get_real(NULL, &out_vr, 1, (double*)&one) == fmi2Error &&
            a.set_real(NULL, &out_vr, 1, &one) == fmi2Error && a.enter_init(NULL) == fmi2Error,
        "NULL instance");
  a.free_instance(NULL);
  printf("ok  %-58s (fmi2Error; no logger to tell)\n", "fmi2 calls with a NULL instance");

  /* Arguments, before initialisation. */
  double value;
  c = a.instantiate("host", fmi2CoSimulation, f2.token, NULL, &callbacks2, 0, 0);
  EXPECT_REFUSED(a.set_real(c, NULL, 1, &one), fmi2Error, "fmi2SetReal, NULL value references");
  a.reset(c);
  EXPECT_REFUSED(a.set_real(c, &fixed_vr, 1, NULL), fmi2Error, "fmi2SetReal, NULL values");
  a.reset(c);
  EXPECT_REFUSED(a.set_real(c, &bad_vr, 1, &one), fmi2Error, "fmi2SetReal, value reference out of range");
  a.reset(c);
  EXPECT_REFUSED(a.set_real(c, &fixed_vr, 1, &nan), fmi2Error, "fmi2SetReal, NaN parameter");
  a.reset(c);
  EXPECT_REFUSED(a.set_real(c, &v.x[0], 1, &inf), fmi2Error, "fmi2SetReal, infinite start state");
  a.reset(c);
  EXPECT_REFUSED(a.set_real(c, &out_vr, 1, &one), fmi2Error, "fmi2SetReal on an output");
  a.reset(c);
  EXPECT_REFUSED(a.set_real(c, &time_vr, 1, &one), fmi2Error, "fmi2SetReal on time");
  a.reset(c);
  {
    const double zero = 0.0;
    EXPECT_REFUSED(a.set_real(c, &v.substep, 1, &zero), fmi2Error, "fmi2SetReal, fmu_substep = 0");
    a.reset(c);
  }
  EXPECT_REFUSED(a.setup_experiment(c, fmi2False, 0.0, nan, fmi2False, 0.0), fmi2Error,
                 "fmi2SetupExperiment, NaN start time");
  a.reset(c);
  EXPECT_REFUSED(a.setup_experiment(c, fmi2False, 0.0, 1.0, fmi2True, 0.5), fmi2Error,
                 "fmi2SetupExperiment, stop before start");
  a.reset(c);
  if (!FMU_PARAMETERS_SETTABLE) {
    EXPECT_REFUSED(a.set_real(c, &fixed_vr, 1, &one), fmi2Error, "fmi2SetReal on a baked parameter (constant)");
    a.reset(c);
  }
  EXPECT_REFUSED(a.get_real(c, &out_vr, 1, &value), fmi2Error, "fmi2GetReal before initialisation");
  a.reset(c);
  EXPECT_REFUSED(a.do_step(c, 0.0, 1e-3, 0), fmi2Error, "fmi2DoStep before initialisation");
  a.reset(c);
  EXPECT_REFUSED(a.exit_init(c), fmi2Error, "fmi2ExitInitializationMode without Enter");
  a.reset(c);
  EXPECT_REFUSED(a.set_time(c, 0.0), fmi2Error, "fmi2SetTime on a Co-Simulation instance");
  a.reset(c);
  {
    const fmi2String cats[1] = {"noSuchCategory"};
    EXPECT_REFUSED(a.set_debug_logging(c, fmi2True, 1, cats), fmi2Error, "fmi2SetDebugLogging, unknown category");
    a.reset(c);
  }
  {
    const int iv = 1;
    EXPECT_REFUSED(a.set_integer(c, &fixed_vr, 1, &iv), fmi2Error, "fmi2SetInteger (no Integer variables)");
    a.reset(c);
  }
  EXPECT_REFUSED(a.get_state(c, NULL), fmi2Error, "fmi2GetFMUstate, NULL pointer");
  a.reset(c);
  EXPECT_REFUSED(a.set_state(c, NULL), fmi2Error, "fmi2SetFMUstate, NULL state");
  a.reset(c);
  {
    unsigned garbage[64] = {0};
    EXPECT_REFUSED(a.set_state(c, garbage), fmi2Error, "fmi2SetFMUstate, not a state of this FMU");
    a.reset(c);
  }
  {
    size_t size;
    EXPECT_REFUSED(a.serialized_size(c, NULL, &size), fmi2Error, "fmi2SerializedFMUstateSize (not supported)");
    a.reset(c);
  }
  /* A quaternion of zero norm as the start state. */
  {
    const double zeros[4] = {0, 0, 0, 0};
    unsigned qvr[4];
    for (int i = 0; i < 4; ++i) qvr[i] = v.x[fmu_quaternions[0] + i]; /* scalar part, then x, y, z */
    int ok = a.set_real(c, qvr, 4, zeros) == fmi2OK && a.enter_init(c) == fmi2OK;
    CHECK(ok, "zero quaternion set-up");
    EXPECT_REFUSED(a.exit_init(c), fmi2Error, "fmi2ExitInitializationMode, zero quaternion");
  }
  /* In the failed mode: refused until reset. */
  EXPECT_REFUSED(a.enter_init(c), fmi2Error, "fmi2EnterInitializationMode after an error");
  CHECK(a.reset(c) == fmi2OK, "fmi2Reset after an error");
  a.free_instance(c);

  /* Wrong calls while stepping. */
  c = start2(&a, &f2, &v, &sc, fmi2CoSimulation, 1e-3);
  CHECK(c != NULL, "CS set-up");
#define RESTART()                                           \
  do {                                                      \
    a.free_instance(c);                                     \
    c = start2(&a, &f2, &v, &sc, fmi2CoSimulation, 1e-3);   \
  } while (0)
  EXPECT_REFUSED(a.enter_init(c), fmi2Error, "fmi2EnterInitializationMode twice");
  RESTART();
  EXPECT_REFUSED(a.set_real(c, &fixed_vr, 1, &one), fmi2Error, "fmi2SetReal, fixed parameter in Step Mode");
  RESTART();
  EXPECT_REFUSED(a.set_real(c, &v.x[0], 1, &one), fmi2Error, "fmi2SetReal, a state in Step Mode");
  RESTART();
  EXPECT_REFUSED(a.do_step(c, 0.0, 0.0, 0), fmi2Error, "fmi2DoStep, h = 0");
  RESTART();
  EXPECT_REFUSED(a.do_step(c, 0.0, -1e-3, 0), fmi2Error, "fmi2DoStep, h < 0");
  RESTART();
  EXPECT_REFUSED(a.do_step(c, 0.0, nan, 0), fmi2Error, "fmi2DoStep, h = NaN");
  RESTART();
  EXPECT_REFUSED(a.do_step(c, 0.25, 1e-3, 0), fmi2Error, "fmi2DoStep, wrong communication point");
  RESTART();
  EXPECT_REFUSED(a.do_step(c, 0.0, 1e9, 0), fmi2Error, "fmi2DoStep, too many substeps");
  RESTART();
  EXPECT_REFUSED(a.get_real(c, &bad_vr, 1, &value), fmi2Error, "fmi2GetReal, value reference out of range");
  RESTART();
  EXPECT_REFUSED(a.get_real(c, &out_vr, 1, NULL), fmi2Error, "fmi2GetReal, NULL values");
  RESTART();
  {
    double x[FMU_NX];
    EXPECT_REFUSED(a.get_states(c, x, FMU_NX), fmi2Error, "fmi2GetContinuousStates on Co-Simulation");
    RESTART();
  }
  if (FMU_NINPUTS > 0) {
    EXPECT_REFUSED(a.set_real(c, &v.in[0], 1, &nan), fmi2Error, "fmi2SetReal, NaN input");
    RESTART();
    EXPECT_REFUSED(a.set_real(c, &v.in[0], 1, &inf), fmi2Error, "fmi2SetReal, infinite input");
    RESTART();
    /* An input so large that the kernels overflow: the step fails, the state stays. */
    double x_before[FMU_NX], x_after[FMU_NX], last = -1;
    const double huge = 1e308;
    a.get_real(c, v.x, FMU_NX, x_before);
    CHECK(a.set_real(c, &v.in[0], 1, &huge) == fmi2OK, "a huge (finite) input");
    EXPECT_REFUSED(a.do_step(c, 0.0, 1e-3, 0), fmi2Error, "fmi2DoStep, the model overflows");
    CHECK(a.get_real(c, v.x, FMU_NX, x_after) == fmi2OK && max_abs_diff(x_before, x_after, FMU_NX) == 0.0,
          "the state after a failed step is the state before it");
    CHECK(a.get_real_status(c, fmi2LastSuccessfulTime, &last) == fmi2OK && last == 0.0,
          "fmi2LastSuccessfulTime after the failed step: %g", last);
    EXPECT_REFUSED(a.do_step(c, 0.0, 1e-3, 0), fmi2Error, "fmi2DoStep after a failed step");
    RESTART();
  }
  /* Tunable parameters and inputs may change while stepping (not an error). */
  {
    unsigned tunable_vr = bad_vr;
    const unsigned char tun[FMU_NP] = FMU_P_TUNABLE_INIT;
    for (int i = 0; i < FMU_NP; ++i)
      if (tun[i] && FMU_PARAMETERS_SETTABLE) {
        tunable_vr = FMU_VR_P + i;
        break;
      }
    if (tunable_vr != bad_vr) {
      double pv;
      a.get_real(c, &tunable_vr, 1, &pv);
      pv *= 1.01;
      ++cases;
      CHECK(a.set_real(c, &tunable_vr, 1, &pv) == fmi2OK && a.do_step(c, 0.0, 1e-3, 0) == fmi2OK,
            "a tunable parameter set in Step Mode");
      printf("ok  %-58s (accepted)\n", "fmi2SetReal, tunable parameter in Step Mode");
    }
  }
  a.free_instance(c);

  /* Model Exchange. */
  c = start2(&a, &f2, &v, &sc, fmi2ModelExchange, 1e-3);
  CHECK(c != NULL, "ME set-up");
#undef RESTART
#define RESTART()                                            \
  do {                                                       \
    a.free_instance(c);                                      \
    c = start2(&a, &f2, &v, &sc, fmi2ModelExchange, 1e-3);   \
  } while (0)
  {
    double x[FMU_NX], dx[FMU_NX];
    EXPECT_REFUSED(a.do_step(c, 0.0, 1e-3, 0), fmi2Error, "fmi2DoStep on Model Exchange");
    RESTART();
    a.get_states(c, x, FMU_NX);
    EXPECT_REFUSED(a.set_states(c, x, FMU_NX - 1), fmi2Error, "fmi2SetContinuousStates, wrong nx");
    RESTART();
    EXPECT_REFUSED(a.set_states(c, NULL, FMU_NX), fmi2Error, "fmi2SetContinuousStates, NULL");
    RESTART();
    a.get_states(c, x, FMU_NX);
    x[FMU_NQ] = nan;
    EXPECT_REFUSED(a.set_states(c, x, FMU_NX), fmi2Error, "fmi2SetContinuousStates, NaN state");
    RESTART();
    EXPECT_REFUSED(a.get_derivatives(c, dx, FMU_NX + 1), fmi2Error, "fmi2GetDerivatives, wrong nx");
    RESTART();
    EXPECT_REFUSED(a.set_time(c, inf), fmi2Error, "fmi2SetTime, infinite time");
    RESTART();
    EXPECT_REFUSED(a.new_discrete_states(c, NULL), fmi2Error, "fmi2NewDiscreteStates in Continuous-Time Mode");
    RESTART();
    fmi2Boolean e;
    EXPECT_REFUSED(a.completed_step(c, fmi2True, &e, NULL), fmi2Error, "fmi2CompletedIntegratorStep, NULL flag");
    RESTART();
    EXPECT_REFUSED(a.set_real(c, &fixed_vr, 1, &one), fmi2Error, "fmi2SetReal, parameter in Continuous-Time Mode");
    RESTART();
    {
      double seed = 1, out;
      EXPECT_REFUSED(a.directional_derivative(c, &out_vr, 1, &fixed_vr, 1, &seed, &out), fmi2Error,
                     "fmi2GetDirectionalDerivative (not provided)");
    }
  }
  a.free_instance(c);
#undef RESTART

  /* FMI 3.0 Co-Simulation. */
  EXPECT_NULL(b.instantiate("h3", "{wrong}", NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3, NULL),
              "fmi3InstantiateCoSimulation, wrong token");
  EXPECT_NULL(b.instantiate("h3", f3.token, NULL, 0, 0, fmi3True, 0, NULL, 0, NULL, logger3, NULL),
              "fmi3InstantiateCoSimulation, event mode asked");
  EXPECT_NULL(b.instantiate_me("h3", f3.token, NULL, 0, 0, NULL, logger3), "fmi3InstantiateModelExchange");
  ++cases;
  CHECK(b.do_step(NULL, 0, 1e-3, 0, NULL, NULL, NULL, NULL) == fmi3Error && b.set(NULL, &out_vr, 1, &one, 1) == fmi3Error,
        "fmi3 NULL instance");
  b.free_instance(NULL);
  printf("ok  %-58s (fmi3Error; no callback to tell)\n", "fmi3 calls with a NULL instance");
  fmi3Instance i3 = b.instantiate("h3", f3.token, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3, NULL);
  CHECK(i3 != NULL, "fmi3 instance");
  fmi3Boolean ev, te, er;
  fmi3Float64 last;
  EXPECT_REFUSED(b.do_step(i3, 0, 1e-3, 0, &ev, &te, &er, &last), fmi3Error, "fmi3DoStep before initialisation");
  b.reset(i3);
  EXPECT_REFUSED(b.set(i3, &fixed_vr, 1, &nan, 1), fmi3Error, "fmi3SetFloat64, NaN parameter");
  b.reset(i3);
  EXPECT_REFUSED(b.set(i3, &fixed_vr, 1, &one, 2), fmi3Error, "fmi3SetFloat64, nValues != nValueReferences");
  b.reset(i3);
  EXPECT_REFUSED(b.set(i3, &bad_vr, 1, &one, 1), fmi3Error, "fmi3SetFloat64, value reference out of range");
  b.reset(i3);
  {
    fmi3Int32 iv;
    EXPECT_REFUSED(b.get_int32(i3, &fixed_vr, 1, &iv, 1), fmi3Error, "fmi3GetInt32 (no Int32 variables)");
    b.reset(i3);
  }
  EXPECT_REFUSED(b.get_state(i3, NULL), fmi3Error, "fmi3GetFMUState, NULL pointer");
  b.reset(i3);
  CHECK(b.enter_init(i3, 0, 0, 0.0, 0, 0) == fmi3OK && b.exit_init(i3) == fmi3OK, "fmi3 initialisation");
  EXPECT_REFUSED(b.do_step(i3, 0, 1e-3, 0, NULL, &te, &er, &last), fmi3Error, "fmi3DoStep, NULL eventHandlingNeeded");
  b.reset(i3);
  CHECK(b.enter_init(i3, 0, 0, 0.0, 0, 0) == fmi3OK && b.exit_init(i3) == fmi3OK, "fmi3 initialisation");
  EXPECT_REFUSED(b.set(i3, &out_vr, 1, &one, 1), fmi3Error, "fmi3SetFloat64 on an output");
  b.reset(i3);
  CHECK(b.enter_init(i3, 0, 0, 0.0, 0, 0) == fmi3OK && b.exit_init(i3) == fmi3OK, "fmi3 initialisation");
  EXPECT_REFUSED(b.enter_event_mode(i3), fmi3Error, "fmi3EnterEventMode (no event mode)");
  b.reset(i3);
  CHECK(b.enter_init(i3, 0, 0, 0.0, 0, 0) == fmi3OK && b.exit_init(i3) == fmi3OK, "fmi3 initialisation");
  EXPECT_REFUSED(b.do_step(i3, 0.0, -1.0, 0, &ev, &te, &er, &last), fmi3Error, "fmi3DoStep, h < 0");
  b.reset(i3);
  if (FMU_NINPUTS > 0) {
    CHECK(b.enter_init(i3, 0, 0, 0.0, 0, 0) == fmi3OK && b.exit_init(i3) == fmi3OK, "fmi3 initialisation");
    EXPECT_REFUSED(b.set(i3, &v.in[0], 1, &nan, 1), fmi3Error, "fmi3SetFloat64, NaN input");
    b.reset(i3);
  }
  b.free_instance(i3);
  unload(&f2);
  unload(&f3);
  printf("%s: %d error-path cases, %d failure(s)\n", FMU_MODEL_IDENTIFIER, cases, failures);
  return failures ? 1 : 0;
}

int main(int argc, char** argv) {
  if (argc >= 4 && !strcmp(argv[1], "run")) return run_checks(argv[2], argv[3], argc >= 5 ? argv[4] : NULL);
  if (argc == 4 && !strcmp(argv[1], "errors")) return error_checks(argv[2], argv[3]);
  fprintf(stderr, "usage: %s run FMI2_DIR FMI3_DIR [REFERENCE] | errors FMI2_DIR FMI3_DIR\n", argv[0]);
  return 2;
}
