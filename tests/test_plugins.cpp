// Plugins as files (plugin.hpp, plugin_loader.hpp): the test plugins of tests/plugins/, loaded
// by each route (--plugin, TVSOLVE_PLUGIN_PATH, an experiment file, load_plugin in this
// process), reach every command; a file that is not a plugin of this tvsolve is refused, one
// line naming it.
#include "cli_process.hpp"
#include "cli_runner.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiment_file.hpp"
#include "tvsolve/plugin_loader.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/version.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using tvsolve_test::run_cli;

const std::string kKinds = TVSOLVE_TEST_KINDS_PLUGIN;

long lines_of(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

// The text of a file.
std::string file_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What `tvsolve ARGS` refuses, checked to be one line naming `file` and exit code 2.
std::string refusal(const std::string& args, const std::string& file) {
  const auto out = run_cli(args);
  INFO(out.text);
  CHECK(out.code == 2);
  CHECK(lines_of(out.text) == 1);
  CHECK_THAT(out.text, Catch::Contains(file));
  return out.text;
}

}  // namespace

TEST_CASE("plugins: --plugin adds a problem, a stepper, a backend and a noise model to list",
          "[plugins][cli]") {
  const auto without = run_cli("list");
  REQUIRE(without.code == 0);
  CHECK_THAT(without.text, !Catch::Contains("plugin-sqrt"));
  const auto with = run_cli("--plugin " + kKinds + " list");
  REQUIRE(with.code == 0);
  for (const char* name : {"plugin-sqrt", "plugin-mni", "plugin-cod", "plugin-ramp", "offset"})
    CHECK_THAT(with.text, Catch::Contains(name));
  // The same file twice (--plugin and the variable) is loaded once, not a clash with itself.
  const auto twice = run_cli("--plugin " + kKinds + " --plugin=" + kKinds + " list",
                             "TVSOLVE_PLUGIN_PATH=" + kKinds);
  CHECK(twice.code == 0);
  // After the command, as before it (every command's help lists it: tests/test_cli_help.cpp).
  const auto after = run_cli("list --plugin " + kKinds);
  CHECK(after.code == 0);
  CHECK(after.text == with.text);
}

TEST_CASE("plugins: a plugin's stepper and backend, mni and cod renamed, give their runs bit for "
          "bit", "[plugins][cli]") {
  tvsolve_test::ScratchFolder dir;
  const std::string common = "--plugin " + kKinds +
                             " run --problem paper-linear --tf 1 --noise constant:10 --trace ";
  REQUIRE(run_cli(common + dir / "builtin.csv --stepper mni --backend cod").code == 0);
  const auto out = run_cli(common + dir / "plugin.csv --stepper plugin-mni --backend plugin-cod "
                                    "--theta 0.3 --noise plugin-ramp:2");
  INFO(out.text);
  REQUIRE(out.code == 0);
  // The gain and the noise reach the plugin's entries: the same flags on the built-ins agree.
  REQUIRE(run_cli(common + dir / "builtin-set.csv --stepper mni --backend cod --theta 0.3 "
                           "--noise plugin-ramp:2")
              .code == 0);
  CHECK(file_text(dir / "plugin.csv") == file_text(dir / "builtin-set.csv"));
  CHECK(file_text(dir / "plugin.csv") != file_text(dir / "builtin.csv"));
}

TEST_CASE("plugins: TVSOLVE_PLUGIN_PATH loads its files, and names itself when one is refused",
          "[plugins][cli]") {
  const auto out = run_cli("run --problem plugin-sqrt --problem.offset 3 --tf 1",
                           "TVSOLVE_PLUGIN_PATH=:" + kKinds + ":");
  INFO(out.text);
  CHECK(out.code == 0);
  const auto missing = run_cli("list", "TVSOLVE_PLUGIN_PATH=" + kKinds + ":/nonexistent/x.so");
  CHECK(missing.code == 2);
  CHECK(lines_of(missing.text) == 1);
  CHECK_THAT(missing.text, Catch::Contains("TVSOLVE_PLUGIN_PATH: plugin '/nonexistent/x.so' "
                                           "cannot be read"));
}

