// The soak (scripts/soak.sh; not in the default suite): one long run — by default of the
// 10 × 11 system of seed 000 with MNI under random noise — watching what a long run could
// lose (memory that grows with the samples, sample times that drift from t_k = t0 + kΔ) and
// measuring what the run did (how it ended, ‖x‖ along the way, σ_min of the Jacobian, MSSRE).
//
//   tvsolve_soak [SAMPLES [DT [NOISE]]] [OPTION]...    defaults: 1e7, 1e-6, uniform:200,2
//     --FIELD=VALUE     a field of `tvsolve run` that describes the run (--stepper=nsn,
//                       --problem=..., --tf=..., --seed=..., --divergence-growth=...); --noise
//                       (repeatable) replaces NOISE; the span is [t0, t0 + SAMPLES·DT) unless
//                       --tf is given
//     --set=KEY=VALUE   a setting of the problem, stepper or backend (problem.n=10, a1=1)
//     --norm-at=T,...   also ‖x_k‖ at the first sample with t_k ≥ T (at most 3 times)
//     --sigma-min-all   also the smallest σ_min(J) over all samples and its t (an SVD per
//                       sample: for short runs)
//     --label=NAME      the row's name in the CSV
//     --csv=FILE        append one row of the measurements to FILE (its header first when new)
//
// Exit status: 1 when a check failed (times not exact, memory grew), else the run's own
// (0 completed, 3 diverged, …: process_exit_code), 2 for a bad argument.
#include "tvsolve/builtin.hpp"
#include "tvsolve/config.hpp"
#include "tvsolve/experiment.hpp"
#include "tvsolve/run_description.hpp"
#include "tvsolve/run_spec.hpp"
#include "tvsolve/simulate.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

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

// σ_min of J_f_x at (x, t); NaN when the problem cannot be evaluated there, J is not finite,
// or J is too large for a dense SVD.
double sigma_min(const Problem& problem, const Eigen::VectorXd& x, double t, Evaluation& eval) {
  if (static_cast<double>(problem.rows()) * problem.cols() > 1e6) return NAN;
  eval.failed = false;
  EvalRequest request;
  request.jacobian = true;
  problem.evaluate(x, t, request, eval);
  if (eval.failed) return NAN;
  const Eigen::MatrixXd J = problem.storage() == JacobianStorage::Sparse
                                ? Eigen::MatrixXd(eval.J_f_x_sparse)
                                : eval.J_f_x;
  if (!J.allFinite()) return NAN;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
}

struct Args {
  Experiment run;
  double samples = 1e7;
  std::vector<double> norm_at;
  bool sigma_min_all = false;
  std::string label, csv;
};

// One line naming what is wrong, exit 2.
[[noreturn]] void usage_error(const std::string& what) {
  std::fprintf(stderr, "tvsolve_soak: %s\n", what.c_str());
  std::exit(2);
}

