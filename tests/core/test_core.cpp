// core: the one hash (FNV-1a 64), exact values in messages, the random stream.
#include <gtest/gtest.h>

#include <string>

#include "arches/errors.h"
#include "arches/rng.h"
#include "arches/state_hash.h"

namespace arches {
namespace {

TEST(StateHasher, IsFnv1a64) {
    EXPECT_EQ(detail::StateHasher::of_text(""), 0xcbf29ce484222325ULL);  // the offset basis
    EXPECT_EQ(detail::StateHasher::of_text("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(detail::StateHasher::of_text("foobar"), 0x85944171f73967e8ULL);
}

TEST(Errors, MessagesShowValuesExactly) {
    EXPECT_EQ(format_value(0.1), "0.10000000000000001");
    EXPECT_EQ(format_value(-2.0), "-2");
    try {
        require_positive("time_step", 0.0);
        FAIL() << "0 accepted";
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(std::string(e.what()), "invalid time_step = 0: expected a finite number > 0");
        EXPECT_EQ(e.parameter(), "time_step");
    }
}

TEST(Rng, TheSameSeedGivesTheSameStream) {
    Rng a(42), b(42), c(43);
    bool differs = false;
    for (int k = 0; k < 100; ++k) {
        const uint64_t x = a.next_u64();
        EXPECT_EQ(x, b.next_u64());
        differs |= x != c.next_u64();
    }
    EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace arches
