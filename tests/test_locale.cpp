// Issue 23, item 12: in a process whose locale writes a decimal comma (a Python that called
// locale.setlocale(LC_ALL, "") under de_DE.UTF-8, a C++ host that set std::locale::global),
// every run with a real setting failed ("theta: '0.25' is not a number") and traces were
// written with commas. Here the suite's parsing and writing run under such a locale: the
// numbers read and written are the "C" locale's, bit for bit the same as without it.
//
// The locale is made by scripts/install-deps.sh (localedef -i de_DE -f UTF-8 de_DE.UTF-8); a
// machine without it fails these tests, naming the command, rather than skipping them.
#include "cli_process.hpp"
#include "cli_runner.hpp"
#include "command_line_round_trip.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/checkpoint.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/report/run_figure.hpp"
#include "tvsolve/report/summary_json.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/work_budget.hpp"
#ifdef TVSOLVE_HAVE_TOML
#include "tvsolve/experiment_file.hpp"
#endif

#include <catch2/catch.hpp>

#include <clocale>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>

using namespace tvsolve;

namespace {

constexpr const char* kCommaLocale = "de_DE.UTF-8";

// The C and the C++ global locales set to de_DE.UTF-8 while it lives (std::locale::global of a
// named locale calls setlocale(LC_ALL, …) too), both restored after.
class CommaLocale {
 public:
  CommaLocale() : cpp_before_(std::locale()), c_before_(std::setlocale(LC_ALL, nullptr)) {
    try {
      std::locale::global(std::locale(kCommaLocale));
    } catch (const std::runtime_error&) {
      FAIL("the locale " << kCommaLocale
                         << " is missing: run scripts/install-deps.sh (it runs localedef -i "
                            "de_DE -f UTF-8 de_DE.UTF-8)");
    }
  }
  ~CommaLocale() {
    std::locale::global(cpp_before_);
    std::setlocale(LC_ALL, c_before_.c_str());
  }
  CommaLocale(const CommaLocale&) = delete;
  CommaLocale& operator=(const CommaLocale&) = delete;

 private:
  std::locale cpp_before_;
  std::string c_before_;
};

// The run of the issue: real settings in every kind of field.
Experiment example() {
  Experiment e;
  e.spec.problem = "paper-linear";
  e.spec.stepper = "mni";
  e.spec.gains.set("theta", "0.25");
  e.spec.noise = {"uniform:0.5,0.25", "constant:1.5"};
  e.spec.seed = 3;
  e.spec.options.dt = 0.01;
  e.spec.options.t0 = 0.125;
  e.spec.options.tf = 1.5;
  e.spec.options.window_set = true;
  e.spec.options.window = Window{0.5, 1.25};
  return e;
}

}  // namespace

TEST_CASE("locale: the comma locale is there, and writes commas where C++ and C are asked",
          "[locale]") {
  // That the tests below can fail: under it, the standard functions do write "0,25".
  const CommaLocale comma;
  std::ostringstream stream;
  stream << 0.25;
  CHECK(stream.str() == "0,25");
  char text[16];
  std::snprintf(text, sizeof text, "%g", 0.25);
  CHECK(std::string(text) == "0,25");
}

TEST_CASE("locale: numbers are read and written as in C under a comma locale", "[locale]") {
  const CommaLocale comma;
  CHECK(parse_double("0.25", "theta") == 0.25);
  CHECK_THROWS_WITH(parse_double("0,25", "theta"), "theta: '0,25' is not a number");
  CHECK(parse_doubles("1.5,2.5", "x0") == std::vector<double>{1.5, 2.5});
  CHECK(parse_integer("1e3", "n") == 1000);
  CHECK(format_number(0.25) == "0.25");
  CHECK(format_number(1e-300) == "1e-300");
  TextStream stream;
  stream << 0.25;
  CHECK(stream.str() == "0.25");
  char text[16];
  c_snprintf(text, sizeof text, "%.3g", 0.25);
  CHECK(std::string(text) == "0.25");
  CHECK(format_bytes(1536) == "1.5 KiB");
}

