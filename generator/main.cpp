// bikegen: derives the equations of motion of the catalogued models with GiNaC and emits
// their C kernels into generated/<model>/.
#include "codegen/emitter.hpp"
#include "codegen/kernel.hpp"
#include "core/nonsmooth.hpp"
#include "models/models.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <map>
#include <set>

using namespace bikegen;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<codegen::GeneratedKernel> generate_all(const std::vector<codegen::KernelSpec>& specs,
                                                   const SymbolRegistry& reg,
                                                   const std::map<std::string, double>* baked = nullptr) {
  std::vector<codegen::GeneratedKernel> out;
  for (const auto& s : specs) out.push_back(codegen::generate_kernel(s, reg, baked));
  return out;
}

long total_ops(const std::vector<codegen::GeneratedKernel>& v) {
  long n = 0;
  for (const auto& k : v) n += k.code.ops.total();
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bikegen: symbolic equations of motion of bicycles and wheels, emitted as C kernels"};
  std::string templates = BIKEGEN_DEFAULT_TEMPLATES;
  std::string out_dir;
  std::vector<std::string> only;
  bool list = false, quiet = false;
  app.add_option("--templates", templates, "folder of the mustache templates")->check(CLI::ExistingDirectory);
  app.add_option("-o,--out", out_dir, "output folder (one sub-folder per model)");
  app.add_option("-m,--model", only, "generate only these models (default: all)");
  app.add_flag("--list", list, "list the models and exit");
  app.add_flag("-q,--quiet", quiet, "print only errors");
  CLI11_PARSE(app, argc, argv);

  register_nonsmooth_functions();
  const auto& cat = models::catalogue();
  if (list) {
    for (const auto& e : cat) std::cout << e.name << "\n";
    return 0;
  }
  if (out_dir.empty()) {
    std::cerr << "bikegen: --out is required\n";
    return 2;
  }
  std::set<std::string> wanted(only.begin(), only.end());
  for (const auto& w : wanted) {
    bool found = false;
    for (const auto& e : cat) found |= e.name == w;
    if (!found) {
      std::cerr << "bikegen: unknown model '" << w << "' (see --list)\n";
      return 2;
    }
  }

  try {
    for (const auto& entry : cat) {
      if (!wanted.empty() && !wanted.count(entry.name)) continue;
      auto t0 = std::chrono::steady_clock::now();
      ModelDefinition def = entry.make();
      const auto specs = standard_kernels(def);
      const double t_derive = seconds_since(t0);
      auto t1 = std::chrono::steady_clock::now();
      const auto kernels = generate_all(specs, *def.symbols);
      const double t_cse = seconds_since(t1);
      std::vector<codegen::GeneratedKernel> baked;
      double t_baked = 0.0;
      if (def.bake) {
        auto t2 = std::chrono::steady_clock::now();
        baked = generate_all(specs, *def.symbols, &def.baked_parameters);
        t_baked = seconds_since(t2);
      }
      codegen::EmitOptions opt{templates, out_dir};
      codegen::emit_model(def, def.name, kernels, kernels, baked, "runtime vector p", opt);
      if (def.bake)
        codegen::emit_model(def, def.name + "_baked", baked, kernels, baked,
                            "baked: the defaults of the parameter table are constants; p is ignored", opt);
      if (!quiet)
        std::cout << fmt::format(
            "{:<16} derive+jacobians {:7.3f} s, cse+print {:7.3f} s{}, {} kernels, {} ops{}\n",
            def.name, t_derive, t_cse,
            def.bake ? fmt::format(", baked {:7.3f} s", t_baked) : std::string(), kernels.size(),
            total_ops(kernels), def.bake ? fmt::format(" ({} baked)", total_ops(baked)) : std::string());
    }
  } catch (const std::exception& e) {
    std::cerr << "bikegen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
