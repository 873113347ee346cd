file(GLOB mesh_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(mesh_tests SOURCES ${mesh_test_sources} LIBS vtank::mesh)

# Decomposition tests under mpiexec on 1, 2 and 4 ranks (MPI-aware main from tests/par).
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(mesh_mpi_tests mpi_decomposition.cpp ${CMAKE_SOURCE_DIR}/tests/par/mpi_main.cpp)
vtank_target_flags(mesh_mpi_tests)
target_link_libraries(mesh_mpi_tests PRIVATE vtank::mesh GTest::gtest GTest::gmock)
target_compile_definitions(mesh_mpi_tests PRIVATE VTANK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(ranks 1 2 4)
  add_test(NAME mesh.decomposition_${ranks}_ranks
    COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG}
            ${ranks} $<TARGET_FILE:mesh_mpi_tests>)
  set_tests_properties(mesh.decomposition_${ranks}_ranks PROPERTIES LABELS unit
    PROCESSORS ${ranks} TIMEOUT 180 ENVIRONMENT "${VTANK_MPI_TEST_ENVIRONMENT}")
endforeach()
