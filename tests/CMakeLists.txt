# Test suite. Labels (ctest -L): unit (seconds), verification (exact solutions, convergence
# order), validation (published figures), regression (small stored references), slow (full
# studies, not run by CI), study (the rolling-missile study's report, quick preset). Every test
# binary runs with floating-point exceptions trapped.
find_package(GTest CONFIG REQUIRED)

set(CARTWHEEL_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The project's shared folder (reference data, real input files)")
message(STATUS "  shared data: ${CARTWHEEL_SHARED_DIR}")

add_library(cartwheel_test_support STATIC support/test_main.cpp support/validation_table.cpp
                                          support/test_paths.cpp)
target_include_directories(cartwheel_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cartwheel_test_support PUBLIC cartwheel::core GTest::gtest GTest::gmock)
target_compile_definitions(cartwheel_test_support PRIVATE
  CARTWHEEL_SHARED_DIR="${CARTWHEEL_SHARED_DIR}"
  CARTWHEEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CARTWHEEL_BINARY_DIR="${PROJECT_BINARY_DIR}")
cartwheel_target_defaults(cartwheel_test_support)

# cartwheel_add_test(NAME name SOURCES a.cpp ... LABELS unit ... [LIBRARIES lib ...] [TIMEOUT s])
function(cartwheel_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LABELS;LIBRARIES" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE cartwheel_test_support ${T_LIBRARIES})
  cartwheel_target_defaults(${T_NAME})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)

# RM-1 static grid study (0.31M, 0.97M, 3.86M cells, 200 W-cycles each; about 40 min on 2
# cores): C_A and C_l within 3% between the two finest, C_N and C_m reported.
add_test(NAME rm1_grid_study
         COMMAND ${PROJECT_SOURCE_DIR}/tests/validation/rm1_grid_study.sh --check)
set_tests_properties(rm1_grid_study PROPERTIES LABELS "slow;validation" TIMEOUT 7200
                     ENVIRONMENT CARTWHEEL_BUILD_DIR=${PROJECT_BINARY_DIR})

# Robustness of the 3D solver defaults: RM-1 0.31M cells at M 1.6, 1.2 and 3 (alpha 8), canards
# at 10 deg, a sphere at M 0.5, each 6 orders within 150 W-cycles (about 6 min on 2 cores).
add_test(NAME rm1_robustness
         COMMAND ${PROJECT_SOURCE_DIR}/tests/validation/rm1_robustness.sh --check)
set_tests_properties(rm1_robustness PROPERTIES LABELS "slow;validation" TIMEOUT 3600
                     ENVIRONMENT CARTWHEEL_BUILD_DIR=${PROJECT_BINARY_DIR})

# AGARD CT5 both ways (tests/validation/agard_ct5_loops.sh): the domain and relative treatments'
# CN(alpha) loops over the third cycle agree within 0.02 at every phase. In CI at 36 steps a
# cycle (about 7 min on 2 cores); the time-step study at 36, 72 and 144 (slow, about 45 min).
# Both work in BUILD/validation/agard_ct5_loops, hence the lock.
add_test(NAME agard_ct5_both_ways
         COMMAND ${PROJECT_SOURCE_DIR}/tests/validation/agard_ct5_loops.sh --check 36)
set_tests_properties(agard_ct5_both_ways PROPERTIES LABELS "validation" TIMEOUT 3600
                     RESOURCE_LOCK agard_ct5_loops
                     ENVIRONMENT CARTWHEEL_BUILD_DIR=${PROJECT_BINARY_DIR})
add_test(NAME agard_ct5_time_step_study
         COMMAND ${PROJECT_SOURCE_DIR}/tests/validation/agard_ct5_loops.sh --check 36 72 144)
set_tests_properties(agard_ct5_time_step_study PROPERTIES LABELS "slow;validation"
                     TIMEOUT 10800 RESOURCE_LOCK agard_ct5_loops
                     ENVIRONMENT CARTWHEEL_BUILD_DIR=${PROJECT_BINARY_DIR})

# The quasi-steady limit (tests/validation/agard_ct5_quasi_steady.sh): CT5 pitching at
# k = 0.0001 gives the steady solver's CN at each incidence within 0.005 (about 3 min).
add_test(NAME agard_ct5_quasi_steady
         COMMAND ${PROJECT_SOURCE_DIR}/tests/validation/agard_ct5_quasi_steady.sh --check)
set_tests_properties(agard_ct5_quasi_steady PROPERTIES LABELS "validation" TIMEOUT 3600
                     ENVIRONMENT CARTWHEEL_BUILD_DIR=${PROJECT_BINARY_DIR})

# RM-1 rolling with fixed canards (the paper's Fig. 9) on the coarse dither mesh: the shifts
# between dynamic and sequential-static C_N and C_Y (total, canards, tails) at 2, 1 and 0.58 deg
# a step (about 15 min on 2 cores).
add_test(NAME rm1_roll_lag
         COMMAND ${PROJECT_SOURCE_DIR}/tests/validation/rm1_roll_lag.sh --check 2 1 0.58)
set_tests_properties(rm1_roll_lag PROPERTIES LABELS "slow;validation" TIMEOUT 7200
                     ENVIRONMENT CARTWHEEL_BUILD_DIR=${PROJECT_BINARY_DIR})

# Style: clang-format over every tracked C++ file (skipped where clang-format is absent).
find_program(CLANG_FORMAT_PROGRAM NAMES clang-format clang-format-14)
if(CLANG_FORMAT_PROGRAM)
  add_test(NAME style_clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
  set_tests_properties(style_clang_format PROPERTIES LABELS unit
                       ENVIRONMENT CLANG_FORMAT=${CLANG_FORMAT_PROGRAM})
else()
  message(STATUS "  clang-format not found: no style test")
endif()

# The rolling-missile study's report from its quick preset (tests/study/study_report.sh): make
# -C cases/rolling-missile report PRESET=quick into BUILD/study/quick, then every figure a real
# image and every table number recomputed from the CSV files (tests/study/check_report.py).
# About 7 min on 2 cores.
add_test(NAME study_report_quick COMMAND ${PROJECT_SOURCE_DIR}/tests/study/study_report.sh quick)
set_tests_properties(study_report_quick PROPERTIES LABELS "validation;study" TIMEOUT 3600
                     ENVIRONMENT CARTWHEEL_BUILD_DIR=${PROJECT_BINARY_DIR})
# The study's analysis functions on tables with known answers (tests/study/test_analysis.py).
add_test(NAME study_analysis COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/study/test_analysis.py)
set_tests_properties(study_analysis PROPERTIES LABELS "unit;study" TIMEOUT 60)
