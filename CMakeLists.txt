cmake_minimum_required(VERSION 3.25)
project(rbhd VERSION 0.1.0 LANGUAGES CXX)

# rbhd — a verified reference implementation of rigid-body hybrid dynamics with plastic impact.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# An unset build type is Release: optimised, what a user building the library or `rbhd` expects
# (docs/architecture.md §5). A multi-config generator chooses per build and is left alone.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (default Release)" FORCE)
endif()

option(RBHD_WERROR "Treat warnings in project code as errors (CI turns it on; off for users: docs/platform.md §6)" OFF)
option(RBHD_CHECKED "Keep RBHD_ASSERT invariants on in optimised builds (the tests use this)" ON)
option(RBHD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RBHD_TESTS "Build the tests" ON)
# The Python module `rbhd` (docs/python.md): on when pybind11 and the Python 3 development files are found.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.10 CONFIG QUIET)
if(Python_FOUND AND pybind11_FOUND)
  set(RBHD_PYTHON_DEFAULT ON)
else()
  set(RBHD_PYTHON_DEFAULT OFF)
endif()
option(RBHD_PYTHON "Build the Python module rbhd (python/, docs/python.md)" ${RBHD_PYTHON_DEFAULT})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(simdjson 3.0 REQUIRED)  # libsimdjson-dev: the oracle's fast reader of request lines

# Warnings: project code only. Third-party headers (Eigen, Boost, RapidCheck, GoogleTest) come in as
# SYSTEM headers, so their own warnings are silent. The exception list, for warnings GCC 12 raises in
# third-party code after inlining it into ours (where SYSTEM does not apply):
#   -Wno-maybe-uninitialized  false positives inside Boost.Multiprecision's cpp_int limb storage at -O2.
#   -Wno-restrict             GCC 12's false positive inside libstdc++'s "literal" + std::string&& at -O3
#                             (GCC bug 105329, fixed in GCC 13; docs/platform.md §6).
set(RBHD_WARNINGS -Wall -Wextra -Wpedantic -Wno-maybe-uninitialized)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND RBHD_WARNINGS -Wno-restrict)
endif()
if(RBHD_WERROR)
  list(APPEND RBHD_WARNINGS -Werror)
