file(GLOB fv_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(fv_tests SOURCES ${fv_test_sources} LIBS vtank::fv)
file(GLOB fv_long_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/long_*.cpp)
vtank_add_test(fv_long_tests SOURCES ${fv_long_sources} LIBS vtank::fv LABELS long)
file(GLOB fv_slow_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow_*.cpp)
vtank_add_test(fv_slow_tests SOURCES ${fv_slow_sources} LIBS vtank::fv LABELS slow)
# MPI consistency: the same MMS on 1, 2 and 4 ranks equals the serial solution.
add_executable(fv_mms_parallel mpi_mms_parallel.cpp)
vtank_target_flags(fv_mms_parallel)
target_link_libraries(fv_mms_parallel PRIVATE vtank::fv GTest::gtest)
target_compile_definitions(fv_mms_parallel PRIVATE VTANK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(np 1 2 4)
  add_test(NAME fv.mms_parallel.np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   $<TARGET_FILE:fv_mms_parallel>)
  set_tests_properties(fv.mms_parallel.np${np} PROPERTIES LABELS unit
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;${VTANK_MPI_TEST_ENVIRONMENT}")
endforeach()
