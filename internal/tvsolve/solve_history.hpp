// A warm start for iterative solvers from the last few solves of G y = r.
//
// A time-varying run solves at every sample with a G and an r that change
// smoothly in t, so the new r is close to a combination of the last few: fit
// r ≈ Σ αᵢ rᵢ by least squares and start from y = Σ αᵢ yᵢ, which would be the
// solution were G fixed. This is Paul Fischer's projection (PETSc's KSPGuess
// "model 3"); `cg` keeps one over Eigen vectors (SolveHistory), `petsc` one over
// PETSc vectors (backends/petsc/projected_guess.hpp); both fit with
// fit_to_history. A noise drawn afresh at every sample puts a new random part
// into each r, which no combination of the past ones holds: there it saves little.
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace tvsolve {

// α minimizing ‖r − Σ αᵢ rᵢ‖ from the Gram matrix G = [rᵢ · rⱼ] and c = [r · rᵢ]:
// α = G⁺ c, dropping G's eigenvalues below 32 ε of its largest (PETSc's choice,
// which it found to save the most iterations). The same inputs give the same
// bits, so ranks that reduced the same dot products agree on α.
Eigen::VectorXd fit_to_history(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c);

// A history's place in a checkpoint: pairs "<prefix>r0", "<prefix>y0", … (oldest first)
// and "<prefix>gram", the Gram matrix of the rᵢ, column by column.
std::string history_part(const std::string& prefix, const char* what, int i);
// The number of pairs `parts` holds under `prefix`; throws std::invalid_argument when
// there are more than `capacity`, a vector has not `size` entries, or the Gram matrix
// is missing or of another size. `who` starts the message ("cg", "petsc").
int saved_history_pairs(const std::map<std::string, Eigen::VectorXd>& parts,
                        const std::string& prefix, int capacity, Eigen::Index size,
                        const std::string& who);
// The Gram matrix kept at capacity × capacity with its leading count × count block in
// use: drop_oldest_pair moves the block up and left by one (the oldest rᵢ leaves);
// set_newest_pair fills row and column count − 1 from `dots` (rₙₑ𝓌 · rᵢ, i < count).
void drop_oldest_pair(Eigen::MatrixXd& gram, int count);
void set_newest_pair(Eigen::MatrixXd& gram, int count, const double* dots);

// The last `capacity` pairs (rᵢ, yᵢ) of one process's solves.
class SolveHistory {
 public:
  explicit SolveHistory(int capacity = 0) : capacity_(capacity) {}
  int capacity() const { return capacity_; }
  int size() const { return static_cast<int>(r_.size()); }
  void forget();

  // y = Σ αᵢ yᵢ with r ≈ Σ αᵢ rᵢ; false, y untouched, while empty.
  bool form(const Eigen::Ref<const Eigen::VectorXd>& r, Eigen::Ref<Eigen::VectorXd> y) const;
  // Takes the pair of a converged solve; the oldest goes once `capacity` are held.
  void add(const Eigen::Ref<const Eigen::VectorXd>& r, const Eigen::Ref<const Eigen::VectorXd>& y);

  // As checkpoint parts (history_part).
  void save(std::map<std::string, Eigen::VectorXd>& parts, const std::string& prefix) const;
  // Throws std::invalid_argument as saved_history_pairs does.
  void restore(const std::map<std::string, Eigen::VectorXd>& parts, const std::string& prefix,
               Eigen::Index size);

 private:
  int capacity_;
  std::vector<Eigen::VectorXd> r_, y_;  // oldest first
  Eigen::MatrixXd gram_;                // rᵢ · rⱼ in its leading size() × size() block
  mutable Eigen::VectorXd dots_;        // r · rᵢ
};

}  // namespace tvsolve
