# One interface target carries the warning and sanitizer flags to every module.
add_library(abrade_options INTERFACE)
target_compile_options(abrade_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion)
target_compile_definitions(abrade_options INTERFACE ABRADE_VERSION="${PROJECT_VERSION}")
target_include_directories(abrade_options INTERFACE ${PROJECT_SOURCE_DIR})
# -march=native lets the compiler use this processor's vector units (the beam
# kernel ran about 40 % faster with AVX2). -ffp-contract=off keeps it from fusing
# a*b+c into one rounding, so a native build computes bit for bit what a portable
# one does: results do not depend on the processor's instruction set. AVX-512 is
# left out: GCC 12 warns falsely in Eigen's AVX-512 kernels (maybe-uninitialized),
# and it brought nothing measurable over AVX2 here.
target_compile_options(abrade_options INTERFACE -ffp-contract=off)
if(ABRADE_NATIVE)
  target_compile_options(abrade_options INTERFACE -march=native -mno-avx512f)
endif()
if(ABRADE_SANITIZE)
  target_compile_options(abrade_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(abrade_options INTERFACE -fsanitize=address,undefined)
endif()
