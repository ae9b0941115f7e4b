# The campaign engine, one library per room (docs/design-notes.md). A room links only the rooms
# below it, bottom first: parsing <- recorded <- sampling <- config <- store <- runner <- plots; every room
# may use models, estimators and analysis. tests/architecture/ checks the includes the same way.
function(fdi_room room)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/src/*.cpp)
  add_library(fdi_${room} ${sources})
  target_include_directories(fdi_${room} PUBLIC ${room}/include PRIVATE ${room}/src)
  target_link_libraries(fdi_${room} PRIVATE fmt::fmt)
endfunction()

fdi_room(parsing)
target_link_libraries(fdi_parsing PUBLIC fdi_models yaml-cpp)

fdi_room(recorded)
target_link_libraries(fdi_recorded PUBLIC fdi_parsing fdi_models fdi_estimators PRIVATE fdi_analysis)

fdi_room(sampling)
target_link_libraries(fdi_sampling PUBLIC fdi_models)

fdi_room(config)
target_link_libraries(fdi_config PUBLIC fdi_parsing fdi_recorded fdi_sampling fdi_models fdi_estimators)

fdi_room(store)
target_link_libraries(fdi_store PUBLIC fdi_analysis PRIVATE fdi_parsing nlohmann_json::nlohmann_json SQLite::SQLite3)

fdi_room(runner)
target_link_libraries(fdi_runner PUBLIC fdi_config fdi_store
  PRIVATE fdi_analysis nlohmann_json::nlohmann_json TBB::tbb)

# Finding the figures' scripts and a python3 with matplotlib, and running them; it needs no other room.
fdi_room(plots)

# Every room, for the test suites and benchmarks that exercise the engine as a whole.
add_library(fdi_campaign INTERFACE)
target_link_libraries(fdi_campaign INTERFACE fdi_parsing fdi_recorded fdi_sampling fdi_config fdi_store fdi_runner)
