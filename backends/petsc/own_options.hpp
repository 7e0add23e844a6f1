// A petsc backend's own PETSc options database, so that one backend's options
// (its `options` setting, its BoomerAMG defaults) never reach another in the same
// process — not even from the instance Plugins::backend builds to check settings.
//
// What a backend reads, each over the one before (docs/distributed.md, "PETSc's
// options"): its settings, set in code; its defaults (set_default); the process's
// database as it was when the backend was made (PETSC_OPTIONS, ~/.petscrc, a host
// program's command line); its `options` setting.
#pragma once

#include <petscsys.h>

#include <string>

namespace tvsolve::petsc {

class OwnOptions {
 public:
  // The process's database copied, then `text` inserted over it.
  explicit OwnOptions(const std::string& text);
  ~OwnOptions();
  OwnOptions(const OwnOptions&) = delete;
  OwnOptions& operator=(const OwnOptions&) = delete;

  // For PetscObjectSetOptions on the objects the backend creates.
  ::PetscOptions get() const { return db_; }
  // name = value unless the database has name already.
  void set_default(const char* name, const char* value);

 private:
  ::PetscOptions db_ = nullptr;
};

// While one lives, `options` is PETSc's default database. PETSc does not pass an
// object's database on to every object it creates inside it (PCMG's level
// smoothers, under gamg, read the default one), so the backend's PETSc calls run
// under this. Not for concurrent use from several threads (nor is PETSc).
class AsDefaultOptions {
 public:
  explicit AsDefaultOptions(const OwnOptions& options);
  ~AsDefaultOptions();
  AsDefaultOptions(const AsDefaultOptions&) = delete;
  AsDefaultOptions& operator=(const AsDefaultOptions&) = delete;
};

}  // namespace tvsolve::petsc
