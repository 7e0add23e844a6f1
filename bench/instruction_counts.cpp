// Runs one of bench_dense's cases (dense_cases.hpp) a fixed number of times with callgrind's
// instrumentation on around the loop alone, so that under
//
//   valgrind --tool=callgrind --instr-atstart=no build/bench/instruction_counts CASE [COUNT]
//
// the inclusive count of every function, divided by the iterations printed, is a per-iteration
// figure that leaves the set-up (problem, stepper, reset) out. scripts/count-instructions.sh runs
// every case and writes docs/results/instruction-counts.csv and .md. Outside valgrind the
// macros do nothing and the program just runs the loop.
//
//   instruction_counts --list         the cases, one a line
//   instruction_counts CASE [COUNT]   COUNT iterations (the case's default without it)
#include "dense_cases.hpp"

#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace tvsolve::bench;

struct Case {
  const char* name;
  const char* what;     // what one call is
  long count;           // calls by default
  long per_call;        // iterations (updates, samples) in one call
  std::function<double(long)> run;  // makes `count` calls, instrumented
};

// The loop of `calls` calls of `once`, counted; the set-up is the caller's.
template <class F>
double counted(long calls, F once) {
  double sink = 0.0;
  CALLGRIND_ZERO_STATS;
  CALLGRIND_START_INSTRUMENTATION;
  for (long i = 0; i < calls; ++i) sink += once();
  CALLGRIND_STOP_INSTRUMENTATION;
  return sink;
}

std::vector<Case> cases() {
  return {
      {"update_10x11_cholesky", "MNI update of the 10 x 11 paper system (cholesky)", 1000, 1,
       [](long calls) {
         PaperUpdates updates("cholesky", 10);
         return counted(calls, [&] { updates.step(); return updates.x()[0]; });
       }},
      {"puma_sample_cholesky", "MNI sample of the PUMA 560 on its tricuspid (cholesky)",
       kPumaSamples, 1,
       [](long calls) {
         PumaSamples samples("cholesky");
         return counted(calls, [&] { samples.step(); return samples.x()[0]; });
       }},
      {"puma_run_simulate_cholesky", "500-sample PUMA run through simulate() (cholesky)", 4,
       kPumaSamples,
       [](long calls) {
         PumaSimulateRuns runs("cholesky");
         return counted(calls, [&] { return runs.run(); });
       }},
      {"puma_run_step_loop_cholesky", "the same 500 step() calls in a bare loop (cholesky)", 4,
       kPumaSamples,
       [](long calls) {
         PumaStepLoops loops("cholesky");
         return counted(calls, [&] { return loops.run(); });
       }},
  };
}

int usage(const char* why) {
  std::fprintf(stderr,
               "instruction_counts: %s (usage: instruction_counts --list | CASE [COUNT])\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<Case> all = cases();
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    for (const Case& c : all) std::printf("%s\n", c.name);
    return 0;
  }
  if (argc < 2 || argc > 3) return usage("expected a case and at most a count");
  const Case* chosen = nullptr;
  for (const Case& c : all)
    if (std::strcmp(argv[1], c.name) == 0) chosen = &c;
  if (!chosen) return usage(("no case named '" + std::string(argv[1]) + "'").c_str());
  long count = chosen->count;
  if (argc == 3) {
    char* end = nullptr;
    count = std::strtol(argv[2], &end, 10);
    if (end == argv[2] || *end != '\0' || count < 1 || count > 1000000)
      return usage(("the count must be an integer from 1 to 1000000, not '" +
                    std::string(argv[2]) + "'").c_str());
  }
  const double sink = chosen->run(count);
  // The script reads the iterations line; the sink keeps the loop from being optimized away.
  std::printf("case: %s\nwhat: %s\ncalls: %ld\niterations: %ld\nsink: %.17g\n", chosen->name,
              chosen->what, count, count * chosen->per_call, sink);
  return 0;
}
