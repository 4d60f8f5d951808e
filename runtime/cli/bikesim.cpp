// bikesim: simulation, steady states, linearisation and eigenvalues of the generated
// wheel and bicycle models.
#include "commands.hpp"

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"bikesim: bicycle and wheel dynamics with tyre slip, on generated kernels"};
  app.require_subcommand(1);
  CLI::App* simulate = app.add_subcommand("simulate", "nonlinear time responses");
  simulate->require_subcommand(1);
  std::vector<std::pair<CLI::App*, bikedyn::cli::Action>> actions;
  bikedyn::cli::add_wheel_commands(*simulate, actions);
  bikedyn::cli::add_bicycle_commands(app, *simulate, actions);
  bikedyn::cli::add_whipple_commands(*simulate, actions);
  CLI11_PARSE(app, argc, argv);
  try {
    for (auto& [cmd, action] : actions)
      if (cmd->parsed()) return action();
  } catch (const std::exception& e) {
    std::cerr << "bikesim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
