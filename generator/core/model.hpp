// What a model file produces: its symbols, equations of motion, outputs and metadata.
// Everything downstream (kernels, CSE, emission) works from this plain description.
#pragma once

#include "codegen/kernel.hpp"
#include "core/symbols.hpp"

#include <ginac/ginac.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace bikegen {

struct ModelOutput {
  std::string name;
  std::string unit;
  std::string description;
  GiNaC::ex expr;
};

struct ModelDefinition {
  std::string name;         // C prefix and folder name under generated/
  std::string title;        // one line
  std::string description;  // a paragraph: what the model is, its conventions
  std::string source_file;  // model file, relative to the project root
  std::shared_ptr<SymbolRegistry> symbols;

  // M(q, p) u' = f(t, q, u, z, inputs, p);  q' = N(q) u;  z' = g(t, q, u, z, inputs, p)
  std::vector<GiNaC::ex> mass_matrix;       // nu x nu, row-major
  std::vector<GiNaC::ex> forcing;           // nu
  std::vector<GiNaC::ex> coordinate_rates;  // nq
  std::vector<GiNaC::ex> state_rates;       // nz
  std::vector<ModelOutput> outputs;
  // Motion cueing at the rider's head (where a model declares them): the rows of its
  // `head_cues` kernel, whose expressions may contain the accelerations a = u' (the
  // registry's auxiliary vector). Their names, units and descriptions become the header's
  // head_cues tables, the C stepper's cue function and the FMU's head_* outputs.
  std::vector<ModelOutput> head_cues;

  std::vector<int> quaternions;             // q index of the scalar part of each unit quaternion
  std::vector<std::string> notes;           // conventions, shown in the generated header
  std::vector<codegen::KernelSpec> extra_kernels;
  // Parameter values baked into the "_baked" variant (defaults where not given).
  std::map<std::string, double> baked_parameters;
  bool bake = false;                        // also emit <name>_baked

  // Kinematic constraints of a no-slip model. Speeds are ordered independent first: the last
  // `dependent_speeds` of them are fixed by velocity constraints A(q) u = 0, and each
  // holonomic constraint h(q) = 0 fixes the coordinate listed for it. Only these sizes reach
  // the generated headers; the constraint kernels themselves are extra_kernels.
  int dependent_speeds = 0;
  std::vector<int> dependent_coordinates;
  bool constrained() const { return dependent_speeds > 0 || !dependent_coordinates.empty(); }
  // Standard kernels that do not apply (e.g. the Jacobians of unconstrained dynamics, for a
  // constrained model); each must name a standard kernel.
  std::set<std::string> omitted_kernels;
  // Parameters a host may change during a run (an FMU declares them variability "tunable"):
  // the force laws and the points where loads act or motion is measured. The rest (geometry,
  // masses, inertias, gravity) fix the vehicle and its steady states and are "fixed". Each
  // must name a parameter.
  std::set<std::string> tunable_parameters;
};

std::size_t nq(const ModelDefinition& m);
std::size_t nu(const ModelDefinition& m);
std::size_t nz(const ModelDefinition& m);

// How standard_kernels gives its Jacobians: formed on the expression graph by
// codegen::generate_kernels (the generator's way: each formed once, shared between its own
// kernel and the fused step_jacobians), or as GiNaC's diff of every entry (the reference
// that the tests evaluate with GiNaC, and what a caller that reads `entries` needs).
enum class JacobianForm { kGinacDiff, kGraph };

// mass_matrix, forcing, dynamics, kinematics and their exact Jacobians, relaxation,
// outputs: the kernels every model emits (see the table in README.md).
std::vector<codegen::KernelSpec> standard_kernels(const ModelDefinition& m,
                                                  JacobianForm form = JacobianForm::kGinacDiff);

// Column-major Jacobian of `f` with respect to `vars`, as a kernel array whose entries are
// formed on the expression graph when the kernel is generated (graph_jacobian()).
codegen::KernelArray graph_jacobian_array(const std::string& name, const std::string& description,
                                          const std::vector<GiNaC::ex>& f, const std::vector<GiNaC::ex>& vars,
                                          const std::vector<std::string>& row_names,
                                          const std::vector<std::string>& col_names);

// Column-major Jacobian of `f` with respect to `vars`, as a kernel array of GiNaC
// derivatives (for a model file that works on the entries).
codegen::KernelArray jacobian_array(const std::string& name, const std::string& description,
                                    const std::vector<GiNaC::ex>& f,
                                    const std::vector<GiNaC::ex>& vars,
                                    const std::vector<std::string>& row_names,
                                    const std::vector<std::string>& col_names);

}  // namespace bikegen
