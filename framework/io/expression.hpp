#pragma once
// Expressions in diagram files: a string value that starts with '=' is evaluated,
// e.g. "=-k/m", "=2*pi/5", "=cos(2*pi/5)", "=x0[1]", or "=P1" (a whole vector or
// matrix parameter). Arithmetic is on numbers: + - * / ^ (right-associative),
// unary minus, parentheses, the constants pi and e, and the functions sin cos tan
// asin acos atan atan2 sinh cosh tanh exp log log10 sqrt abs floor ceil pow, and min max
// of two or more arguments.
// Names are parameters, resolved through a callback; "model.M" reads the field M of an
// object parameter (an included file), e.g. "=model.M" or "=model.M[0][0]".
#include <functional>
#include <string>

#include "framework/engine/params.hpp"

namespace flotilla {

// The nesting levels (parentheses, unary signs, powers) of all the expressions being
// evaluated at once on one thread, counted together: an expression nests at most 100
// levels, and one referencing a parameter defined by another expression adds that
// expression's levels to its own. This bounds the stack the evaluation needs: 500
// levels fit an 8 MiB stack even under AddressSanitizer (2000 overflowed it there).
inline constexpr int kMaxExpressionNesting = 500;

using NameLookup = std::function<Json(const std::string& name)>;

// Evaluates `text` (without the leading '='). Throws DiagramError with a message
// saying what was expected at which character.
Json evaluate_expression(const std::string& text, const NameLookup& lookup);

}  // namespace flotilla
