include(GoogleTest)

# ctest runs as many tests at once as there are cores (-j in scripts/test.sh), so
# each test runs on one OpenMP thread: two-thread tests on a busy 2-core machine
# spin in libgomp's barriers and ran several times slower. Tests about threads
# (cli_determinism, the benchmarks) set their own count.
set(ABRADE_TEST_ENV "OMP_NUM_THREADS=1")

# The tests' precompiled header (cmake/Precompiled.cmake): the libraries' headers and
# GoogleTest, with the tests' definitions, reused by every test executable.
set(abrade_test_definitions ABRADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ABRADE_EXE="$<TARGET_FILE:abrade>" ABRADE_PYTHON="/usr/bin/python3")
abrade_pch_target(abrade_pch_test LIBS GTest::gtest HEADERS <gtest/gtest.h>
                  DEFINITIONS ${abrade_test_definitions})

# abrade_test(NAME LABEL SOURCES... [LIBS ...] [TIMEOUT s] [COST s]): one GoogleTest
# executable, its tests registered with ctest under the label, run from the
# repository root. COST (about the seconds each test takes) lets ctest start the
# long tests first in a clean clone, which has no timings of earlier runs: the main
# job's test, started last, had kept one core busy alone for minutes.
function(abrade_test name label)
  cmake_parse_arguments(T "" "TIMEOUT;COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # The precompiled header's own dependencies, so every test compiles with its flags.
  target_link_libraries(${name} PRIVATE ${abrade_pch_libs} GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE ${abrade_test_definitions})
  abrade_use_pch(${name} FROM abrade_pch_test)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS ${label} TIMEOUT ${T_TIMEOUT}
                                  ENVIRONMENT ${ABRADE_TEST_ENV} COST ${T_COST}
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(verification)
# The sanitizer build (scripts/sanitize.sh) runs only the unit and verification
# tests: the long validation runs and the stability suite stay in the main build.
if(NOT ABRADE_SANITIZE)
  add_subdirectory(validation)
  add_subdirectory(stability)
endif()
if(ABRADE_BUILD_BENCH AND NOT ABRADE_SANITIZE)
  add_subdirectory(bench)
endif()
