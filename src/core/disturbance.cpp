#include "tvsolve/constants.hpp"
#include "tvsolve/c_locale.hpp"
#include "tvsolve/disturbance.hpp"

#include "tvsolve/plugins.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tvsolve {
namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t counter_bits(std::uint64_t seed, std::uint64_t k, std::uint64_t i) {
  return splitmix64(splitmix64(splitmix64(seed) ^ k) ^ i);
}

std::string number(double v) {
  TextStream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The models whose components are all alike serve any block of rows as they are.
class Alike : public Disturbance {
 public:
  void accumulate_rows(long k, double t, Eigen::Index,
                       Eigen::Ref<Eigen::VectorXd> omega) const final {
    accumulate(k, t, omega);
  }
};

class Zero final : public Alike {
 public:
  void accumulate(long, double, Eigen::Ref<Eigen::VectorXd>) const override {}
  std::string describe() const override { return "zero"; }
  bool is_zero() const override { return true; }
};

class Constant final : public Alike {
 public:
  explicit Constant(double c) : c_(c) {}
  void accumulate(long, double, Eigen::Ref<Eigen::VectorXd> omega) const override {
    omega.array() += c_;
  }
  std::string describe() const override { return "constant:" + number(c_); }
  bool is_zero() const override { return c_ == 0.0; }

 private:
  double c_;
};

class Linear final : public Alike {
 public:
  Linear(double lambda, double v) : lambda_(lambda), v_(v) {}
  void accumulate(long, double t, Eigen::Ref<Eigen::VectorXd> omega) const override {
    omega.array() += lambda_ * t + v_;
  }
  std::string describe() const override { return "linear:" + number(lambda_) + "," + number(v_); }
  bool is_zero() const override { return lambda_ == 0.0 && v_ == 0.0; }

 private:
  double lambda_, v_;
};

class Uniform final : public Disturbance {
 public:
  Uniform(double center, double half_width, std::uint64_t seed)
      : center_(center), half_width_(half_width), seed_(seed) {}
  void accumulate(long k, double t, Eigen::Ref<Eigen::VectorXd> omega) const override {
    accumulate_rows(k, t, 0, omega);
  }
  void accumulate_rows(long k, double, Eigen::Index first,
                       Eigen::Ref<Eigen::VectorXd> omega) const override {
    for (Eigen::Index i = 0; i < omega.size(); ++i)
      omega[i] += center_ + half_width_ * (2.0 * counter_uniform(seed_, k, first + i) - 1.0);
  }
  std::string describe() const override {
    return "uniform:" + number(center_) + "," + number(half_width_);
  }

 private:
  double center_, half_width_;
  std::uint64_t seed_;
};

class Gaussian final : public Disturbance {
 public:
  Gaussian(double mean, double sigma, std::uint64_t seed) : mean_(mean), sigma_(sigma), seed_(seed) {}
  void accumulate(long k, double t, Eigen::Ref<Eigen::VectorXd> omega) const override {
    accumulate_rows(k, t, 0, omega);
  }
  void accumulate_rows(long k, double, Eigen::Index first,
                       Eigen::Ref<Eigen::VectorXd> omega) const override {
    for (Eigen::Index i = 0; i < omega.size(); ++i)
      omega[i] += mean_ + sigma_ * counter_normal(seed_, k, first + i);
  }
  std::string describe() const override {
    return "gaussian:" + number(mean_) + "," + number(sigma_);
  }

 private:
  double mean_, sigma_;
  std::uint64_t seed_;
};

class Harmonic final : public Alike {
 public:
  Harmonic(double amplitude, double frequency) : amplitude_(amplitude), frequency_(frequency) {}
  void accumulate(long, double t, Eigen::Ref<Eigen::VectorXd> omega) const override {
    omega.array() += amplitude_ * std::sin(2.0 * kPi * frequency_ * t);
  }
  std::string describe() const override {
    return "harmonic:" + number(amplitude_) + "," + number(frequency_);
  }
  bool is_zero() const override { return amplitude_ == 0.0; }

 private:
  double amplitude_, frequency_;
};

class Sum final : public Disturbance {
 public:
  explicit Sum(std::vector<std::unique_ptr<Disturbance>> terms) : terms_(std::move(terms)) {}
  void accumulate(long k, double t, Eigen::Ref<Eigen::VectorXd> omega) const override {
    for (const auto& term : terms_) term->accumulate(k, t, omega);
  }
  void accumulate_rows(long k, double t, Eigen::Index first,
                       Eigen::Ref<Eigen::VectorXd> omega) const override {
    for (const auto& term : terms_) term->accumulate_rows(k, t, first, omega);
  }
  std::string describe() const override {
    if (terms_.empty()) return "zero";
    std::string out;
    for (const auto& term : terms_) out += (out.empty() ? "" : " + ") + term->describe();
    return out;
  }
  bool is_zero() const override {
    for (const auto& term : terms_)
      if (!term->is_zero()) return false;
    return true;
  }

 private:
  std::vector<std::unique_ptr<Disturbance>> terms_;
};

}  // namespace

