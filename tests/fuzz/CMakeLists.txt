# libFuzzer targets (make fuzz; tests/fuzz/run.sh runs them): one per file type the users give,
# the recorded-flight CSV, the units and the results database. Built only in the FDI_FUZZ tree.
add_library(fdi_fuzz_support STATIC repository_files.cpp)
target_link_libraries(fdi_fuzz_support PUBLIC fdi_parsing)
target_compile_definitions(fdi_fuzz_support PRIVATE FDI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(fdi_fuzz_target name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fdi_fuzz_support ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

fdi_fuzz_target(flight_file fdi_config)
fdi_fuzz_target(aircraft_file fdi_config)
fdi_fuzz_target(sensor_file fdi_config)
fdi_fuzz_target(fault_file fdi_config)
fdi_fuzz_target(estimator_file fdi_config)
fdi_fuzz_target(campaign_file fdi_runner)
fdi_fuzz_target(recorded_csv fdi_config)
fdi_fuzz_target(units fdi_recorded)
fdi_fuzz_target(results_db fdi_store)
