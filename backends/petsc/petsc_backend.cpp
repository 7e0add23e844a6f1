// The `petsc` backend: dx = Jᵀ y with (J Jᵀ) y = r, J a PETSc AIJ matrix of the
// rank's rows (global columns) on the backend's own arrays. J Jᵀ is formed
// explicitly by MatTranspose and the product J · Jᵀ, both reused from sample to
// sample (not MatMatTransposeMult: with MAT_REUSE_MATRIX on MPIAIJ PETSc 3.18.5
// gives wrong values on 2 ranks and corrupts the heap; docs/distributed.md). KSP solves it: CG with an AMG
// preconditioner kept across samples until the iterations climb, y warm-started
// from the last solves (projected_guess.hpp);
// or a Cholesky factorization (MUMPS, CHOLMOD) refreshed at every sample. Each
// backend reads PETSc options from its own database (own_options.hpp).
#include "own_options.hpp"
#include "petsc_runtime.hpp"
#include "projected_guess.hpp"

#include "tvsolve/backends/petsc.hpp"
#include "tvsolve/config.hpp"

#include <petscksp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace tvsolve {

bool PetscOptions::IsValid(std::string* why) const {
  const auto fail = [why](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  const std::vector<std::string> pcs{"gamg", "hypre", "jacobi", "none"};
  const std::vector<std::string> factors{"mumps", "cholmod", "petsc"};
  if (std::find(pcs.begin(), pcs.end(), preconditioner) == pcs.end())
    return fail("petsc: preconditioner '" + preconditioner + "' is not gamg, hypre, jacobi, none");
  if (std::find(factors.begin(), factors.end(), factorization) == factors.end())
    return fail("petsc: factorization '" + factorization + "' is not mumps, cholmod, petsc");
  if (!(tolerance > 0.0 && tolerance < 1.0))
    return fail("petsc: tolerance = " + format_number(tolerance) + " must be in (0, 1)");
  if (max_iterations < 1) return fail("petsc: max_iterations must be at least 1");
  if (!(refresh >= 0.0 && std::isfinite(refresh)))
    return fail("petsc: refresh = " + format_number(refresh) + " must be finite and >= 0");
  if (history < 0 || history > kMaxHistory)
    return fail("petsc: history = " + std::to_string(history) + " must be in [0, " +
                std::to_string(kMaxHistory) + "]");
  return true;
}

namespace {

using petsc::check;

template <class T, class Destroy>
void destroy(T& object, Destroy how) {
  if (object) how(&object);
  object = nullptr;
}

class PetscPseudoInverse final : public PseudoInverse {
 public:
  explicit PetscPseudoInverse(const PetscOptions& options)
      : o_(options), options_(options.options), guess_(options.warm_start ? options.history : 0) {
    try_options();
  }
  ~PetscPseudoInverse() override { release(); }

  std::string name() const override { return "petsc"; }
  bool rank_revealing() const override { return false; }
  bool iterative() const override { return o_.solver == PetscSolver::Cg; }
  bool distributed() const override { return true; }
  bool accepts(JacobianStorage storage, Eigen::Index rows, Eigen::Index cols,
               std::string* why) const override {
    const char* no = storage != JacobianStorage::Sparse
                         ? "it serves sparse Jacobians (a dense J: use cod, svd, ...)"
                     : rows > cols ? "it solves J J^T y = r, which needs m <= n (use spqr)"
                                   : nullptr;
    if (no && why) *why = no;
    return no == nullptr;
  }
  void set_distribution(const Distribution* distribution) override {
    distribution_ = distribution;
  }
  void analyze(const Eigen::SparseMatrix<double>& pattern) override;
  FactorStatus factorize(const Eigen::SparseMatrix<double>& J) override;
  using PseudoInverse::factorize;  // a dense J is Unsupported (accepts says so first)
  SolveReport solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                    Eigen::Ref<Eigen::VectorXd> dx) override;

  // The warm start (y and the history of solves), so that a resumed run goes on bit for bit.
  void save_state(std::map<std::string, Eigen::VectorXd>& parts) const override {
    if (!have_y_) return;
    parts["y"] = local(y_);
    guess_.save(parts);
  }
  // Taken up at the first factorize, which creates the vectors.
  void restore_state(const std::map<std::string, Eigen::VectorXd>& parts) override {
    const auto it = parts.find("y");
    if (it == parts.end()) return;
    if (it->second.size() != rows_)
      throw std::invalid_argument("petsc: a saved warm start has " +
                                  std::to_string(it->second.size()) + " entries, J has " +
                                  std::to_string(rows_) + " rows");
    petsc::ProjectedGuess::saved_pairs(parts, o_.warm_start ? o_.history : 0, rows_);
    saved_ = parts;
  }

 private:
  void release() {
    guess_.release();
    destroy(ksp_, KSPDestroy);
    destroy(A_, MatDestroy);
    destroy(Jt_, MatDestroy);
    destroy(J_, MatDestroy);
    destroy(b_, VecDestroy);
    destroy(y_, VecDestroy);
    destroy(dx_, VecDestroy);
  }
  bool agree(bool local) const { return distribution_ ? distribution_->all(local) : local; }
  Eigen::VectorXd local(Vec v) const {
    const PetscScalar* a = nullptr;
    PetscInt n = 0;
    check(VecGetLocalSize(v, &n), "VecGetLocalSize");
    check(VecGetArrayRead(v, &a), "VecGetArrayRead");
    Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(a, n);
    check(VecRestoreArrayRead(v, &a), "VecRestoreArrayRead");
    return out;
  }
  void configure(KSP ksp);
  void try_options();
  void set_up_solver();
  bool normal_diagonal();
  FactorStatus factorize_values(const Eigen::SparseMatrix<double>& J);
  SolveReport solve_values(const Eigen::Ref<const Eigen::VectorXd>& r,
                           Eigen::Ref<Eigen::VectorXd> dx);

  PetscOptions o_;
  petsc::OwnOptions options_;  // what ksp_ and A_ read; release() frees them first
  const Distribution* distribution_ = nullptr;
  MPI_Comm comm_ = PETSC_COMM_SELF;
  int ranks_ = 1;
  PetscInt rows_ = 0, cols_ = 0, global_rows_ = 0, global_cols_ = 0;
  // J's local rows as PETSc's MPIAIJ splits them, and the matrix uses these arrays
  // in place (no copy of J in PETSc): first the "diagonal" block (the rank's own
  // columns, numbered from its first), rows starting at row_start_, then the
  // off-diagonal block (ghost columns, global numbers), rows at off_start_; each
  // row sorted. values_[k] is Eigen's value csc_of_[k]. One rank: no off block.
  std::vector<PetscInt> row_start_, off_start_, columns_;
  std::vector<PetscScalar> values_;
  std::vector<Eigen::Index> csc_of_;
  std::size_t own_entries_ = 0;  // the diagonal block's, where the off block starts
  Eigen::Index pattern_cols_ = 0;
  Mat J_ = nullptr, Jt_ = nullptr, A_ = nullptr;  // J, Jᵀ, J Jᵀ
  KSP ksp_ = nullptr;
  Vec b_ = nullptr, y_ = nullptr, dx_ = nullptr;
  bool have_y_ = false, zero_ = false;
  petsc::ProjectedGuess guess_;
  std::map<std::string, Eigen::VectorXd> saved_;  // a checkpoint's warm start, until set up
  // The preconditioner's age: the iterations of the solve right after it was built.
  bool rebuild_ = true, just_built_ = false;
  PetscInt built_iterations_ = 0;
};

void PetscPseudoInverse::analyze(const Eigen::SparseMatrix<double>& pattern) {
  release();
  have_y_ = false;
  saved_.clear();
  rebuild_ = true;
  const BlockLayout* layout = distribution_ ? &distribution_->layout() : nullptr;
  const auto* mpi = dynamic_cast<const petsc::MpiDistribution*>(distribution_);
  if (distribution_ && distribution_->ranks() > 1 && !mpi)
    throw std::invalid_argument("petsc: the problem is spread over processes by other means than "
                                "MPI (petsc's MpiDistribution)");
  comm_ = mpi ? mpi->comm() : PETSC_COMM_SELF;
  ranks_ = distribution_ ? distribution_->ranks() : 1;
  if (ranks_ > 1 && o_.solver == PetscSolver::Direct && o_.factorization != "mumps")
    throw std::invalid_argument("petsc: factorization=" + o_.factorization +
                                " runs in one process; across ranks use factorization=mumps");
  const Eigen::Index ghosts = layout ? static_cast<Eigen::Index>(layout->ghost_cols.size()) : 0;
  rows_ = static_cast<PetscInt>(pattern.rows());
  cols_ = static_cast<PetscInt>(pattern.cols() - ghosts);
  pattern_cols_ = pattern.cols();
  global_rows_ = layout ? static_cast<PetscInt>(layout->global_rows) : rows_;
  global_cols_ = layout ? static_cast<PetscInt>(layout->global_cols) : cols_;
  const Eigen::Index first_col = layout ? layout->first_col : 0;
  const auto global_col = [&](Eigen::Index c) {
    return static_cast<PetscInt>(c < cols_ ? first_col + c : layout->ghost_cols[c - cols_]);
  };
  // CSC (local columns) to CSR, each row sorted by global column and split into
  // own columns (local numbers) and ghosts (global numbers).
  const Eigen::Index nnz = pattern.nonZeros();
  std::vector<PetscInt> row_entries(static_cast<std::size_t>(rows_) + 1, 0);
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  for (Eigen::Index k = 0; k < nnz; ++k) ++row_entries[inner[k] + 1];
  std::partial_sum(row_entries.begin(), row_entries.end(), row_entries.begin());
  std::vector<std::pair<PetscInt, Eigen::Index>> entries(static_cast<std::size_t>(nnz));
  std::vector<PetscInt> next(row_entries.begin(), row_entries.end() - 1);
  for (Eigen::Index c = 0; c < pattern.cols(); ++c)
    for (int k = outer[c]; k < outer[c + 1]; ++k)
      entries[static_cast<std::size_t>(next[inner[k]]++)] = {global_col(c), k};
  const auto own = [&](PetscInt g) { return g >= first_col && g < first_col + cols_; };
  row_start_.assign(static_cast<std::size_t>(rows_) + 1, 0);
  off_start_.assign(static_cast<std::size_t>(rows_) + 1, 0);
  for (PetscInt i = 0; i < rows_; ++i) {
    std::sort(entries.begin() + row_entries[i], entries.begin() + row_entries[i + 1]);
    const auto mine = std::count_if(entries.begin() + row_entries[i],
                                    entries.begin() + row_entries[i + 1],
                                    [&](const auto& e) { return own(e.first); });
    row_start_[i + 1] = row_start_[i] + static_cast<PetscInt>(mine);
    off_start_[i + 1] = off_start_[i] + (row_entries[i + 1] - row_entries[i]) -
                        static_cast<PetscInt>(mine);
  }
  own_entries_ = static_cast<std::size_t>(row_start_[rows_]);
  columns_.resize(entries.size());
  csc_of_.resize(entries.size());
  std::size_t d = 0, o = own_entries_;
  for (const auto& [g, k] : entries) {
    const bool mine = own(g);
    std::size_t& at = mine ? d : o;
    columns_[at] = mine ? g - static_cast<PetscInt>(first_col) : g;
    csc_of_[at++] = k;
  }
  values_.assign(entries.size(), 0.0);
}

// J Jᵀ's diagonal holds ‖row i of J‖², and the preconditioners (Jacobi, the smoothers of
// GAMG and BoomerAMG) and the Cholesky pivots divide by it. Where a row's square is 0, a
// subnormal or inf in doubles (a zero row, or one too small or too large to square), J Jᵀ is
// singular in doubles: refused here, as a status. PETSc 3.18's GAMG, given the zero J Jᵀ of
// J = diag(4.9e-324, 4.9e-324), failed its set-up and then crashed destroying it
// (tests/test_fuzz_findings.cpp). Summed as PETSc sums them; 0 and inf come out the same in
// any order.
bool PetscPseudoInverse::normal_diagonal() {
  const Eigen::Index first_row = distribution_ ? distribution_->layout().first_row : 0;
  for (PetscInt i = 0; i < rows_; ++i) {
    double square = 0.0;
    for (PetscInt k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      const double v = values_[static_cast<std::size_t>(k)];
      square += v * v;
    }
    for (PetscInt k = off_start_[i]; k < off_start_[i + 1]; ++k) {
      const double v = values_[own_entries_ + static_cast<std::size_t>(k)];
      square += v * v;
    }
    if (!std::isnormal(square)) {
      message_ = "petsc: row " + std::to_string(first_row + i) + " of J has squared norm " +
                 format_number(square) +
                 " in doubles (zero, subnormal or infinite): J J^T is singular in doubles "
                 "(scale the problem's rows towards norm 1)";
      return false;
    }
  }
  return true;
}

// BoomerAMG as hypre's authors advise for 2-D and 3-D problems (HMIS coarsening,
// ext+i interpolation truncated to 4 entries), with Chebyshev smoothing: on grid-linear
// kind=laplacian at 10⁶ a sample costs 0.85 s against 1.1 s with PETSc's defaults, and
// Chebyshev instead of l1-scaled SOR/Jacobi takes it from 0.74 to 0.45 s on 1 rank and
// 0.45 to 0.30 s on 2, at the same 8–9 CG iterations (docs/results/distributed-scaling.md).
// Each is a default: an option the user set wins.
void use_boomeramg_defaults(petsc::OwnOptions& options) {
  options.set_default("-pc_hypre_boomeramg_coarsen_type", "HMIS");
  options.set_default("-pc_hypre_boomeramg_interp_type", "ext+i");
  options.set_default("-pc_hypre_boomeramg_P_max", "4");
  options.set_default("-pc_hypre_boomeramg_relax_type_all", "Chebyshev");
}

// The solver and preconditioner this backend's settings choose, on `ksp`, before its operators.
void PetscPseudoInverse::configure(KSP ksp) {
  // Before KSPGetPC, which gives the PC the KSP's database.
  check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(ksp), options_.get()),
        "PetscObjectSetOptions");
  PC pc = nullptr;
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  if (o_.solver == PetscSolver::Direct) {
    check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
    check(PCSetType(pc, PCCHOLESKY), "PCSetType");
    const char* solver = o_.factorization == "mumps"     ? MATSOLVERMUMPS
                         : o_.factorization == "cholmod" ? MATSOLVERCHOLMOD
                                                         : MATSOLVERPETSC;
    check(PCFactorSetMatSolverType(pc, solver), "PCFactorSetMatSolverType");
    if (o_.factorization == "petsc")
      check(PCFactorSetMatOrderingType(pc, MATORDERINGND), "PCFactorSetMatOrderingType");
  } else {
    check(KSPSetType(ksp, KSPCG), "KSPSetType");
    // The tolerance means what cg's does: ‖r − J Jᵀ y‖ / ‖r‖.
    check(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    check(KSPSetTolerances(ksp, o_.tolerance, 0.0, PETSC_DEFAULT, o_.max_iterations),
          "KSPSetTolerances");
    const std::string& p = o_.preconditioner;
    if (p == "hypre") {
      check(PCSetType(pc, PCHYPRE), "PCSetType");
      check(PCHYPRESetType(pc, "boomeramg"), "PCHYPRESetType");
      use_boomeramg_defaults(options_);
    } else {
      check(PCSetType(pc, p == "gamg" ? PCGAMG : p == "jacobi" ? PCJACOBI : PCNONE), "PCSetType");
    }
  }
}

