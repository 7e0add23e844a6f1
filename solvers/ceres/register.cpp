// The `ceres` stepper by name, its Ceres options as declared settings.
#include "tvsolve/solvers/ceres.hpp"

namespace tvsolve {

void register_ceres_steppers(StepperRegistry& registry) {
  const CeresStepperOptions d;
  const Range tolerance = Range{0.0, 1.0, false, true};
  registry.add(
      "ceres",
      "solve-to-convergence baseline: x_{k+1} = argmin ||f(x, t_k) + d_k||^2 by Ceres "
      "(its own linear solvers: the run's backend does not apply)",
      Schema()
          .integer("max_num_iterations", d.max_num_iterations,
                   "Ceres iterations per sample; reaching it stops the run (not-converged)",
                   Range::closed(1, 1e6))
          .real("function_tolerance", d.function_tolerance, "stop when |dcost|/cost is below it",
                tolerance)
          .real("gradient_tolerance", d.gradient_tolerance,
                "stop when the max-norm of the projected gradient is below it", tolerance)
          .real("parameter_tolerance", d.parameter_tolerance,
                "stop when |dx| < tol * (|x| + tol)", tolerance)
          .choice("linear_solver", to_string(d.linear_solver),
                  {"auto", "dense-qr", "dense-normal-cholesky", "sparse-normal-cholesky"},
                  "auto: dense-qr for dense problems, sparse-normal-cholesky for sparse ones")
          .choice("trust_region", to_string(d.trust_region), {"levenberg-marquardt", "dogleg"},
                  "Ceres' trust-region strategy")
          .choice("scaling", to_string(d.scaling), {"none", "jacobi"},
                  "none: identity damping, steps in the row space of J (minimum-norm, as the "
                  "rules); jacobi: Ceres' default, x drifts along the null space of J"),
      [](const Settings& s, const BackendMaker&) {
        CeresStepperOptions o;
        o.max_num_iterations = static_cast<int>(s.integer("max_num_iterations"));
        o.function_tolerance = s.real("function_tolerance");
        o.gradient_tolerance = s.real("gradient_tolerance");
        o.parameter_tolerance = s.real("parameter_tolerance");
        o.linear_solver = parse_ceres_linear_solver(s.text("linear_solver"));
        o.trust_region = parse_ceres_trust_region(s.text("trust_region"));
        o.scaling = parse_ceres_scaling(s.text("scaling"));
        return std::make_unique<CeresStepper>(o);
      });
}

}  // namespace tvsolve