Args parse_args(int argc, char** argv) {
  Args a;
  RunSpec& spec = a.run.spec;
  spec.problem = "paper-linear";  // 10 x 11
  spec.stepper = "mni";
  spec.noise = {"uniform:200,2"};
  spec.seed = 1;
  spec.options.dt = 1e-6;
  spec.options.keep_trace = false;
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> fields;  // --FIELD values, in order
  Config settings;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      positional.push_back(arg);
      continue;
    }
    const auto eq = arg.find('=');
    const std::string name = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    if (name == "sigma-min-all") {
      if (eq != std::string::npos) usage_error("--sigma-min-all takes no value");
      a.sigma_min_all = true;
      continue;
    }
    const bool own = name == "set" || name == "norm-at" || name == "label" || name == "csv";
    const RunField* f = own ? nullptr : find_run_field(name);
    if (!own && (f == nullptr || f->role != FieldRole::Description ||
                 f->kind == FieldKind::Settings || f->kind == FieldKind::Flag ||
                 f->key == "plugins"))
      usage_error("unknown option --" + name +
                  " (the options: a field of `tvsolve run` that describes the run, --set, "
                  "--norm-at, --sigma-min-all, --label, --csv)");
    std::string value;
    if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      usage_error("--" + name + " needs a value");
    }
    if (name == "set") {
      const auto at = value.find('=');
      if (at == std::string::npos || at == 0)
        usage_error("--set takes KEY=VALUE, not '" + value + "'");
      const std::string key = value.substr(0, at);
      if (settings.has(key)) usage_error("--set " + key + " is given twice");
      settings.set(key, value.substr(at + 1));
    } else if (name == "norm-at") {
      a.norm_at = parse_doubles(value, "--norm-at");
      if (a.norm_at.size() > 3) usage_error("--norm-at takes at most 3 times");
    } else if (name == "label") {
      a.label = value;
    } else if (name == "csv") {
      if (value.empty()) usage_error("--csv needs a file name");
      a.csv = value;
    } else {
      fields[find_run_field(name)->key].push_back(value);
    }
  }
  if (positional.size() > 3)
    usage_error("too many arguments: SAMPLES [DT [NOISE]] and options");
  if (!positional.empty()) {
    a.samples = parse_double(positional[0], "SAMPLES");
    if (!(a.samples >= 1)) usage_error("SAMPLES must be >= 1, not '" + positional[0] + "'");
  }
  if (positional.size() > 1) spec.options.dt = parse_double(positional[1], "DT");
  if (positional.size() > 2) spec.noise = {positional[2]};
  for (const auto& [key, values] : fields) {
    const RunField& f = *find_run_field(key);
    try {
      f.set(a.run, parse_field_text(f, values, "--" + key));
    } catch (const std::invalid_argument& e) {
      usage_error("--" + key + ": " + e.what());
    }
  }
  if (!fields.count("tf")) spec.options.tf = spec.options.t0 + a.samples * spec.options.dt;
  assign_settings(builtin_plugins(), spec, settings);
  return a;
}

// Watches every sample: its time against k·Δ in long double, the memory at a few points of
// the run, ‖x‖ at the times asked, and (when asked) σ_min(J) at every sample.
class Watch final : public Observer {
 public:
  Watch(double t0, double dt, long count, const Args& args)
      : t0_(t0), dt_(dt), count_(count), norm_at_(args.norm_at),
        sigma_all_(args.sigma_min_all) {
    norm_t_.assign(norm_at_.size(), NAN);
    norm_x_.assign(norm_at_.size(), NAN);
  }
  void on_start(const Problem& problem, const SimulateOptions&) override {
    problem_ = &problem;
    if (sigma_all_) prepare_evaluation(problem, eval_);
  }
  void on_sample(const Sample& s, const Eigen::VectorXd& x) override {
    const long double exact = static_cast<long double>(t0_) + static_cast<long double>(s.k) * dt_;
    const double ulp = std::nextafter(s.t, INFINITY) - s.t;
    worst_ulps_ = std::max(worst_ulps_, static_cast<double>(std::fabs(s.t - exact) / ulp));
    exact_formula_ = exact_formula_ && s.t == t0_ + static_cast<double>(s.k) * dt_;
    monotone_ = monotone_ && s.t > last_t_;
    last_t_ = s.t;
    last_residual_ = s.residual;
    last_x_ = x;  // the same size each sample: no allocation after the first
    for (std::size_t i = 0; i < norm_at_.size(); ++i)
      if (std::isnan(norm_t_[i]) && s.t >= norm_at_[i]) {
        norm_t_[i] = s.t;
        norm_x_[i] = x.norm();
      }
    if (sigma_all_) {
      const double sigma = sigma_min(*problem_, x, s.t, eval_);
      if (sigma < sigma_min_) {
        sigma_min_ = sigma;
        sigma_min_t_ = s.t;
      }
    }
    if (s.k == 10000 || s.k == count_ / 10 || s.k == count_ / 2 || s.k + 1 == count_) {
      std::printf("  k = %9ld  t = %-22.17g  RSS %6ld kB  peak RSS %6ld kB  residual %.3e\n", s.k,
                  s.t, status_kb("VmRSS:"), status_kb("VmHWM:"), s.residual);
      std::fflush(stdout);
      if (s.k == 10000) start_peak_ = status_kb("VmHWM:");
    }
  }
  double worst_ulps_ = 0.0;
  bool exact_formula_ = true, monotone_ = true;
  long start_peak_ = -1;  // -1: the run ended before sample 10^4
  double last_t_ = -INFINITY, last_residual_ = NAN;
  Eigen::VectorXd last_x_;
  std::vector<double> norm_t_, norm_x_;
  double sigma_min_ = INFINITY, sigma_min_t_ = NAN;

