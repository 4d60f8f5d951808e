// What a simulation returns: the samples so far, why it ended, and the solver's counts.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace bikedyn {

struct StopCondition {
  std::string output;  // an output of the system, or a recorded state, by name
  double threshold = 0.0;
  int direction = 0;   // -1 stops when the value falls through the threshold, +1 rising, 0 both
  std::string reason;  // reported when it fires
};

struct SolverStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, fd_rhs_evals = 0, error_test_fails = 0,
       newton_iters = 0, newton_conv_fails = 0, projections = 0, root_evals = 0;
  double last_step = 0.0;
  // Adds the counts of an earlier segment (the last step stays this one's).
  SolverStats& operator+=(const SolverStats& o) {
    steps += o.steps; rhs_evals += o.rhs_evals; jac_evals += o.jac_evals; fd_rhs_evals += o.fd_rhs_evals;
    error_test_fails += o.error_test_fails; newton_iters += o.newton_iters;
    newton_conv_fails += o.newton_conv_fails; projections += o.projections; root_evals += o.root_evals;
    return *this;
  }
};

enum class StopKind { kEndTime, kCondition, kSolverFailure };

struct SimulationResult {
  int n_state = 0, n_outputs = 0;
  std::vector<std::string> state_names, output_names;
  std::vector<double> t;
  std::vector<double> x;  // one row of n_state per sample
  std::vector<double> y;  // one row of n_outputs per sample
  StopKind stop = StopKind::kEndTime;
  std::string message;    // why the run ended
  double t_stop = 0.0;
  SolverStats stats;
  bool ok() const { return stop != StopKind::kSolverFailure; }
  std::size_t samples() const { return t.size(); }
  double state(std::size_t k, int i) const { return x[k * n_state + i]; }
  double output(std::size_t k, int i) const { return y[k * n_outputs + i]; }
};

}  // namespace bikedyn
