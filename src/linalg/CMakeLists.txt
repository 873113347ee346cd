# Linear algebra: CSR matrices assembled by the FV layer, solved with PETSc KSP (hypre BoomerAMG,
# GAMG, block Jacobi-ILU). Depends on core (and par once it exists) plus MPI and PETSc.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
file(GLOB linalg_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(linalg_depends core)
if(TARGET vtank_par)
  list(APPEND linalg_depends par)
endif()
vtank_add_layer(linalg
  SOURCES ${linalg_sources}
  DEPENDS ${linalg_depends}
  LIBS MPI::MPI_CXX PkgConfig::PETSC)
