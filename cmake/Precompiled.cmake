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

if(ABRADE_PCH)
  file(WRITE ${CMAKE_BINARY_DIR}/abrade_pch.cpp "// the precompiled headers' own file\n")
  # The libraries' and the abrade program's.
  add_library(abrade_pch_lib OBJECT ${CMAKE_BINARY_DIR}/abrade_pch.cpp)
  target_link_libraries(abrade_pch_lib PRIVATE abrade_options Eigen3::Eigen OpenMP::OpenMP_CXX
                                               nlohmann_json::nlohmann_json)
  target_precompile_headers(abrade_pch_lib PRIVATE ${abrade_pch_common})
endif()

# abrade_use_pch(TARGET...): the libraries' precompiled header for these targets.
function(abrade_use_pch)
  if(ABRADE_PCH)
    foreach(t ${ARGN})
      target_precompile_headers(${t} REUSE_FROM abrade_pch_lib)
    endforeach()
  endif()
endfunction()
