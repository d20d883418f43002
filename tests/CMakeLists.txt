find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)

# One executable for the unit and golden tests, one for the property tests; each test is registered
# with ctest separately (gtest_discover_tests) so a failure names its theorem.
include(GoogleTest)

add_library(rbhd_testing INTERFACE)
target_include_directories(rbhd_testing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbhd_testing INTERFACE rbhd GTest::gtest GTest::gtest_main)

add_executable(rbhd_tests
  test_lp.cpp
  test_linear.cpp
  test_chapter.cpp
  test_practice.cpp
  test_redundant.cpp
  test_errors.cpp
  test_expression.cpp
  test_friction.cpp)
target_link_libraries(rbhd_tests PRIVATE rbhd_testing)
target_compile_options(rbhd_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_tests DISCOVERY_TIMEOUT 60)

add_executable(rbhd_properties properties.cpp properties_friction.cpp generators.cpp)
target_link_libraries(rbhd_properties PRIVATE rbhd_testing rapidcheck rapidcheck_gtest)
target_compile_options(rbhd_properties PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_properties DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=1000 seed=20261213")

# The walkthrough runs as a test, and the packaging test builds a consumer of the installed tree.
add_test(NAME walkthrough COMMAND chapter_walkthrough)
set_tests_properties(walkthrough PROPERTIES PASS_REGULAR_EXPRESSION "Practice problem 2")
add_test(NAME package_find_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
set_tests_properties(package_find_package PROPERTIES TIMEOUT 600)
