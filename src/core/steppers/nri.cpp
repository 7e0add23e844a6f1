// Newton–Raphson iteration, seed 000 eq. (3): x_{k+1} = x_k − J_k⁺ e_k.
#include "tvsolve/steppers/rules.hpp"

namespace tvsolve {

Nri::Nri(std::unique_ptr<PseudoInverse> backend, const NriOptions&)
    : CommonFormStepper(std::move(backend)) {}

void Nri::form_bracket(const Evaluation& eval, double, Eigen::VectorXd& u) { u = eval.f; }

}  // namespace tvsolve
