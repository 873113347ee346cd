file(GLOB rbd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
vtank_add_layer(rbd SOURCES ${rbd_sources} DEPENDS core)
