cmake_minimum_required(VERSION 3.25)
project(tino VERSION 0.1.0 DESCRIPTION "Cognitive robot toolchain: KB compiler and runtime" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TINO_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TINO_FUZZ "Build the libFuzzer targets (needs clang as the C++ compiler)" OFF)
option(TINO_BENCHMARKS "Build the benchmarks (not tests)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(TINO_FUZZ)
  # libFuzzer instruments every library; the fuzz targets link the driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TINO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
find_package(Threads REQUIRED)

include(CTest)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TinoHelpers)
# tino_add_activities, tino_add_vocabulary, tino_add_robot: the project builds
# its own robots and tests with the functions its package gives users.
include(TinoFunctions)

# Each part of the architecture is a folder with its own CMakeLists.txt; the
# order follows the data: grammar -> compiler -> runtime -> tests.
add_subdirectory(compiler)
add_subdirectory(grammars)
add_subdirectory(runtime)
# The generated office buildings are benchmark instances and test inputs.
add_subdirectory(benchmarks/generator)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(TINO_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()
# The Tino:: targets, install rules and TinoConfig.cmake (docs/package.md).
include(TinoPackage)