 private:
  double t0_, dt_;
  long count_;
  std::vector<double> norm_at_;
  bool sigma_all_;
  const Problem* problem_ = nullptr;
  Evaluation eval_;
};

// How far t0 + Δ + Δ + … (count times, the summing a driver could do instead) ends from
// t0 + count·Δ, in ulp of the latter.
double summed_ulps(double t0, double dt, long count) {
  double t = t0;
  for (long k = 0; k < count; ++k) t += dt;
  const long double exact = static_cast<long double>(t0) + static_cast<long double>(count) * dt;
  const double near = static_cast<double>(exact);
  return static_cast<double>(std::fabs(t - exact) / (std::nextafter(near, INFINITY) - near));
}

// A number for the CSV: %.*g, empty when not a number (not measured).
std::string num(double v, int digits = 6) {
  if (!std::isfinite(v)) return "";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

const char* const kHeader =
    "run,problem,settings,stepper,noise,dt,tf,divergence_growth,samples,status,exit,t_stop,"
    "reason,wall_s,cpu_s,rss_before_kb,peak_rss_1e4_kb,peak_rss_end_kb,memory,times_exact,"
    "worst_ulp,summed_ulp,mssre,residual_end,x_norm_end,sigma_min_end,sigma_min_all,"
    "sigma_min_all_t,t_1,x_norm_1,t_2,x_norm_2,t_3,x_norm_3,checks";

// Refuses, before the run, a CSV whose first line is another header.
void check_csv(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  if (in && std::getline(in, first) && first != kHeader)
    usage_error(path + ": its first line is not the soak's CSV header; give a new file");
}

// The settings of the run's plugins as `problem.m=10 stepper.a1=1`.
std::string settings_text(const RunSpec& spec) {
  std::string out;
  using Part = std::pair<const char*, const Config*>;
  for (const Part& part : {Part{"problem", &spec.problem_settings}, Part{"stepper", &spec.gains},
                           Part{"backend", &spec.backend_settings}})
    for (const auto& [key, value] : part.second->entries())
      out += (out.empty() ? "" : " ") + std::string(part.first) + "." + key + "=" + value;
  return out;
}

std::string noise_text(const RunSpec& spec) {
  std::string out;
  for (const std::string& n : spec.noise) out += (out.empty() ? "" : "+") + n;
  return out.empty() ? "zero" : out;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  RunParts parts;
  try {
    args = parse_args(argc, argv);
    if (!args.csv.empty()) check_csv(args.csv);
    parts = make_run(builtin_plugins(), args.run.spec);
  } catch (const std::invalid_argument& e) {
    usage_error(e.what());
  }
  const RunSpec& spec = args.run.spec;
  const long count = spec.options.sample_count();
  const std::string settings = settings_text(spec);
  std::printf("soak: %ld samples of %s %dx%d%s%s, %s, noise %s, dt %g, t in [%g, %g)\n", count,
              spec.problem.c_str(), parts.problem->rows(), parts.problem->cols(),
              settings.empty() ? "" : " ", settings.c_str(), spec.stepper.c_str(),
              noise_text(spec).c_str(), spec.options.dt, spec.options.t0, spec.options.tf);
  const long rss_before = status_kb("VmHWM:");
  std::printf("  before the run: RSS %ld kB, peak RSS %ld kB\n", status_kb("VmRSS:"), rss_before);
  Watch watch(spec.options.t0, spec.options.dt, count, args);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const Result r = simulate(*parts.problem, *parts.stepper, *parts.disturbance, parts.x0,
                            spec.options, {&watch});
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long end_peak = status_kb("VmHWM:");
  std::printf("%s\n", r.summary.brief_report().c_str());

  // Flat: a leak of even one byte a sample would add ~10 MB over 10^7 samples. A run that
  // ended before sample 10^4 has no start to compare with.
  const bool measured = watch.start_peak_ >= 0;
  const bool flat = !measured || end_peak - watch.start_peak_ <= 256;
  const char* memory = !measured ? "n/a" : flat ? "flat" : "GREW";
  std::printf("  peak RSS after 10^4 samples %ld kB, at the end %ld kB: %s (%+ld kB)\n",
              watch.start_peak_, end_peak, memory, measured ? end_peak - watch.start_peak_ : 0L);
  const double summed = summed_ulps(spec.options.t0, spec.options.dt, r.summary.samples);
  std::printf(
      "  sample times: t_k == t0 + k*dt for every k: %s; increasing: %s; "
      "worst |t_k - k*dt| = %.2f ulp (long double reference); summing dt instead: %.3g ulp\n",
      watch.exact_formula_ ? "yes" : "NO", watch.monotone_ ? "yes" : "NO", watch.worst_ulps_,
      summed);
  std::printf("  wall %.1f s, CPU %.1f s, %.3g s per sample of wall\n", wall, cpu,
              wall / static_cast<double>(std::max(1L, r.summary.samples)));

  Evaluation eval;
  prepare_evaluation(*parts.problem, eval);
  const double sigma_end = r.summary.samples > 0
                               ? sigma_min(*parts.problem, watch.last_x_, watch.last_t_, eval)
                               : NAN;
  const double x_norm_end = r.summary.samples > 0 ? watch.last_x_.norm() : NAN;
  std::printf("  last sample t = %.10g: residual %.3e, |x| %.3e, sigma_min(J) %.3g\n",
              watch.last_t_, watch.last_residual_, x_norm_end, sigma_end);
  for (std::size_t i = 0; i < args.norm_at.size(); ++i)
    std::printf("  |x| at t = %.10g (first sample with t >= %g): %.3e\n", watch.norm_t_[i],
                args.norm_at[i], watch.norm_x_[i]);
  if (args.sigma_min_all)
    std::printf("  smallest sigma_min(J) over the samples: %.3g at t = %.10g\n", watch.sigma_min_,
                watch.sigma_min_t_);

  const bool ok = watch.exact_formula_ && watch.monotone_ && watch.worst_ulps_ <= 1.0 && flat;
  const int exit_code = ok ? process_exit_code(r.summary.status) : 1;
  std::printf("soak: checks %s; the run %s (exit %d)\n", ok ? "passed" : "FAILED",
              to_string(r.summary.status), exit_code);

  if (!args.csv.empty()) {
    std::ifstream probe(args.csv);
    const bool fresh = !probe || probe.peek() == std::ifstream::traits_type::eof();
    probe.close();
    std::ofstream out(args.csv, std::ios::app);
    if (fresh) out << kHeader << "\n";
    std::vector<std::string> row = {
        field(args.label), spec.problem, field(settings), spec.stepper, field(noise_text(spec)),
        num(spec.options.dt), num(spec.options.tf), num(spec.options.divergence_growth),
        std::to_string(r.summary.samples),
        to_string(r.summary.status), std::to_string(process_exit_code(r.summary.status)),
        num(watch.last_t_, 10), field(r.summary.message), num(wall, 4), num(cpu, 4),
        std::to_string(rss_before), std::to_string(watch.start_peak_), std::to_string(end_peak),
        memory, watch.exact_formula_ && watch.monotone_ ? "yes" : "no", num(watch.worst_ulps_, 3),
        num(summed, 3), num(r.summary.mssre, 4), num(watch.last_residual_, 4),
        num(x_norm_end, 4), num(sigma_end, 4),
        args.sigma_min_all ? num(watch.sigma_min_, 4) : "",
        args.sigma_min_all ? num(watch.sigma_min_t_, 10) : ""};
    for (std::size_t i = 0; i < 3; ++i) {
      row.push_back(i < args.norm_at.size() ? num(watch.norm_t_[i], 10) : "");
      row.push_back(i < args.norm_at.size() ? num(watch.norm_x_[i], 4) : "");
    }
    row.push_back(ok ? "passed" : "FAILED");
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
    out << "\n";
    if (!out.flush()) {
      std::fprintf(stderr, "tvsolve_soak: %s: could not write the row\n", args.csv.c_str());
      return 1;
    }
  }
  return exit_code;
}
