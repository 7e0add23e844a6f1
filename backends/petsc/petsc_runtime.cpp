#include "petsc_runtime.hpp"

#include "tvsolve/backends/petsc.hpp"
#include "tvsolve/process_gather.hpp"
#include "tvsolve/pseudo_inverse.hpp"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace tvsolve::petsc {

namespace {

// PETSC_COMM_WORLD's collective calls before any problem exists (ProcessGroup), and gather.
class WorldCollectives final : public GatheringCollectives {
 public:
  std::string broadcast(const std::string& text) const override {
    unsigned long long size = text.size();
    MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, PETSC_COMM_WORLD);
    std::string out = text;
    out.resize(size);
    // MPI counts are ints: a long text goes in pieces.
    constexpr unsigned long long kPiece = 1ull << 30;
    for (unsigned long long at = 0; at < size; at += kPiece)
      MPI_Bcast(&out[at], static_cast<int>(std::min(kPiece, size - at)), MPI_CHAR, 0,
                PETSC_COMM_WORLD);
    return out;
  }
  std::vector<std::string> gather(const std::string& text) const override {
    int rank = 0, size = 1;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    MPI_Comm_size(PETSC_COMM_WORLD, &size);
    unsigned long long mine = text.size();
    std::vector<unsigned long long> sizes(static_cast<std::size_t>(rank == 0 ? size : 1));
    MPI_Gather(&mine, 1, MPI_UNSIGNED_LONG_LONG, sizes.data(), 1, MPI_UNSIGNED_LONG_LONG, 0,
               PETSC_COMM_WORLD);
    // Point to point, in pieces (MPI counts are ints), rank by rank.
    constexpr unsigned long long kPiece = 1ull << 30;
    if (rank != 0) {
      for (unsigned long long at = 0; at < mine; at += kPiece)
        MPI_Send(text.data() + at, static_cast<int>(std::min(kPiece, mine - at)), MPI_CHAR, 0, 0,
                 PETSC_COMM_WORLD);
      return {};
    }
    std::vector<std::string> texts(static_cast<std::size_t>(size));
    texts[0] = text;
    for (int from = 1; from < size; ++from) {
      std::string& out = texts[static_cast<std::size_t>(from)];
      out.resize(sizes[static_cast<std::size_t>(from)]);
      for (unsigned long long at = 0; at < out.size(); at += kPiece)
        MPI_Recv(&out[at], static_cast<int>(std::min(kPiece, out.size() - at)), MPI_CHAR, from,
                 0, PETSC_COMM_WORLD, MPI_STATUS_IGNORE);
    }
    return texts;
  }
  long minimum(long local) const override {
    long least = local;
    MPI_Allreduce(&local, &least, 1, MPI_LONG, MPI_MIN, PETSC_COMM_WORLD);
    return least;
  }
};

// The text PETSc raised an error with ("Unable to find requested KSP type nonsense"), which
// PetscErrorMessage's generic one for the code lacks: kept by the handler, for check()'s line.
// PETSc's own handler would print a traceback of 16 lines (on every rank) instead.
thread_local std::string raised;

PetscErrorCode keep_message(MPI_Comm, int, const char*, const char*, PetscErrorCode code,
                            PetscErrorType type, const char* message, void*) {
  if (type == PETSC_ERROR_INITIAL) raised = message ? message : "";
  return code;
}

// One line: PETSc's generic text for the code, and the text it was raised with.
std::string error_line(PetscErrorCode code, const char* what) {
  const char* generic = nullptr;
  PetscErrorMessage(code, &generic, nullptr);
  std::string line = std::string("PETSc: ") + what + " failed: " +
                     (generic ? generic : "error " + std::to_string(code));
  if (!raised.empty() && (!generic || raised != generic)) line += ": " + raised;
  raised.clear();
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

void finalize() {
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (!finalized) PetscFinalize();
}

}  // namespace

void ensure_initialized() {
  static std::once_flag once;
  std::call_once(once, [] {
    PetscBool started = PETSC_FALSE;
    PetscInitialized(&started);
    if (started) return;  // a host program started PETSc itself: it finalizes it too
    // Errors come back as codes (check() turns them into exceptions of one line), not printed
    // tracebacks: from before PetscInitialize on, whose own errors (a PETSC_OPTIONS naming an
    // options file that does not exist) would print one otherwise.
    check(PetscPushErrorHandler(keep_message, nullptr), "PetscPushErrorHandler");
    // Before PetscInitialize: options that must hold from the start.
    check(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr), "PetscOptionsSetValue");
    check(PetscInitializeNoArguments(), "PetscInitialize");
    std::atexit(finalize);
  });
}

ProcessGroup world() {
  ensure_initialized();
  ProcessGroup group;
  MPI_Comm_rank(PETSC_COMM_WORLD, &group.rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &group.size);
  static const WorldCollectives collectives;
  group.collectives = &collectives;
  return group;
}

void check(PetscErrorCode code, const char* what) {
  if (code == 0) {
    if (!raised.empty()) raised.clear();  // an error some call ignored: not this one's
    return;
  }
  if (code == PETSC_ERR_MEM) throw OutOfMemory(error_line(code, what));
  // A type name PETSc does not know comes from the options, wherever they are read (gamg reads
  // its levels' -mg_levels_ksp_type only when it is set up, inside KSPSolve).
  if (code == PETSC_ERR_ARG_UNKNOWN_TYPE) check_options(code, what);
  throw std::runtime_error(error_line(code, what));
}

void check_options(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  if (code == PETSC_ERR_MEM) throw OutOfMemory(error_line(code, what));
  throw std::invalid_argument(error_line(code, what) +
                              " (PETSc's options: PETSC_OPTIONS, the backend's options setting)");
}

MpiDistribution::MpiDistribution(MPI_Comm comm, BlockLayout layout)
    : comm_(comm), layout_(std::move(layout)) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
}

double MpiDistribution::sum(double local) const {
  double total = 0.0;
  MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return total;
}

bool MpiDistribution::all(bool local) const {
  int mine = local ? 1 : 0, every = 0;
  MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, comm_);
  return every != 0;
}

Split even_split(long total, int rank, int ranks) {
  const long base = total / ranks, extra = total % ranks;
  Split s;
  s.count = base + (rank < extra ? 1 : 0);
  s.first = rank * base + std::min<long>(rank, extra);
  return s;
}

}  // namespace tvsolve::petsc

namespace tvsolve {

bool launched_by_mpi() {
  // What the launchers set in each process they start: Open MPI's mpirun,
  // MPICH/Hydra and Slurm's PMI, PMIx (Slurm srun --mpi=pmix, Open MPI 5).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  // A process that started MPI alone (a singleton: the petsc backend in one process)
  // sets PMIX_RANK in its own environment, and a program it runs inherits it: that
  // child was started by no launcher, and must not wait for ranks that do not exist.
  const char* ess = std::getenv("OMPI_MCA_ess");
  const bool singleton = ess != nullptr && std::string(ess) == "singleton";
  return std::getenv("PMIX_RANK") != nullptr && !singleton;
}

void abort_mpi_processes(int code) {
  PetscBool started = PETSC_FALSE;
  PetscInitialized(&started);
  if (started) MPI_Abort(PETSC_COMM_WORLD, code);
}

ProcessGroup mpi_processes() {
  return launched_by_mpi() ? petsc::world() : ProcessGroup{};
}

}  // namespace tvsolve
