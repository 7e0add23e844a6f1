// Each setting declared once (issue 18, item 1): a setting added to a plugin's options
// declaration reaches every surface — `tvsolve list`, TOML, JSON, checkpoints, flags — and the
// rules of a schema are what the options' IsValid, the registry and the tuner all refuse.
#include "docs_settings_example.hpp"
#include "run_flags.hpp"

#include "tvsolve/backends/sparse.hpp"
#include "tvsolve/builtin.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/report/plugin_list.hpp"
#include "tvsolve/report/summary_json.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/steppers/rules.hpp"
#ifdef TVSOLVE_HAVE_TOML
#include "tvsolve/experiment_file.hpp"
#endif
#include "tvsolve/experiments/tune.hpp"

#include <catch2/catch.hpp>

namespace {

using namespace tvsolve;

// The built-in set plus "leaky", a ZNN whose settings are LeakyOptions'.
Plugins with_leaky() {
  Plugins plugins = builtin_plugins();
  plugins.steppers.add("leaky", "ZNN, its options declared once", LeakyOptions::settings().schema(),
                       [](const Settings& s, const BackendMaker& backend) {
                         const LeakyOptions o = LeakyOptions::settings().read(s);
                         ZnnOptions znn;
                         znn.eta = o.gain;
                         return std::make_unique<Znn>(backend(), znn);
                       });
  return plugins;
}

Experiment leaky_experiment() {
  Experiment e;
  e.spec.stepper = "leaky";
  e.spec.gains = Config().set("verbose", "true").set("leak", "0.25");
  e.spec.backend = "cg";
  e.spec.backend_settings = Config().set("warm_start", "false");
  return e;
}

Experiment through_flags(const Plugins& plugins, std::vector<std::string> args) {
  CLI::App app("tvsolve");
  CLI::App* cmd = app.add_subcommand("run");
  cli::RunFlags flags;
  flags.add_to(*cmd, true);
  flags.settings.add_to(*cmd, plugins);
  args.insert(args.begin(), "run");
  std::vector<const char*> argv = {"tvsolve"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return flags.resolve(plugins, *cmd);
}

}  // namespace

TEST_CASE("settings once: a declared setting reaches list, TOML, JSON, checkpoint and flags",
          "[schema][settings-once]") {
  const Plugins plugins = with_leaky();
  const std::string list = report::plugin_list_text(plugins);
  CHECK_THAT(list, Catch::Contains("verbose (boolean, default false) — say more"));
  CHECK_THAT(list, Catch::Contains("gain (number in (0, 2), default 0.5) — its gain"));
  CHECK_THAT(list, Catch::Contains("rule: gain + leak < 2"));
  CHECK_THAT(list, Catch::Contains("warm_start (boolean, default true)"));
  CHECK_THAT(report::plugin_list_text(builtin_plugins()), !Catch::Contains("leaky"));

  const Experiment e = leaky_experiment();
#ifdef TVSOLVE_HAVE_TOML
  const std::string toml = experiment_to_toml(e, plugins);
  CHECK_THAT(toml, Catch::Contains("verbose = true\n") && Catch::Contains("warm_start = false\n") &&
                       Catch::Contains("leak = 0.25\n"));
  CHECK_THAT(toml, Catch::Contains("# gain = 0.5  # its gain"));  // the default, as a comment
  const Experiment back = parse_experiment(toml, "leaky.toml", plugins);
  CHECK(first_difference(e, back, true) == "");
  CHECK(back.spec.gains.get_string("verbose", "") == "true");
  // A TOML boolean is read as the Bool's text; a TOML string "yes" is refused.
  const Experiment typed = parse_experiment(
      "stepper = \"leaky\"\n[gains]\nverbose = false\n", "typed.toml", plugins);
  CHECK(typed.spec.gains.get_string("verbose", "") == "false");
  CHECK_THROWS_WITH(parse_experiment("stepper = \"leaky\"\n[gains]\nverbose = \"yes\"\n",
                                     "yes.toml", plugins),
                    Catch::Contains("verbose = 'yes' is not a boolean: true or false (write true)"));
#endif
  const std::string json = report::summary_json(e, Summary{}, plugins);
  CHECK_THAT(json, Catch::Contains("\"verbose\": true") && Catch::Contains("\"warm_start\": false") &&
                       Catch::Contains("\"leak\": 0.25"));

  Checkpoint c;
  c.spec = e.spec;
  const Checkpoint read = parse_checkpoint(format_checkpoint(c), "leaky");
  CHECK(read.spec.gains.get_string("verbose", "") == "true");
  CHECK(read.spec.backend_settings.get_string("warm_start", "") == "false");

  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--stepper", "leaky", "--verbose", "true", "--leak", "0.25", "--backend", "cg",
            "--warm_start", "false"},
           {"--stepper", "leaky", "--stepper.verbose", "true", "--stepper.leak", "0.25",
            "--backend", "cg", "--backend.warm_start", "false"}}) {
    INFO(args[3]);
    const Experiment flagged = through_flags(plugins, args);
    CHECK(first_difference(e, flagged) == "");
  }
  // The factory reads what was declared: the struct's fields from the settings.
  const Settings settings(LeakyOptions::settings().schema(), e.spec.gains);
  const LeakyOptions o = LeakyOptions::settings().read(settings);
  CHECK(o.verbose);
  CHECK(o.leak == 0.25);
  CHECK(o.gain == 0.5);  // the struct's default is the schema's
}

