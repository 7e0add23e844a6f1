// The checkpoint parser. Half the inputs are taken as they are (the hash must
// refuse nearly all of them); the other half are signed by the harness first,
// so that the records themselves are explored. Properties: text is refused
// with std::invalid_argument or parsed; a parsed checkpoint formats to text
// that parses to the same text again; a small run it describes is resumed or
// refused with std::invalid_argument, never worse.
#include "fuzz_support.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/simulate.hpp"

#include <stdexcept>

using namespace tvsolve;
using tvsolve_fuzz::violated;

namespace {

// Only runs that take moments: small settings, at most 200 samples.
bool small(const Checkpoint& c) {
  for (const Config* config : {&c.spec.problem_settings, &c.spec.gains, &c.spec.backend_settings})
    if (!tvsolve_fuzz::small_sizes(*config, 32)) return false;
  std::string why;
  return c.spec.options.IsValid(&why) && c.spec.options.sample_count() <= 200;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 65536) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] & 1) text += checkpoint_end_line(text);
  Checkpoint c;
  try {
    c = parse_checkpoint(text, "fuzz");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const std::string formatted = format_checkpoint(c);
  try {
    if (format_checkpoint(parse_checkpoint(formatted, "formatted")) != formatted)
      violated("format(parse(format(c))) != format(c)");
  } catch (const std::invalid_argument& e) {
    violated(std::string("a formatted checkpoint does not parse: ") + e.what());
  }
  if (!small(c)) return 0;
  try {
    const Plugins& plugins = builtin_plugins();
    RunParts parts = make_run(plugins, c.spec);
    const Result r =
        resume(*parts.problem, *parts.stepper, *parts.disturbance, c.spec.options, c.progress);
    if (r.summary.samples > c.spec.options.sample_count())
      violated("more samples than the run has");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
