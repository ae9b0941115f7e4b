// Fuzz target: the units of a recorded flight's column map (find_unit), for every dimension: an
// input is a unit or it is not; a unit converts finite numbers to finite numbers.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fdi/recorded/units.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view unit(reinterpret_cast<const char*>(data), size);
  for (int d = 0; d <= static_cast<int>(fdi::Dimension::dimensionless); ++d) {
    const auto dim = static_cast<fdi::Dimension>(d);
    const auto conversion = fdi::find_unit(dim, unit);
    if (!conversion) continue;
    if (!std::isfinite(conversion->to_si(1.0)) || conversion->scale == 0.0) __builtin_trap();
    if (fdi::find_unit(dim, fdi::si_unit(dim)) == std::nullopt) __builtin_trap();
  }
  return 0;
}
