include(GoogleTest)

# A test's time limit: AddressSanitizer makes the campaign tests about ten times slower (the Van
# Eykeren & Chu guard campaign took more than 300 s under it).
set(fdi_test_timeout_s 300)
if(FDI_SANITIZE)
  set(fdi_test_timeout_s 1800)
endif()

# One test executable per folder; every *.cpp in the folder is part of it.
function(fdi_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  # Compiled eight files to a unit: gtest, Eigen and the engine's headers are parsed and their
  # templates instantiated once per unit, not once per file (the suites' objects were 60 % of a
  # clean build). So that files can share a unit, each test file keeps its helpers in a namespace
  # named after the file (run_scorer_test.cpp: namespace run_scorer_test), not an anonymous one.
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main fmt::fmt)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FDI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FDI_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    FDI_BINARY="$<TARGET_FILE:fdibench>")
  add_dependencies(${name} fdibench)
  # A test that gtest reports as skipped fails: no test here is skipped on purpose, and an
  # exception in SetUpTestSuite (a missing scenario file, say) makes gtest skip the suite's tests,
  # which CMake's default SKIP_REGULAR_EXPRESSION would count as not run, not as failed.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${fdi_test_timeout_s}
    SKIP_REGULAR_EXPRESSION "fdibench-no-test-is-skipped" FAIL_REGULAR_EXPRESSION "SKIPPED")
endfunction()

# Each suite links the rooms its files include, no more: the models and estimators suites load
# the repository's aircraft, flight and sensor files (config); the campaign and command-line
# suites exercise the engine as a whole.
fdi_test_suite(fdi_models_tests models fdi_models fdi_estimators fdi_config)
fdi_test_suite(fdi_estimators_tests estimators fdi_estimators fdi_models fdi_config)
fdi_test_suite(fdi_campaign_tests campaign fdi_campaign)
fdi_test_suite(fdi_analysis_tests analysis fdi_analysis nlohmann_json::nlohmann_json)
fdi_test_suite(fdi_cli_tests cli fdi_campaign nlohmann_json::nlohmann_json SQLite::SQLite3)
fdi_test_suite(fdi_alloc_tests alloc fdi_config fdi_recorded)

