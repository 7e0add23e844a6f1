// The C++ fragments the docs show, compiled and run here: each fragment between the lines that
// name its page is what the page shows (`<!-- excerpt: tests/test_docs_snippets.cpp -->`, checked
// by `ctest -L docs`), and the checks after it say that it does what the page says.
#include <tvsolve/builtin.hpp>
#include <tvsolve/experiment_file.hpp>   // tvsolve::experiment_file (when toml++ was found)

#include "tvsolve/experiments/table1.hpp"
#include "tvsolve/run_spec.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

TEST_CASE("docs/extending.md: a row of a reproduction is one line", "[docs]") {
  // docs/extending.md, "A row of a reproduction":
  tvsolve::experiments::Table1Options options;
  options.methods.push_back({"NSN", "nsn"});  // a row; the paper's value reads n/a
  // (end of the excerpt)
  REQUIRE_FALSE(options.methods.empty());
  CHECK(options.methods.back().stepper == "nsn");
  for (std::size_t i = 0; i + 1 < options.methods.size(); ++i)
    CHECK(options.methods[i].stepper != "nsn");  // a new row, not one of the defaults again
}

#ifdef TVSOLVE_HAVE_TOML
TEST_CASE("docs/toml.md: from C++, read, change, run, write back", "[docs][toml]") {
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path() / ("tvsolve-docs-toml-" +
                                                       std::to_string(std::rand()));
  fs::create_directories(folder);
  const fs::path before = fs::current_path();
  fs::current_path(folder);
  std::ofstream("experiment.toml") << "problem = \"rotation2x2\"\nstepper = \"mni\"\ntf = 1.0\n";
  // docs/toml.md, "From C++":
  tvsolve::Experiment e = tvsolve::read_experiment_file("experiment.toml", tvsolve::builtin_plugins());
  e.spec.options.tf = 20;                  // change what you like: e.spec is a RunSpec
  tvsolve::Result r = tvsolve::run(tvsolve::builtin_plugins(), e.spec);
  std::string text = tvsolve::experiment_to_toml(e, tvsolve::builtin_plugins());
  // (end of the excerpt)
  fs::current_path(before);
  fs::remove_all(folder);
  CHECK(r.summary.status == tvsolve::RunStatus::Completed);
  CHECK(r.summary.samples == 2000);  // t in [0, 20) at dt = 0.01: the change took
  CHECK(text.find("tf = 20") != std::string::npos);
}
#endif
