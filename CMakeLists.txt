cmake_minimum_required(VERSION 3.25)
project(vtank VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings are errors in CI builds (CI=true in the environment) unless set explicitly.
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "" AND NOT "$ENV{CI}" STREQUAL "false")
  set(vtank_werror_default ON)
else()
  set(vtank_werror_default OFF)
endif()
option(VTANK_WERROR "Treat warnings as errors" ${vtank_werror_default})
option(VTANK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VTANK_WITH_CFD "Build the CFD layers (par, mesh, linalg, fv, flow, ...; needs MPI and PETSc)" ON)
option(VTANK_BUILD_TESTS "Build the tests" ON)
option(VTANK_BUILD_BENCH "Build the benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/VtankModule.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

if(VTANK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Layers in dependency order (DESIGN.md). A layer is built once its first code exists.
set(VTANK_SYSTEM_LAYERS core rbd maneuver)
set(VTANK_CFD_LAYERS par mesh linalg fv flow motion coupling captive io)
set(VTANK_LAYERS ${VTANK_SYSTEM_LAYERS})
if(VTANK_WITH_CFD)
  list(APPEND VTANK_LAYERS ${VTANK_CFD_LAYERS})
endif()

foreach(layer IN LISTS VTANK_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/CMakeLists.txt)
    add_subdirectory(src/${layer})
  endif()
endforeach()

add_subdirectory(apps)

if(VTANK_BUILD_TESTS)
  foreach(layer IN LISTS VTANK_LAYERS ITEMS apps tools)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${layer}/CMakeLists.txt)
      add_subdirectory(tests/${layer})
    endif()
  endforeach()
endif()

if(VTANK_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Companion tools (plots and reports in Python) with their own tests.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