# The one replacement of the global operator new (plain and aligned), counting the heap
# allocations of the suites that test allocation-free steps; defined once per executable.
foreach(suite fdi_alloc_tests fdi_estimators_tests fdi_analysis_tests)
  target_sources(${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/allocation_counting/counting_allocator.cpp)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/allocation_counting/counting_allocator.cpp
    TARGET_DIRECTORY ${suite} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endforeach()

# The campaign suite drives SQLite directly (the store's transactions) and checks the Sobol'
# direction numbers against Boost's generator (header-only, a test oracle only).
find_package(Boost 1.74 REQUIRED)
target_link_libraries(fdi_campaign_tests PRIVATE SQLite::SQLite3 Boost::headers)

# Every file the docs and code comments cite is in the repository; and the check names the
# file:line of each broken reference (on a fixture with two).
set(fdi_references_check ${CMAKE_CURRENT_SOURCE_DIR}/docs/references_exist.sh)
add_test(NAME docs.ReferencesExist
  COMMAND sh ${fdi_references_check} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/data/broken-references)
add_test(NAME docs.ReferencesCheckNamesEachBrokenOne
  COMMAND sh ${fdi_references_check} ${CMAKE_CURRENT_SOURCE_DIR}/data/broken-references)
set_tests_properties(docs.ReferencesCheckNamesEachBrokenOne PROPERTIES PASS_REGULAR_EXPRESSION
  "guide\\.md:3: cites missing-page\\.md.*widget\\.hpp:2: cites docs/nowhere\\.md.*2 broken")

# The one-way arrows of docs/design-notes.md ("Layout") over the sources, and the check itself
# on a tree with one include that points up: it must name that file:line and the arrow.
add_test(NAME architecture.arrows
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_arrows.sh ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.arrows_name_an_upward_include
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_arrows.sh ${CMAKE_CURRENT_SOURCE_DIR}/architecture/upward-include)
set_tests_properties(architecture.arrows_name_an_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "campaign/parsing/include/fdi/parsing/reads_the_runner.hpp:4: parsing includes fdi/runner/, a room above it: the arrow runner <- parsing breaks the order")
add_test(NAME architecture.arrows_fail_on_an_upward_include
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_arrows.sh ${CMAKE_CURRENT_SOURCE_DIR}/architecture/upward-include)
set_tests_properties(architecture.arrows_fail_on_an_upward_include PROPERTIES WILL_FAIL TRUE)

# Random kills (tests/soak/soak.sh; `make soak` runs the full 20): 5 SIGKILLs of a 400-run campaign,
# of its shards and of their merge, each resumed, ending with the digest of an uninterrupted run.
add_test(NAME soak.short COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.sh $<TARGET_FILE:fdibench> --kills 5)
set_tests_properties(soak.short PROPERTIES FAIL_REGULAR_EXPRESSION "FAILED")

# tests/fuzz/run.sh (make fuzz; the fuzz targets build in their own clang tree): its help and its
# refusals here, the fuzzing itself in `make fuzz` and CI.
add_test(NAME fuzz.run_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh --help)
set_tests_properties(fuzz.run_help PROPERTIES PASS_REGULAR_EXPRESSION "tests/fuzz/run.sh BUILD \\[--runs N\\]")
add_test(NAME fuzz.run_refuses_a_tree_without_targets COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh ${CMAKE_BINARY_DIR})
set_tests_properties(fuzz.run_refuses_a_tree_without_targets PROPERTIES PASS_REGULAR_EXPRESSION
  "run.sh: no fuzz targets in .* \\(build them with make fuzz\\)")
add_test(NAME fuzz.run_refuses_a_bad_count COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh ${CMAKE_BINARY_DIR} --runs 1e6)
set_tests_properties(fuzz.run_refuses_a_bad_count PROPERTIES PASS_REGULAR_EXPRESSION "run.sh: '1e6' is not a whole number")

# bench/compare.sh, the two-commit speed comparison: its summary on a fixture whose medians and
# per-pair ratios are worked out by hand (A 100, 110, 90 against B 50, 60, 48: medians 100 and
# 50, ratio 0.5; per pair 0.5, 0.5455, 0.5333), its refusals, and its help.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bench.compare_summary
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/compare_summary.py
    ${CMAKE_CURRENT_SOURCE_DIR}/data/compare/measurements.tsv --old o --new n)
set_tests_properties(bench.compare_summary PROPERTIES PASS_REGULAR_EXPRESSION
  "\\| campaign CPU s \\| 100 \\| 50 \\| 0\\.5 \\| 0\\.5333 \\[0\\.5, 0\\.5455\\] \\| 3 \\|.*\\| only old ns \\| 5 \\| — \\| — \\| only one side measured \\| 0 \\|")
add_test(NAME bench.compare_summary_names_a_bad_line
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/compare_summary.py
    ${CMAKE_CURRENT_SOURCE_DIR}/data/compare/bad-side.tsv)
set_tests_properties(bench.compare_summary_names_a_bad_line PROPERTIES PASS_REGULAR_EXPRESSION
  "bad-side\\.tsv: line 3: side 'C', expected A \\(OLD\\) or B \\(NEW\\)")
add_test(NAME bench.compare_refuses_an_unknown_commit
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/compare.sh no-such-commit HEAD)
set_tests_properties(bench.compare_refuses_an_unknown_commit PROPERTIES PASS_REGULAR_EXPRESSION
  "'no-such-commit' is not a commit of")
add_test(NAME bench.compare_refuses_a_bad_pair_count
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/compare.sh --pairs 0 HEAD HEAD)
set_tests_properties(bench.compare_refuses_a_bad_pair_count PROPERTIES PASS_REGULAR_EXPRESSION
  "--pairs must be a positive whole number \\(got '0'\\)")
add_test(NAME bench.compare_keeps_out_of_a_foreign_folder
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/compare.sh --work ${CMAKE_CURRENT_SOURCE_DIR}/data/compare HEAD HEAD)
set_tests_properties(bench.compare_keeps_out_of_a_foreign_folder PROPERTIES PASS_REGULAR_EXPRESSION
  "--work .*/data/compare is not empty and not a folder of bench/compare.sh")
add_test(NAME bench.compare_help COMMAND bash ${PROJECT_SOURCE_DIR}/bench/compare.sh --help)
set_tests_properties(bench.compare_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: bench/compare.sh \\[options\\] OLD NEW")