// PETSc's options (PETSC_OPTIONS, the `options` setting) tried once when the backend is made,
// on a solver of its own, so that one PETSc refuses (-ksp_type nonsense) is a refusal before
// the run, not a failed factorization at its first sample: std::invalid_argument.
void PetscPseudoInverse::try_options() {
  const petsc::AsDefaultOptions in_use(options_);
  KSP ksp = nullptr;
  try {
    check(KSPCreate(PETSC_COMM_SELF, &ksp), "KSPCreate");
    configure(ksp);
    petsc::check_options(KSPSetFromOptions(ksp), "KSPSetFromOptions");
  } catch (const std::runtime_error& e) {
    if (ksp) KSPDestroy(&ksp);
    throw std::invalid_argument(std::string("petsc: ") + e.what());
  } catch (...) {
    if (ksp) KSPDestroy(&ksp);
    throw;
  }
  KSPDestroy(&ksp);
}

void PetscPseudoInverse::set_up_solver() {
  check(KSPCreate(comm_, &ksp_), "KSPCreate");
  configure(ksp_);
  check(KSPSetOperators(ksp_, A_, A_), "KSPSetOperators");
  // -ksp_type, -pc_type, ... override
  petsc::check_options(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
}

FactorStatus PetscPseudoInverse::factorize(const Eigen::SparseMatrix<double>& J) {
  message_.clear();
  try {
    const petsc::AsDefaultOptions in_use(options_);
    return status_ = factorize_values(J);
  } catch (const std::invalid_argument&) {  // PETSc refused its options: bad input
    release();
    throw;
  } catch (const std::bad_alloc& e) {  // PETSC_ERR_MEM, or our own arrays: a status
    release();
    message_ = std::string("petsc: out of memory: ") + e.what();
    return status_ = FactorStatus::OutOfMemory;
  } catch (const std::runtime_error& e) {  // PETSc refused (check()): a status, not a crash
    release();  // the next factorize starts afresh
    message_ = e.what();
    return status_ = FactorStatus::Singular;
  }
}

FactorStatus PetscPseudoInverse::factorize_values(const Eigen::SparseMatrix<double>& J) {
  if (J.rows() != rows_ || J.cols() != pattern_cols_ ||
      J.nonZeros() != static_cast<Eigen::Index>(values_.size()))
    analyze(J);  // another pattern: slower, never wrong
  const double* v = J.valuePtr();
  bool finite = true;
  for (std::size_t k = 0; k < values_.size(); ++k) {
    values_[k] = v[csc_of_[k]];
    finite = finite && std::isfinite(values_[k]);
  }
  // Every rank takes the same path through the collective calls below.
  if (!agree(finite)) return FactorStatus::NonFinite;
  // J = 0: J⁺ r = 0, and nothing for PETSc to factorize.
  zero_ = agree(std::all_of(values_.begin(), values_.end(), [](double x) { return x == 0.0; }));
  if (zero_) return FactorStatus::Ok;
  const bool normal = normal_diagonal();
  if (!agree(normal)) {
    if (normal) message_ = "petsc: a row of J on another rank squares to zero, a subnormal or inf";
    return FactorStatus::Singular;
  }
  const bool first = J_ == nullptr;
  if (first) {
    if (ranks_ > 1) {
      check(MatCreateMPIAIJWithSplitArrays(comm_, rows_, cols_, global_rows_, global_cols_,
                                           row_start_.data(), columns_.data(), values_.data(),
                                           off_start_.data(), columns_.data() + own_entries_,
                                           values_.data() + own_entries_, &J_),
            "MatCreateMPIAIJWithSplitArrays");
    } else {  // the matrix reads values_ in place
      check(MatCreateSeqAIJWithArrays(comm_, rows_, cols_, row_start_.data(), columns_.data(),
                                      values_.data(), &J_),
            "MatCreateSeqAIJWithArrays");
    }
    check(MatTranspose(J_, MAT_INITIAL_MATRIX, &Jt_), "MatTranspose");
    // J Jᵀ by PETSc's "scalable" product across ranks: its default for MPIAIJ keeps
    // work arrays of the global column count on every rank, which would not shrink
    // with more ranks (-mat_product_algorithm chooses another).
    check(MatProductCreate(J_, Jt_, nullptr, &A_), "MatProductCreate");
    check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(A_), options_.get()),
          "PetscObjectSetOptions");
    check(MatProductSetType(A_, MATPRODUCT_AB), "MatProductSetType");
    if (ranks_ > 1)
      check(MatProductSetAlgorithm(A_, MATPRODUCTALGORITHMSCALABLE), "MatProductSetAlgorithm");
    check(MatProductSetFill(A_, PETSC_DEFAULT), "MatProductSetFill");
    petsc::check_options(MatProductSetFromOptions(A_), "MatProductSetFromOptions");
    check(MatProductSymbolic(A_), "MatProductSymbolic");
    check(MatProductNumeric(A_), "MatProductNumeric");
    check(MatSetOption(A_, MAT_SPD, PETSC_TRUE), "MatSetOption");
    check(MatCreateVecs(A_, &y_, &b_), "MatCreateVecs");
    check(MatCreateVecs(J_, &dx_, nullptr), "MatCreateVecs");
    set_up_solver();
    guess_.set_up(b_);
    if (!saved_.empty()) {  // a checkpoint's warm start
      const Eigen::VectorXd& y = saved_.at("y");
      PetscScalar* a = nullptr;
      check(VecGetArray(y_, &a), "VecGetArray");
      std::copy(y.data(), y.data() + rows_, a);
      check(VecRestoreArray(y_, &a), "VecRestoreArray");
      guess_.restore(saved_);
      saved_.clear();
      have_y_ = true;
    }
  } else {
    // The blocks hold values_ themselves; Restore tells PETSc they changed.
    Mat blocks[2] = {J_, nullptr};
    if (ranks_ > 1) check(MatMPIAIJGetSeqAIJ(J_, &blocks[0], &blocks[1], nullptr), "MatMPIAIJGetSeqAIJ");
    const PetscScalar* ours[2] = {values_.data(), values_.data() + own_entries_};
    const std::size_t counts[2] = {own_entries_, values_.size() - own_entries_};
    for (int b = 0; b < (ranks_ > 1 ? 2 : 1); ++b) {
      PetscScalar* a = nullptr;
      check(MatSeqAIJGetArray(blocks[b], &a), "MatSeqAIJGetArray");
      if (a != ours[b]) std::copy(ours[b], ours[b] + counts[b], a);
      check(MatSeqAIJRestoreArray(blocks[b], &a), "MatSeqAIJRestoreArray");
    }
    // And J's own state, which MatTranspose's reuse reads: unchanged, it would keep the old Jᵀ.
    if (ranks_ > 1) {
      check(MatAssemblyBegin(J_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
      check(MatAssemblyEnd(J_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    }
    check(MatTranspose(J_, MAT_REUSE_MATRIX, &Jt_), "MatTranspose");
    check(MatProductNumeric(A_), "MatProductNumeric");
  }
  // A direct factorization is refreshed every sample; AMG is kept while it works.
  const bool rebuild = first || rebuild_ || o_.solver == PetscSolver::Direct || o_.refresh == 0.0;
  check(KSPSetReusePreconditioner(ksp_, rebuild ? PETSC_FALSE : PETSC_TRUE),
        "KSPSetReusePreconditioner");
  just_built_ = rebuild;
  rebuild_ = false;
  return FactorStatus::Ok;
}

SolveReport PetscPseudoInverse::solve(const Eigen::Ref<const Eigen::VectorXd>& r,
                                      Eigen::Ref<Eigen::VectorXd> dx) {
  SolveReport report;
  if (status_ == FactorStatus::Ok && zero_) {
    dx.setZero();
    return report;
  }
  if (status_ != FactorStatus::Ok || ksp_ == nullptr) {
    dx.setConstant(std::numeric_limits<double>::quiet_NaN());
    report.converged = false;
    return report;
  }
  try {
    const petsc::AsDefaultOptions in_use(options_);
    return solve_values(r, dx);
  } catch (const std::invalid_argument&) {  // PETSc refused its options (check_options): bad input
    throw;
  } catch (const std::runtime_error& e) {
    message_ = e.what();
    have_y_ = false;
    guess_.forget();
    dx.setConstant(std::numeric_limits<double>::quiet_NaN());
    report.converged = false;
    return report;
  }
}

SolveReport PetscPseudoInverse::solve_values(const Eigen::Ref<const Eigen::VectorXd>& r,
                                             Eigen::Ref<Eigen::VectorXd> dx) {
  SolveReport report;
  PetscScalar* a = nullptr;
  check(VecGetArray(b_, &a), "VecGetArray");
  std::copy(r.data(), r.data() + rows_, a);
  check(VecRestoreArray(b_, &a), "VecRestoreArray");
  PetscReal norm_r = 0.0;
  check(VecNorm(b_, NORM_2, &norm_r), "VecNorm");
  if (norm_r == 0.0) {  // dx = 0 exactly, on every rank (the norm is global)
    dx.setZero();
    return report;
  }
  // Warm: y from the history of solves, or (history = 0) the previous y as it is.
  const bool warm = iterative() && o_.warm_start && have_y_;
  if (!warm) check(VecSet(y_, 0.0), "VecSet");
  else guess_.form(b_, y_);
  check(KSPSetInitialGuessNonzero(ksp_, warm ? PETSC_TRUE : PETSC_FALSE),
        "KSPSetInitialGuessNonzero");
  check(KSPSolve(ksp_, b_, y_), "KSPSolve");
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  PetscInt its = 0;
  check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
  report.iterations = iterative() ? static_cast<int>(its) : 0;  // preonly counts its one apply
  report.converged = reason > 0;
  if (iterative()) {
    PetscReal rnorm = 0.0;
    check(KSPGetResidualNorm(ksp_, &rnorm), "KSPGetResidualNorm");
    report.relative_residual = rnorm / norm_r;
    if (just_built_) built_iterations_ = its;
    else if (o_.refresh > 0.0 && its > o_.refresh * static_cast<double>(built_iterations_) + 2)
      rebuild_ = true;  // the kept preconditioner has aged: rebuilt at the next sample
  }
  just_built_ = false;
  if (!report.converged) {
    message_ = std::string("KSP stopped: ") + KSPConvergedReasons[reason];
    have_y_ = false;
    guess_.forget();
  } else {
    have_y_ = true;
    if (iterative()) guess_.add(b_, y_);
  }
  check(MatMult(Jt_, y_, dx_), "MatMult");  // dx = Jᵀ y
  const PetscScalar* d = nullptr;
  check(VecGetArrayRead(dx_, &d), "VecGetArrayRead");
  std::copy(d, d + cols_, dx.data());
  check(VecRestoreArrayRead(dx_, &d), "VecRestoreArrayRead");
  return report;
}

}  // namespace

std::unique_ptr<PseudoInverse> make_petsc_pseudo_inverse(const PetscOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument(why);
  return std::make_unique<PetscPseudoInverse>(options);
}

}  // namespace tvsolve
