# End-to-end tests of the `vtank` command: exit codes, error messages, outputs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME apps.cli COMMAND ${Python3_EXECUTABLE} -m unittest -v test_cli
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(apps.cli PROPERTIES
  LABELS unit
  ENVIRONMENT "VTANK=$<TARGET_FILE:vtank>;VTANK_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
add_test(NAME apps.cfd COMMAND ${Python3_EXECUTABLE} -m unittest -v test_cfd WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(apps.cfd PROPERTIES LABELS unit
  ENVIRONMENT "VTANK=$<TARGET_FILE:vtank>;VTANK_SOURCE_DIR=${CMAKE_SOURCE_DIR};${VTANK_MPI_TEST_ENVIRONMENT}")
add_test(NAME apps.cfd_restart COMMAND ${Python3_EXECUTABLE} -m unittest -v test_cfd_restart
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(apps.cfd_restart PROPERTIES LABELS unit
  ENVIRONMENT "VTANK=$<TARGET_FILE:vtank>;VTANK_SOURCE_DIR=${CMAKE_SOURCE_DIR};${VTANK_MPI_TEST_ENVIRONMENT}")
