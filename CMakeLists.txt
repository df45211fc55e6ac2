cmake_minimum_required(VERSION 3.25)
project(grist VERSION 0.1.0 LANGUAGES CXX)

# Release with optimisation unless the user asks otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GRIST_NATIVE "Tune for the building machine (-march=native)" ON)
option(GRIST_BUILD_TESTS "Build the tests" ON)
option(GRIST_BUILD_BENCH "Build the benchmarks" ON)
option(GRIST_FUZZ "Build the libFuzzer target (clang)" OFF)
option(GRIST_MPI "grist calibrate under mpirun, where MPI is found (docs/calibrate.md)" ON)

find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 REQUIRED NO_MODULE)
# Derivative-free optimisers for grist calibrate (Debian libnlopt-cxx-dev).
# Debian ships two configs named NLopt (cmake/nlopt for the C library,
# cmake/nlopt_cxx for NLopt::nlopt_cxx); ask for the C++ one first.
find_package(NLopt REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt at ${NLopt_DIR} has no NLopt::nlopt_cxx target; install libnlopt-cxx-dev (scripts/setup.sh)")
endif()

# grist calibrate spreads its runs over the ranks of an mpirun job (Debian
# openmpi-bin libopenmpi-dev). The C API is enough (OpenMPI's C++ bindings
# are deprecated). Without it grist builds all the same and calibrate runs
# on the local cores only.
set(GRIST_HAVE_MPI OFF)
if(GRIST_MPI)
  enable_language(C)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(GRIST_HAVE_MPI ON)
  else()
    message(STATUS "MPI not found: grist calibrate runs on the local cores only (scripts/setup.sh installs OpenMPI)")
  endif()
endif()

add_library(grist_warnings INTERFACE)
target_compile_options(grist_warnings INTERFACE -Wall -Wextra -Wpedantic)

# -fno-math-errno: sqrt compiles to the instruction alone, without the
# branch to the library call that would set errno (grist never reads it).
set(GRIST_OPT_FLAGS -O3 -fno-math-errno)
if(GRIST_NATIVE)
  list(APPEND GRIST_OPT_FLAGS -march=native)
endif()

if(GRIST_FUZZ)
  # Everything instrumented for libFuzzer, ASan and UBSan (docs/fuzzing.md).
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRIST_FUZZ needs clang: CC=clang CXX=clang++ cmake -B build-fuzz -DGRIST_FUZZ=ON ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src/grist)
add_subdirectory(apps/grist)
if(GRIST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRIST_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRIST_FUZZ)
  add_subdirectory(fuzz)
endif()
