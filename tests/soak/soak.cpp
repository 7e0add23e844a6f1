// The soak (scripts/soak.sh; not in the default suite): one long run of the
// 10 × 11 system of seed 000 under random noise, watching what a long run
// could lose — memory that grows with the samples, sample times that drift
// from t_k = t0 + kΔ — and reporting the final MSSRE.
//
//   tvsolve_soak [SAMPLES [DT [NOISE]]]     defaults: 1e7, 1e-6, uniform:200,2
#include "tvsolve/builtin.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace {

using namespace tvsolve;

// kB of the process, from /proc/self/status: "VmRSS" (now) or "VmHWM" (peak).
long status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field, 0) == 0)
      return std::strtol(line.c_str() + std::strlen(field) + 1, nullptr, 10);
  return -1;
}

// Watches every sample: its time against k·Δ in long double, and the memory
// at a few points of the run.
class Watch final : public Observer {
 public:
  Watch(double t0, double dt, long count) : t0_(t0), dt_(dt), count_(count) {}
  void on_sample(const Sample& s, const Eigen::VectorXd&) override {
    const long double exact = static_cast<long double>(t0_) + static_cast<long double>(s.k) * dt_;
    const double ulp = std::nextafter(s.t, INFINITY) - s.t;
    worst_ulps_ = std::max(worst_ulps_, static_cast<double>(std::fabs(s.t - exact) / ulp));
    exact_formula_ = exact_formula_ && s.t == t0_ + static_cast<double>(s.k) * dt_;
    monotone_ = monotone_ && s.t > last_t_;
    last_t_ = s.t;
    if (s.k == 10000 || s.k == count_ / 10 || s.k == count_ / 2 || s.k + 1 == count_) {
      std::printf("  k = %9ld  t = %-22.17g  RSS %6ld kB  peak RSS %6ld kB  residual %.3e\n", s.k,
                  s.t, status_kb("VmRSS:"), status_kb("VmHWM:"), s.residual);
      std::fflush(stdout);
      if (s.k == 10000) start_peak_ = status_kb("VmHWM:");
    }
  }
  double worst_ulps_ = 0.0;
  bool exact_formula_ = true, monotone_ = true;
  long start_peak_ = -1;

 private:
  double t0_, dt_;
  long count_;
  double last_t_ = -INFINITY;
};

}  // namespace

int main(int argc, char** argv) {
  const double samples = argc > 1 ? std::atof(argv[1]) : 1e7;
  const double dt = argc > 2 ? std::atof(argv[2]) : 1e-6;
  const std::string noise = argc > 3 ? argv[3] : "uniform:200,2";
  RunSpec spec;
  spec.problem = "paper-linear";  // 10 x 11
  spec.stepper = "mni";
  spec.noise = {noise};
  spec.seed = 1;
  spec.options.dt = dt;
  spec.options.tf = samples * dt;
  spec.options.keep_trace = false;
  const long count = spec.options.sample_count();
  std::printf(
      "soak: %ld samples of paper-linear 10x11, mni theta 0.25, noise %s, dt %g, t in [0, %g)\n",
      count, noise.c_str(), dt, spec.options.tf);
  std::printf("  before the run: RSS %ld kB, peak RSS %ld kB\n", status_kb("VmRSS:"),
              status_kb("VmHWM:"));
  RunParts parts = make_run(builtin_plugins(), spec);
  Watch watch(spec.options.t0, dt, count);
  const auto start = std::chrono::steady_clock::now();
  const Result r = simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0,
                            spec.options, {&watch});
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long end_peak = status_kb("VmHWM:");
  std::printf("%s\n", r.summary.brief_report().c_str());
  // Flat: a leak of even one byte a sample would add ~10 MB over 10^7 samples.
  const bool flat = end_peak - watch.start_peak_ <= 256;
  std::printf("  peak RSS after 10^4 samples %ld kB, at the end %ld kB: %s (%+ld kB)\n",
              watch.start_peak_, end_peak, flat ? "flat" : "GREW", end_peak - watch.start_peak_);
  std::printf(
      "  sample times: t_k == t0 + k*dt for every k: %s; increasing: %s; "
      "worst |t_k - k*dt| = %.2f ulp (long double reference)\n",
      watch.exact_formula_ ? "yes" : "NO", watch.monotone_ ? "yes" : "NO", watch.worst_ulps_);
  std::printf("  wall %.1f s, %.3g s per sample\n", wall,
              wall / static_cast<double>(std::max(1L, r.summary.samples)));
  const bool ok = r.summary.status == RunStatus::Completed && watch.exact_formula_ &&
                  watch.monotone_ && watch.worst_ulps_ <= 1.0 && flat;
  std::printf("soak: %s\n", ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
