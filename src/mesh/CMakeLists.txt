file(GLOB mesh_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(ZLIB REQUIRED)
vtank_add_layer(mesh SOURCES ${mesh_sources} DEPENDS core par LIBS metis ZLIB::ZLIB)
