// The JSON of the project's outputs (a run's summary, a tuning result): one escaper for
// every JSON text the library writes, so that no text a user gave can end a string early.
#pragma once

#include <string>
#include <vector>

namespace tvsolve::report {

// A JSON string: quotes, backslashes and every control byte escaped.
std::string json_string(const std::string& text);
// JSON has no NaN or infinity: those are null.
std::string json_number(double v);
std::string json_numbers(const std::vector<double>& values);

}  // namespace tvsolve::report
