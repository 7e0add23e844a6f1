// The TOML experiment-file parser (`tvsolve run FILE.toml`, Python's
// tvsolve.run(file=...)): arbitrary text through parse_experiment.
// Properties: only std::invalid_argument leaves the parser; an experiment it
// accepts is written by experiment_to_toml as a file that it reads back to the
// same run, every number bit for bit, and that writes the same text again; a
// small run it describes is made or refused with std::invalid_argument.
#include "fuzz_support.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiment_file.hpp"
#include "tvsolve/run_spec.hpp"

#include <stdexcept>

using namespace tvsolve;
using tvsolve_fuzz::same_bits;
using tvsolve_fuzz::violated;

namespace {

bool same_numbers(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

void check_same_run(const Experiment& a, const Experiment& b, const std::string& text) {
  const RunSpec &s = a.spec, &r = b.spec;
  const SimulateOptions &o = s.options, &p = r.options;
  const bool same =
      s.problem == r.problem && s.stepper == r.stepper && s.backend == r.backend &&
      s.noise == r.noise && s.seed == r.seed && same_numbers(s.x0, r.x0) &&
      same_bits(o.dt, p.dt) && same_bits(o.t0, p.t0) && same_bits(o.tf, p.tf) &&
      o.injection == p.injection && o.window_set == p.window_set &&
      (!o.window_set || (same_bits(o.window.t_begin, p.window.t_begin) &&
                         same_bits(o.window.t_end, p.window.t_end))) &&
      s.problem_settings.entries() == r.problem_settings.entries() &&
      s.gains.entries() == r.gains.entries() &&
      s.backend_settings.entries() == r.backend_settings.entries() &&
      a.outputs.trace == b.outputs.trace && a.outputs.trace_state == b.outputs.trace_state &&
      a.outputs.json == b.outputs.json && a.outputs.plot == b.outputs.plot;
  if (!same) violated("experiment_to_toml does not read back to the same run:\n" + text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Plugins& plugins = builtin_plugins();
  Experiment e;
  try {
    e = parse_experiment(text, "fuzz.toml", plugins);
  } catch (const std::invalid_argument&) {
    return 0;  // refused, with its place in the file
  }
  const std::string written = experiment_to_toml(e, plugins);
  Experiment again;
  try {
    again = parse_experiment(written, "written.toml", plugins);
  } catch (const std::invalid_argument& error) {
    violated("experiment_to_toml wrote a file its parser refuses (" + std::string(error.what()) +
             "):\n" + written);
  }
  check_same_run(e, again, written);
  if (experiment_to_toml(again, plugins) != written)
    violated("experiment_to_toml is not stable:\n" + written);
  if (!tvsolve_fuzz::small_sizes(e.spec.problem_settings)) return 0;
  try {
    make_run(plugins, e.spec);
  } catch (const std::invalid_argument&) {
    // a bad name, setting, noise spec, span or x0: refused, as documented
  }
  return 0;
}
