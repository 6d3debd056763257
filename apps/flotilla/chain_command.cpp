#include "apps/flotilla/chain_command.hpp"

#include <iostream>

#include "framework/io/output_paths.hpp"

namespace flotilla::cli {

void ChainOptions::add_to(CLI::App& app) {
  app.add_option("--masses", spec.masses,
                 "number of masses N (1 to " + std::to_string(generators::kMaxChainMasses) +
                     "; 12 blocks each)")
      ->required();
  app.add_option("--mass", spec.mass, "each mass m [kg]")->capture_default_str();
  app.add_option("--stiffness", spec.stiffness, "each spring k [N/m]")->capture_default_str();
  app.add_option("--damping", spec.damping, "each damper c [N s/m]")->capture_default_str();
  app.add_option("--t-final", spec.t_final, "final time [s]")->capture_default_str();
  app.add_option("--linear-solver", spec.linear_solver, "the solver section's linear_solver")
      ->capture_default_str();
  app.add_option("--mass-subsystem", mass_subsystem,
                 "the mass subsystem file, relative to the current directory")
      ->capture_default_str();
  app.add_option("--out", out, "the diagram file to write")->required();
}

int chain_command(const ChainOptions& options) {
  check_output_file(options.out, "--out");
  generators::write_mass_chain(options.spec, options.mass_subsystem, options.out);
  std::cout << "flotilla: wrote " << options.out << ": " << options.spec.masses << " masses, "
            << generators::chain_block_count(options.spec.masses) << " blocks, "
            << generators::kStatesPerMass * options.spec.masses << " states\n";
  return 0;
}

}  // namespace flotilla::cli
