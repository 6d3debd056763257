#pragma once
// The mass chain (docs/performance.md): N masses between two walls, neighbours joined by a
// spring k and a damper c, F = sin t on the first mass, each mass an instance of
// diagrams/examples/subsystems/chain_mass.json (12 primitive blocks: Sums, Gains and two
// Integrators). A diagram of many small blocks, for measuring how the engine's cost grows
// with the number of blocks; `flotilla chain` writes it. For mass i,
//   m x_i'' = k (x_{i-1} - x_i) + k (x_{i+1} - x_i) + c (v_{i-1} - v_i) + c (v_{i+1} - v_i)
//             + F_i,   x_0 = x_{N+1} = 0 (the walls),   F_1 = sin t, F_i = 0 otherwise.
#include <filesystem>
#include <string>

#include "framework/engine/params.hpp"

namespace flotilla::generators {

struct MassChainSpec {
  int masses = 0;
  double mass = 1.0;
  double stiffness = 10.0;
  double damping = 1.0;
  double t_final = 20.0;
  std::string linear_solver = "klu";
  std::string mass_subsystem = "subsystems/chain_mass.json";  // as the file refers to it
};

// A chain of N masses has kBlocksPerMass N + 2 blocks (the walls' Constant and the force's
// Sine) and kStatesPerMass N continuous states: subsystems/chain_mass.json's blocks.
inline constexpr int kBlocksPerMass = 12;
inline constexpr int kStatesPerMass = 2;
inline constexpr long chain_block_count(long masses) {
  return kBlocksPerMass * masses + 2;
}

// The largest chain written: 600,002 blocks. The loader counts each mass's seven ports too
// (19 per mass), so this is what its default limit (--max-blocks 10^6) accepts.
inline constexpr int kMaxChainMasses = 50000;
// The longest run: 10^7 rows of the 0.01 s output grid (--max-rows' default).
inline constexpr double kMaxChainFinalTime = 1e5;

// The diagram; logs x and v of the first and of the last mass. Throws DiagramError for a
// bad spec (the message names the field and its value).
Json mass_chain_diagram(const MassChainSpec& spec);

// Writes mass_chain_diagram(spec) to `file`, referring to `mass_json` relative to the
// file's directory. Throws DiagramError if mass_json is not a file, Error if the file
// cannot be written.
void write_mass_chain(const MassChainSpec& spec, const std::filesystem::path& mass_json,
                      const std::filesystem::path& file);

}  // namespace flotilla::generators
