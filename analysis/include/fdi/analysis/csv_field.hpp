#pragma once
// One field of a CSV line, quoted as RFC 4180 wants (its quotes doubled) when it holds a comma, a
// quote or a line break: fault-case names, estimator variant names ("aekf[window=50,threshold=3]")
// and the columns they prefix.
#include <string>
#include <string_view>

namespace fdi {

std::string csv_field(std::string_view s);

}  // namespace fdi
