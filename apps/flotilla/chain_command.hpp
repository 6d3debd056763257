#pragma once
// `flotilla chain`: writes the mass chain diagram of N masses (generators/mass_chain.hpp,
// docs/performance.md), a diagram of many small blocks for measuring the engine.
#include <CLI/CLI.hpp>
#include <string>

#include "generators/mass_chain.hpp"

namespace flotilla::cli {

struct ChainOptions {
  generators::MassChainSpec spec;
  std::string mass_subsystem = "diagrams/examples/subsystems/chain_mass.json";
  std::string out;

  void add_to(CLI::App& app);
};

// Writes the diagram and says so; returns the exit code.
int chain_command(const ChainOptions& options);

}  // namespace flotilla::cli
