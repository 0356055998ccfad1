abrade_test(stability_suite stability SOURCES test_hard_cases.cpp
            LIBS abrade_viz nlohmann_json::nlohmann_json)
add_dependencies(stability_suite abrade)
# The case-reader fuzzer (clang, libFuzzer): regression inputs, then 30 s of
# fuzzing (scripts/fuzz.sh BUILD SECONDS fuzzes longer).
find_program(ABRADE_CLANGXX clang++)
if(ABRADE_CLANGXX)
  add_test(NAME fuzz_case_reader
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 30)
  set_tests_properties(fuzz_case_reader PROPERTIES LABELS stability TIMEOUT 400)
else()
  message(WARNING "clang++ not found: the fuzz test is not registered (apt-get install clang)")
endif()
