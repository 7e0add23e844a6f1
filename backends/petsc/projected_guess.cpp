#include "projected_guess.hpp"

#include "petsc_runtime.hpp"

#include "tvsolve/solve_history.hpp"

#include <algorithm>
#include <string>

namespace tvsolve::petsc {

namespace {

const std::string kPrefix = "history.";  // the parts' names, as cg's

}  // namespace

void ProjectedGuess::set_up(Vec like) {
  release();
  if (capacity_ <= 0) return;
  check(VecGetLocalSize(like, &local_), "VecGetLocalSize");
  r_.assign(static_cast<std::size_t>(capacity_), nullptr);
  y_.assign(static_cast<std::size_t>(capacity_), nullptr);
  for (int i = 0; i < capacity_; ++i) {
    check(VecDuplicate(like, &r_[static_cast<std::size_t>(i)]), "VecDuplicate");
    check(VecDuplicate(like, &y_[static_cast<std::size_t>(i)]), "VecDuplicate");
  }
  gram_.setZero(capacity_, capacity_);
  dots_.assign(static_cast<std::size_t>(capacity_), 0.0);
  alpha_.assign(static_cast<std::size_t>(capacity_), 0.0);
}

void ProjectedGuess::release() {
  for (Vec& v : r_) if (v) VecDestroy(&v);
  for (Vec& v : y_) if (v) VecDestroy(&v);
  r_.clear();
  y_.clear();
  count_ = 0;
}

bool ProjectedGuess::form(Vec r, Vec y) {
  if (count_ == 0) return false;
  check(VecMDot(r, count_, r_.data(), dots_.data()), "VecMDot");
  const Eigen::VectorXd alpha = fit_to_history(gram_.topLeftCorner(count_, count_),
                                               Eigen::Map<const Eigen::VectorXd>(dots_.data(), count_));
  std::copy(alpha.data(), alpha.data() + count_, alpha_.begin());
  check(VecSet(y, 0.0), "VecSet");
  check(VecMAXPY(y, count_, alpha_.data(), y_.data()), "VecMAXPY");
  return true;
}

void ProjectedGuess::add(Vec r, Vec y) {
  if (capacity_ <= 0) return;
  if (count_ == capacity_) {  // the oldest pair's vectors take the newest
    std::rotate(r_.begin(), r_.begin() + 1, r_.end());
    std::rotate(y_.begin(), y_.begin() + 1, y_.end());
    drop_oldest_pair(gram_, count_);
    --count_;
  }
  const auto last = static_cast<std::size_t>(count_);
  check(VecCopy(r, r_[last]), "VecCopy");
  check(VecCopy(y, y_[last]), "VecCopy");
  ++count_;
  check(VecMDot(r_[last], count_, r_.data(), dots_.data()), "VecMDot");
  set_newest_pair(gram_, count_, dots_.data());
}

void ProjectedGuess::save(std::map<std::string, Eigen::VectorXd>& parts) const {
  const auto local = [this](Vec v) {
    const PetscScalar* a = nullptr;
    check(VecGetArrayRead(v, &a), "VecGetArrayRead");
    Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(a, local_);
    check(VecRestoreArrayRead(v, &a), "VecRestoreArrayRead");
    return out;
  };
  for (int i = 0; i < count_; ++i) {
    parts[history_part(kPrefix, "r", i)] = local(r_[static_cast<std::size_t>(i)]);
    parts[history_part(kPrefix, "y", i)] = local(y_[static_cast<std::size_t>(i)]);
  }
  if (count_ > 0) {
    const Eigen::MatrixXd g = gram_.topLeftCorner(count_, count_);
    parts[kPrefix + "gram"] = Eigen::Map<const Eigen::VectorXd>(g.data(), g.size());
  }
}

int ProjectedGuess::saved_pairs(const std::map<std::string, Eigen::VectorXd>& parts,
                                int capacity, PetscInt local) {
  return saved_history_pairs(parts, kPrefix, capacity, local, "petsc");
}

void ProjectedGuess::restore(const std::map<std::string, Eigen::VectorXd>& parts) {
  const int count = saved_pairs(parts, capacity_, local_);
  if (count == 0) return;
  const auto put = [](const Eigen::VectorXd& from, Vec v) {
    PetscScalar* a = nullptr;
    check(VecGetArray(v, &a), "VecGetArray");
    std::copy(from.data(), from.data() + from.size(), a);
    check(VecRestoreArray(v, &a), "VecRestoreArray");
  };
  for (int i = 0; i < count; ++i) {
    put(parts.at(history_part(kPrefix, "r", i)), r_[static_cast<std::size_t>(i)]);
    put(parts.at(history_part(kPrefix, "y", i)), y_[static_cast<std::size_t>(i)]);
  }
  gram_.topLeftCorner(count, count) =
      Eigen::Map<const Eigen::MatrixXd>(parts.at(kPrefix + "gram").data(), count, count);
  count_ = count;
}

}  // namespace tvsolve::petsc