endif()
if(RBHD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(rbhd
  src/constraints.cpp
  src/contact.cpp
  src/expression.cpp
  src/scalar.cpp
  src/transitions.cpp
  src/simulate.cpp
  src/simulate_mp.cpp
  src/instantiate_double.cpp
  src/instantiate_mp50.cpp
  src/instantiate_mp100.cpp
  src/instantiate_rational.cpp
  src/explain.cpp)
add_library(rbhd::rbhd ALIAS rbhd)
target_include_directories(rbhd PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(rbhd PUBLIC Eigen3::Eigen Boost::headers)
target_compile_options(rbhd PRIVATE ${RBHD_WARNINGS})
if(RBHD_CHECKED)
  target_compile_definitions(rbhd PUBLIC RBHD_CHECKED)
endif()

# Model files, the JSON-lines oracle and the command line `rbhd` (docs/model-format.md, docs/protocol.md).
add_library(rbhd_io src/model_file.cpp src/oracle/operations.cpp src/oracle/oracle.cpp src/oracle/codec_read.cpp src/oracle/codec_write.cpp
  src/oracle/op_modes.cpp src/oracle/op_state.cpp src/oracle/op_simulate.cpp src/oracle/op_compare.cpp src/model_check.cpp
  src/model_constraints.cpp src/model_drawing.cpp src/plot.cpp src/svg.cpp src/svg_parts.cpp src/svg_bodies.cpp src/figure.cpp src/svg_figure.cpp src/simulate_expression.cpp
  src/compare/candidate.cpp src/compare/dense.cpp src/compare/events.cpp src/compare/compare.cpp src/compare/compare_svg.cpp)
add_library(rbhd::rbhd_io ALIAS rbhd_io)
target_include_directories(rbhd_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rbhd_io PUBLIC rbhd nlohmann_json::nlohmann_json PRIVATE simdjson::simdjson)
target_compile_options(rbhd_io PRIVATE ${RBHD_WARNINGS})
# The reference scenario suite (scenarios/, made by tools/make_scenarios.py) and the models it uses are
# compiled into the command line: `rbhd scenarios list|export|check`.
file(GLOB rbhd_scenario_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.json ${PROJECT_SOURCE_DIR}/examples/models/*.json)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/scenarios_embedded.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scenarios_embedded.cpp "-DFILES=${rbhd_scenario_files}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${rbhd_scenario_files} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake VERBATIM)
add_executable(rbhd_cli src/cli/main.cpp src/cli/text.cpp src/cli/compare_text.cpp src/cli/explain_text.cpp src/cli/scenarios.cpp ${CMAKE_CURRENT_BINARY_DIR}/scenarios_embedded.cpp)
set_target_properties(rbhd_cli PROPERTIES OUTPUT_NAME rbhd)
# Start-up (docs/platform.md §10): the dynamic loader looks each of the C++ library's own ~1,800 symbol
# references up in the order of DT_NEEDED, and the link would name libsimdjson first; naming the C++
# library (the compiler's first implicit library: stdc++, or c++ for libc++) ahead of it saves each of
# those lookups a visit to libsimdjson (measured in docs/performance.md §7).
set(rbhd_cxx_library "")
if(CMAKE_CXX_IMPLICIT_LINK_LIBRARIES)
  list(GET CMAKE_CXX_IMPLICIT_LINK_LIBRARIES 0 rbhd_cxx_library)
  if(NOT rbhd_cxx_library MATCHES "^(stdc\\+\\+|c\\+\\+)$")
    set(rbhd_cxx_library "")
  endif()
endif()
target_link_libraries(rbhd_cli PRIVATE ${rbhd_cxx_library} rbhd_io CLI11::CLI11)
target_include_directories(rbhd_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(rbhd_cli PRIVATE ${RBHD_WARNINGS})

# Benchmarks (not tests): ./build/rbhd_bench examples/models
add_executable(rbhd_bench bench/throughput.cpp)
target_link_libraries(rbhd_bench PRIVATE rbhd_io)
target_compile_options(rbhd_bench PRIVATE ${RBHD_WARNINGS})
# ./build/rbhd_guard_mix > guards_mix.jsonl — a seeded realistic mix of guard requests for `rbhd query`
add_executable(rbhd_guard_mix bench/guard_mix.cpp)
target_compile_options(rbhd_guard_mix PRIVATE ${RBHD_WARNINGS})
# ./build/rbhd_guard_scale [--scalar double|rational] — guard time against the number of touching rows
add_executable(rbhd_guard_scale bench/guard_scale.cpp)
target_link_libraries(rbhd_guard_scale PRIVATE rbhd)
target_compile_options(rbhd_guard_scale PRIVATE ${RBHD_WARNINGS})
# python3 bench/startup.py build — the command line's start-up against this empty C++ program
add_executable(rbhd_empty bench/empty.cpp)

# ./build/rbhd_simulate_bench examples/models — accuracy and time of executions against closed forms
add_executable(rbhd_simulate_bench bench/simulate.cpp)
target_link_libraries(rbhd_simulate_bench PRIVATE rbhd_io)
target_compile_options(rbhd_simulate_bench PRIVATE ${RBHD_WARNINGS})
# ./build/rbhd_battery examples/models — the battery of ordinary scenes, run and checked (tests/battery.hpp)
add_executable(rbhd_battery bench/battery.cpp tests/battery.cpp)
target_include_directories(rbhd_battery PRIVATE tests)
target_link_libraries(rbhd_battery PRIVATE rbhd_io CLI11::CLI11)
target_compile_options(rbhd_battery PRIVATE ${RBHD_WARNINGS})

# Real peers (optional, built when the Debian packages are found): drivers that run scenarios of the
# suite in another simulator and write candidate CSVs for `rbhd compare` (docs/peers.md §4).
# libmujoco-dev 2.2: found by its header and library, not its CMake package, whose imported target
# names /usr/include/libqhull_r (libqhull-dev, which it does not depend on) and fails generation.
find_path(RBHD_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(RBHD_MUJOCO_LIBRARY mujoco)
if(RBHD_MUJOCO_INCLUDE AND RBHD_MUJOCO_LIBRARY)
  file(STRINGS ${RBHD_MUJOCO_INCLUDE}/mujoco/mujoco.h mujoco_version REGEX "#define mjVERSION_HEADER")
endif()
if(mujoco_version MATCHES "mjVERSION_HEADER 22[0-9]")
  # ./build/rbhd_mujoco DIR/ball_drop.json --dt 0.001 > ball.csv   (DIR from `rbhd scenarios export DIR`)
  add_executable(rbhd_mujoco bench/peers/mujoco_driver.cpp)
  target_include_directories(rbhd_mujoco SYSTEM PRIVATE ${RBHD_MUJOCO_INCLUDE})
  target_link_libraries(rbhd_mujoco PRIVATE ${RBHD_MUJOCO_LIBRARY} nlohmann_json::nlohmann_json)
  target_compile_options(rbhd_mujoco PRIVATE ${RBHD_WARNINGS})
endif()

# libsiconos-kernel-dev + libsiconos-numerics-dev 4.4: the scenes of constant mass and force in Siconos,
# event-driven (LsodarOSI) and time-stepping (MoreauJeanOSI).
find_path(RBHD_SICONOS_INCLUDE siconos/kernel/SiconosKernel.hpp)
find_library(RBHD_SICONOS_KERNEL siconos_kernel)
find_library(RBHD_SICONOS_NUMERICS siconos_numerics)
if(RBHD_SICONOS_INCLUDE AND RBHD_SICONOS_KERNEL AND RBHD_SICONOS_NUMERICS)
  # ./build/rbhd_siconos DIR/ball_drop.json --method event|moreau --h 1e-3 > ball.csv
  add_executable(rbhd_siconos bench/peers/siconos_driver.cpp bench/peers/scene.cpp)
  # Siconos 4.4's Boost.uBLAS storage calls std::allocator::construct, removed in C++20: its TU is C++17.
  set_source_files_properties(bench/peers/siconos_driver.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
  target_include_directories(rbhd_siconos SYSTEM PRIVATE ${RBHD_SICONOS_INCLUDE}/siconos ${RBHD_SICONOS_INCLUDE}/siconos/kernel
                             ${RBHD_SICONOS_INCLUDE}/siconos/numerics)
  target_link_libraries(rbhd_siconos PRIVATE rbhd_io nlohmann_json::nlohmann_json ${RBHD_SICONOS_KERNEL} ${RBHD_SICONOS_NUMERICS})
  target_compile_options(rbhd_siconos PRIVATE ${RBHD_WARNINGS})
endif()

# The chapter walkthrough (the README's first command).
add_executable(chapter_walkthrough examples/01_chapter_walkthrough.cpp)
target_link_libraries(chapter_walkthrough PRIVATE rbhd)
target_compile_options(chapter_walkthrough PRIVATE ${RBHD_WARNINGS})

# The chapter's execution under gravity, printed in the chapter's notation beside its closed forms
# (proofs/simulate_chapter.md §A), and drawn: ./build/simulate_chapter [drawing.svg]
add_executable(simulate_chapter examples/02_simulate_chapter.cpp)
target_link_libraries(simulate_chapter PRIVATE rbhd_io)
target_compile_definitions(simulate_chapter PRIVATE RBHD_MODELS="${PROJECT_SOURCE_DIR}/examples/models")
target_compile_options(simulate_chapter PRIVATE ${RBHD_WARNINGS})

# Installation and the CMake package: find_package(rbhd) on an installed tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS rbhd rbhd_io EXPORT rbhdTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS rbhd_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rbhdTargets NAMESPACE rbhd:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rbhd)
configure_package_config_file(cmake/rbhdConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rbhdConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rbhd)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rbhdConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rbhdConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rbhdConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rbhd)

# The Python module links the two libraries into a shared object, so they are position independent.
if(RBHD_PYTHON)
  set_target_properties(rbhd rbhd_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()

if(RBHD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
