file(GLOB fv_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(fv_tests SOURCES ${fv_test_sources} LIBS vtank::fv)
file(GLOB fv_long_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/long_*.cpp)
vtank_add_test(fv_long_tests SOURCES ${fv_long_sources} LIBS vtank::fv LABELS long)
