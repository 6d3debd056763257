#pragma once
// A diagram file's "conditions": named expressions over its parameters, each with the
// comparison it must satisfy (a theorem's design conditions, say), evaluated when the
// diagram loads, once per instance of the file (docs/diagram-format.md, "Conditions"):
//
//   "conditions": [
//     {"name": "kappa_i11", "expression": "=min(k1[0], k1[1], k1[2]) - 3*a_d/2",
//      "must_be": "> 0", "source": "(23)", "comment": "Theorem 1"}
//   ]
//
// A failing condition is a warning, unless it is "strict": true, which refuses the diagram.
#include <string>
#include <vector>

#include "framework/engine/params.hpp"

namespace flotilla {

class Scope;

struct ConditionResult {
  std::string name;        // with the instance's path: "vessel1/kappa_i11"
  std::string expression;  // as written ("=...")
  std::string must_be;     // "> 0"
  double value = 0.0;
  bool holds = false;
  bool strict = false;
  std::string source;   // where it comes from, e.g. "(23)"
  std::string comment;  // free text
  std::string origin;   // file and JSON path of its declaration
};

// Evaluates the "conditions" section `section` of `file` (at "/conditions") in `scope`,
// its names prefixed by `prefix` ("vessel1/"), and appends the results to `out`. Throws
// DiagramError at the entry's path for a malformed entry, an expression that is not a
// finite number, and a strict condition that fails.
void evaluate_conditions(const Json& section, const std::string& file, const std::string& prefix,
                         Scope& scope, std::vector<ConditionResult>& out);

// The table `check` and `run` print: one line per condition, with its value and whether it
// holds.
std::string conditions_table(const std::vector<ConditionResult>& conditions);

// What `run` prints: the table, or for more than kMaxTableRows conditions (a formation of
// many vessels) how many hold.
inline constexpr std::size_t kMaxTableRows = 30;
std::string conditions_summary(const std::vector<ConditionResult>& conditions);

// "flotilla: warning: ..." naming the conditions that fail (none strict: those refuse the
// diagram), with a line break; "" when all hold.
std::string failing_conditions_warning(const std::vector<ConditionResult>& conditions);

// run.json's "conditions": name -> {value, must_be, holds, strict, source, comment, origin}.
Json conditions_json(const std::vector<ConditionResult>& conditions);

}  // namespace flotilla
