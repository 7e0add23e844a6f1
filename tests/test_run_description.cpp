// The run description's one field list (run_description.hpp): random descriptions round-trip
// through every format — TOML, checkpoint, command line — and every pair of them, equal field
// by field (doubles bit for bit); and no field is unreachable from any surface. The JSON and
// Python round trips are in python/tests/test_run_description.py.
#include "command_line_round_trip.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/report/summary_json.hpp"
#include "tvsolve/run_description.hpp"
#ifdef TVSOLVE_HAVE_TOML
#include "tvsolve/experiment_file.hpp"
#endif

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace {

using namespace tvsolve;

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  bool coin() { return std::uniform_int_distribution<int>(0, 1)(rng_) == 1; }
  std::size_t index(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  // Doubles of every magnitude and sign, integers and "round" ones among them.
  double real() {
    switch (index(4)) {
      case 0: return static_cast<double>(static_cast<int>(index(2001)) - 1000);
      case 1: return std::uniform_real_distribution<double>(-1e3, 1e3)(rng_);
      case 2: return (coin() ? 1 : -1) * std::pow(10.0, std::uniform_real_distribution<double>(-300, 300)(rng_));
      default: return 1.0 / 3.0 * static_cast<double>(index(100) + 1);
    }
  }
  double positive() {
    const double v = std::fabs(real());
    return v > 0 ? v : 1.0;
  }
  double real_in(const Range& r) {
    for (int tries = 0; tries < 100; ++tries) {
      double v = real();
      if (std::isfinite(r.min) && std::isfinite(r.max))
        v = r.min + (r.max - r.min) * std::uniform_real_distribution<double>(0.01, 0.99)(rng_);
      else if (std::isfinite(r.min))
        v = r.min + std::abs(v) + 1e-3;
      if (r.contains(v)) return v;
    }
    FAIL("no value drawn in " << r.text());
    return 0.0;
  }
  // Text no surface may mangle: quotes, backslashes, blanks, '=', '%', '#', control bytes,
  // UTF-8; never empty, never NUL (neither can pass through argv).
  std::string text() {
    static const std::vector<std::string> pieces = {
        "a", "Z", "0", " ", "\"", "\\", "'", "=", "%", "#", ",", ":", "\n", "\t", "\x01",
        "\x7f", "é", "→", "[", "]", "{", "}", "-", ".", "/", "${x}", "$(rm)"};
    std::string out;
    const std::size_t n = 1 + index(8);
    for (std::size_t i = 0; i < n; ++i) out += pieces[index(pieces.size())];
    return out;
  }
  template <class R>
  std::string name(const R& registry) {
    const std::vector<std::string> names = registry.names();
    return names[index(names.size())];
  }
  // Each setting of `schema` given or not, with a value it accepts, in its canonical text;
  // drawn again until the schema's rules (NSN's 2*a1 + a2 < 4) accept the whole.
  Config settings(const Schema& schema) {
    for (int tries = 0; tries < 100; ++tries) {
      Config c = some_settings(schema);
      if (schema.problem(c, "draw").empty()) return c;
    }
    FAIL("no settings drawn that the rules of the schema accept");
    return {};
  }
  Config some_settings(const Schema& schema) {
    Config c;
    for (const Setting& s : schema.settings()) {
      if (!coin()) continue;
      switch (s.type) {
        case SettingType::Real: c.set(s.key, format_number(real_in(s.range))); break;
        case SettingType::Integer: {
          const double lo = std::max(s.range.min, -1000.0), hi = std::min(s.range.max, 1000.0);
          long v = static_cast<long>(std::ceil(lo + (s.range.min_open ? 1 : 0)));
          v += static_cast<long>(index(static_cast<std::size_t>(std::max(1.0, hi - v))));
          if (!s.range.contains(static_cast<double>(v))) v = static_cast<long>(std::ceil(lo));
          if (s.range.contains(static_cast<double>(v))) c.set(s.key, std::to_string(v));
          break;
        }
        case SettingType::Choice: c.set(s.key, s.choices[index(s.choices.size())]); break;
        case SettingType::Text: c.set(s.key, text()); break;
        case SettingType::Bool: c.set(s.key, coin() ? "true" : "false"); break;
        case SettingType::RealList: {
          std::string list;
          for (std::size_t i = 0, n = 1 + index(3); i < n; ++i)
            list += (i ? "," : "") + format_number(real_in(s.range));
          c.set(s.key, list);
          break;
        }
      }
    }
    return c;
  }

  Experiment experiment(const Plugins& plugins) {
    Experiment e;
    RunSpec& s = e.spec;
    s.problem = name(plugins.problems);
    s.stepper = name(plugins.steppers);
    s.backend = name(plugins.backends);
    s.problem_settings = settings(plugins.problems.schema(s.problem));
    s.gains = settings(plugins.steppers.schema(s.stepper));
    s.backend_settings = settings(plugins.backends.schema(s.backend));
    // Each number as its field accepts it alone (dt and the threshold > 0, a window not empty;
    // what depends on several is the run's check, not the formats'), each noise spec a model's.
    s.options.dt = positive();
    s.options.t0 = real();
    s.options.tf = real();
    if (coin()) {
      const double a = real(), b = real();
      if (a != b) s.options.window = Window{std::min(a, b), std::max(a, b)}, s.options.window_set = true;
    }
    for (std::size_t i = 0, n = index(4); i < n; ++i)
      s.noise.push_back(coin() ? "constant:" + format_number(real())
                               : "uniform:" + format_number(real()) + "," + format_number(positive()));
    s.options.injection = noise_injections()[index(noise_injections().size())];
    s.seed = std::uniform_int_distribution<std::uint64_t>(0, (1ull << 63) - 1)(rng_);
    for (std::size_t i = 0, n = coin() ? index(5) : 0; i < n; ++i) s.x0.push_back(real());
    s.options.divergence_threshold = positive();
    s.options.divergence_growth = coin() ? 0.0 : 1.0 + positive();
    if (coin()) e.outputs.trace = text();
    e.outputs.trace_state = coin();
    if (coin()) e.outputs.json = text();
    if (coin()) e.outputs.plot = text();
    return e;
  }

 private:
  std::mt19937_64 rng_;
};

// The three codecs this program can run, each a round trip of one experiment.
#ifdef TVSOLVE_HAVE_TOML
Experiment through_toml(const Experiment& e) {
  const Plugins& plugins = builtin_plugins();
  return parse_experiment(experiment_to_toml(e, plugins), "draw.toml", plugins);
}
#endif

// A checkpoint holds the description, not the outputs.
Experiment through_checkpoint(const Experiment& e) {
  Checkpoint c;
  c.spec = e.spec;
  Experiment back;
  back.spec = parse_checkpoint(format_checkpoint(c), "draw").spec;
  back.outputs = e.outputs;
  return back;
}

using tvsolve_test::through_command_line;

using Codec = Experiment (*)(const Experiment&);
struct NamedCodec {
  const char* name;
  Codec codec;
};
const std::vector<NamedCodec>& codecs() {
  static const std::vector<NamedCodec> all = {
#ifdef TVSOLVE_HAVE_TOML
      {"toml", through_toml},
#endif
      {"checkpoint", through_checkpoint},
      {"command line", through_command_line}};
  return all;
}

}  // namespace

