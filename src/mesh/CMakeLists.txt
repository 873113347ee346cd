file(GLOB mesh_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
vtank_add_layer(mesh SOURCES ${mesh_sources} DEPENDS core par LIBS metis)
