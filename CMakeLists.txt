cmake_minimum_required(VERSION 3.25)
project(hdisim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string concatenation at -O2 (GCC
# bug 105651, a false positive fixed in GCC 13); it would bury real warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# Sanitizer build type: cmake -DCMAKE_BUILD_TYPE=Sanitize. At -O1 with the sanitizers
# GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s std::regex (its NFA states'
# std::function), a false positive of that combination that the Release build (-O2,
# no sanitizers) does not show; the Release build keeps the warning.
set(CMAKE_CXX_FLAGS_SANITIZE
    "-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -Wno-maybe-uninitialized")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_MODULE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Built-in plugins land where the installed layout puts them, relative to bin/.
set(HDISIM_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/hdisim/plugins)
set(HDISIM_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/${HDISIM_PLUGIN_INSTALL_DIR})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt 2.7 REQUIRED)  # hdisim design (libnlopt-dev: NLoptConfig.cmake, NLopt::nlopt)
# FindHDF5 checks its C wrapper compiler with a C test program.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_path(SUITESPARSE_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

option(HDISIM_BUILD_TESTS "Build the test suite" ON)
# Unity builds (docs/performance.md, "CI"): each framework system and each test folder
# compiles as one translation unit, which halves the build. OFF for quicker rebuilds
# of a single file while working on it.
option(HDISIM_UNITY_BUILD "Compile each framework system and test folder as one unit" ON)
include(tests/validation/cml_sample.cmake)  # HDISIM_CML_SAMPLE_DIR, for validation tests and benchmarks
option(HDISIM_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer targets (tests/fuzz, docs/fuzzing.md): clang only, a build of its own
# (tools/fuzz.sh TARGET SECONDS). Everything is instrumented for coverage and built
# with ASan and UBSan.
option(HDISIM_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(HDISIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HDISIM_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++-14); see tools/fuzz.sh")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HDISIM_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(sdk)
add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(python)  # the Python module (HDISIM_BUILD_PYTHON; its tests: Python.*)
if(HDISIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HDISIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HDISIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