TEST_CASE("run description: random descriptions round-trip through every format and pair",
          "[run-description]") {
  const Plugins& plugins = builtin_plugins();
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    Draw draw(seed);
    const Experiment e = draw.experiment(plugins);
    for (const NamedCodec& first : codecs()) {
      const Experiment once = first.codec(e);
      INFO("seed " << seed << ", through " << first.name << "\n" << command_line_of(e).size()
                   << " flags");
      REQUIRE(first_difference(e, once, true) == "");
      for (const NamedCodec& second : codecs()) {
        INFO("then through " << second.name);
        REQUIRE(first_difference(e, second.codec(once), true) == "");
      }
    }
  }
}

// Each field alone set away from its default: every surface must carry the difference, so a
// surface that skipped a field (or wrote it and never read it) fails here by the field's name.
TEST_CASE("run description: no field is unreachable from any surface", "[run-description]") {
  const Plugins& plugins = builtin_plugins();
  const Experiment defaults;
  for (const RunField& f : run_fields()) {
    INFO("field " << f.key);
    // Its values are plugin files that load: each surface carries it in test_user_plugins.cpp.
    if (f.key == "plugins") continue;
    Experiment e;
    FieldValue v = f.get(e);
    switch (f.kind) {
      case FieldKind::Text: v.text = f.plugin == PluginKind::Problem   ? "rotation2x2"
                                     : f.plugin == PluginKind::Stepper ? "nri"
                                     : f.plugin == PluginKind::Backend ? "svd"
                                     : f.key == "injection"            ? "squared"
                                                                       : "out/x";
        break;
      case FieldKind::Real: v.real = f.key == "divergence-growth" ? 2.0 : 0.125; break;  // >= 1
      case FieldKind::Count: v.count = 77; break;
      case FieldKind::Flag: v.flag = true; break;
      case FieldKind::Reals: v.reals = {0.25, 0.5}; break;
      case FieldKind::Texts: v.texts = {"constant:3"}; break;
      case FieldKind::Settings: {
        Draw draw(3);
        while (v.settings.entries().empty())
          v.settings = draw.settings(plugin_schema(plugins, e, f.plugin));
        break;
      }
    }
    f.set(e, v);
    REQUIRE(first_difference(defaults, e, true) == f.key);
    for (const NamedCodec& c : codecs()) {
      INFO("through " << c.name);
      if (std::string(c.name) == "checkpoint" && f.role == FieldRole::Output) continue;
      CHECK(first_difference(defaults, c.codec(e), true) == f.key);
    }
    // JSON has no reader here: its line for the field must show the new value, not the default's.
    const auto json_line = [&f, &plugins](const Experiment& x) {
      const std::string json = report::experiment_json(x, plugins);
      const std::size_t at = json.find("\"" + f.key + "\": ");
      REQUIRE(at != std::string::npos);
      return json.substr(at, json.find('\n', at) - at);
    };
    CHECK(json_line(e) != json_line(defaults));
  }
}

