# The case-reader fuzzer: its own small project, built with clang (libFuzzer needs
# it; the main build may use GCC). scripts/fuzz.sh configures, builds and runs it;
# the main suite runs that script as the test `fuzz_case_reader`.
cmake_minimum_required(VERSION 3.20)
project(abrade_fuzz CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzzer needs clang++ (Debian package clang)")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(toml11 3.7 REQUIRED)
set(src ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(fuzz_case_file fuzz_case_file.cpp ${src}/core/case_file.cpp ${src}/core/case_keys.cpp
                              ${src}/core/case_keys_scene.cpp)
target_include_directories(fuzz_case_file PRIVATE ${src})
target_link_libraries(fuzz_case_file PRIVATE toml11::toml11)
target_compile_options(fuzz_case_file PRIVATE -g -fsanitize=fuzzer,address,undefined
                                              -fno-sanitize-recover=undefined -Wall -Wextra)
target_link_options(fuzz_case_file PRIVATE -fsanitize=fuzzer,address,undefined)
