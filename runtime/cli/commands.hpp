// Registration of the bikesim sub-commands (one file per family of commands).
#pragma once

#include "bikedyn/io/plot.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace bikedyn::cli {

// Each returns the action to run if its command was selected.
using Action = std::function<int()>;
void add_wheel_commands(CLI::App& simulate, std::vector<std::pair<CLI::App*, Action>>& actions);
// `simulate bicycle` and `eig` (the tyred bicycle; other models join `eig` there).
void add_bicycle_commands(CLI::App& app, CLI::App& simulate, std::vector<std::pair<CLI::App*, Action>>& actions);
// `simulate whipple`: the no-slip bicycle (whipple_commands.cpp).
void add_whipple_commands(CLI::App& simulate, std::vector<std::pair<CLI::App*, Action>>& actions);
// The no-slip bicycle in `eig`: --model no-slip runs it alone (benchmark-form matrices, table,
// characteristic speeds, benchmark-style PNG); --model both adds its curves, from
// no_slip_eigenvalue_series, to the tyre bicycle's plot of the same bicycle.
struct NoSlipEigOptions {
  std::string bicycle_file;  // BicycleParameters file; empty: the benchmark bicycle
  bool strict_inertia = false;  // refuse inertias outside the triangle inequality
  double v_min = 0.0, v_max = 10.0, dv = 0.01;
  std::string out = "out", name = "eig_bicycle";
  bool plot = true;
};
int run_no_slip_eig(const NoSlipEigOptions& o);
std::vector<PlotSeries> no_slip_eigenvalue_series(const std::string& bicycle_file, double v_min, double v_max,
                                                  double dv, bool strict_inertia = false);

}  // namespace bikedyn::cli
