file(GLOB maneuver_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(test_maneuver SOURCES ${maneuver_test_sources} LIBS vtank::maneuver)
