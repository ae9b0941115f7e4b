// FNV-1a 64 against the published test vectors (Fowler, Noll & Vo, draft-eastlake-fnv, and the
// FNV test suite at isthe.com/chongo/tech/comp/fnv), and hashing in pieces.
#include <gtest/gtest.h>

#include "fdi/models/fnv1a.hpp"

namespace fdi {
namespace fnv1a_test {

TEST(Fnv1a64, PublishedTestVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foo"), 0xdcb27518fed9d577ULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
  static_assert(fnv1a64("") == kFnv1a64OffsetBasis);  // usable in constant expressions
}

TEST(Fnv1a64, AHashContinuedOverTheRestIsTheHashOfTheWhole) {
  EXPECT_EQ(fnv1a64_continue(fnv1a64("foo"), "bar"), fnv1a64("foobar"));
  EXPECT_EQ(fnv1a64_continue(kFnv1a64OffsetBasis, "foobar"), fnv1a64("foobar"));
  // Bytes above 0x7f are hashed as unsigned octets, whatever the signedness of char.
  EXPECT_EQ(fnv1a64("\xff"), (kFnv1a64OffsetBasis ^ 0xffULL) * kFnv1a64Prime);
}

}  // namespace fnv1a_test
}  // namespace fdi
