cmake_minimum_required(VERSION 3.22)
project(tumble VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Rigid-body physics: dynamics, FCL collision, impulse contact solving")

if(NOT DEFINED PROJECT_IS_TOP_LEVEL)
  string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PROJECT_IS_TOP_LEVEL)
endif()

option(TUMBLE_BUILD_TESTS "Build Tumble's test suites" ${PROJECT_IS_TOP_LEVEL})
option(TUMBLE_BUILD_DEMOS "Build Tumble's demo programs" ${PROJECT_IS_TOP_LEVEL})
option(TUMBLE_BUILD_BENCHMARKS "Build the benchmarks (tests/bench), with the peer engines found" ${PROJECT_IS_TOP_LEVEL})
option(TUMBLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TUMBLE_PRECOMPILE_HEADERS "Precompile the headers most sources include (Eigen, GoogleTest)" ON)
option(TUMBLE_INSTALL "Generate install rules and the tumble CMake package" ${PROJECT_IS_TOP_LEVEL})

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Settings every Tumble target shares. Floating-point contraction is off so that the same
# scene gives bit-identical states whatever the compiler decides to fuse.
add_library(tumble_options INTERFACE)
target_compile_features(tumble_options INTERFACE cxx_std_20)
target_compile_options(tumble_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -ffp-contract=off>)
# Internal invariants (TUMBLE_ASSERT) are checked where the test suites are meant to find bugs.
target_compile_definitions(tumble_options INTERFACE
  $<$<OR:$<CONFIG:Debug>,$<BOOL:${TUMBLE_SANITIZE}>>:TUMBLE_CHECK_INVARIANTS>)
if(TUMBLE_SANITIZE)
  target_compile_options(tumble_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(tumble_options INTERFACE -fsanitize=address,undefined)
endif()

# Eigen, and GoogleTest in the tests, are most of a source's compile time: about 3 of the 4 s a
# test source takes at -O2. Each target with several sources compiles them once, into a
# precompiled header, or (`REUSE_FROM other`) uses another target's. ccache cannot cache a source
# built with one, so a build that relies on ccache may turn TUMBLE_PRECOMPILE_HEADERS off.
function(tumble_precompile_headers target)
  if(TUMBLE_PRECOMPILE_HEADERS)
    if(ARGV1 STREQUAL "REUSE_FROM")
      target_precompile_headers(${target} REUSE_FROM ${ARGV2})
    else()
      target_precompile_headers(${target} PRIVATE ${ARGN})
    endif()
    # A precompiled header the compiler finds unusable would otherwise be skipped without a word.
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Winvalid-pch>)
  endif()
endfunction()

add_subdirectory(collision)
add_subdirectory(engine)

if(TUMBLE_INSTALL)
  include(engine/cmake/tumble_install.cmake)
endif()

if(TUMBLE_BUILD_DEMOS)
  add_subdirectory(demos)
endif()

if(TUMBLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
