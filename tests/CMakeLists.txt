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
  test_friction.cpp
  test_simulate.cpp)
target_link_libraries(rbhd_tests PRIVATE rbhd_testing)
target_compile_options(rbhd_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_tests DISCOVERY_TIMEOUT 60)

add_executable(rbhd_properties properties.cpp properties_friction.cpp properties_guard.cpp generators.cpp generators_spatial.cpp)
target_link_libraries(rbhd_properties PRIVATE rbhd_testing rapidcheck rapidcheck_gtest)
target_compile_options(rbhd_properties PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_properties DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=1000 seed=20261213")

add_executable(rbhd_io_tests test_io.cpp fuzz_io.cpp test_simulate_models.cpp test_trend.cpp test_guard_search.cpp
  test_points.cpp test_drawing.cpp)
target_link_libraries(rbhd_io_tests PRIVATE rbhd_testing rbhd_io rapidcheck rapidcheck_gtest)
target_compile_definitions(rbhd_io_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(rbhd_io_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_io_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=2000 seed=20261213")

# The fast subset of the battery of ordinary scenes (battery.hpp); the whole battery is rbhd_battery.
add_executable(rbhd_battery_tests test_battery.cpp battery.cpp)
target_link_libraries(rbhd_battery_tests PRIVATE rbhd_testing rbhd_io)
target_compile_definitions(rbhd_battery_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(rbhd_battery_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_battery_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The walkthrough runs as a test, and the packaging test builds a consumer of the installed tree.
add_test(NAME walkthrough COMMAND chapter_walkthrough)
set_tests_properties(walkthrough PROPERTIES PASS_REGULAR_EXPRESSION "Practice problem 2")
add_test(NAME simulate_chapter COMMAND simulate_chapter ${CMAKE_CURRENT_BINARY_DIR}/simulate_chapter.svg)
set_tests_properties(simulate_chapter PROPERTIES PASS_REGULAR_EXPRESSION "agrees with the closed forms")
set(rbhd_package_python "")
if(RBHD_PYTHON AND NOT IS_ABSOLUTE "${RBHD_PYTHON_INSTALL_DIR}")  # the installed module is imported too
  set(rbhd_package_python -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${RBHD_PYTHON_INSTALL_DIR})
endif()
add_test(NAME package_find_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR} ${rbhd_package_python}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
set_tests_properties(package_find_package PROPERTIES TIMEOUT 600)

# Golden command-line outputs for the chapter (text for people, JSON for programs) and exit codes.
set(chapter ${PROJECT_SOURCE_DIR}/examples/models/chapter.json)
function(rbhd_cli_test name args)
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} -DRBHD=$<TARGET_FILE:rbhd_cli> "-DARGS=${args}" ${ARGN}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run.cmake)
endfunction()
set(golden ${CMAKE_CURRENT_SOURCE_DIR}/golden)
rbhd_cli_test(modes "modes ${chapter} --scalar rational" -DGOLDEN=${golden}/chapter_modes.txt)
rbhd_cli_test(modes_json "modes ${chapter} --scalar rational --json" -DGOLDEN=${golden}/chapter_modes.json)
rbhd_cli_test(transitions "transitions ${chapter}" -DGOLDEN=${golden}/chapter_transitions.txt)
rbhd_cli_test(achievable "achievable ${chapter} --u 0,-10 --scalar rational" -DGOLDEN=${golden}/chapter_achievable_gravity.txt)
rbhd_cli_test(guard "guard ${chapter} --mode 1 --q -1,1 --qd -5,0 --scalar rational" -DGOLDEN=${golden}/chapter_guard_1_4.txt)
rbhd_cli_test(guard_json "guard ${chapter} --mode 1 --q -1,1 --qd -5,0 --scalar rational --json" -DGOLDEN=${golden}/chapter_guard_1_4.json)
rbhd_cli_test(guard_trend "guard ${PROJECT_SOURCE_DIR}/examples/models/bead.json --mode circle --q 0,1 --qd 1,0 --scalar rational" -DGOLDEN=${golden}/bead_guard_trend.txt)
rbhd_cli_test(reset "reset ${chapter} --from 1 --to 4 --q -1,1 --qd -5,0 --scalar rational" -DGOLDEN=${golden}/chapter_reset_1_4.txt)
rbhd_cli_test(outside_domain "flow ${chapter} --mode 1 --q 0,0 --qd 0,0" -DEXPECT_RC=1 "-DSTDERR_MATCH=state_not_in_domain")
rbhd_cli_test(missing_model "modes ${CMAKE_CURRENT_SOURCE_DIR}/golden/no_such_model.json" -DEXPECT_RC=2 "-DSTDERR_MATCH=cannot read")
rbhd_cli_test(bad_scalar "modes ${chapter} --scalar quad" -DEXPECT_RC=2)
rbhd_cli_test(simulate "simulate ${chapter} --mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 20" -DGOLDEN=${golden}/chapter_simulate.txt)
rbhd_cli_test(simulate_outside "simulate ${chapter} --mode 1 --q 0,0 --qd 0,0 --until 1" -DEXPECT_RC=1 "-DSTDERR_MATCH=state_not_in_domain")
# Exit codes of simulate: 0 for the answers (reached_time, zeno, ambiguous, no_admissible_mode), 1 for
# step_failure and instantaneous_cycle; --zeno continue; --progress.
set(rocking "${PROJECT_SOURCE_DIR}/examples/models/rocking_block.json --mode L,Lt --q 0,1.0449208736014398,0.1 --qd 0,0,0 --until 3")
rbhd_cli_test(simulate_zeno "simulate ${rocking}" "-DSTDOUT_MATCH=^.*zeno at t = .*t∞ ∈ \\[1\\.47349")
rbhd_cli_test(simulate_zeno_continue "simulate ${rocking} --zeno continue" "-DSTDOUT_MATCH=zeno_limit.*reached_time at t = 3.0 in mode L,Lt,R,Rt")
rbhd_cli_test(simulate_step_failure "simulate ${chapter} --mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 20 --max-events 2" -DEXPECT_RC=1
              "-DSTDOUT_MATCH=step_failure at t = 1.0")
rbhd_cli_test(simulate_bad_zeno "simulate ${rocking} --zeno maybe" -DEXPECT_RC=2)
rbhd_cli_test(simulate_progress "simulate ${chapter} --mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 4 --max-step 2e-5 --progress"
              "-DSTDERR_MATCH=rbhd simulate: t = [0-9.e-]+, [0-9]+ events so far")

# The fuzz properties of the readers under AddressSanitizer + UndefinedBehaviorSanitizer in every
# build (issue "Model files…", §4): the model parser, the expression parser and the JSON-lines oracle
# are compiled instrumented into this executable (the linker then takes no copy of them from the
# archives); the component and simulate instantiations come from the plain librbhd and librbhd_io (instrumenting them too is the full sanitizer build, README). Bounded: 2000 cases each.
if(NOT RBHD_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(oracle_sources oracle/oracle.cpp oracle/codec_read.cpp oracle/codec_write.cpp oracle/op_modes.cpp oracle/op_state.cpp
    oracle/op_simulate.cpp model_check.cpp)
  list(TRANSFORM oracle_sources PREPEND ${PROJECT_SOURCE_DIR}/src/)
  add_executable(rbhd_fuzz_asan fuzz_io.cpp
    ${PROJECT_SOURCE_DIR}/src/model_file.cpp ${PROJECT_SOURCE_DIR}/src/expression.cpp ${oracle_sources})
  target_include_directories(rbhd_fuzz_asan PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(rbhd_fuzz_asan PRIVATE rbhd_io rbhd nlohmann_json::nlohmann_json simdjson::simdjson GTest::gtest GTest::gtest_main rapidcheck rapidcheck_gtest)
  # Eigen frees with plain free() unless it sees __SANITIZE_ADDRESS__, when it over-allocates and
  # offsets; the plain libraries and this executable must agree, so tell Eigen malloc is aligned
  # (glibc's and ASan's malloc both return 16-byte aligned blocks on x86-64).
  target_compile_definitions(rbhd_fuzz_asan PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models" EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_compile_options(rbhd_fuzz_asan PRIVATE ${RBHD_WARNINGS} -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rbhd_fuzz_asan PRIVATE -fsanitize=address,undefined)
  gtest_discover_tests(rbhd_fuzz_asan DISCOVERY_TIMEOUT 60 TEST_PREFIX "asan."
    PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=2000 seed=20261213;ASAN_OPTIONS=detect_leaks=1")
endif()

# The Python module's tests (python/tests, pytest and Hypothesis) and its example script, with the
# module and the command line from this build.
# They need pytest, Hypothesis and numpy in the interpreter the module is built for; an interpreter without
# them (a pyenv one ahead of Debian's on PATH) is named at configure time, and the tests are not registered.
if(RBHD_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, hypothesis, numpy"
                  RESULT_VARIABLE rbhd_python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(NOT rbhd_python_test_modules EQUAL 0)
    message(WARNING "${Python_EXECUTABLE} lacks pytest, hypothesis or numpy: the Python tests are not registered "
                    "(Debian: apt-get install python3-pytest python3-hypothesis python3-numpy, and configure with "
                    "-DPython_EXECUTABLE=/usr/bin/python3)")
  endif()
endif()
if(RBHD_PYTHON AND rbhd_python_test_modules EQUAL 0)
  set(rbhd_python_env "PYTHONPATH=$<TARGET_FILE_DIR:rbhd_python>" "RBHD=$<TARGET_FILE:rbhd_cli>"
      "RBHD_MODELS=${PROJECT_SOURCE_DIR}/examples/models")
  add_test(NAME python_tests COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  add_test(NAME python_example COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/chapter.py
           ${CMAKE_CURRENT_BINARY_DIR}/python_chapter.png)
  set_tests_properties(python_tests python_example PROPERTIES ENVIRONMENT "${rbhd_python_env}" TIMEOUT 120)
  set_tests_properties(python_example PROPERTIES PASS_REGULAR_EXPRESSION "reached_time")
endif()

# rbhd compare and the reference scenarios (issue 11): compare's unit tests, and every scenario of the
# suite re-run in double against its stored mp100 answer.
add_executable(rbhd_compare_tests test_compare.cpp)
target_link_libraries(rbhd_compare_tests PRIVATE rbhd_io GTest::gtest GTest::gtest_main)
target_include_directories(rbhd_compare_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rbhd_compare_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(rbhd_compare_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_compare_tests DISCOVERY_TIMEOUT 60)
add_test(NAME scenarios_check COMMAND rbhd_cli scenarios check)  # exit code 1 unless every scenario is reproduced
if(TARGET rbhd_mujoco)
  add_test(NAME peer_mujoco_ball COMMAND ${CMAKE_COMMAND} -DRBHD=$<TARGET_FILE:rbhd_cli> -DMUJOCO=$<TARGET_FILE:rbhd_mujoco>
           -DDIR=${CMAKE_CURRENT_BINARY_DIR}/peer_mujoco -P ${CMAKE_CURRENT_SOURCE_DIR}/peers/mujoco_ball.cmake)
endif()
