cmake_minimum_required(VERSION 3.25)
project(snookie VERSION 0.1.0 LANGUAGES CXX)

option(SNOOKIE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SNOOKIE_BUILD_RENDER "Build the offscreen rendering library" ON)
option(SNOOKIE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SNOOKIE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SNOOKIE_WERROR "Treat warnings as errors" OFF)
option(SNOOKIE_BUILD_FUZZ "Build the libFuzzer targets (clang only; see docs/fuzzing.md)" OFF)
option(SNOOKIE_SHARED "Build libsnookie as a shared library (else static)" ON)
option(SNOOKIE_MPI "Run batches over MPI ranks when MPI is found" ON)
option(SNOOKIE_PYTHON "Build the Python module when pybind11 and NumPy are found" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Warnings and sanitizers apply to the project's own targets through this interface library.
add_library(snookie_flags INTERFACE)
target_compile_options(snookie_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${SNOOKIE_WERROR}>:-Werror>
                       # gcc 12 at -O3 warns falsely on std::string concatenation (GCC PR 105329)
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(SNOOKIE_SANITIZE)
  target_compile_options(snookie_flags INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(snookie_flags INTERFACE -fsanitize=address,undefined)
endif()

if(SNOOKIE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SNOOKIE_BUILD_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation and AddressSanitizer for everything the fuzz targets run.
  target_compile_options(snookie_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer)
  target_link_options(snookie_flags INTERFACE -fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
# Double-precision Bullet: the float build loses millimetres at millisecond steps.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
get_target_property(_bt_inc PkgConfig::BULLET INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(PkgConfig::BULLET PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_bt_inc}")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)
set(SNOOKIE_HAVE_MPI OFF)
if(SNOOKIE_MPI)
  find_package(MPI COMPONENTS CXX)  # the C API, through the CXX component (C is not enabled)
  find_program(SNOOKIE_MPIRUN NAMES mpirun mpiexec)
  if(MPI_CXX_FOUND)
    set(SNOOKIE_HAVE_MPI ON)
  else()
    message(STATUS "MPI not found: snookie batch run works on one machine only")
  endif()
endif()

# Installed programs find libsnookie in the prefix's library folder, wherever the prefix is.
include(GNUInstallDirs)
file(RELATIVE_PATH _bin_to_lib "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${_bin_to_lib}")

add_subdirectory(src)
# Code that only tests, benchmarks, fuzzing and tools/make-assets use: the reference queries,
# shape makers and mesh writers (snookie_testing).
add_subdirectory(tests/support)
if(SNOOKIE_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(tools)
set(SNOOKIE_HAVE_PYTHON OFF)
if(SNOOKIE_PYTHON)
  # Debian's interpreter, which has NumPy: another python3 may come first on PATH
  # (-DPython3_EXECUTABLE=... picks one on purpose).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    message(STATUS "Python module: for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, "
                   "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")
    set(SNOOKIE_HAVE_PYTHON ON)
    add_subdirectory(python)
  else()
    message(STATUS "Python module off: it needs python3-dev, python3-numpy and pybind11-dev for "
                   "${Python3_EXECUTABLE}")
  endif()
endif()

if(SNOOKIE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SNOOKIE_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/SnookieInstall.cmake)
