// simulate(): sampling, statuses, reproducibility, the CSV trace.
#include "tvsolve/builtin.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/report/csv_trace.hpp"
#include "tvsolve/linear_problem.hpp"
#include "tvsolve/problems/paper_linear.hpp"
#include "tvsolve/simulate.hpp"

#include "temp_files.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

using namespace tvsolve;

namespace {

const PaperLinearSystem kProblem(10, 11);

Result run(const std::string& stepper, const std::string& noise, std::uint64_t seed,
           SimulateOptions options = {}, const Problem& problem = kProblem,
           std::vector<Observer*> observers = {}) {
  auto s = builtin_plugins().stepper(stepper);
  auto d = builtin_plugins().disturbance(noise, seed);
  return simulate(problem, *s, *d, Eigen::VectorXd::Zero(problem.cols()), options, observers);
}

// A 2x2 problem whose P turns NaN (or zero) from t = 0.5 on.
FunctionLinearProblem breaking_problem(double bad_value) {
  auto P = [bad_value](double t) -> Eigen::MatrixXd {
    if (t >= 0.5) return Eigen::MatrixXd::Constant(2, 2, bad_value);
    return Eigen::MatrixXd::Identity(2, 2) * (2 + std::sin(t));
  };
  auto q = [](double t) -> Eigen::VectorXd { return Eigen::VectorXd::Constant(2, std::cos(t)); };
  auto zero_m = [](double) -> Eigen::MatrixXd { return Eigen::MatrixXd::Zero(2, 2); };
  auto zero_v = [](double) -> Eigen::VectorXd { return Eigen::VectorXd::Zero(2); };
  return FunctionLinearProblem("breaking", 2, 2, P, q, zero_m, zero_v);
}

}  // namespace

TEST_CASE("samples are t_k = t0 + k dt while t_k < tf, computed from k", "[simulate]") {
  SimulateOptions o;
  o.t0 = 0.0;
  o.tf = 1.0;
  o.dt = 0.1;
  const Result r = run("nri", "zero", 1, o);
  REQUIRE(r.trace.size() == 10);
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    CHECK(r.trace[k].k == static_cast<long>(k));
    CHECK(r.trace[k].t == 0.0 + static_cast<double>(k) * 0.1);
  }
  CHECK(r.summary.steps == 9);
  o.dt = 0.001;
  o.tf = 10.0;
  CHECK(o.sample_count() == 10000);
  o.t0 = 0.05;
  o.tf = 0.35;
  o.dt = 0.1;  // 0.05, 0.15, 0.25 (0.35 is not < tf)
  CHECK(o.sample_count() == 3);
}

TEST_CASE("the summary explains itself", "[simulate]") {
  SimulateOptions o;
  o.window_set = true;
  o.window = Window{1.0, 4.0};
  const Result r = run("mni", "constant:200", 1, o);
  const Summary& s = r.summary;
  CHECK(s.status == RunStatus::Completed);
  CHECK(s.window_samples == 300);
  CHECK(s.mssre == mssre(r.trace, o.window));
  CHECK(s.actpu > 0);
  const std::string report = s.brief_report();
  CHECK_THAT(report, Catch::Contains("completed") && Catch::Contains("MSSRE") &&
                         Catch::Contains("[1, 4)") && Catch::Contains("constant:200"));
  // Default window: the second half of the run.
  CHECK(SimulateOptions{}.effective_window().t_begin == 5.0);
}

TEST_CASE("two runs with the same seed give bit-identical traces", "[simulate][reproducible]") {
  for (const std::string stepper : {"nri", "znn", "zdt", "mni", "nsn"}) {
    INFO(stepper);
    const Result a = run(stepper, "uniform:200,2", 9);
    const Result b = run(stepper, "uniform:200,2", 9);
    const Result c = run(stepper, "uniform:200,2", 10);
    REQUIRE(a.trace.size() == b.trace.size());
    bool same = true, differs = false;
    for (std::size_t k = 0; k < a.trace.size(); ++k) {
      same = same && a.trace[k].residual == b.trace[k].residual;
      differs = differs || a.trace[k].residual != c.trace[k].residual;
    }
    CHECK(same);
    CHECK(differs);
    CHECK((a.x_final.array() == b.x_final.array()).all());
  }
}

