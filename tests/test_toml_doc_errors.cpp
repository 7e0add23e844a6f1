// docs/toml.md's list of error messages is what `tvsolve run` prints: each of its lines comes
// from one file below, run in a folder of its own, and must be the first line the tool prints
// (`…` in the page stands for any text).
#include "cli_process.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using tvsolve_test::ScratchFolder;

// The page's block after the marker of the errors list, line by line.
std::vector<std::string> documented_lines() {
  std::ifstream in(std::string(TVSOLVE_SOURCE_DIR) + "/docs/toml.md");
  std::string line;
  while (std::getline(in, line) && line.rfind("<!-- not run: nine files", 0) != 0) {
  }
  std::vector<std::string> lines;
  std::getline(in, line);  // the fence
  while (std::getline(in, line) && line != "```") lines.push_back(line);
  return lines;
}

// `…` matches any text; the rest is literal.
bool matches(const std::string& shown, const std::string& printed) {
  std::string pattern;
  const std::string ellipsis = "…";
  for (std::size_t at = 0; at < shown.size();) {
    if (shown.compare(at, ellipsis.size(), ellipsis) == 0) {
      pattern += ".*";
      at += ellipsis.size();
      continue;
    }
    const char c = shown[at++];
    if (std::string("\\^$.|?*+()[]{}").find(c) != std::string::npos) pattern += '\\';
    pattern += c;
  }
  return std::regex_match(printed, std::regex(pattern));
}

const char* const kHead =
    "problem = \"paper-linear\"\nstepper = \"mni\"\nbackend = \"cod\"\n";

}  // namespace

TEST_CASE("docs/toml.md: each error message listed is the one tvsolve run prints", "[docs][toml]") {
  // The files, in the page's order.
  const std::vector<std::string> files = {
      "problem = \"paper-linear\"\nbackend = \"cod\"\nstepr = \"mni\"\n",
      "problem = \"paper-linear\"\ntheta = 0.25\n",
      std::string(kHead) + "dt = 0.01\ntf = 10.0\nwindow = [1.0, 4.0]\nnoise = [\"zero\"]\n" +
          "trace = \"mni.csv\"\n[settings]\nm = 10\n[gains]\nthetaa = 0.1\n",
      std::string(kHead) + "dt = 0.01\ntf = 10.0\nwindow = [1.0, 4.0]\nnoise = [\"zero\"]\n" +
          "trace = \"mni.csv\"\n[settings]\nm = 10\n[gains]\ntheta = 1.5\n",
      "problem = \"paper-lin\"\n",
      std::string(kHead) + "dt = \"x\"\n",
      std::string(kHead) + "dt = 0.01\ndt = 0.02\n",
      std::string(kHead) + "dt = nan\n",
      std::string(kHead) + "dt = 0.01\ntf = 10.0\nnoise = [\"zero\", \"uniform:1\"]\n",
  };
  const std::vector<std::string> shown = documented_lines();
  REQUIRE(shown.size() == files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    ScratchFolder dir;
    std::ofstream(dir / "experiment.toml") << files[i];
    // Run where the file is, so that the tool names it as the page does.
    const auto done = tvsolve_test::run_cli_process(
        {"run", "experiment.toml"}, dir / "out.txt", 0, dir.path());
    std::istringstream out(done.text);
    std::string first;
    std::getline(out, first);
    INFO("docs/toml.md shows: " << shown[i] << "\nprinted: " << first);
    CHECK(done.code == 2);
    CHECK(matches(shown[i], first));
  }
}
