// Derivation speed against the peer: derives, linearises and emits the no-slip Whipple
// bicycle (generator/models/whipple.cpp) with bikegen's library, and in the same run times
// SymPy's own Whipple bicycle test, sympy.physics.mechanics.tests.test_kane3.test_bicycle
// (Kane's method with the same constraints, then linearisation), in a python3 subprocess.
// Prints both times, their ratio (issue 4 asks for at least 100), and the operation counts
// of the mass matrix and forcing kernels after CSE (SymPy's CSE of its mass matrix and
// forcing gives about 2,500 operations).
//
//   bench_whipple_vs_sympy [--repeat N] [--skip-sympy] [--sympy-ops] [--python python3]
#include "codegen/emitter.hpp"
#include "codegen/kernel.hpp"
#include "core/nonsmooth.hpp"
#include "models/models.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace bikegen;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Timing {
  double derive = 0, cse = 0, emit = 0;
  double total() const { return derive + cse + emit; }
};

// One full generation of the model into `dir`: Kane's equations, constraints and the
// symbolic linearisation (make_whipple), every kernel's CSE and C text, the files.
Timing generate_once(const std::filesystem::path& templates, const std::filesystem::path& dir,
                     std::vector<codegen::GeneratedKernel>* kernels_out) {
  Timing t;
  auto t0 = std::chrono::steady_clock::now();
  ModelDefinition def = models::make_whipple();
  const auto specs = standard_kernels(def);
  t.derive = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  // All kernels from one graph, as bikegen makes them (one table of parameter terms).
  std::vector<codegen::GeneratedKernel> kernels = codegen::generate_kernels(specs, *def.symbols);
  t.cse = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  codegen::emit_model(def, def.name, kernels, kernels, {}, "runtime vector p", {templates, dir});
  t.emit = seconds_since(t0);
  if (kernels_out) *kernels_out = std::move(kernels);
  return t;
}

// Runs `command`, returns its standard output; empty on failure.
std::string run(const std::string& command, int* status) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) {
    *status = -1;
    return out;
  }
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  *status = pclose(pipe.release());
  return out;
}

// The last line "<key> <number>" of `text`.
double value_of(const std::string& text, const std::string& key) {
  double v = std::nan("");
  std::size_t pos = 0;
  while ((pos = text.find(key + " ", pos)) != std::string::npos) {
    v = std::stod(text.substr(pos + key.size() + 1));
    pos += key.size();
  }
  return v;
}

const char* kSympyTiming = R"PY(
import time
t0 = time.perf_counter()
from sympy.physics.mechanics.tests.test_kane3 import test_bicycle
t1 = time.perf_counter()
test_bicycle()
t2 = time.perf_counter()
print("import", t1 - t0)
print("test_bicycle", t2 - t1)
)PY";

