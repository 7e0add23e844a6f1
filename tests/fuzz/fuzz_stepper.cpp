// One run of a few samples of every rule on an arbitrary small linear problem
// f = (A + tB) x − (b + tc), with gains inside and outside their validated
// ranges (GainCheck::Unchecked), any backend, any Δ and disturbance term; and
// the `ceres` solve-to-convergence stepper (when built) with its trust region
// and linear solver picked from the bytes.
// Properties: a rule is made or refused with std::invalid_argument; a step's
// report is coherent (updated ⇔ Ok and no failed evaluation, and a message
// exactly when not updated); the driver ends in one of its statuses and never
// counts more samples than the run has.
#include "fuzz_support.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/linear_problem.hpp"
#include "tvsolve/simulate.hpp"
#include "tvsolve/steppers/rules.hpp"

#include <stdexcept>

using namespace tvsolve;
using tvsolve_fuzz::violated;

namespace {

std::unique_ptr<Stepper> make_rule(int which, std::unique_ptr<PseudoInverse> backend, double g1,
                                   double g2, double limit) {
  const GainCheck unchecked = GainCheck::Unchecked;
#ifdef TVSOLVE_HAVE_CERES
  if (which % 6 == 5) {
    const Plugins& plugins = builtin_plugins();
    Config gains;
    gains.set("linear_solver", (which / 6) % 2 ? "dense-qr" : "dense-normal-cholesky");
    gains.set("trust_region", (which / 12) % 2 ? "dogleg" : "levenberg-marquardt");
    gains.set("scaling", (which / 24) % 2 ? "jacobi" : "none");
    gains.set("max_num_iterations", "20");
    return plugins.steppers.create("ceres", gains, plugins.backend("cod"));
  }
#endif
  switch (which % 6) {
    case 0: return std::make_unique<Nri>(std::move(backend));
    case 1: return std::make_unique<Znn>(std::move(backend), ZnnOptions{g1}, unchecked);
    case 2: return std::make_unique<Zdt>(std::move(backend), ZdtOptions{g1}, unchecked);
    case 3: return std::make_unique<Nsn>(std::move(backend), NsnOptions{g1, g2, limit}, unchecked);
    default: return std::make_unique<Mni>(std::move(backend), MniOptions{g1, limit}, unchecked);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tvsolve_fuzz::Bytes bytes(data, size);
  const int m = 1 + bytes.byte() % 5, n = 1 + bytes.byte() % 5;
  const int rule = bytes.byte();
  const Plugins& plugins = builtin_plugins();
  const std::vector<std::string> backends = plugins.backends.names();
  const std::string backend = backends[bytes.byte() % backends.size()];
  const double scale = bytes.scale();
  auto matrix = [&] {
    Eigen::MatrixXd M(m, n);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = bytes.hard_double() * scale;
    return M;
  };
  auto vector = [&](int size) {
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) v[i] = bytes.hard_double();
    return v;
  };
  const Eigen::MatrixXd A = matrix(), B = matrix();
  const Eigen::VectorXd b = vector(m), c = vector(m), x0 = vector(n), d = vector(m);
  const double g1 = bytes.hard_double(), g2 = bytes.hard_double(), limit = bytes.hard_double();
  const double dt = bytes.hard_double();
  const FunctionLinearProblem problem(
      "fuzz", m, n, [&](double t) -> Eigen::MatrixXd { return A + t * B; },
      [&](double t) -> Eigen::VectorXd { return b + t * c; },
      [&](double) -> Eigen::MatrixXd { return B; }, [&](double) -> Eigen::VectorXd { return c; });

  std::unique_ptr<Stepper> stepper;
  try {
    stepper = make_rule(rule, plugins.backends.create(backend, {}), g1, g2, limit);
    stepper->reset(problem, x0);
  } catch (const std::invalid_argument&) {
    return 0;  // non-finite gains or limit, a backend that cannot serve the size
  }
  for (int k = 0; k < 3; ++k) {
    const StepReport r = stepper->step(0.01 * k, std::isfinite(dt) ? dt : 0.01, d);
    const bool fine = r.status == FactorStatus::Ok && !r.evaluation_failed;
    if (r.updated != fine)
      violated("updated = " + std::to_string(r.updated) + " with status " + to_string(r.status));
    if (r.updated != r.message.empty())
      violated("a message exactly when not updated: '" + r.message + "'");
    if (!r.updated) break;
  }

  // Through the driver, with whatever Δ the bytes give (refused if invalid).
  SimulateOptions o;
  o.dt = dt;
  o.tf = std::isfinite(dt) && dt > 0 ? 8.5 * dt : 1.0;
  o.keep_trace = true;
  try {
    stepper = make_rule(rule, plugins.backends.create(backend, {}), g1, g2, limit);
    const Result result =
        simulate(problem, *stepper, *plugins.disturbance("uniform:0,1", 3), x0, o);
    if (result.summary.samples > o.sample_count() ||
        result.trace.size() != static_cast<std::size_t>(result.summary.samples))
      violated("the driver's sample counts disagree");
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
