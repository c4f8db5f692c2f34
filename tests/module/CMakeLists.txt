# Module-level guarantees: determinism, robustness under random use and bad input, and fuzzing
# of the scene reader and the narrowphase. Test names start with "Module".
find_package(nlohmann_json 3 REQUIRED)

tumble_test_suite(tumble_module_tests
  build_flags_test.cpp
  determinism_test.cpp
  out_of_range_test.cpp
  narrow_phase_fuzz_test.cpp
  scene_fuzz_test.cpp
  snapshot_extremes_test.cpp
  snapshot_file_test.cpp
  snapshot_fuzz_test.cpp
  snapshot_test.cpp
  snapshot_validation_test.cpp
  solver_lanes_test.cpp
  stress_test.cpp
)
target_include_directories(tumble_module_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# tumble_internal: solver_lanes_test chooses the solver's path through an internal header.
target_link_libraries(tumble_module_tests PRIVATE nlohmann_json::nlohmann_json tumble_scene_catalog
  tumble_internal)
target_compile_definitions(tumble_module_tests PRIVATE
  TUMBLE_SCENES_DIR="${PROJECT_SOURCE_DIR}/demos/scenes")

# Bit-identical results depend on the compiler never fusing a*b+c into one rounding. Fail the
# configure step, not just a test, if the flag disappears from the shared options or if the
# libraries stop using them.
get_target_property(tumble_shared_options tumble_options INTERFACE_COMPILE_OPTIONS)
if(NOT "${tumble_shared_options}" MATCHES "-ffp-contract=off")
  message(FATAL_ERROR "tumble_options must compile with -ffp-contract=off (determinism)")
endif()
foreach(library tumble_engine tumble_collision)
  get_target_property(library_links ${library} LINK_LIBRARIES)
  if(NOT "${library_links}" MATCHES "tumble_options")
    message(FATAL_ERROR "${library} must link tumble_options (it sets -ffp-contract=off)")
  endif()
endforeach()
# The test reads the options back too, so that `ctest` alone reports a removal.
target_compile_definitions(tumble_module_tests PRIVATE
  TUMBLE_SHARED_OPTIONS="$<JOIN:$<TARGET_PROPERTY:tumble_options,INTERFACE_COMPILE_OPTIONS>, >")

# Real coverage-guided fuzzers need libFuzzer, which only clang provides (tests/fuzz/run.sh).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
endif()

# Every public declaration has a doc comment. The self-test runs the scanner on headers with known
# gaps, so that a scanner which stopped seeing them cannot pass the real check silently.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME ModuleDocComments
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_comments.py ${PROJECT_SOURCE_DIR})
  add_test(NAME ModuleDocCommentsSelfTest
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_comments.py --self-test)
else()
  message(STATUS "python3 not found: ModuleDocComments (tests/module/check_doc_comments.py) not registered")
endif()
