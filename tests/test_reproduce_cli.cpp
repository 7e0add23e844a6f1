// The tracking reproductions run from the built tool and write reports that
// name their status (figures off, so no gnuplot is needed).
#include "cli_runner.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("tvsolve reproduce writes each tracking report", "[cli][reproduce]") {
  auto name = GENERATE(as<std::string>{}, "puma560", "panda-clover", "serial-butterfly", "stewart");
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("tvsolve_reproduce_" + name);
  std::filesystem::remove_all(out);
  const tvsolve_test::CliOutput run =
      tvsolve_test::run_cli("reproduce " + name + " --out " + out.string() + " --no-plots");
  INFO(run.text);
  CHECK(run.code == 0);
  const std::string report = read(out / (name + ".md"));
  CHECK_THAT(report, Catch::Contains("**Status:**") && Catch::Contains("claims confirmed") &&
                         Catch::Contains("| the paper says |"));
  CHECK(std::filesystem::file_size(out / (name + ".csv")) > 0);
  std::filesystem::remove_all(out);
}
