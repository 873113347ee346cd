file(GLOB linalg_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(linalg_tests SOURCES ${linalg_test_sources} LIBS vtank::linalg)
