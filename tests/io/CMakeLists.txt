file(GLOB io_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(io_tests SOURCES ${io_test_sources} LIBS vtank::io)

# Parallel output and restart under mpiexec (2 and 4 ranks); uses the MPI-aware test main.
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(io_mpi_tests mpi_io_tests.cpp ${CMAKE_SOURCE_DIR}/tests/par/mpi_main.cpp)
vtank_target_flags(io_mpi_tests)
target_link_libraries(io_mpi_tests PRIVATE vtank::io GTest::gtest GTest::gmock)
foreach(ranks 1 2 4)
  add_test(NAME io.mpi_${ranks}_ranks
    COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG}
            ${ranks} $<TARGET_FILE:io_mpi_tests>)
  set_tests_properties(io.mpi_${ranks}_ranks PROPERTIES LABELS unit PROCESSORS ${ranks}
    TIMEOUT 120 ENVIRONMENT "${VTANK_MPI_TEST_ENVIRONMENT}")
endforeach()
