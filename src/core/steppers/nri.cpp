// Newton–Raphson iteration, seed 000 eq. (3): x_{k+1} = x_k − J_k⁺ e_k.
#include "tvsolve/stepper.hpp"

namespace tvsolve {
namespace {

class Nri final : public Stepper {
 public:
  using Stepper::Stepper;
  std::string name() const override { return "nri"; }

 protected:
  void form_bracket(const Evaluation& eval, double, Eigen::VectorXd& u) override { u = eval.f; }
};

}  // namespace

std::unique_ptr<Stepper> make_nri(std::unique_ptr<PseudoInverse> backend, const NriOptions&) {
  return std::make_unique<Nri>(std::move(backend));
}

}  // namespace tvsolve
