// `tvsolve --help` and every command's: the examples and the exit codes, none of CLI11's type
// names, every example shown runs as shown, and docs/cli.md's table of exit codes is the code's.
#include "cli_process.hpp"
#include "cli_runner.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/report/cli_help.hpp"
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/exit_codes.hpp"
#include "tvsolve/simulate.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using tvsolve_test::run_cli;

// The help of the command at `path` ("" the tool).
std::string help_of(const std::string& path) {
  const auto out = run_cli(path + (path.empty() ? "" : " ") + "--help");
  INFO(path << ":\n" << out.text);
  REQUIRE(out.code == 0);
  return out.text;
}

// Every command, found through the helps' "Subcommands:" lists (a new command is not missed).
std::vector<std::string> commands(const std::string& path = "") {
  std::vector<std::string> all = {path};
  std::istringstream help(help_of(path));
  bool listing = false;
  for (std::string line; std::getline(help, line);) {
    if (line == "Subcommands:") listing = true;
    else if (line.empty() || line[0] != ' ') listing = false;
    else if (listing) {
      const std::string name = line.substr(2, line.find(' ', 2) - 2);
      for (const std::string& sub : commands(path.empty() ? name : path + " " + name))
        all.push_back(sub);
    }
  }
  return all;
}

// Runs each example of `path` in order in one empty folder.
void run_examples(const std::string& path) {
  tvsolve_test::ScratchFolder dir;
  for (const std::string& example : tvsolve::report::help_examples(path)) {
    INFO("the example `" << example << "` of `" << path << " --help`");
    REQUIRE(example.rfind("tvsolve ", 0) == 0);
#ifndef TVSOLVE_HAVE_NLOPT
    if (path == "tune") continue;  // not built
#endif
    if (example.find(".png") != std::string::npos && !tvsolve::report::gnuplot_available()) continue;
    const auto out = run_cli(example.substr(8), "cd '" + dir.path() + "' &&");
    INFO(out.text);
    CHECK(out.code == 0);
  }
}

}  // namespace

TEST_CASE("help: every command shows its examples and the exit codes, without CLI11's type names",
          "[cli][help]") {
  const std::vector<std::string> all = commands();
  CHECK(all.size() >= 15);  // the tool, 8 commands, 2 studies, 5 reproductions
  const std::regex noise(R"(\b(TEXT|FLOAT|INT|UINT|UINT64|INT64|BOOLEAN)\b|:[A-Z]{3,}|\{(true|false)\})");
  for (const std::string& path : all) {
    INFO("`tvsolve " << path << " --help`");
    const std::string help = help_of(path);
    std::smatch found;
    CHECK_FALSE(std::regex_search(help, found, noise));
    if (!found.empty()) UNSCOPED_INFO("shows " << found.str());
    CHECK_THAT(help, Catch::Contains(tvsolve::report::help_footer(path)));
    CHECK_THAT(help, Catch::Contains("Exit codes:") && Catch::Contains("130  interrupted"));
    CHECK_THAT(help, Catch::Contains("Examples:\n  tvsolve "));
    // Every command takes the plugin files after it too (`tvsolve list --plugin PATH`).
    CHECK_THAT(help, Catch::Contains("--plugin PATH"));
  }
  // The table: one row per code, each status of a run among them with its code.
  for (const tvsolve::RunStatus status :
       {tvsolve::RunStatus::Completed, tvsolve::RunStatus::Diverged, tvsolve::RunStatus::NonFinite,
        tvsolve::RunStatus::Singular, tvsolve::RunStatus::EvaluationFailed,
        tvsolve::RunStatus::NotConverged, tvsolve::RunStatus::Interrupted,
        tvsolve::RunStatus::OutOfMemory, tvsolve::RunStatus::Fold}) {
    bool listed = false;
    for (const tvsolve::ExitCode& c : tvsolve::exit_codes())
      listed = listed || c.code == tvsolve::process_exit_code(status);
    CHECK(listed);
  }
}

TEST_CASE("help: docs/cli.md's exit codes are the table of the code", "[cli][help][docs]") {
  std::ifstream in(std::string(TVSOLVE_SOURCE_DIR) + "/docs/cli.md");
  const std::string doc{std::istreambuf_iterator<char>(in), {}};
  const std::string begin = "<!-- exit codes: begin -->\n", end = "<!-- exit codes: end -->";
  const std::size_t from = doc.find(begin), to = doc.find(end);
  REQUIRE(from != std::string::npos);
  REQUIRE(to != std::string::npos);
  CHECK(doc.substr(from + begin.size(), to - from - begin.size()) ==
        tvsolve::report::exit_codes_markdown());
  // The row of --backend names every backend this build has (`tvsolve list`).
  const std::size_t row = doc.find("| `--backend NAME` |");
  REQUIRE(row != std::string::npos);
  const std::string line = doc.substr(row, doc.find('\n', row) - row);
  for (const std::string& name : tvsolve::builtin_plugins().backends.names()) {
    INFO("backend " << name);
    CHECK_THAT(line, Catch::Contains("`" + name + "`"));
  }
}

TEST_CASE("help: the examples of run, batch, batch-merge, list, tune and plot run as shown",
          "[cli][help][examples]") {
  for (const std::string path : {"", "run", "batch", "batch-merge", "list", "tune", "plot"})
    run_examples(path);
}

// [unsanitized]: not in the sanitizer builds, where it would run every reproduction a second
// time at full size (most of the ASan suite's time); the golden test runs each one there.
TEST_CASE("help: the examples of the studies and the reproductions run as shown",
          "[cli][help][examples][long][unsanitized]") {
  for (const std::string& path : commands())
    if (path.rfind("study", 0) == 0 || path.rfind("reproduce", 0) == 0) run_examples(path);
}
