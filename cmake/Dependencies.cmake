# Every dependency is a Debian 12 package. A missing one stops configure and names
# the package that provides it.
macro(abrade_require name debian_package)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "abrade needs ${name}; on Debian 12 install it with: apt-get install ${debian_package}")
  endif()
endmacro()

find_package(Eigen3 3.4 QUIET NO_MODULE)
abrade_require(Eigen3 libeigen3-dev)

find_package(SUNDIALS 6.4 QUIET CONFIG)
if(NOT SUNDIALS_FOUND)
  # Debian's libsundials-dev ships no CMake config: find the libraries by hand.
  # CVODES (CVODE with quadratures: the heat's books integrated alongside).
  find_path(SUNDIALS_INCLUDE_DIR cvodes/cvodes.h)
  find_library(SUNDIALS_CVODE_LIB sundials_cvodes)
  find_library(SUNDIALS_NVECSERIAL_LIB sundials_nvecserial)
  find_library(SUNDIALS_KLU_LIB sundials_sunlinsolklu)
  find_library(SUNDIALS_SPARSE_LIB sundials_sunmatrixsparse)
  find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
  if(SUNDIALS_INCLUDE_DIR AND SUNDIALS_CVODE_LIB AND SUNDIALS_NVECSERIAL_LIB AND SUNDIALS_KLU_LIB
     AND SUNDIALS_SPARSE_LIB AND KLU_INCLUDE_DIR)
    file(STRINGS "${SUNDIALS_INCLUDE_DIR}/sundials/sundials_config.h" _sv REGEX "SUNDIALS_VERSION \"")
    string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" SUNDIALS_VERSION "${_sv}")
    if(SUNDIALS_VERSION VERSION_LESS 6.4)
      message(FATAL_ERROR "abrade needs SUNDIALS >= 6.4, found ${SUNDIALS_VERSION}")
    endif()
    set(SUNDIALS_FOUND TRUE)
    add_library(abrade_sundials INTERFACE)
    target_include_directories(abrade_sundials INTERFACE ${SUNDIALS_INCLUDE_DIR} ${KLU_INCLUDE_DIR})
    target_link_libraries(abrade_sundials INTERFACE ${SUNDIALS_CVODE_LIB} ${SUNDIALS_NVECSERIAL_LIB}
                          ${SUNDIALS_KLU_LIB} ${SUNDIALS_SPARSE_LIB})
  endif()
else()
  add_library(abrade_sundials INTERFACE)
  # KLU (SuiteSparse, through libsundials-dev's dependencies) for thermal.linear_solver = "klu".
  target_link_libraries(abrade_sundials INTERFACE SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared
                        SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared)
endif()
abrade_require(SUNDIALS libsundials-dev)

find_package(HDF5 1.10 QUIET COMPONENTS C)
abrade_require(HDF5 libhdf5-dev)

find_package(VTK 9.1 QUIET COMPONENTS CommonCore CommonDataModel IOXML)
abrade_require(VTK libvtk9-dev)

find_package(toml11 3.7 QUIET)
abrade_require(toml11 libtoml11-dev)

find_package(CLI11 2.1 QUIET)
abrade_require(CLI11 libcli11-dev)

find_package(nlohmann_json 3.11 QUIET)
abrade_require(nlohmann_json nlohmann-json3-dev)

find_package(OpenMP QUIET COMPONENTS CXX)
abrade_require(OpenMP "g++ (libgomp)")

if(ABRADE_BUILD_TESTS)
  find_package(GTest 1.12 QUIET)
  abrade_require(GTest libgtest-dev)
endif()
if(ABRADE_BUILD_BENCH)
  find_package(benchmark 1.7 QUIET)
  abrade_require(benchmark libbenchmark-dev)
endif()
