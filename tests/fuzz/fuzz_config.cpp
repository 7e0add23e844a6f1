// The settings path of the tool: `--set KEY=VALUE` lines into a Config, the
// strict number parsers and typed getters, assign_settings and each plugin's
// schema check. Properties: a parsed number is finite and its shortest text
// (format_number) reads back to the same bits; a Config that passes its
// schema's check never fails a typed read; nothing but std::invalid_argument
// ever leaves the parsers.
#include "fuzz_support.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/run_spec.hpp"

#include <stdexcept>

using namespace tvsolve;
using tvsolve_fuzz::violated;

namespace {

void check_numbers(const std::string& text) {
  try {
    const double v = parse_double(text, "v");
    if (!std::isfinite(v)) violated("parse_double('" + text + "') is not finite");
    if (!tvsolve_fuzz::same_bits(parse_double(format_number(v), "v"), v))
      violated("format_number(" + text + ") = " + format_number(v) + " does not read back");
  } catch (const std::invalid_argument&) {
  }
  try {
    const long i = parse_integer(text, "i");
    if (parse_integer(std::to_string(i), "i") != i) violated("parse_integer round trip: " + text);
  } catch (const std::invalid_argument&) {
  }
  try {
    const std::vector<double> list = parse_doubles(text, "list");
    std::size_t commas = 0;
    for (char c : text) commas += c == ',';
    if (list.size() != commas + 1) violated("parse_doubles('" + text + "') lost an entry");
  } catch (const std::invalid_argument&) {
  }
}

// After a schema's check, every typed read of its settings succeeds.
template <class R>
bool checked(const R& registry, const std::string& name, const Config& config) {
  const Schema& schema = registry.schema(name);
  try {
    schema.check(config, name);
  } catch (const std::invalid_argument&) {
    return false;
  }
  const Settings settings(schema, config);
  for (const Setting& s : schema.settings()) {
    try {
      switch (s.type) {
        case SettingType::Real: settings.real(s.key); break;
        case SettingType::Integer: settings.integer(s.key); break;
        case SettingType::Text:
        case SettingType::Choice: settings.text(s.key); break;
        case SettingType::RealList: settings.reals(s.key); break;
      }
    } catch (const std::invalid_argument& e) {
      violated(name + ": '" + s.key + "' passed the check but its typed read failed: " + e.what());
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  tvsolve_fuzz::Bytes bytes(data, size);
  const Plugins& plugins = builtin_plugins();
  const auto pick = [&bytes](const std::vector<std::string>& names) {
    return names[bytes.byte() % names.size()];
  };
  RunSpec spec;
  spec.problem = pick(plugins.problems.names());
  spec.stepper = pick(plugins.steppers.names());
  spec.backend = pick(plugins.backends.names());
  const std::string text = bytes.rest();
  Config flat;  // as PluginFlags::collect reads --set lines: KEY=VALUE, each key once
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos || eq == 0) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    check_numbers(value);
    if (flat.has(key)) return 0;  // the tool refuses a key given twice
    flat.set(key, value);
    try {
      flat.get_double(key, 0.0);
    } catch (const std::invalid_argument&) {
    }
    try {
      flat.get_int(key, 0);
    } catch (const std::invalid_argument&) {
    }
    try {
      flat.get_doubles(key);
    } catch (const std::invalid_argument&) {
    }
  }
  try {
    assign_settings(plugins, spec, flat);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  try {
    if (checked(plugins.backends, spec.backend, spec.backend_settings)) {
      const BackendMaker backend = plugins.backend(spec.backend, spec.backend_settings);
      if (checked(plugins.steppers, spec.stepper, spec.gains))
        plugins.steppers.create(spec.stepper, spec.gains, backend);
      if (checked(plugins.problems, spec.problem, spec.problem_settings) &&
          tvsolve_fuzz::small_sizes(spec.problem_settings))
        plugins.problem(spec.problem, spec.problem_settings, backend);
    }
  } catch (const std::invalid_argument&) {
    // a constraint across settings (NSN's stable triangle, m <= n): refused, as documented
  }
  return 0;
}
