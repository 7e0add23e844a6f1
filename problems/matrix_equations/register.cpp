// The matrix equations by name (docs/zoo.md); each setting is declared once, in its
// options' schema (matrix_equations.hpp), and read from it here.
#include "tvsolve/problems/matrix_equations.hpp"

#include <stdexcept>

namespace tvsolve {

void register_matrix_equation_problems(ProblemRegistry& registry) {
  using S = const Settings&;
  using M = const BackendMaker&;
  registry.add("matrix-inverse",
               "A(t) X = I, x = vec(X), J = I (x) A; family=zhang: the classic 2x2, family=random: "
               "n x n with cond(A(t)) = cond",
               MatrixInverseOptions::settings().schema(), [](S s, M) {
                 const MatrixInverseOptions o = MatrixInverseOptions::settings().read(s);
                 if (o.family == InverseFamily::Zhang)
                   for (const char* key : {"n", "seed", "cond"})
                     if (s.given(key))
                       throw std::invalid_argument(std::string("matrix-inverse: ") + key +
                                                   " is a setting of family=random; family=zhang "
                                                   "is the fixed 2 x 2 A(t)");
                 return std::make_unique<MatrixInverseProblem>(o);
               });
  registry.add("pseudo-inverse",
               "the Moore-Penrose inverse of a full-rank m x n A(t): X A A^T = A^T (m <= n), "
               "A^T A X = A^T (m > n)",
               PseudoInverseProblemOptions::settings().schema(), [](S s, M) {
                 return std::make_unique<PseudoInverseProblem>(
                     PseudoInverseProblemOptions::settings().read(s));
               });
  registry.add("sylvester", "A(t) X + X B(t) = C(t), X m x n, J = I (x) A + B^T (x) I, exact X*(t)",
               SylvesterOptions::settings().schema(), [](S s, M) {
                 return std::make_unique<SylvesterProblem>(SylvesterOptions::settings().read(s));
               });
  registry.add("lyapunov",
               "A(t)^T X + X A(t) = -Q(t), A stable, Q > 0, X symmetric (unknowns: its lower "
               "triangle), exact X*(t)",
               LyapunovOptions::settings().schema(), [](S s, M) {
                 return std::make_unique<LyapunovProblem>(LyapunovOptions::settings().read(s));
               });
}

}  // namespace tvsolve
