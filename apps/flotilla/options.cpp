#include "apps/flotilla/options.hpp"

#include <algorithm>

#include "framework/error.hpp"

namespace flotilla::cli {

namespace {

std::pair<std::string, std::string> split_assignment(const std::string& text, const char* flag) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw DiagramError(std::string(flag) + " " + text + ": expected name=value");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace

void DiagramOptions::add_to(CLI::App& app) {
  app.add_option("diagram", diagram, "diagram file (JSON)")->required();
  app.add_option("--variant", variants, "choose a variant: name=choice (repeatable)")
      ->type_name("NAME=CHOICE");
  app.add_option("--param", parameters,
                 "set a diagram parameter: name=value, value JSON or an expression (repeatable)")
      ->type_name("NAME=VALUE");
}

LoadOptions DiagramOptions::load_options() const {
  LoadOptions o;
  for (const auto& v : variants) {
    auto [name, choice] = split_assignment(v, "--variant");
    if (!o.variants.emplace(name, choice).second)
      throw DiagramError("--variant " + name + " given twice");
  }
  for (const auto& p : parameters) {
    auto [name, value] = split_assignment(p, "--param");
    Json parsed;
    try {
      parsed = parse_command_line_value(value);
    } catch (const DiagramError& e) {
      throw DiagramError("--param " + name + "=" + value + ": " + e.what());
    }
    if (!o.parameters.emplace(name, std::move(parsed)).second)
      throw DiagramError("--param " + name + " given twice");
  }
  return o;
}

void SolverOverrides::add_to(CLI::App& app) {
  app.add_option("--solver", method, "integration method: bdf, adams or rk4")
      ->check(CLI::IsMember({"bdf", "adams", "rk4"}));
  app.add_option("--linear-solver", linear_solver,
                 "Newton linear solver: auto, dense, krylov, none")
      ->check(CLI::IsMember({"auto", "dense", "krylov", "none"}));
  app.add_option("--rtol", rtol, "relative tolerance");
  app.add_option("--atol", atol, "absolute tolerance");
  app.add_option("--t-final", t_final, "final time [s]");
  app.add_option("--output-interval", output_interval, "logging interval [s]");
  app.add_option("--max-step", max_step, "largest step [s] (0: no limit)");
  app.add_option("--rk4-step", rk4_step, "step of the rk4 method [s]");
}

void SolverOverrides::apply(SolverSettings& s) const {
  if (method) s.method = parse_method(*method);
  if (linear_solver) s.linear_solver = parse_linear_solver(*linear_solver);
  if (rtol) s.relative_tolerance = *rtol;
  if (atol) s.absolute_tolerance = *atol;
  if (t_final) s.final_time = *t_final;
  if (output_interval) s.output_interval = *output_interval;
  if (max_step) s.max_step = *max_step;
  if (rk4_step) s.rk4_step = *rk4_step;
  try {
    validate(s);
  } catch (const SolverSettingError& e) {
    std::string flag = e.key();
    std::replace(flag.begin(), flag.end(), '_', '-');
    throw DiagramError("command line: --" + flag + " (or the file's solver." + e.key() +
                       "): " + e.what());
  }
}

}  // namespace flotilla::cli
