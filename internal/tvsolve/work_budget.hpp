// Limits on what one request may ask for — a run, a study, a batch — so that
// a slip of the keyboard (--count 1e9, --trace-state on a huge problem) is
// refused up front with its estimate, instead of running for days, filling
// the disk, or ending in std::bad_alloc.
#pragma once

#include <string>

namespace tvsolve {

struct WorkLimits {
  double samples = 1e10;                      // samples over all the runs of one request
  double memory_bytes = 16.0 * (1ull << 30);  // held at once
  double output_bytes = 64.0 * (1ull << 30);  // written to files
};

// What a request would take; the caller fills what it knows (0: none).
struct WorkEstimate {
  double runs = 1;             // independent runs (studies: magnitudes × seeds × steppers)
  double samples_per_run = 0;  // SimulateOptions::sample_count()
  double memory_bytes = 0;     // held at once
  double output_bytes = 0;     // written
  double samples() const { return runs * samples_per_run; }
};

// Throws std::invalid_argument, one line naming `what` ("study noise"), the
// estimate with its parts and the limit exceeded, when the estimate exceeds
// a limit or is not finite.
void check_work_budget(const std::string& what, const WorkEstimate& estimate,
                       const WorkLimits& limits = {});

class Problem;

// Bytes one run of `problem` holds beyond the problem itself, for refusing slips up front
// (a batch holds one per thread): its Evaluation (f, J, f_t), the backend's copy or factor of
// J counted as three more J's (a dense factor, CHOLMOD's or SPQR's fill, cg's J Jᵀ), and a
// score of vectors of the stepper, the backend and the driver. An estimate, not a measurement:
// docs/reliability.md compares it with the resident size of a few runs. A sparse problem's
// pattern is built once to count its entries.
double estimated_run_bytes(const Problem& problem);

// "1.5 GiB", "800 B": a byte count for messages.
std::string format_bytes(double bytes);

}  // namespace tvsolve
