file(GLOB linalg_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(linalg_tests SOURCES ${linalg_test_sources} LIBS vtank::linalg)
# MPI: the symmetric Gauss–Seidel solver and CsrHalo on 1 and 2 ranks equal the serial solve.
add_executable(linalg_mpi_smooth_solver mpi_smooth_solver.cpp)
vtank_target_flags(linalg_mpi_smooth_solver)
target_link_libraries(linalg_mpi_smooth_solver PRIVATE vtank::linalg)
foreach(np 1 2)
  add_test(NAME linalg.mpi_smooth_solver.np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   $<TARGET_FILE:linalg_mpi_smooth_solver>)
  set_tests_properties(linalg.mpi_smooth_solver.np${np} PROPERTIES LABELS unit
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;${VTANK_MPI_TEST_ENVIRONMENT}")
endforeach()
# MPI: vtank's own AMG (cg + amg) on 1 and 2 ranks equals the serial solve, no PETSc.
add_executable(linalg_mpi_amg mpi_amg.cpp)
vtank_target_flags(linalg_mpi_amg)
target_link_libraries(linalg_mpi_amg PRIVATE vtank::linalg)
foreach(np 1 2)
  add_test(NAME linalg.mpi_amg.np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   $<TARGET_FILE:linalg_mpi_amg>)
  set_tests_properties(linalg.mpi_amg.np${np} PROPERTIES LABELS unit
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;${VTANK_MPI_TEST_ENVIRONMENT}")
endforeach()
# MPI: vtank's own BiCGStab + ILU(0)/DILU (block Jacobi across ranks) on 1 and 2 ranks equals
# the serial solve to tolerance, no PETSc.
add_executable(linalg_mpi_bicgstab mpi_bicgstab.cpp)
vtank_target_flags(linalg_mpi_bicgstab)
target_link_libraries(linalg_mpi_bicgstab PRIVATE vtank::linalg)
foreach(np 1 2)
  add_test(NAME linalg.mpi_bicgstab.np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
                   $<TARGET_FILE:linalg_mpi_bicgstab>)
  set_tests_properties(linalg.mpi_bicgstab.np${np} PROPERTIES LABELS unit
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;${VTANK_MPI_TEST_ENVIRONMENT}")
endforeach()