// SymPy's CSE of the same test's mass matrix and forcing (the reduced equations of its
// KanesMethod), counted with count_ops: the test's derivation up to kanes_equations, run
// from the test's own source.
const char* kSympyOps = R"PY(
import inspect, textwrap, time
import sympy as sm
from sympy.physics.mechanics.tests import test_kane3
src = inspect.getsource(test_kane3.test_bicycle)
body = src[src.index("\n") + 1:src.index("    # This is the start of entering")]
body = textwrap.dedent(body.split("\n", 1)[1])
g = dict(vars(test_kane3))
exec(body, g)
KM = g["KM"]
exprs = list(KM.mass_matrix) + list(KM.forcing)
rep, red = sm.cse(exprs)
print("sympy_cse_ops", sum(sm.count_ops(e) for _, e in rep) + sum(sm.count_ops(e) for e in red))
)PY";

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  bool sympy = true, sympy_ops = false;
  std::string python = "python3";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--skip-sympy") sympy = false;
    else if (a == "--sympy-ops") sympy_ops = true;
    else if (a == "--python" && i + 1 < argc) python = argv[++i];
    else {
      std::cerr << "usage: bench_whipple_vs_sympy [--repeat N] [--skip-sympy] [--sympy-ops] [--python python3]\n";
      return 2;
    }
  }
  register_nonsmooth_functions();
  const auto dir = std::filesystem::temp_directory_path() / "bench_whipple_vs_sympy";
  std::filesystem::create_directories(dir);

  // ---- bikegen ---------------------------------------------------------------------------
  std::vector<Timing> times;
  std::vector<codegen::GeneratedKernel> kernels;
  for (int i = 0; i < repeat; ++i) times.push_back(generate_once(BIKEGEN_TEMPLATES, dir, i == 0 ? &kernels : nullptr));
  std::vector<Timing> sorted = times;
  std::sort(sorted.begin(), sorted.end(), [](const Timing& a, const Timing& b) { return a.total() < b.total(); });
  const Timing& med = sorted[sorted.size() / 2];
  std::cout << fmt::format("bikegen, no-slip Whipple bicycle: derive (Kane, constraints, linearisation), CSE and "
                           "C printing of {} kernels, emission; {} runs\n",
                           kernels.size(), repeat);
  std::cout << fmt::format("  first run {:.3f} s; median {:.3f} s (derive {:.3f}, cse+print {:.3f}, emit {:.3f}); "
                           "fastest {:.3f} s\n",
                           times.front().total(), med.total(), med.derive, med.cse, med.emit, sorted.front().total());

  std::map<std::string, long> ops;
  for (const auto& k : kernels) ops[k.spec.name] = k.code.ops.total();
  std::cout << "  operations after CSE (MANIFEST):\n";
  for (const char* n : {"mass_matrix", "forcing", "dynamics", "velocity_constraint", "velocity_constraint_bias",
                        "constrained_dynamics", "benchmark_matrices"})
    std::cout << fmt::format("    {:<26} {:>6}\n", n, ops[n]);
  std::cout << fmt::format("    {:<26} {:>6}   (mass matrix and forcing over all six speeds)\n", "M and f together",
                           ops["dynamics"]);
  std::cout << fmt::format("    {:<26} {:>6}   (velocity_constraint + constrained_dynamics: all the runtime needs "
                           "for the reduced M and f)\n",
                           "reduced equations", ops["velocity_constraint"] + ops["constrained_dynamics"]);

  // ---- SymPy -----------------------------------------------------------------------------
  if (!sympy) return 0;
  int status = 0;
  std::cout << fmt::format("SymPy: {} -c <time sympy.physics.mechanics.tests.test_kane3.test_bicycle()> ...\n", python);
  std::cout.flush();
  const std::string out = run(python + " -c " + shell_quote(kSympyTiming) + " 2>&1", &status);
  const double t_sympy = value_of(out, "test_bicycle");
  if (status != 0 || !std::isfinite(t_sympy)) {
    std::cerr << "SymPy run failed (status " << status << "):\n" << out;
    return 1;
  }
  std::cout << fmt::format("  test_bicycle {:.2f} s (import {:.2f} s, not counted)\n", t_sympy, value_of(out, "import"));
  std::cout << fmt::format("ratio: SymPy / bikegen (median) = {:.0f}  (goal: at least 100)\n", t_sympy / med.total());
  if (sympy_ops) {
    const std::string o2 = run(python + " -c " + shell_quote(kSympyOps) + " 2>&1", &status);
    const double n = value_of(o2, "sympy_cse_ops");
    if (status != 0 || !std::isfinite(n)) std::cerr << "SymPy op count failed:\n" << o2;
    else
      std::cout << fmt::format("SymPy cse(mass_matrix, forcing): {:.0f} operations (count_ops); bikegen M and f: {}, "
                               "with the constraint kernels: {}\n",
                               n, ops["dynamics"], ops["velocity_constraint"] + ops["constrained_dynamics"]);
  }
  return 0;
}
