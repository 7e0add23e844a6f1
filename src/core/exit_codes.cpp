#include "tvsolve/exit_codes.hpp"

#include "tvsolve/simulate.hpp"

namespace tvsolve {

const std::vector<ExitCode>& exit_codes() {
  static const std::vector<ExitCode> codes = {
      {0, "completed"},
      {kExitOutputError, "an output could not be written (a full disk, an I/O error, a closed or "
                         "full stdout)"},
      {kExitBadInput, "bad input: usage, a file, a value (one line on stderr naming it, before "
                      "any work)"},
      {process_exit_code(RunStatus::Diverged),
       "diverged: a residual above --divergence-threshold, or above --divergence-growth times "
       "the problem's scale"},
      {process_exit_code(RunStatus::NonFinite),
       "non-finite: NaN or infinity in the residual, the iterate, J or the correction"},
      {process_exit_code(RunStatus::Singular), "singular: the backend could not factorize J"},
      {process_exit_code(RunStatus::EvaluationFailed),
       "evaluation failed: the problem could not be evaluated (an inner solve)"},
      {process_exit_code(RunStatus::NotConverged),
       "not converged: an iterative backend stopped before its tolerance"},
      {process_exit_code(RunStatus::OutOfMemory), "out of memory (the line names what ran out)"},
      {process_exit_code(RunStatus::Fold),
       "fold: the estimate of J's smallest singular value reached the problem's tolerance"},
      {process_exit_code(RunStatus::Interrupted), "interrupted (SIGINT or SIGTERM)"},
  };
  return codes;
}

}  // namespace tvsolve