TEST_CASE("plugins: batch, tune and study see a plugin's entries", "[plugins][cli]") {
  tvsolve_test::ScratchFolder dir;
  const auto batch = run_cli("--plugin " + kKinds +
                             " batch --problem plugin-sqrt --stepper plugin-mni --tf 1 "
                             "--grid offset=2,4 --out " + dir / "batch.csv");
  INFO(batch.text);
  CHECK(batch.code == 0);
  CHECK(lines_of(file_text(dir / "batch.csv")) == 3);  // the header and two runs
  const auto study = run_cli("--plugin " + kKinds +
                             " study order --problem plugin-sqrt --stepper plugin-mni --tf 2 "
                             "--count 5 --no-plots --out " + dir / "study");
  INFO(study.text);
  CHECK(study.code == 0);
  CHECK_THAT(file_text(dir / "study/study-order-plugin-sqrt.md"), Catch::Contains("plugin-mni"));
#ifdef TVSOLVE_HAVE_NLOPT
  const auto tune = run_cli("--plugin " + kKinds +
                            " tune --problem plugin-sqrt --stepper plugin-mni --tf 1");
  INFO(tune.text);
  CHECK(tune.code == 0);
#endif
}

// The plugins are a field of the run (run_description.hpp): its JSON summary and its checkpoint
// record them, a resume loads them again, a study's Regenerate line gives them, and --plugin
// after the command loads them as before it.
TEST_CASE("plugins: a run's plugins reach its JSON, its checkpoint's resume and a study's "
          "Regenerate line", "[plugins][cli][run-description]") {
  tvsolve_test::ScratchFolder dir;
  const std::string canonical = std::filesystem::canonical(kKinds).string();
  const auto run = run_cli("run --plugin " + kKinds + " --problem plugin-sqrt --tf 2 --json " +
                           dir / "run.json --checkpoint " + dir / "run.ckpt --checkpoint-every 50");
  INFO(run.text);
  REQUIRE(run.code == 0);
  CHECK_THAT(file_text(dir / "run.json"), Catch::Contains("\"plugins\": [\"" + canonical + "\"]"));
  // The resume names no plugin: the checkpoint's are loaded (before: "unknown problem").
  const auto resumed = run_cli("run --resume " + dir / "run.ckpt --json " + dir / "resumed.json");
  INFO(resumed.text);
  CHECK(resumed.code == 0);
  CHECK_THAT(file_text(dir / "resumed.json"), Catch::Contains("plugin-sqrt"));
  // The built-ins alone: the field unset.
  REQUIRE(run_cli("run --tf 1 --json " + dir / "plain.json").code == 0);
  CHECK_THAT(file_text(dir / "plain.json"), Catch::Contains("\"plugins\": null"));
  const auto study = run_cli("--plugin " + kKinds + " study order --problem plugin-sqrt "
                             "--stepper plugin-mni --tf 2 --count 5 --no-plots --out " + dir / "s");
  INFO(study.text);
  REQUIRE(study.code == 0);
  const std::string md = file_text(dir / "s/study-order-plugin-sqrt.md");
  const std::size_t at = md.find("- Regenerate: `tvsolve ");
  REQUIRE(at != std::string::npos);
  const std::string line = md.substr(at + 23, md.find('`', at + 23) - at - 23);
  CHECK_THAT(line, Catch::Contains("--plugin=" + canonical));
  const auto again = run_cli(line);  // writes the same report again
  INFO(again.text);
  CHECK(again.code == 0);
}

TEST_CASE("plugins: an experiment file's plugins, relative to the file, and --dump keeps them",
          "[plugins][cli][toml]") {
#ifdef TVSOLVE_HAVE_TOML
  tvsolve_test::ScratchFolder dir;
  const std::string relative =
      std::filesystem::relative(std::filesystem::canonical(kKinds), dir.path()).string();
  std::ofstream(dir / "run.toml") << "plugins = [\"" << relative << "\"]\n"
                                  << "problem = \"plugin-sqrt\"\nstepper = \"plugin-mni\"\n"
                                  << "tf = 1.0\n[settings]\noffset = 3.0\n";
  const auto out = run_cli("run " + dir / "run.toml --dump " + dir / "dumped.toml");
  INFO(out.text);
  REQUIRE(out.code == 0);
  const std::string dumped = file_text(dir / "dumped.toml");
  CHECK_THAT(dumped, Catch::Contains("plugins = [\"" +
                                     std::filesystem::canonical(kKinds).string() + "\"]"));
  CHECK(run_cli("run " + dir / "dumped.toml").code == 0);
  // Without its plugin the file's problem is unknown; with a wrong path, the place is named.
  std::ofstream(dir / "bad.toml") << "plugins = [\"nothing-here.so\"]\nproblem = \"plugin-sqrt\"\n";
  const auto bad = run_cli("run " + dir / "bad.toml");
  CHECK(bad.code == 2);
  CHECK(lines_of(bad.text) == 1);
  CHECK_THAT(bad.text, Catch::Contains("bad.toml:1:") && Catch::Contains("nothing-here.so"));
  // read_experiment_file does not load: the plugin must be in the set it is given.
  CHECK_THROWS_WITH(tvsolve::read_experiment_file(dir / "run.toml", tvsolve::builtin_plugins()),
                    Catch::Contains("is not loaded into this plugin set"));
#endif
}

