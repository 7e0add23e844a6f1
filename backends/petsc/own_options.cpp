#include "own_options.hpp"

#include "petsc_runtime.hpp"

#include <string>

namespace tvsolve::petsc {

OwnOptions::OwnOptions(const std::string& text) {
  ensure_initialized();  // PETSC_OPTIONS is in the process's database from here on
  check(PetscOptionsCreate(&db_), "PetscOptionsCreate");
  try {
    char* process = nullptr;
    check(PetscOptionsGetAll(nullptr, &process), "PetscOptionsGetAll");
    const PetscErrorCode copied = PetscOptionsInsertString(db_, process);
    PetscFree(process);
    check(copied, "PETSc's options (PETSC_OPTIONS)");
    // Inserted last, so its values replace the process's for the same name.
    if (!text.empty()) check(PetscOptionsInsertString(db_, text.c_str()), "the options setting");
  } catch (...) {
    PetscOptionsDestroy(&db_);
    throw;
  }
}

OwnOptions::~OwnOptions() {
  // -options_left reports, at PetscFinalize, the process's options nothing used: those
  // this backend used are marked used there (PetscOptionsHasName marks what it finds).
  PetscBool finalized = PETSC_TRUE;
  PetscFinalized(&finalized);
  PetscInt n = 0;
  char **names = nullptr, **values = nullptr;
  if (!finalized && PetscOptionsLeftGet(nullptr, &n, &names, &values) == 0) {
    for (PetscInt i = 0; i < n; ++i) {
      PetscBool used = PETSC_FALSE, found = PETSC_FALSE;
      PetscOptionsUsed(db_, names[i], &used);
      const std::string name = std::string("-") + names[i];
      if (used) PetscOptionsHasName(nullptr, nullptr, name.c_str(), &found);
    }
    PetscOptionsLeftRestore(nullptr, &n, &names, &values);
  }
  PetscOptionsDestroy(&db_);
}

void OwnOptions::set_default(const char* name, const char* value) {
  PetscBool set = PETSC_FALSE;
  check(PetscOptionsHasName(db_, nullptr, name, &set), "PetscOptionsHasName");
  if (!set) check(PetscOptionsSetValue(db_, name, value), "PetscOptionsSetValue");
}

AsDefaultOptions::AsDefaultOptions(const OwnOptions& options) {
  check(PetscOptionsPush(options.get()), "PetscOptionsPush");
}

AsDefaultOptions::~AsDefaultOptions() { PetscOptionsPop(); }

}  // namespace tvsolve::petsc
