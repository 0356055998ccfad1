include(GoogleTest)

# ctest runs as many tests at once as there are cores (-j in scripts/test.sh), so
# each test runs on one OpenMP thread: two-thread tests on a busy 2-core machine
# spin in libgomp's barriers and ran several times slower. Tests about threads
# (cli_determinism, the benchmarks) set their own count.
set(ABRADE_TEST_ENV "OMP_NUM_THREADS=1")

# abrade_test(NAME LABEL SOURCES... [LIBS ...]): one GoogleTest executable, its
# tests registered with ctest under the label, run from the repository root.
function(abrade_test name label)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE abrade_options GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    ABRADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ABRADE_EXE="$<TARGET_FILE:abrade>"
    ABRADE_PYTHON="/usr/bin/python3")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS ${label} TIMEOUT ${T_TIMEOUT}
                                  ENVIRONMENT ${ABRADE_TEST_ENV}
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
