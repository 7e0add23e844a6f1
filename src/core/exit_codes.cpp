#include "tvsolve/exit_codes.hpp"

#include "tvsolve/simulate.hpp"

#include <algorithm>

namespace tvsolve {

namespace {

// What each run status's exit code means. A switch without a default: a RunStatus added
// without its line here is a -Wswitch warning, an error in the project's builds.
const char* meaning(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Diverged:
      return "diverged: a residual above --divergence-threshold, or above --divergence-growth "
             "times the problem's scale";
    case RunStatus::NonFinite:
      return "non-finite: NaN or infinity in the residual, the iterate, J or the correction";
    case RunStatus::Singular: return "singular: the backend could not factorize J";
    case RunStatus::EvaluationFailed:
      return "evaluation failed: the problem could not be evaluated (an inner solve)";
    case RunStatus::NotConverged:
      return "not converged: an iterative backend stopped before its tolerance";
    case RunStatus::Interrupted: return "interrupted (SIGINT or SIGTERM)";
    case RunStatus::OutOfMemory: return "out of memory (the line names what ran out)";
    case RunStatus::Fold:
      return "fold: the estimate of J's smallest singular value reached the problem's tolerance";
    case RunStatus::JointLimit:
      return "joint limit: a joint limit blocks the path (the line names the joint, its bound "
             "and the sample)";
  }
  return "";
}

}  // namespace

const std::vector<ExitCode>& exit_codes() {
  static const std::vector<ExitCode> codes = [] {
    std::vector<ExitCode> all = {
        {kExitOutputError, "an output could not be written (a full disk, an I/O error, a closed "
                           "or full stdout)"},
        {kExitBadInput, "bad input: usage, a file, a value (one line on stderr naming it, "
                        "before any work)"},
    };
    // Every RunStatus, in order: process_exit_code answers 1 past the last one.
    for (int s = 0; process_exit_code(static_cast<RunStatus>(s)) != 1; ++s) {
      const auto status = static_cast<RunStatus>(s);
      all.push_back({process_exit_code(status), meaning(status)});
    }
    std::sort(all.begin(), all.end(),
              [](const ExitCode& a, const ExitCode& b) { return a.code < b.code; });
    return all;
  }();
  return codes;
}

}  // namespace tvsolve
