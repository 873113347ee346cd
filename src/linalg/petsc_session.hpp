#pragma once
/// One PETSc (and, through it, MPI) initialisation per process.
namespace vtank::linalg {

/// RAII guard for PETSc. The first guard alive initialises PETSc (which initialises MPI if nobody
/// did); PETSc is finalised when the process-wide guard is destroyed at exit. Guards nest freely.
/// Use `PetscSession::ensure()` from library code; applications may also hold a guard in main().
class PetscSession {
public:
  PetscSession();
  ~PetscSession();
  PetscSession(const PetscSession &) = delete;
  PetscSession &operator=(const PetscSession &) = delete;

  /// Initialises PETSc once for the whole process (a function-local static guard), idempotent.
  static void ensure();
  /// True while PETSc is initialised.
  [[nodiscard]] static bool is_active();
};

} // namespace vtank::linalg
