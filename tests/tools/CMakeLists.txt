find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check ${CMAKE_SOURCE_DIR}/scripts/check_layers.py)
add_test(NAME layers.tree_respects_layer_rules COMMAND ${Python3_EXECUTABLE} ${check} ${CMAKE_SOURCE_DIR})
add_test(NAME layers.forbidden_include_is_rejected
  COMMAND ${Python3_EXECUTABLE} ${check} ${CMAKE_CURRENT_SOURCE_DIR}/layer_fixture)
set_tests_properties(layers.forbidden_include_is_rejected PROPERTIES
  WILL_FAIL TRUE
  LABELS unit)
set_tests_properties(layers.tree_respects_layer_rules PROPERTIES LABELS unit)
add_test(NAME layers.forbidden_include_is_named
  COMMAND ${Python3_EXECUTABLE} ${check} ${CMAKE_CURRENT_SOURCE_DIR}/layer_fixture)
set_tests_properties(layers.forbidden_include_is_named PROPERTIES
  PASS_REGULAR_EXPRESSION "src/core/forbidden.hpp:3: layer 'core' may not include 'vtank/rbd/"
  LABELS unit)
