// The command-line tool as a script would use it.
#include "cli_runner.hpp"
#include "temp_files.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

using tvsolve_test::run_cli;
using tvsolve_test::temporaries_of;

std::size_t count_lines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

}  // namespace

TEST_CASE("tvsolve run prints a summary and writes the trace", "[cli]") {
  const std::string trace = "cli_trace.csv";
  const auto out = run_cli("run --problem paper-linear --m 10 --n 11 --stepper mni --theta 0.25 "
                             "--dt 0.01 --tf 2 --noise constant:200 --noise uniform:0,1 --seed 3 "
                             "--window 1,2 --trace " + trace);
  CHECK(out.code == 0);
  CHECK_THAT(out.text, Catch::Contains("completed") && Catch::Contains("MSSRE"));
  std::ifstream in(trace);
  std::string header;
  std::getline(in, header);
  CHECK(header.rfind("k,t,residual", 0) == 0);
  CHECK(count_lines(trace) == 201);
  std::remove(trace.c_str());
}

TEST_CASE("bad input gives one clear line and exit code 2", "[cli][bad-input]") {
  for (const auto& [args, message] : std::initializer_list<std::pair<const char*, const char*>>{
           {"run --stepper mni --theta 1.5", "theta = 1.5 is outside (0, 1)"},
           {"run --dt 0", "dt = 0 must be > 0"},
           {"run --noise constant:x", "is not a number"},
           {"run --x0 1,2", "x0 has 2 values"},
           {"run --stepper foo", "unknown stepper 'foo'"},
           {"run --backend foo", "unknown backend 'foo'"},
           {"run --problem paper-linear --m 0", "m = 0"},
           {"run --window 3,1", "is empty"}}) {
    INFO(args);
    const auto out = run_cli(args);
    CHECK(out.code == 2);
    CHECK_THAT(out.text, Catch::Contains(message));
    CHECK(std::count(out.text.begin(), out.text.end(), '\n') == 1);
  }
}

TEST_CASE("a diverging run exits with its status and keeps a complete trace", "[cli]") {
  const std::string trace = "cli_diverged.csv";
  const auto out = run_cli("run --stepper nri --injection raw --noise linear:1e12,0 --trace " + trace);
  CHECK(out.code == 3);
  CHECK_THAT(out.text, Catch::Contains("diverged"));
  CHECK(count_lines(trace) >= 2);
  CHECK(temporaries_of(trace).empty());
  std::remove(trace.c_str());
}