TEST_CASE("run description: a difference is named by its field", "[run-description]") {
  Experiment a, b;
  CHECK(first_difference(a, b, true) == "");
  b.spec.options.dt = 0.02;
  CHECK(first_difference(a, b) == "dt");
  b = a;
  b.spec.gains.set("theta", "0.5");
  CHECK(first_difference(a, b) == "gains");
  b = a;
  b.outputs.trace = "t.csv";
  CHECK(first_difference(a, b) == "");  // an output is no part of the description
  CHECK(first_difference(a, b, true) == "trace");
  b = a;
  b.spec.options.t0 = -0.0;  // bit for bit: -0 is not 0
  CHECK(first_difference(a, b) == "t0");
}

TEST_CASE("run description: settings in long and short forms, clashes and ambiguity named",
          "[run-description]") {
  const Plugins& plugins = builtin_plugins();
  RunSpec spec;
  spec.stepper = "nsn";
  assign_settings(plugins, spec, Config().set("stepper.a1", "1.5").set("m", "4"));
  CHECK(spec.gains.get_string("a1", "") == "1.5");
  CHECK(spec.problem_settings.get_string("m", "") == "4");
  CHECK_THROWS_WITH(assign_settings(plugins, spec, Config().set("a1", "1").set("stepper.a1", "2")),
                    Catch::Contains("given twice"));
  CHECK_THROWS_WITH(assign_settings(plugins, spec, Config().set("backend.a1", "1")),
                    Catch::Contains("backend 'cod' has no setting 'a1'"));
  // A key two of the run's plugins declare: the short form is refused, naming both long forms.
  Plugins mine = plugins;
  mine.backends.add("twin", "a backend with a setting named as a problem's",
                    Schema().real("m", 1, "m"),
                    [&plugins](const Settings&) { return plugins.backend("cod")(); });
  spec = RunSpec{};
  spec.backend = "twin";
  CHECK_THROWS_WITH(assign_settings(mine, spec, Config().set("m", "3")),
                    Catch::Contains("both problem 'paper-linear' and backend 'twin'") &&
                        Catch::Contains("problem.m or backend.m"));
  assign_settings(mine, spec, Config().set("backend.m", "3"));
  CHECK(spec.backend_settings.get_string("m", "") == "3");
  CHECK(spec.problem_settings.entries().empty());
}
