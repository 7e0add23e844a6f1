// Batch runs (experiments/batch.hpp, `tvsolve batch`): results independent of
// the number of threads bit for bit, seeds from the run's index, the grid's
// grammar, the statistics, and the command's output and errors.
#include "cli_runner.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/experiments/batch.hpp"
#include "tvsolve/work_budget.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace tvsolve;

namespace {

// The paper's system under random noise, over a grid of two gains and two
// magnitudes of the noise, with several seeds per point.
BatchSpec noisy_grid(int threads) {
  BatchSpec spec;
  spec.base.problem = "paper-linear";
  spec.base.stepper = "mni";
  spec.base.backend = "cholesky";
  spec.base.noise = {"uniform:0,2", "constant:1"};
  spec.base.seed = 11;
  spec.base.options.tf = 2.0;
  spec.grid = {parse_grid_axis("theta=0.1,0.25"), parse_grid_axis("noise.half_width=1,4")};
  spec.runs = 6;
  spec.threads = threads;
  return spec;
}

// The CSV without its last column (with --timings: ACTPU, a measurement).
std::string without_timing(const std::string& csv) {
  std::istringstream lines(csv);
  std::string out;
  for (std::string line; std::getline(lines, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("batch: the results do not depend on the number of threads, bit for bit",
          "[batch][parallel]") {
  const BatchResult one = run_batch(builtin_plugins(), noisy_grid(1));
  const BatchResult two = run_batch(builtin_plugins(), noisy_grid(2));
  REQUIRE(one.runs.size() == 24);
  REQUIRE(two.runs.size() == 24);
  CHECK(one.threads == 1);
#ifdef _OPENMP
  CHECK(two.threads == 2);
#endif
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    INFO("run " << i);
    CHECK(one.runs[i].summary.status == RunStatus::Completed);
    CHECK(one.runs[i].summary.mssre == two.runs[i].summary.mssre);  // exactly
    CHECK(one.runs[i].summary.steps == two.runs[i].summary.steps);
  }
  // The CSV holds no measurement unless asked: the same bytes; with timings, all but ACTPU.
  CHECK(batch_csv(one) == batch_csv(two));
  CHECK(without_timing(batch_csv(one, true)) == batch_csv(two));
  CHECK(batch_csv(one, true).rfind("index,seed,theta,noise.half_width,status,mssre,actpu\n", 0) == 0);
}

TEST_CASE("batch: seeds and grid values come from the run's index", "[batch]") {
  const BatchResult result = run_batch(builtin_plugins(), noisy_grid(2));
  CHECK(result.keys == std::vector<std::string>{"theta", "noise.half_width"});
  // Index = point · runs + replicate, the last axis fastest; seeds repeat at every point.
  for (const BatchRun& run : result.runs) {
    INFO("run " << run.index);
    const long point = run.index / 6, replicate = run.index % 6;
    CHECK(run.seed == 11u + static_cast<std::uint64_t>(replicate));
    CHECK(run.point[0] == (point / 2 == 0 ? "0.1" : "0.25"));
    CHECK(run.point[1] == (point % 2 == 0 ? "1" : "4"));
  }
  // A batch run is the single run with its settings and seed.
  const BatchRun& run = result.runs[3 * 6 + 4];  // theta 0.25, half-width 4, seed 15
  RunSpec single = noisy_grid(1).base;
  single.noise = {"uniform:0,4", "constant:1"};
  single.seed = 15;
  single.gains.set("theta", "0.25");
  single.options.keep_trace = false;
  CHECK(tvsolve::run(builtin_plugins(), single).summary.mssre == run.summary.mssre);
  // Larger noise, larger MSSRE: the grid really reached the noise.
  CHECK(result.runs[1 * 6].summary.mssre > result.runs[0].summary.mssre);
}

TEST_CASE("batch: the grid may name plugins, the span, the noise and settings", "[batch]") {
  BatchSpec spec;
  spec.base.stepper = "nri";
  spec.base.options.tf = 1.0;
  spec.settings.set("m", "4").set("n", "5");
  spec.grid = {parse_grid_axis("stepper=nri,znn"), parse_grid_axis("backend=cod,svd"),
               parse_grid_axis("dt=0.01,0.02")};
  const BatchResult result = run_batch(builtin_plugins(), spec);
  REQUIRE(result.runs.size() == 8);
  CHECK(result.runs[0].summary.stepper == "nri");
  CHECK(result.runs[7].summary.stepper == "znn");
  CHECK(result.runs[2].summary.backend == "svd");
  CHECK(result.runs[1].summary.dt == 0.02);
  CHECK(result.runs[1].summary.samples == 50);
  CHECK(result.runs[0].summary.samples == 100);
  // The settings reach the problem of every point (4 x 5).
  CHECK(result.runs[5].summary.status == RunStatus::Completed);
}

TEST_CASE("batch: statistics over the completed runs, failures by status", "[batch]") {
  BatchSpec spec;
  spec.base.stepper = "nri";
  spec.base.options.tf = 1.0;
  // 1e13 drives the residual past the divergence threshold (1e10).
  spec.grid = {parse_grid_axis("noise.c=1,2,3,1e13")};
  spec.base.noise = {"constant:0"};
  const BatchResult result = run_batch(builtin_plugins(), spec);
  const BatchStatistics s = statistics(result);
  CHECK(s.runs == 4);
  CHECK(s.completed == 3);
  REQUIRE(s.failures.count("diverged") == 1);
  CHECK(s.failures.at("diverged") == 1);
  const double a = result.runs[0].summary.mssre, b = result.runs[1].summary.mssre,
               c = result.runs[2].summary.mssre;
  CHECK(s.mean == Approx((a + b + c) / 3));
  CHECK(s.median == b);
  CHECK(s.max == c);
  const std::string text = batch_summary(result);
  CHECK_THAT(text, Catch::Contains("4 runs") && Catch::Contains("3 completed runs") &&
                       Catch::Contains("failures: diverged 1"));
}

TEST_CASE("batch: a bad grid is refused before any run, with one line", "[batch][bad-input]") {
  const auto refused = [](const std::vector<std::string>& axes, const std::string& text,
                          std::vector<std::string> noise = {"uniform:0,1", "uniform:1,2"}) {
    BatchSpec spec;
    spec.base.noise = std::move(noise);
    for (const auto& a : axes) spec.grid.push_back(parse_grid_axis(a));
    try {
      run_batch(builtin_plugins(), spec);
    } catch (const std::invalid_argument& e) {
      INFO(e.what());
      return std::string(e.what()).find(text) != std::string::npos;
    }
    return false;
  };
  CHECK(refused({"thetta=0.1"}, "did you mean 'theta'"));
  CHECK(refused({"theta=0.1,7"}, "theta"));  // outside (0, 1)
  CHECK(refused({"dt=0.1,x"}, "grid dt"));
  CHECK(refused({"theta=0.1", "theta=0.2"}, "given twice"));
  CHECK(refused({"noise.half_width=1"}, "several noise terms have 'half_width'"));
  CHECK(refused({"noise3.center=1"}, "no noise term 3"));
  CHECK(refused({"noise.sigma=1"}, "no noise term has a parameter 'sigma'"));
  CHECK(refused({"noise0.c=1"}, "counted from 1"));
  CHECK(refused({"stepper=mni,nope"}, "unknown stepper 'nope'"));
  CHECK_THROWS_WITH(parse_grid_axis("theta"), Catch::Contains("expected KEY=V1,V2"));
  CHECK_THROWS_WITH(parse_grid_axis("theta=0.1,,0.2"), Catch::Contains("blank"));
  BatchSpec spec;
  spec.runs = 0;
  CHECK_THROWS_WITH(run_batch(builtin_plugins(), spec), Catch::Contains("runs must be >= 1"));
  spec.runs = 1;
  spec.settings.set("theta", "0.1");
  spec.grid = {parse_grid_axis("theta=0.2")};
  CHECK_THROWS_WITH(run_batch(builtin_plugins(), spec), Catch::Contains("both given"));
  // 10^5 runs of 10^6 samples each: past the work budget, refused before any run.
  BatchSpec huge;
  huge.runs = 100000;
  huge.base.options.tf = 10000.0;
  CHECK_THROWS_WITH(run_batch(builtin_plugins(), huge),
                    Catch::Contains("batch") && Catch::Contains("samples"));
}

TEST_CASE("tvsolve batch writes the same rows on 1 and 2 threads", "[batch][cli]") {
  const std::string args =
      "batch --problem random-smooth --set m=3 --set n=5 --noise gaussian:0,1 --tf 2 --runs 8 "
      "--grid theta=0.2,0.4 --noise.seed 3";
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string one_csv = dir + "/tvsolve_test_batch_one.csv";
  const std::string two_csv = dir + "/tvsolve_test_batch_two.csv";
  std::remove(one_csv.c_str());
  std::remove(two_csv.c_str());
  const auto one = tvsolve_test::run_cli(args + " --threads 1 --out " + one_csv);
  const auto two = tvsolve_test::run_cli(args + " --threads 2 --out " + two_csv);
  INFO(one.text << two.text);
  REQUIRE(one.code == 0);
  REQUIRE(two.code == 0);
  CHECK_THAT(one.text, Catch::Contains("16 runs on 1 thread") && Catch::Contains("median"));
  const std::string rows = read(one_csv);
  CHECK(rows.rfind("index,seed,theta,status,mssre\n", 0) == 0);
  CHECK(std::count(rows.begin(), rows.end(), '\n') == 17);
  CHECK(rows == read(two_csv));
  // The progress bar is for terminals only: none in a pipe.
  CHECK(one.text.find("runs\r") == std::string::npos);
  CHECK(one.text.find('[') == std::string::npos);
  std::remove(one_csv.c_str());
  std::remove(two_csv.c_str());
}

TEST_CASE("tvsolve batch refuses bad input with exit code 2", "[batch][cli][bad-input]") {
  const auto bad = tvsolve_test::run_cli("batch --grid thetta=0.1");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.text, Catch::Contains("did you mean 'theta'"));
  const auto runs = tvsolve_test::run_cli("batch --runs 0");
  CHECK(runs.code == 2);
  CHECK_THAT(runs.text, Catch::Contains("runs must be >= 1"));
}

// Issue 23, item 6: the counts a batch is given are bounded before anything is made — here a
// grid of 1001 × 1001 points, refused by its count before its first point is built.
TEST_CASE("tvsolve batch refuses a grid of more than 10^6 points up front",
          "[batch][cli][bad-input][work-budget]") {
  std::string values;
  for (int i = 1; i <= 1001; ++i) values += (i > 1 ? "," : "") + std::to_string(i);
  const auto r = tvsolve_test::run_cli("batch --tf .1 --grid tf=" + values + " --grid t0=" + values);
  INFO(r.text.substr(0, 200));
  CHECK(r.code == 2);
  CHECK(r.text == "tvsolve: error: grid: more than 1e6 grid points\n");
}

// Issue 23, item 6: 64 threads of grid-linear at n = 2·10⁶ with cg allocated until
// std::bad_alloc (about 27 GB measured, on a 23 GB machine). A batch's memory is the runs held
// at once (threads × one run's) beside its problems, refused up front with the figure.
TEST_CASE("tvsolve batch refuses, up front, the memory of its threads together",
          "[batch][cli][bad-input][work-budget]") {
  const auto many = tvsolve_test::run_cli(
      "batch --problem grid-linear --set n=2000000 --backend cg --runs 64 --threads 64 --tf .02");
  INFO(many.text);
  CHECK(many.code == 2);
  CHECK_THAT(many.text,
             Catch::StartsWith("tvsolve: error: batch (64 runs at once, about ") &&
                 Catch::Contains(" MiB each, beside ") &&
                 Catch::Contains("; fewer threads hold less) would hold about ") &&
                 Catch::Contains("GiB in memory, more than the limit of 16 GiB"));
  CHECK(std::count(many.text.begin(), many.text.end(), '\n') == 1);
  // Two runs on those 64 threads hold two runs at once, and fit: it is the runs held
  // together that were refused, not the problem or the thread count.
  const auto few = tvsolve_test::run_cli(
      "batch --problem grid-linear --set n=2000000 --backend cg --runs 2 --threads 64 --tf .02");
  INFO(few.text);
  CHECK(few.code == 0);
}

TEST_CASE("batch: the memory estimate counts threads, runs and the grid's problems",
          "[batch][work-budget]") {
  const auto problem =
      builtin_plugins().problem("grid-linear", Config().set("n", "2000000"), nullptr);
  const double one = estimated_run_bytes(*problem);
  // Measured (docs/reliability.md): one more run of this problem with cg adds about 420 MB of
  // resident memory; the estimate is above it and within a factor of two.
  CHECK(one > 420e6);
  CHECK(one < 840e6);
  BatchSpec spec;
  spec.base.problem = "grid-linear";
  spec.base.backend = "cg";
  spec.base.options.tf = 0.02;
  spec.settings.set("n", "2000000");
  spec.threads = 64;
  spec.runs = 64;
  CHECK_THROWS_WITH(run_batch(builtin_plugins(), spec),
                    Catch::Contains("batch (64 runs at once") && Catch::Contains("in memory"));
}