TEST_CASE("the injection convention scales the noise by dt or not", "[simulate]") {
  // NRI's constant-noise offset is the injected term itself: dt*c*sqrt(m) or c*sqrt(m).
  SimulateOptions o;
  o.window_set = true;
  o.window = Window{1.0, 3.0};
  const double scaled = run("nri", "constant:200", 1, o).summary.mssre;
  o.injection = NoiseInjection::Raw;
  const double raw = run("nri", "constant:0.5", 1, o).summary.mssre;
  CHECK(scaled == Approx(0.01 * 200 * std::sqrt(10.0)).epsilon(0.02));
  CHECK(raw == Approx(0.5 * std::sqrt(10.0)).epsilon(0.08));
  CHECK(parse_noise_injection("raw") == NoiseInjection::Raw);
  CHECK_THROWS_WITH(parse_noise_injection("half"), Catch::Contains("unknown"));
}

TEST_CASE("each injection convention multiplies the noise by its factor, bit for bit",
          "[simulate][injection]") {
  // With Delta a power of two, omega under raw, omega/Delta under scaled and omega/Delta^2
  // under squared put the same bits into every update: the runs must agree sample by sample.
  CHECK(injection_factor(NoiseInjection::ScaledBySamplingPeriod, 0.25) == 0.25);
  CHECK(injection_factor(NoiseInjection::Raw, 0.25) == 1.0);
  CHECK(injection_factor(NoiseInjection::Squared, 0.25) == 0.0625);
  SimulateOptions o;
  o.dt = 1.0 / 128;
  o.tf = 2.0;
  const auto spec = [](double scale) {
    return "uniform:" + format_number(3.0 * scale) + "," + format_number(0.75 * scale);
  };
  for (const char* stepper : {"nri", "znn", "zdt", "mni", "nsn"}) {
    INFO(stepper);
    o.injection = NoiseInjection::Raw;
    const Result raw = run(stepper, spec(1.0), 5, o);
    o.injection = NoiseInjection::ScaledBySamplingPeriod;
    const Result scaled = run(stepper, spec(128.0), 5, o);
    o.injection = NoiseInjection::Squared;
    const Result squared = run(stepper, spec(128.0 * 128.0), 5, o);
    REQUIRE(raw.trace.size() == 256);
    REQUIRE(scaled.trace.size() == raw.trace.size());
    REQUIRE(squared.trace.size() == raw.trace.size());
    bool same = true;
    for (std::size_t k = 0; k < raw.trace.size(); ++k)
      same = same && raw.trace[k].residual == scaled.trace[k].residual &&
             raw.trace[k].residual == squared.trace[k].residual;
    CHECK(same);
    CHECK((raw.x_final.array() == scaled.x_final.array()).all());
    CHECK((raw.x_final.array() == squared.x_final.array()).all());
    // and the noise does reach the update: a tenth of it moves the result
    o.injection = NoiseInjection::Raw;
    CHECK(run(stepper, spec(0.1), 5, o).summary.mssre != raw.summary.mssre);
  }
}

TEST_CASE("the squared convention puts dt^2 * omega into NRI's offset", "[simulate][injection]") {
  SimulateOptions o;
  o.window_set = true;
  o.window = Window{1.0, 3.0};
  o.injection = NoiseInjection::Squared;
  const double squared = run("nri", "constant:20000", 1, o).summary.mssre;
  CHECK(squared == Approx(0.01 * 0.01 * 20000 * std::sqrt(10.0)).epsilon(0.02));
  CHECK(parse_noise_injection("squared") == NoiseInjection::Squared);
  CHECK(std::string(to_string(NoiseInjection::Squared)) == "squared");
  CHECK_THROWS_WITH(parse_noise_injection("cubed"),
                    Catch::Contains("unknown (known: scaled, raw, squared)"));
}

