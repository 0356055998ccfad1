# One interface target carries the warning and sanitizer flags to every module.
add_library(abrade_options INTERFACE)
target_compile_options(abrade_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion)
target_compile_definitions(abrade_options INTERFACE ABRADE_VERSION="${PROJECT_VERSION}")
target_include_directories(abrade_options INTERFACE ${PROJECT_SOURCE_DIR})
if(ABRADE_SANITIZE)
  target_compile_options(abrade_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(abrade_options INTERFACE -fsanitize=address,undefined)
endif()
