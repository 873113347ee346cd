file(GLOB maneuver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
vtank_add_layer(maneuver SOURCES ${maneuver_sources} DEPENDS rbd)
