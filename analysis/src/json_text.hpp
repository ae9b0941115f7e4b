#pragma once
// The text of a JSON document the commands write (report, tune, the estimation table). A name
// that is not valid UTF-8 (a fault case or flight named in a Latin-1 file, or an altered
// database) is written with U+FFFD in its place: nlohmann's default throws on it, which ended
// `report --format json` with a bare type_error (found by tests/fuzz/fuzz_results_db.cpp).
#include <string>

namespace fdi {

template <class Json>
std::string json_text(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace fdi
