file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(core_tests SOURCES ${core_test_sources} LIBS vtank::core)
