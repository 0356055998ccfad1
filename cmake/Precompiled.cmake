# Precompiled headers. A file's front end (Eigen, GoogleTest, nlohmann-json and the
# standard library, parsed anew in every file) is most of its compile time: the
# heat tests' file took 8.3 s at -O3, 5.4 s of it parsing. Each precompiled header
# is built once and reused by every target of its kind (REUSE_FROM: the targets
# share abrade_options' flags). GCC falls back to the plain headers if a flag
# differs, so the build stays correct either way; -DABRADE_PCH=OFF builds
# without (the fuzzer's own build, tests/fuzz, never uses them, which keeps every
# file's own includes complete).
option(ABRADE_PCH "Precompile the common headers (shorter builds)" ON)

set(abrade_pch_common <algorithm> <array> <chrono> <cmath> <cstddef> <cstdint> <cstdio>
    <cstring> <filesystem> <fstream> <functional> <limits> <map> <memory> <numeric>
    <optional> <span> <sstream> <stdexcept> <string> <utility> <vector> <Eigen/Core>
    <Eigen/Geometry> <nlohmann/json.hpp>)

# What every precompiled header's target, and every target reusing one, compiles with.
set(abrade_pch_libs abrade_options Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)

# abrade_pch_target(NAME [LIBS ...] [HEADERS ...] [DEFINITIONS ...]): a precompiled
# header of the common headers and these, for the targets that reuse it.
function(abrade_pch_target name)
  cmake_parse_arguments(P "" "" "LIBS;HEADERS;DEFINITIONS" ${ARGN})
  if(ABRADE_PCH)
    add_library(${name} OBJECT ${CMAKE_BINARY_DIR}/abrade_pch.cpp)
    target_link_libraries(${name} PRIVATE ${abrade_pch_libs} ${P_LIBS})
    target_compile_definitions(${name} PRIVATE ${P_DEFINITIONS})
    target_precompile_headers(${name} PRIVATE ${abrade_pch_common} ${P_HEADERS})
  endif()
endfunction()

# abrade_use_pch(TARGET... [FROM pch]): the targets reuse that precompiled header
# (default the libraries', abrade_pch_lib).
function(abrade_use_pch)
  cmake_parse_arguments(U "" "FROM" "" ${ARGN})
  if(NOT U_FROM)
    set(U_FROM abrade_pch_lib)
  endif()
  if(ABRADE_PCH)
    foreach(t ${U_UNPARSED_ARGUMENTS})
      target_precompile_headers(${t} REUSE_FROM ${U_FROM})
    endforeach()
  endif()
endfunction()

if(ABRADE_PCH)
  file(WRITE ${CMAKE_BINARY_DIR}/abrade_pch.cpp "// the precompiled headers' own file\n")
endif()
# The libraries' and the abrade program's.
abrade_pch_target(abrade_pch_lib)
