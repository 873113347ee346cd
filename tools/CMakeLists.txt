# Companion tools in Python (plots and reports of vtank runs). They need no build; their unit tests
# run with a Python 3 that has Debian's python3-matplotlib and python3-numpy, and are reported as
# skipped (exit 77) when no such interpreter exists. The C++ build never depends on them.
if(NOT VTANK_BUILD_TESTS)
  return()
endif()

# Prefer an interpreter that can import matplotlib: a pyenv/venv python3 ahead of Debian's on PATH
# usually cannot. Override with -DVTANK_PLOT_PYTHON=/path/to/python3.
set(VTANK_PLOT_PYTHON "" CACHE FILEPATH "Python 3 with numpy and matplotlib for tools/vtank_plot")
set(plot_python "${VTANK_PLOT_PYTHON}")
if(NOT plot_python)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  set(candidates /usr/bin/python3)
  if(Python3_EXECUTABLE)
    list(APPEND candidates ${Python3_EXECUTABLE})
  endif()
  foreach(py IN LISTS candidates)
    if(NOT plot_python AND EXISTS ${py})
      execute_process(COMMAND ${py} -c "import matplotlib, numpy" RESULT_VARIABLE probe
                      OUTPUT_QUIET ERROR_QUIET)
      if(probe EQUAL 0)
        set(plot_python ${py})
      endif()
    endif()
  endforeach()
  if(NOT plot_python)
    list(GET candidates -1 plot_python)
    message(STATUS "vtank_plot: no python3 with matplotlib+numpy; its tests will be skipped")
  endif()
endif()

set(plot_tests ${CMAKE_CURRENT_SOURCE_DIR}/vtank_plot/tests)
foreach(group ConstructionTest CommandTest AtomicWriteTest)
  add_test(NAME tools.vtank_plot.${group}
           COMMAND ${plot_python} -B ${plot_tests}/run_tests.py test_vtank_plot.${group}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tools.vtank_plot.${group} PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                       TIMEOUT 900 ENVIRONMENT "MPLBACKEND=Agg;VTANK_PLOT_REEXEC=1")
endforeach()

# End-to-end on real outputs of the bundled examples (constructions against vtank's metrics).
if(TARGET vtank)
  add_test(NAME tools.vtank_plot.WithVtank
           COMMAND ${plot_python} -B ${plot_tests}/run_tests.py test_with_vtank.WithVtankTest
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(tools.vtank_plot.WithVtank PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                       TIMEOUT 900
                       ENVIRONMENT "MPLBACKEND=Agg;VTANK_PLOT_REEXEC=1;VTANK_EXE=$<TARGET_FILE:vtank>")
endif()