TEST_CASE("locale: a run with real settings runs, its summary written with points",
          "[locale]") {
  const CommaLocale comma;
  const Experiment e = example();
  const Result r = run(builtin_plugins(), e.spec);
  CHECK(r.summary.status == RunStatus::Completed);
  CHECK_THAT(r.summary.message, Catch::Contains("t in [0.125, 1.5)"));
  CHECK_THAT(r.summary.brief_report(), Catch::Contains(", dt 0.01\n") &&
                                          Catch::Contains("over t in [0.5, 1.25)") &&
                                          !Catch::Contains("0,01"));
  const std::string report = r.summary.brief_report();
  const auto mssre = report.find("MSSRE ");
  REQUIRE(mssre != std::string::npos);
  CHECK(report.substr(mssre + 7, 1) == ".");  // "MSSRE 6.4803e-03", not "6,4803e-03"
  const std::string json = report::summary_json(e, r.summary, builtin_plugins());
  CHECK_THAT(json, Catch::Contains("\"dt\": 0.01") && Catch::Contains("\"theta\": 0.25"));
}

TEST_CASE("locale: the description round-trips through every format under a comma locale",
          "[locale]") {
  const CommaLocale comma;
  const Experiment e = example();
  // The checkpoint: hex floats (%a) and their reading.
  Checkpoint c;
  c.spec = e.spec;
  const std::string text = format_checkpoint(c);
  CHECK_THAT(text, Catch::Contains("0x1.47ae147ae147bp-7"));  // dt = 0.01, exact
  Experiment back;
  back.spec = parse_checkpoint(text, "checkpoint").spec;
  CHECK(first_difference(e, back) == "");
#ifdef TVSOLVE_HAVE_TOML
  const std::string toml = experiment_to_toml(e, builtin_plugins());
  CHECK_THAT(toml, Catch::Contains("dt = 0.01") && Catch::Contains("theta = 0.25"));
  CHECK(first_difference(e, parse_experiment(toml, "e.toml", builtin_plugins())) == "");
#endif
  // The command line: the flags a user types, read as the CLI reads them.
  CHECK(first_difference(e, tvsolve_test::through_command_line(e)) == "");
}

TEST_CASE("locale: a trace is written with points and read back under a comma locale",
          "[locale]") {
  const CommaLocale comma;
  const std::string path =
      (std::filesystem::temp_directory_path() / "tvsolve_test_locale_trace.csv").string();
  std::remove(path.c_str());
  Experiment e = example();
  RunParts parts = make_run(builtin_plugins(), e.spec);
  CsvTraceWriter writer(path);
  const Result r = simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0,
                            e.spec.options, std::vector<Observer*>{&writer});
  REQUIRE(r.summary.status == RunStatus::Completed);
  const std::string csv = tvsolve_test::read_text(path);
  CHECK_THAT(csv, Catch::Contains("\n0,0.125,") && Catch::Contains("\n1,0.135"));
  const report::DataTable table = report::read_trace(path);
  REQUIRE(table.rows.size() == r.trace.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    CHECK(table.rows[i][1] == r.trace[i].t);
    CHECK(table.rows[i][2] == r.trace[i].residual);  // %.17g: exact
  }
  std::remove(path.c_str());
}

TEST_CASE("locale: the tool in a comma locale reads and writes points", "[locale][cli]") {
  // The tool never calls setlocale: what LC_ALL says does not reach its numbers. (Should it
  // come to call it, for messages, this shows whether its numbers stay C's.)
  const std::string command = std::string("LC_ALL=") + kCommaLocale + " " + TVSOLVE_CLI_PATH +
                              " run --stepper.theta 0.25 --dt 0.01 --tf 0.5 "
                              "--noise uniform:0.5,0.25 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  tvsolve_test::CliOutput out{0, ""};
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) out.text += buffer;
  out.code = WEXITSTATUS(pclose(pipe));
  INFO(out.text);
  CHECK(out.code == 0);
  CHECK_THAT(out.text, Catch::Contains("t in [0, 0.5)"));
}