TEST_CASE("settings once: a rule of the schema is refused by the registry and by IsValid alike",
          "[schema][settings-once]") {
  const Plugins plugins = with_leaky();
  const Config bad = Config().set("gain", "1.5").set("leak", "0.75");
  CHECK_THROWS_WITH(plugins.stepper("leaky", bad),
                    Catch::Contains("stepper 'leaky': gain = 1.5, leak = 0.75 is outside the "
                                    "stable region (rule: gain + leak < 2)"));
  LeakyOptions o;
  o.gain = 1.5;
  o.leak = 0.75;
  std::string why;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "leaky: gain = 1.5, leak = 0.75 is outside the stable region (rule: gain + leak < 2)");
  o.leak = 0.25;
  CHECK(o.IsValid(&why));
  CHECK_NOTHROW(plugins.stepper("leaky", Config().set("gain", "1.5").set("leak", "0.25")));

  // A rule that is not linear, through the same check, naming the plugin and the rule.
  Plugins more = plugins;
  more.backends.add("even", "cod with a rule",
                    Schema()
                        .integer("a", 2, "one")
                        .integer("b", 2, "another")
                        .rule("a + b is even",
                              [](const Settings& s) {
                                return (s.integer("a") + s.integer("b")) % 2 == 0
                                           ? std::string()
                                           : "a = " + std::to_string(s.integer("a")) + ", b = " +
                                                 std::to_string(s.integer("b")) + " have an odd sum";
                              }),
                    [](const Settings&) { return builtin_plugins().backend("cod", {})(); });
  CHECK_NOTHROW(more.backends.create("even", Config().set("a", "3").set("b", "5")));
  CHECK_THROWS_WITH(more.backends.create("even", Config().set("a", "3")),
                    Catch::Equals("backend 'even': a = 3, b = 2 have an odd sum (rule: a + b is even)"));
}

TEST_CASE("settings once: Bool settings take true and false only", "[schema][settings-once]") {
  const Schema& cg = builtin_plugins().backends.schema("cg");
  REQUIRE(cg.find("warm_start")->type == SettingType::Bool);
  CHECK(cg.problem(Config().set("warm_start", "false"), "cg").empty());
  CHECK_THAT(cg.problem(Config().set("warm_start", "no"), "backend 'cg'"),
             Catch::Equals("backend 'cg': warm_start = 'no' is not a boolean: true or false "
                           "(write false)"));
  CHECK_THAT(cg.problem(Config().set("warm_start", "1"), "backend 'cg'"),
             Catch::Contains("is not a boolean"));
  CgOptions cold;
  cold.warm_start = false;
  CHECK(CgOptions::settings().config(cold).get_string("warm_start", "") == "false");
  const Settings s(cg, Config().set("warm_start", "false"));
  CHECK_FALSE(CgOptions::settings().read(s).warm_start);
  // cg's IsValid is its schema's verdict: the same range, the same words.
  CgOptions bad;
  bad.history = CgOptions::kMaxHistory + 1;
  std::string why;
  CHECK_FALSE(bad.IsValid(&why));
  CHECK(why == "cg: history = 65 is outside [0, 64]");
  CHECK_THAT(builtin_plugins().backends.schema("cg").problem(Config().set("history", "65"), "cg"),
             Catch::Equals(why));
}

