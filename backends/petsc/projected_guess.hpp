// The petsc backend's warm start: the history of solves of include/tvsolve/
// solve_history.hpp (Fischer's projection) over PETSc vectors, the dot products
// reduced over the ranks, so that every rank forms the same guess. Kept here
// rather than PETSc's KSPGuess so that a checkpoint can save it and a resumed
// run go on bit for bit.
#pragma once

#include <petscvec.h>

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace tvsolve::petsc {

class ProjectedGuess {
 public:
  explicit ProjectedGuess(int capacity = 0) : capacity_(capacity) {}
  ~ProjectedGuess() { release(); }
  ProjectedGuess(const ProjectedGuess&) = delete;
  ProjectedGuess& operator=(const ProjectedGuess&) = delete;

  // Vectors laid out as `like` (J Jᵀ's rows); the history is emptied.
  void set_up(Vec like);
  void release();
  void forget() { count_ = 0; }
  int size() const { return count_; }

  // y = Σ α_i y_i with r ≈ Σ α_i r_i; false, y untouched, with no history.
  // Collective: every rank computes the same α from the same global dot products.
  bool form(Vec r, Vec y);
  // Takes (r, y) of a converged solve; the oldest pair goes once `capacity` are held.
  void add(Vec r, Vec y);

  // This rank's part: each r_i and y_i (oldest first) and the Gram matrix of the r_i.
  void save(std::map<std::string, Eigen::VectorXd>& parts) const;
  // The number of saved pairs in `parts`; throws std::invalid_argument when they do
  // not fit `capacity` pairs of `local` entries.
  static int saved_pairs(const std::map<std::string, Eigen::VectorXd>& parts, int capacity,
                         PetscInt local);
  // After set_up: takes the saved history up (checked as saved_pairs checks it).
  void restore(const std::map<std::string, Eigen::VectorXd>& parts);

 private:
  int capacity_;
  int count_ = 0;
  PetscInt local_ = 0;
  std::vector<Vec> r_, y_;  // oldest first; capacity_ of each once set up
  Eigen::MatrixXd gram_;    // r_i · r_j of the held pairs (the leading count_ × count_)
  std::vector<PetscScalar> dots_, alpha_;
};

}  // namespace tvsolve::petsc
