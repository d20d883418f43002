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
  test_simulate.cpp
  test_extrapolation.cpp
  test_explain.cpp)
target_link_libraries(rbhd_tests PRIVATE rbhd_testing)
target_compile_options(rbhd_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_tests DISCOVERY_TIMEOUT 60)

add_executable(rbhd_properties properties.cpp properties_friction.cpp properties_guard.cpp properties_units.cpp generators.cpp generators_spatial.cpp)
target_link_libraries(rbhd_properties PRIVATE rbhd_testing rapidcheck rapidcheck_gtest)
target_compile_options(rbhd_properties PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_properties DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=1000 seed=20261213")
# modes and achievable by search against the enumeration they replace (issue 15): each case runs the
# exponential reference in rational, so these take fewer cases than the properties above.
add_executable(rbhd_properties_search properties_achievable.cpp generators.cpp generators_spatial.cpp)
target_link_libraries(rbhd_properties_search PRIVATE rbhd_testing rapidcheck rapidcheck_gtest)
target_compile_options(rbhd_properties_search PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_properties_search DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=100 seed=20261213")

# test_operations.cpp walks the registry of operations against the oracle, its request reader
# (src/oracle/codec.hpp) and docs/protocol.md (read at test time from the source tree).
add_executable(rbhd_io_tests test_io.cpp test_units.cpp test_escalation.cpp fuzz_io.cpp test_simulate_models.cpp test_trend.cpp
  test_guard_search.cpp test_points.cpp test_drawing.cpp test_figure.cpp test_validation.cpp test_operations.cpp)
target_link_libraries(rbhd_io_tests PRIVATE rbhd_testing rbhd_io rapidcheck rapidcheck_gtest)
target_include_directories(rbhd_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(rbhd_io_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models" RBHD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(rbhd_io_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_io_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=max_success=2000 seed=20261213")

# The fast subset of the battery of ordinary scenes (battery.hpp); the whole battery is rbhd_battery.
add_executable(rbhd_battery_tests test_battery.cpp battery.cpp)
target_link_libraries(rbhd_battery_tests PRIVATE rbhd_testing rbhd_io)
target_compile_definitions(rbhd_battery_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(rbhd_battery_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_battery_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
# Every CSV rbhd simulate writes is a candidate rbhd compare agrees with (issue 24): battery scenes under
# random output options through the oracle, and the command line's own round trip on three example models.
add_executable(rbhd_csv_tests test_csv_compare.cpp battery.cpp)
target_link_libraries(rbhd_csv_tests PRIVATE rbhd_testing rbhd_io)
target_compile_definitions(rbhd_csv_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(rbhd_csv_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_csv_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
# csv_compare.cmake: simulate --csv at output steps 0.25, 0.1, 0.0625 and the default, then compare: exit 0, agrees.
function(rbhd_csv_compare_test name model run)  # ARGN: compare's own options (the run's constant --u)
  add_test(NAME cli_csv_compare_${name}
           COMMAND ${CMAKE_COMMAND} -DRBHD=$<TARGET_FILE:rbhd_cli> -DMODEL=${PROJECT_SOURCE_DIR}/examples/models/${model} "-DRUN=${run}"
                   "-DCOMPARE=${ARGN}" -DDIR=${CMAKE_CURRENT_BINARY_DIR}/csv_compare_${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/csv_compare.cmake)
endfunction()
rbhd_csv_compare_test(ball ball.json "--mode {} --q 0,1 --qd 1,0 --until 2")
rbhd_csv_compare_test(chapter chapter.json "--mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 4" "--u 0,-10")
rbhd_csv_compare_test(rocking_block rocking_block.json "--mode L,Lt --q 0,1.0449208736014398,0.1 --qd 0,0,0 --until 3")
rbhd_csv_compare_test(rocking_block_zeno_continue rocking_block.json "--mode L,Lt --q 0,1.0449208736014398,0.1 --qd 0,0,0 --until 3 --zeno continue")

# Every relative link and anchor of README.md, docs/ and proofs/ resolves.
if(Python_Interpreter_FOUND)
  add_test(NAME docs_links COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_doc_links.py)
endif()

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
# Explanations (docs/protocol.md §4.12): the guard's every candidate, and the walkthrough's whole
# output (its reasons and the errata, each checked: the walkthrough exits 1 if one is not confirmed).
rbhd_cli_test(guard_explain "guard ${chapter} --mode 1 --q -1,1 --qd -5,0 --scalar rational --explain" -DGOLDEN=${golden}/chapter_guard_1_4_explain.txt)
add_test(NAME walkthrough_golden COMMAND ${CMAKE_COMMAND} -DRBHD=$<TARGET_FILE:chapter_walkthrough> -DARGS= -DGOLDEN=${golden}/walkthrough.txt
         -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run.cmake)
# docs/learn.md's exercises: each answer as its command prints it.
rbhd_cli_test(learn_1 "guard ${chapter} --mode 2 --q 1,-1 --qd 0,0 --u -1,-1 --scalar rational --explain"
              "-DSTDOUT_MATCH=  3: admissible.*holds  U_3.λ_3. ≥ 0: 1.*  23: rejected.*fails  U_2.λ_23. ≥ 0: -1/2")
rbhd_cli_test(learn_2 "guard ${chapter} --mode 1 --q -1,1 --qd -1,0 --scalar rational --explain"
              "-DSTDOUT_MATCH=  4: admissible.*  14: rejected.*fails  U_1.P̂_14. ≥ 0: -1/2")
rbhd_cli_test(learn_3 "modes ${chapter} --scalar rational --explain"
              "-DSTDOUT_MATCH=13 ∉ 𝒥: constraints 1 and 3 cannot touch at once: 1/2·a_1.q. . 1/2·a_3.q. = 1.*24 ∉ 𝒥")
rbhd_cli_test(learn_4 "achievable ${chapter} --u 0,-10 --scalar rational --why"
              "-DSTDOUT_MATCH=not achievable .17.:.*.1,14.: no state of D_1 is in G_1,14.*U_1.P̂_14. ≥ 0.*U_1.λ_14. ≥ 0")
rbhd_cli_test(learn_5 "guard ${chapter} --mode 1 --q 2,1 --qd 0,0 --u 0,1 --scalar rational --explain"
              "-DSTDOUT_MATCH=stays: no, outlet: no.*  1: rejected.*fails  .A_2 q̈ . Ȧ_2 qd. > 0: 0 .*  12: admissible")
rbhd_cli_test(learn_6 "reset ${chapter} --from 1 --to 2 --q 2,1 --qd 1,0 --scalar rational --explain"
              "-DSTDOUT_MATCH=qd⁺ = .1/5, 2/5.*warning: this state is not in G_1,2: the guard of 1 .impulsive. sends it to 12")
rbhd_cli_test(learn_7 "figure ${chapter} velocity --mode 0 --q -1,1"
              "-DSTDOUT_MATCH=  cone \\(1, 0\\) to \\(0, 1\\): 1  \\(impulsive.*  cone \\(0, 1\\) to \\(-2, 1\\): 14  \\(impulsive.*  cone \\(-2, 1\\) to \\(-1, -2\\): 4  \\(impulsive")
rbhd_cli_test(learn_8 "figure ${chapter} input --mode 1 --q -1,1"
              "-DSTDOUT_MATCH=  ray \\(0, 1\\): 14  \\(non-impulsive, scope {14}, not staying yet not in the outlet \\(8\\)\\)")
rbhd_cli_test(outside_domain "flow ${chapter} --mode 1 --q 0,0 --qd 0,0" -DEXPECT_RC=1 "-DSTDERR_MATCH=state_not_in_domain")
rbhd_cli_test(missing_model "modes ${CMAKE_CURRENT_SOURCE_DIR}/golden/no_such_model.json" -DEXPECT_RC=2 "-DSTDERR_MATCH=cannot read")
rbhd_cli_test(bad_scalar "modes ${chapter} --scalar quad" -DEXPECT_RC=2)
rbhd_cli_test(simulate "simulate ${chapter} --mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 20" -DGOLDEN=${golden}/chapter_simulate.txt)
rbhd_cli_test(simulate_outside "simulate ${chapter} --mode 1 --q 0,0 --qd 0,0 --until 1" -DEXPECT_RC=1 "-DSTDERR_MATCH=state_not_in_domain")
# Exit codes of simulate: 0 for the answers (reached_time, zeno, ambiguous, no_admissible_mode), 1 for
# step_failure and instantaneous_cycle; --zeno continue; --progress.
set(rocking "${PROJECT_SOURCE_DIR}/examples/models/rocking_block.json --mode L,Lt --q 0,1.0449208736014398,0.1 --qd 0,0,0 --until 3")
rbhd_cli_test(simulate_zeno "simulate ${rocking}" "-DSTDOUT_MATCH=^.*zeno at t = .*t∞ ∈ \\[1\\.47349")
rbhd_cli_test(simulate_zeno_continue "simulate ${rocking} --zeno continue" "-DSTDOUT_MATCH=zeno_limit.*reached_time at t = 3.0 in mode {L,Lt,R,Rt}")
rbhd_cli_test(simulate_step_failure "simulate ${chapter} --mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 20 --max-events 2" -DEXPECT_RC=1
              "-DSTDOUT_MATCH=step_failure at t = 1.0")
rbhd_cli_test(simulate_bad_zeno "simulate ${rocking} --zeno maybe" -DEXPECT_RC=2)
rbhd_cli_test(simulate_progress "simulate ${chapter} --mode {} --q 0,0 --qd 1,0 --u 0,-10 --until 4 --max-step 2e-5 --progress"
              "-DSTDERR_MATCH=rbhd simulate: t = [0-9.e-]+, [0-9]+ events so far")

# Every text printer on nonlinear models (issue 12 §4): labels {L,Lt}, transitions "I → J", the empty
# mode {} or 0, an exclusion with no witness, check's exit code 2 and its warning, --scalar auto, and the
# chapter's notation as input: --mode 12 is --mode 1,2 and --mode 0 is --mode {}.
set(annulus ${golden}/annulus.json)
set(rocking_at "${PROJECT_SOURCE_DIR}/examples/models/rocking_block.json --q 0,1.0449208736014398,0.1")
rbhd_cli_test(modes_no_witness "modes ${annulus}" "-DSTDOUT_MATCH=excluded: {inner,outer} \\(no witness found\\)")
rbhd_cli_test(transitions_nonlinear "transitions ${PROJECT_SOURCE_DIR}/examples/models/rocking_block.json" "-DSTDOUT_MATCH=  {} → {L}\n.*  {L,Lt} → {L}\n")
rbhd_cli_test(achievable_nonlinear "achievable ${annulus} --u 1,0" "-DSTDOUT_MATCH=  {} → {outer}  non-impulsive, witness q = ")
rbhd_cli_test(domain_nonlinear "domain ${rocking_at} --mode L,Lt --qd 0,0,0" "-DSTDOUT_MATCH=^in the domain\n$")
rbhd_cli_test(flow_nonlinear "flow ${rocking_at} --mode {L,Lt} --qd 0,0,0" "-DSTDOUT_MATCH=^q̈ = \\(.*\nλ: L = .*, Lt = ")
rbhd_cli_test(reset_nonlinear "reset ${rocking_at} --from {} --to L,Lt --qd 0,-1,0" "-DSTDOUT_MATCH=qd⁺ = \\(.*\nP̂: L = ")
rbhd_cli_test(guard_nonlinear "guard ${rocking_at} --mode {} --qd 0,-1,0" "-DSTDOUT_MATCH=^impulsive, scope {L,Lt}\n")
rbhd_cli_test(check_valid "check ${PROJECT_SOURCE_DIR}/examples/models/bar.json" "-DSTDOUT_MATCH=^valid\n$")
rbhd_cli_test(check_warning "check ${golden}/annulus_nobox.json" "-DSTDOUT_MATCH=^valid\n  warning: the model is nonlinear and has no configuration_box")
rbhd_cli_test(check_invalid "check ${golden}/not_spd.json" -DEXPECT_RC=2
              "-DSTDOUT_MATCH=^invalid\n  model_invalid: the mass matrix M\\(q\\) is not positive definite: pivot 2 .* at q = \\(-2, -1\\) \\(and at 3 more sample points\\)\n$")
# Values out of their range are refused when the model is read (docs/model-format.md §13.1): check and
# every op exit 2, naming the field, and the --param that gave the value.
set(friction ${PROJECT_SOURCE_DIR}/examples/models/floor_friction.json)
set(mu_refused "constraints\\[1\\]\\.friction: friction 'mu' of constraint .slide. = -0\\.4 < 0")
rbhd_cli_test(check_negative_friction "check ${golden}/negative_friction.json" -DEXPECT_RC=2 "-DSTDERR_MATCH=^rbhd: model_invalid: .*: ${mu_refused}\n$")
rbhd_cli_test(guard_param_negative_friction "guard ${friction} --mode floor --q 0,0 --qd 0,0 --u 1,-1 --param mu=-0.4" -DEXPECT_RC=2
              "-DSTDERR_MATCH=^rbhd: model_invalid: .*: --param mu=-0\\.4: ${mu_refused}\n$")
rbhd_cli_test(simulate_param_negative_friction "simulate ${friction} --mode floor --q 0,0 --qd 1,0 --u 0,-1 --until 1 --param mu=-0.4" -DEXPECT_RC=2
              "-DSTDERR_MATCH=--param mu=-0\\.4: ${mu_refused}")
rbhd_cli_test(query_param_negative_friction "query ${friction} --param mu=-0.4" -DEXPECT_RC=2 "-DSTDERR_MATCH=--param mu=-0\\.4: ${mu_refused}")
rbhd_cli_test(check_param_zero_friction "check ${friction} --param mu=0" "-DSTDOUT_MATCH=^valid \\(polyhedral")
# Without a command first, every command is listed (by name and description only, src/cli/main.cpp),
# and one the line names is set up in full: `--help check` prints check's options.
rbhd_cli_test(help "--help" "-DSTDOUT_MATCH=Subcommands:\n  modes .*\n  transitions .*\n  check .*\n  query .*\n  achievable .*\n  domain .*\n  flow .*\n  guard .*\n  reset .*\n  simulate .*\n  compare .*\n  figure .*\n  scenarios ")
# Γ is (2): I ≠ J with I ∪ J a mode, not "J ⊂ I or I ⊂ J" (12 → 14 adds and removes at once).
rbhd_cli_test(help_transitions_is_eq_2 "transitions --help" "-DSTDOUT_MATCH=Γ \\(2\\): the pairs of modes \\(I, J\\), I ≠ J, whose union I ∪ J is a mode")
rbhd_cli_test(help_named "--help check" "-DSTDOUT_MATCH=Usage: .* check \\[OPTIONS\\] model\n.*  --scalar .*  --json ")
# Boost.Math's constants are initialised on first use, not before main (docs/platform.md §10): pi read in
# mp50 and mp100 must still be pi to every digit printed.
rbhd_cli_test(pi_mp50 "flow ${golden}/ball_pi.json --mode {} --q 0,1 --qd 0,0 --scalar mp50"
              "-DSTDOUT_MATCH=^q̈ = \\(0, -3\\.1415926535897932384626433832795028841971693993751\\)\n")
rbhd_cli_test(pi_mp100 "flow ${golden}/ball_pi.json --mode {} --q 0,1 --qd 0,0 --scalar mp100"
              "-DSTDOUT_MATCH=^q̈ = \\(0, -3\\.141592653589793238462643383279502884197169399375105820974944592307816406286208998628034825342117068\\)\n")
rbhd_cli_test(param_overflow "guard ${PROJECT_SOURCE_DIR}/examples/models/bar.json --mode {} --q 0,1,0 --qd 0,0,0 --param g=1e400" -DEXPECT_RC=2
              "-DSTDERR_MATCH=not_a_number: .*parameters.g")
rbhd_cli_test(scalar_auto "modes ${chapter}" "-DSTDOUT_MATCH=\\(9 modes, exact, in rational\\)")
rbhd_cli_test(mode_concatenated "guard ${chapter} --mode 14 --q -1,1 --qd 0,0 --u 0,-10 --scalar rational" -DGOLDEN=${golden}/chapter_guard_14.txt)
rbhd_cli_test(mode_comma "guard ${chapter} --mode 1,4 --q -1,1 --qd 0,0 --u 0,-10 --scalar rational" -DGOLDEN=${golden}/chapter_guard_14.txt)
rbhd_cli_test(mode_zero "guard ${chapter} --mode 0 --q 0,0 --qd 1,0 --u 0,-10" -DGOLDEN=${golden}/chapter_guard_0.txt)
rbhd_cli_test(mode_braces "guard ${chapter} --mode {} --q 0,0 --qd 1,0 --u 0,-10" -DGOLDEN=${golden}/chapter_guard_0.txt)
rbhd_cli_test(mode_unknown "guard ${chapter} --mode 15 --q 0,0 --qd 1,0" -DEXPECT_RC=2 "-DSTDERR_MATCH=usage: --mode 15: '15' is not a constraint")
rbhd_cli_test(mode_unknown_long "guard ${rocking_at} --mode LR --qd 0,0,0" -DEXPECT_RC=2 "-DSTDERR_MATCH=usage: --mode LR: 'LR' is not a constraint")
# rbhd figure (issue 16 §6): the cones of the guard at the chapter's corner of walls 1 and 4, of qd⁻ and of u at rest.
rbhd_cli_test(figure_velocity "figure ${chapter} velocity --mode 0 --q -1,1" -DGOLDEN=${golden}/chapter_figure_velocity_0.txt)
rbhd_cli_test(figure_input "figure ${chapter} input --mode 1 --q -1,1" -DGOLDEN=${golden}/chapter_figure_input_1.txt)
rbhd_cli_test(figure_line "figure ${chapter} velocity --mode 1 --q -1,1 --u 0,1" -DGOLDEN=${golden}/chapter_figure_velocity_1.txt)
rbhd_cli_test(figure_svg "figure ${chapter} velocity --mode 0 --q -1,1 --svg ${CMAKE_CURRENT_BINARY_DIR}/cli_figure.svg"
              -DGOLDEN=${golden}/chapter_figure_velocity_0.txt)
rbhd_cli_test(figure_not_planar "figure ${PROJECT_SOURCE_DIR}/examples/models/bar.json velocity --mode {} --q 0,1,0" -DEXPECT_RC=1
              "-DSTDERR_MATCH=not_supported: figure: the model has 3 coordinates")
rbhd_cli_test(figure_nonlinear "figure ${PROJECT_SOURCE_DIR}/examples/models/bead.json input --mode circle --q 0,1" -DEXPECT_RC=1
              "-DSTDERR_MATCH=not_supported: figure: the model is not polyhedral")
# A zero in double is 0.0, not -0.0 (A_1 qd = 0·(−1) + (−1)·0 = −0.0 in IEEE arithmetic; the JSON line keeps it).
rbhd_cli_test(guard_explain_double "guard ${chapter} --mode 1 --q 0,1 --qd -1,0 --u 0,1 --scalar double --explain"
              -DGOLDEN=${golden}/chapter_guard_1_explain_double.txt)

# The fuzz properties of the readers under AddressSanitizer + UndefinedBehaviorSanitizer in every
# build (issue "Model files…", §4): the model parser, the expression parser and the JSON-lines oracle
# are compiled instrumented into this executable (the linker then takes no copy of them from the
# archives); the component and simulate instantiations come from the plain librbhd and librbhd_io (instrumenting them too is the full sanitizer build, docs/architecture.md §5). Bounded: 2000 cases each.
if(NOT RBHD_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(oracle_sources oracle/operations.cpp oracle/oracle.cpp oracle/codec_read.cpp oracle/codec_write.cpp oracle/op_modes.cpp oracle/op_state.cpp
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
if(TARGET rbhd_siconos)
  add_test(NAME peer_siconos_friction COMMAND ${CMAKE_COMMAND} -DRBHD=$<TARGET_FILE:rbhd_cli> -DSICONOS=$<TARGET_FILE:rbhd_siconos>
           -DDIR=${CMAKE_CURRENT_BINARY_DIR}/peer_siconos -P ${CMAKE_CURRENT_SOURCE_DIR}/peers/siconos_friction.cmake)
endif()

# Internal errors are not statuses (issue 24): an injected failed invariant through the library, the
# oracle and the command line's exit code (src/cli/text.cpp's exit_code, compiled in).
add_executable(rbhd_internal_error_tests test_internal_error.cpp ${PROJECT_SOURCE_DIR}/src/cli/text.cpp)
target_link_libraries(rbhd_internal_error_tests PRIVATE rbhd_testing rbhd_io)
target_include_directories(rbhd_internal_error_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(rbhd_internal_error_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(rbhd_internal_error_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_internal_error_tests DISCOVERY_TIMEOUT 60)
# --snap (issue 24): states typed in double asked in mp50 and rational (tests/test_snap.cpp).
add_executable(rbhd_snap_tests test_snap.cpp)
target_link_libraries(rbhd_snap_tests PRIVATE rbhd_testing rbhd_io)
target_compile_definitions(rbhd_snap_tests PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(rbhd_snap_tests PRIVATE ${RBHD_WARNINGS})
gtest_discover_tests(rbhd_snap_tests DISCOVERY_TIMEOUT 60)
