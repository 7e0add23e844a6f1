// The experiments' progress callbacks: each compute function tells its caller
// after every run how many are done of how many, without I/O of its own; the
// CLI draws them as a bar on a terminal only, so a pipe stays silent.
#include "cli_runner.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/study.hpp"
#include "tvsolve/experiments/table1.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <utility>
#include <vector>

#include <unistd.h>

namespace {

using namespace tvsolve::experiments;

// Every call, in order.
struct Calls {
  std::vector<std::pair<long, long>> seen;
  Progress callback() {
    return [this](long done, long total) { seen.emplace_back(done, total); };
  }
  // Counted up to the total it announced, once a call.
  void check_counts_up(long step) const {
    REQUIRE(!seen.empty());
    const long total = seen.front().second;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      INFO("call " << i);
      CHECK(seen[i].second == total);
      CHECK(seen[i].first == static_cast<long>(i + 1) * step);
    }
    CHECK(seen.back().first == total);
  }
};

}  // namespace

TEST_CASE("compute_table1 reports each run, up to the total of its cells",
          "[experiments][progress][long]") {
  Table1Options o;
  o.methods = {{"MNI", "mni"}, {"ZNN", "znn"}, {"NRI", "nri"}};
  Calls calls;
  const Table1Results r = compute_table1(tvsolve::builtin_plugins(), o, calls.callback());
  calls.check_counts_up(1);
  // Two Δ × four noises × (three methods + the ZNN η = 1 diagnostic).
  CHECK(calls.seen.back().second == 2 * 4 * (3 + 1));
  // The callback changes nothing in the results.
  const Table1Results quiet = compute_table1(tvsolve::builtin_plugins(), o);
  CHECK(r.cell(1, "MNI", "random").mssre(o.well_conditioned) ==
        quiet.cell(1, "MNI", "random").mssre(o.well_conditioned));
}

TEST_CASE("a study reports each sweep of its ladder", "[experiments][progress]") {
  OrderStudyOptions o;
  o.steppers = {"nri", "mni"};
  o.run.options.tf = 2.0;
  o.count = 5;
  Calls calls;
  compute_order_study(tvsolve::builtin_plugins(), o, calls.callback());
  calls.check_counts_up(5);  // one call per stepper, its five runs at once
  CHECK(calls.seen.back().second == 2 * 5);
}

TEST_CASE("reproduce draws no progress bar into a pipe", "[cli][progress][long]") {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("tvsolve_progress_pipe_" + std::to_string(getpid()));
  const auto out =
      tvsolve_test::run_cli("reproduce table1 --no-plots --out " + dir.string());
  CHECK(out.code == 0);
  CHECK(out.text.find('\r') == std::string::npos);
  CHECK(out.text.find("runs/s") == std::string::npos);
  std::filesystem::remove_all(dir);
}
