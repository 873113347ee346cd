# libFuzzer harnesses for the mesh readers. Not part of the default build; needs clang with
# libFuzzer (Debian: clang, libclang-rt-14-dev):
#   CXX=clang++ cmake -S fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
#   build-fuzz/fuzz_gmsh -max_total_time=60 fuzz/corpus/gmsh
#   build-fuzz/fuzz_foam -max_total_time=60 fuzz/corpus/foam
cmake_minimum_required(VERSION 3.25)
project(vtank_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz harnesses need clang (CXX=clang++)")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Same include layout as the main build: vtank/<layer>/ points at src/<layer>/.
set(include_root ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${include_root}/vtank)
foreach(layer core par mesh)
  if(NOT EXISTS ${include_root}/vtank/${layer})
    file(CREATE_LINK ${root}/src/${layer} ${include_root}/vtank/${layer} SYMBOLIC)
  endif()
endforeach()
file(GLOB mesh_sources ${root}/src/mesh/*.cpp)
file(GLOB par_sources ${root}/src/par/*.cpp)
set(flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g -O1)
add_library(vtank_fuzz_readers STATIC ${mesh_sources} ${par_sources} ${root}/src/core/error.cpp)
target_include_directories(vtank_fuzz_readers PUBLIC ${include_root})
target_compile_options(vtank_fuzz_readers PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                       -fno-omit-frame-pointer -g -O1)
target_link_libraries(vtank_fuzz_readers PUBLIC Eigen3::Eigen MPI::MPI_CXX ZLIB::ZLIB metis)
foreach(harness fuzz_gmsh fuzz_foam)
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE ${flags})
  target_link_options(${harness} PRIVATE ${flags})
  target_link_libraries(${harness} PRIVATE vtank_fuzz_readers)
endforeach()