TEST_CASE("a NaN in P stops the run as non-finite and keeps what was computed", "[simulate][bad-input]") {
  const FunctionLinearProblem nan_problem = breaking_problem(std::numeric_limits<double>::quiet_NaN());
  SimulateOptions o;
  o.tf = 1.0;
  const Result r = run("nri", "zero", 1, o, nan_problem);
  CHECK(r.summary.status == RunStatus::NonFinite);
  CHECK(r.trace.size() == 51);  // k = 0..50, t_50 = 0.5 is the first bad sample
  CHECK(std::isnan(r.trace.back().residual));
  CHECK(std::isfinite(r.trace[49].residual));
  CHECK_THAT(r.summary.message, Catch::Contains("t = 0.5") && Catch::Contains("kept the 51 samples"));
}

TEST_CASE("a zero Jacobian stops the run as singular", "[simulate]") {
  const FunctionLinearProblem zero_problem = breaking_problem(0.0);
  SimulateOptions o;
  o.tf = 1.0;
  const Result r = run("mni", "zero", 1, o, zero_problem);
  CHECK(r.summary.status == RunStatus::Singular);
  CHECK(r.trace.size() == 51);
  CHECK_THAT(r.summary.message, Catch::Contains("could not factorize"));
}

TEST_CASE("a run past the divergence threshold stops as diverged", "[simulate]") {
  SimulateOptions o;
  o.injection = NoiseInjection::Raw;
  o.divergence_threshold = 1e3;
  const Result r = run("nri", "linear:1000,0", 1, o);
  CHECK(r.summary.status == RunStatus::Diverged);
  CHECK(r.trace.back().residual > 1e3);
  CHECK(r.trace.size() < 1000);
}

TEST_CASE("invalid options are refused with a message", "[simulate][bad-input]") {
  SimulateOptions o;
  o.dt = -0.1;
  CHECK_THROWS_WITH(run("nri", "zero", 1, o), Catch::Contains("dt = -0.1 must be > 0"));
  o = SimulateOptions{};
  o.tf = -1;
  CHECK_THROWS_WITH(run("nri", "zero", 1, o), Catch::Contains("greater than t0"));
  o = SimulateOptions{};
  o.window_set = true;
  o.window = Window{3, 2};
  CHECK_THROWS_WITH(run("nri", "zero", 1, o), Catch::Contains("is empty"));
}

TEST_CASE("the CSV trace has one row per sample with 17 digits", "[simulate][csv]") {
  const std::string path = "test_trace_" + std::to_string(std::rand()) + ".csv";
  SimulateOptions o;
  o.tf = 0.5;
  {
    CsvTraceWriter writer(path);
    const Result r = run("mni", "constant:2", 1, o, kProblem, {&writer});
    std::ifstream in(path);
    std::string header, line;
    std::getline(in, header);
    CHECK(header == "k,t,residual,iterations");
    std::size_t rows = 0;
    while (std::getline(in, line)) {
      std::stringstream cells(line);
      std::string k, t, residual;
      std::getline(cells, k, ',');
      std::getline(cells, t, ',');
      std::getline(cells, residual, ',');
      REQUIRE(rows < r.trace.size());
      CHECK(std::stod(residual) == r.trace[rows].residual);  // 17 digits round-trip exactly
      ++rows;
    }
    CHECK(rows == r.trace.size());
  }
  std::remove(path.c_str());
  // A writer whose run never finished leaves no file behind.
  {
    CsvTraceWriter abandoned(path);
  }
  CHECK_FALSE(std::ifstream(path).good());
  CHECK(tvsolve_test::temporaries_of(path).empty());
}
