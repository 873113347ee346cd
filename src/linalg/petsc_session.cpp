#include "vtank/linalg/petsc_session.hpp"

#include "vtank/core/error.hpp"
#include "vtank/par/communicator.hpp"

#include <petscsys.h>

#include <mutex>

namespace vtank::linalg {
namespace {
std::mutex session_mutex;
int session_count = 0;
bool we_initialised = false;
} // namespace

PetscSession::PetscSession() {
  std::lock_guard lock(session_mutex);
  if (session_count++ == 0) {
    PetscBool initialised = PETSC_FALSE;
    PetscInitialized(&initialised);
    if (!initialised) {
      par::isolate_singleton_start(); // PETSc calls MPI_Init itself unless it was called
      if (PetscInitializeNoArguments() != 0) {
        throw RunError("PETSc initialisation failed");
      }
      // Solver errors are turned into exceptions by the callers; no PETSc stack dumps.
      PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
      we_initialised = true;
    }
  }
}

PetscSession::~PetscSession() {
  std::lock_guard lock(session_mutex);
  if (--session_count == 0 && we_initialised) {
    PetscFinalize();
    we_initialised = false;
  }
}

void PetscSession::ensure() {
  {
    // A guard held by the application (e.g. in main) outlives every solver: nothing to add.
    std::lock_guard lock(session_mutex);
    if (session_count > 0)
      return;
  }
  static const PetscSession process_session;
}

bool PetscSession::is_active() {
  PetscBool initialised = PETSC_FALSE;
  PetscInitialized(&initialised);
  return initialised == PETSC_TRUE;
}

} // namespace vtank::linalg
