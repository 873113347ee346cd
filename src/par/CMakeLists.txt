find_package(MPI REQUIRED COMPONENTS CXX)
file(GLOB par_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
vtank_add_layer(par SOURCES ${par_sources} DEPENDS core LIBS MPI::MPI_CXX)
