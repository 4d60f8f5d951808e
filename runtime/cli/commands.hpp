// Registration of the bikesim sub-commands (one file per family of commands).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace bikedyn::cli {

// Each returns the action to run if its command was selected.
using Action = std::function<int()>;
void add_wheel_commands(CLI::App& simulate, std::vector<std::pair<CLI::App*, Action>>& actions);
// `simulate bicycle` and `eig` (the tyred bicycle; other models join `eig` there).
void add_bicycle_commands(CLI::App& app, CLI::App& simulate, std::vector<std::pair<CLI::App*, Action>>& actions);

}  // namespace bikedyn::cli