TEST_CASE("settings once: each dense backend declares and reads only its own settings",
          "[schema][settings-once][backend]") {
  const Plugins& plugins = builtin_plugins();
  CHECK(plugins.backends.schema("dls").find("damping") != nullptr);
  CHECK(plugins.backends.schema("dls").find("max_condition") == nullptr);
  CHECK(plugins.backends.schema("cholesky").find("max_condition") != nullptr);
  CHECK(plugins.backends.schema("cholesky").find("damping") == nullptr);
  CHECK(plugins.backends.schema("cod").settings().size() == 1);
  CHECK_THROWS_WITH(plugins.backends.create("cod", Config().set("damping", "0.1")),
                    Catch::Contains("backend 'cod' has no setting 'damping'"));
  const auto dls = PseudoInverseOptions::settings({"rank_tolerance", "damping"});
  const PseudoInverseOptions o =
      dls.read(Settings(dls.schema(), Config().set("damping", "0.5").set("rank_tolerance", "0.1")));
  CHECK(o.damping == 0.5);
  CHECK(o.rank_tolerance == 0.1);
  CHECK(o.max_condition == PseudoInverseOptions{}.max_condition);
}

TEST_CASE("settings once: NSN's triangle is refused alike by the schema, IsValid and the tuner",
          "[schema][settings-once][stability]") {
  const Schema& nsn = builtin_plugins().steppers.schema("nsn");
  CHECK(default_tuned_gains(nsn) == std::vector<std::string>{"a1", "a2"});
  const std::vector<GainConstraint> constraints = stability_constraints(nsn);
  REQUIRE(constraints.size() == 1);
  CHECK(constraints[0].text == "2*a1 + a2 < 4");
  // The tuner's region: each gain in its schema range, and every constraint.
  auto tuner_accepts = [&](double a1, double a2) {
    const std::map<std::string, double> at{{"a1", a1}, {"a2", a2}};
    for (const auto& [key, v] : at)
      if (!nsn.find(key)->range.contains(v)) return false;
    for (const GainConstraint& c : constraints) {
      double sum = 0.0;
      for (const auto& [key, coefficient] : c.coefficients) sum += coefficient * at.at(key);
      if (!(sum < c.bound)) return false;
    }
    return true;
  };
  int refused = 0, accepted = 0;
  for (double a1 : {-0.5, 0.0, 1e-9, 0.5, 1.0, 1.5, 1.9, 2.0, 2.5})
    for (double a2 : {-1.0, 0.0, 1e-9, 0.2, 1.0, 2.0, 2.2, 3.0, 3.9, 4.0, 5.0}) {
      INFO("a1 = " << a1 << ", a2 = " << a2);
      const bool by_schema =
          nsn.problem(Config().set("a1", a1).set("a2", a2), "stepper 'nsn'").empty();
      const bool by_options = NsnOptions{a1, a2}.IsValid(nullptr);
      const bool jury = a1 > 0 && a1 < 2 && a2 > 0 && 2 * a1 + a2 < 4;  // docs/theory.md
      CHECK(by_schema == jury);
      CHECK(by_options == jury);
      CHECK(tuner_accepts(a1, a2) == jury);
      (jury ? accepted : refused) += 1;
    }
  CHECK(accepted > 10);  // the grid has points on both sides
  CHECK(refused > 10);
  // The message of one refusal, from the schema and from IsValid: the same rule named.
  std::string why;
  CHECK_FALSE(NsnOptions{1.0, 2.0}.IsValid(&why));
  CHECK(why == "nsn: a1 = 1, a2 = 2 is outside the stable region (Jury's test, docs/theory.md) "
               "(rule: 2*a1 + a2 < 4)");
  CHECK(nsn.problem(Config().set("a1", 1.0).set("a2", 2.0), "nsn") == why);
}