TEST_CASE("plugins: another version, another layout, a non-plugin, a missing file and a clash "
          "are refused in one line", "[plugins][cli]") {
  const std::string version = std::string("this is tvsolve ") + tvsolve::kVersion;
  const std::string other = TVSOLVE_TEST_OTHER_VERSION_PLUGIN;
  CHECK_THAT(refusal("--plugin " + other + " list", other),
             Catch::Contains("was built against tvsolve 0.0.1; " + version));
  const std::string layout = TVSOLVE_TEST_OTHER_LAYOUT_PLUGIN;
  CHECK_THAT(refusal("--plugin " + layout + " list", layout),
             Catch::Contains("another C++ ABI or other headers"));
  const std::string not_plugin = TVSOLVE_TEST_NOT_A_PLUGIN;
  CHECK_THAT(refusal("--plugin " + not_plugin + " run --tf 1", not_plugin),
             Catch::Contains("is not a tvsolve plugin") && Catch::Contains(version));
  // A file that is no shared library at all.
  tvsolve_test::ScratchFolder dir;
  std::ofstream(dir / "text.so") << "not an ELF file\n";
  CHECK_THAT(refusal("--plugin " + dir / "text.so" + " list", dir / "text.so"),
             Catch::Contains("cannot be loaded"));
  CHECK_THAT(refusal("--plugin " + dir / "missing.so" + " list", dir / "missing.so"),
             Catch::Contains("cannot be read"));
  const std::string clash = TVSOLVE_TEST_CLASH_PLUGIN;
  CHECK_THAT(refusal("--plugin " + clash + " list", clash),
             Catch::Contains("problem 'paper-linear' is registered already"));
}

TEST_CASE("plugins: load_plugin grows a set, leaves it whole when refused, and loads a file once",
          "[plugins]") {
  tvsolve::Plugins plugins = tvsolve::builtin_plugins();
  const auto names = plugins.problems.names();
  CHECK_THROWS_WITH(tvsolve::load_plugin(plugins, TVSOLVE_TEST_CLASH_PLUGIN),
                    Catch::Contains("is registered already"));
  CHECK(plugins.problems.names() == names);  // not even the clash plugin's first problem
  CHECK(plugins.files.empty());
  tvsolve::load_plugin(plugins, kKinds);
  tvsolve::load_plugin(plugins, kKinds);  // the same file: once
  REQUIRE(plugins.files.size() == 1);
  CHECK(plugins.files[0] == std::filesystem::canonical(kKinds).string());
  CHECK(plugins.problems.contains("plugin-sqrt"));
  CHECK(!tvsolve::builtin_plugins().problems.contains("plugin-sqrt"));  // a copy grew
  // Its problem runs in this process and solves x² = offset + sin t.
  tvsolve::RunSpec spec;
  spec.problem = "plugin-sqrt";
  spec.problem_settings.set("offset", "3");
  spec.stepper = "plugin-mni";
  spec.options.tf = 1.0;
  const tvsolve::Result r = tvsolve::run(plugins, spec);
  REQUIRE(r.summary.status == tvsolve::RunStatus::Completed);
  // x_final is the state of the last sample, t = tf - dt = 0.99.
  CHECK(r.x_final[0] * r.x_final[0] == Approx(3 + std::sin(0.99)).epsilon(1e-3));
}

TEST_CASE("plugins: the variable's and the command line's plugin files", "[plugins]") {
  using V = std::vector<std::string>;
  CHECK(tvsolve::plugin_path_files("") == V{});
  CHECK(tvsolve::plugin_path_files("a.so::b/c.so:") == V{"a.so", "b/c.so"});
  const char* argv[] = {"tvsolve", "--plugin", "a.so", "--plugin=b.so", "run", "--plugin", "c.so"};
  // Before the command and after it (`run --plugin`, as a Regenerate line gives them).
  CHECK(tvsolve::plugin_arguments(7, argv) == V{"a.so", "b.so", "c.so"});
  const char* dangling[] = {"tvsolve", "--plugin"};
  CHECK(tvsolve::plugin_arguments(2, dangling) == V{});
}
