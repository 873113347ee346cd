# Benchmarks: one folder per part, each with its own CMakeLists.txt. They report ratios against
# peers and are never run as timed tests.
find_package(benchmark REQUIRED)
file(GLOB bench_dirs CONFIGURE_DEPENDS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS bench_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(part ${dir} NAME)
    if(part STREQUAL "cfd" AND NOT VTANK_WITH_CFD)
      continue()
    endif()
    add_subdirectory(${part})
  endif()
endforeach()
