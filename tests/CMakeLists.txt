find_package(GTest REQUIRED)

# One executable per test file; each registered explicitly with its label.
function(grist_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE grist_lib GTest::gtest GTest::gtest_main grist_warnings)
  target_compile_options(${name} PRIVATE ${GRIST_OPT_FLAGS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endfunction()

grist_test(test_size_distribution unit unit/test_size_distribution.cpp)
grist_test(test_walls unit unit/test_walls.cpp)
grist_test(test_io unit unit/test_io.cpp)
grist_test(test_restitution_map unit unit/test_restitution_map.cpp)
