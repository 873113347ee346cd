file(GLOB mesh_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
vtank_add_test(mesh_tests SOURCES ${mesh_test_sources} LIBS vtank::mesh)
