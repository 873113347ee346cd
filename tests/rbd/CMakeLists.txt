# Default suite (label unit) and the long-horizon invariants (label slow: too slow for
# Debug + ASan; run them in an optimised build with `ctest -L slow`).
file(GLOB rbd_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(rbd_tests SOURCES ${rbd_test_sources} LIBS vtank::rbd)
file(GLOB rbd_slow_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow_*.cpp)
if(rbd_slow_sources)
  vtank_add_test(rbd_slow_tests SOURCES ${rbd_slow_sources} LIBS vtank::rbd LABELS slow)
endif()