void Disturbance::accumulate_rows(long k, double t, Eigen::Index first_row,
                                  Eigen::Ref<Eigen::VectorXd> omega) const {
  if (first_row != 0)
    throw std::invalid_argument("disturbance " + describe() +
                                " gives no block of rows: it cannot drive a distributed run");
  accumulate(k, t, omega);
}

double counter_uniform(std::uint64_t seed, std::uint64_t k, std::uint64_t i) {
  // The top 53 bits give a double in [0, 1) with every value equally likely.
  return static_cast<double>(counter_bits(seed, k, i) >> 11) * 0x1.0p-53;
}

double counter_normal(std::uint64_t seed, std::uint64_t k, std::uint64_t i) {
  // Box–Muller on two independent counter draws; 1 − u keeps the log finite.
  const double u1 = 1.0 - counter_uniform(seed, 2 * k, i);
  const double u2 = counter_uniform(seed, 2 * k + 1, i);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

std::unique_ptr<Disturbance> make_zero_disturbance() { return std::make_unique<Zero>(); }
std::unique_ptr<Disturbance> make_constant_disturbance(double c) {
  return std::make_unique<Constant>(c);
}
std::unique_ptr<Disturbance> make_linear_disturbance(double lambda, double v) {
  return std::make_unique<Linear>(lambda, v);
}
std::unique_ptr<Disturbance> make_uniform_disturbance(double center, double half_width,
                                                      std::uint64_t seed) {
  if (!(half_width >= 0.0)) throw std::invalid_argument("uniform noise: half-width must be >= 0");
  return std::make_unique<Uniform>(center, half_width, seed);
}
std::unique_ptr<Disturbance> make_gaussian_disturbance(double mean, double sigma,
                                                       std::uint64_t seed) {
  if (!(sigma >= 0.0)) throw std::invalid_argument("gaussian noise: sigma must be >= 0");
  return std::make_unique<Gaussian>(mean, sigma, seed);
}
std::unique_ptr<Disturbance> make_harmonic_disturbance(double amplitude, double frequency) {
  return std::make_unique<Harmonic>(amplitude, frequency);
}
std::unique_ptr<Disturbance> make_sum_disturbance(std::vector<std::unique_ptr<Disturbance>> terms) {
  return std::make_unique<Sum>(std::move(terms));
}

void register_core_disturbances(DisturbanceRegistry& registry) {
  using S = const Settings&;
  registry
      .add("zero", "no disturbance", Schema(), [](S, std::uint64_t) { return make_zero_disturbance(); })
      .add("constant", "omega = C in every component", Schema().real("c", 0.0, "the constant C"),
           [](S s, std::uint64_t) { return make_constant_disturbance(s.real("c")); })
      .add("linear", "omega = LAMBDA t + V in every component",
           Schema().real("lambda", 0.0, "slope LAMBDA").real("v", 0.0, "offset V"),
           [](S s, std::uint64_t) { return make_linear_disturbance(s.real("lambda"), s.real("v")); })
      .add("uniform",
           "omega uniform in CENTER +- HALFWIDTH, independent per component and sample (seeded)",
           Schema()
               .real("center", 0.0, "centre of the interval")
               .real("half_width", 0.0, "half its width", Range::at_least(0.0)),
           [](S s, std::uint64_t seed) {
             return make_uniform_disturbance(s.real("center"), s.real("half_width"), seed);
           })
      .add("gaussian", "omega ~ N(MEAN, SIGMA^2), independent per component and sample (seeded)",
           Schema()
               .real("mean", 0.0, "mean")
               .real("sigma", 0.0, "standard deviation", Range::at_least(0.0)),
           [](S s, std::uint64_t seed) {
             return make_gaussian_disturbance(s.real("mean"), s.real("sigma"), seed);
           })
      .add("harmonic", "omega = AMP sin(2 pi FREQ t) in every component",
           Schema().real("amplitude", 0.0, "amplitude AMP").real("frequency", 0.0, "frequency FREQ (Hz)"),
           [](S s, std::uint64_t) {
             return make_harmonic_disturbance(s.real("amplitude"), s.real("frequency"));
           });
}

}  // namespace tvsolve
