// The time stamps of a results database: ISO 8601 UTC to the second, and read back (timegm, an
// independent conversion) the current time.
#include <gtest/gtest.h>

#include <ctime>
#include <regex>
#include <string>

#include "fdi/store/utc_time.hpp"

namespace fdi {
namespace utc_time_test {

TEST(UtcTime, NowIsIso8601UtcToTheSecond) {
  const std::time_t before = std::time(nullptr);
  const std::string stamp = utc_now();
  const std::time_t after = std::time(nullptr);
  ASSERT_TRUE(std::regex_match(stamp, std::regex(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z)"))) << stamp;
  std::tm tm{};
  ASSERT_NE(strptime(stamp.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm), nullptr) << stamp;
  const std::time_t t = timegm(&tm);
  EXPECT_GE(t, before) << stamp;
  EXPECT_LE(t, after) << stamp;
}

}  // namespace utc_time_test
}  // namespace fdi
