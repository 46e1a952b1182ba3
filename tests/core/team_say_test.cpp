// The messages our players say to each other: what is written is read back, within the
// grid's steps, and anything else is no message of ours.
#include <gtest/gtest.h>

#include "core/messages/team_say.hpp"

namespace fuzzball::core::msg {
namespace {

TEST(TeamSay, AClaimIsReadBack) {
    EXPECT_EQ(encodeClaim(0), "c0");
    EXPECT_EQ(decodeClaim(encodeClaim(17)), 17);
    EXPECT_EQ(decodeClaim(encodeClaim(250)), 99);  // at most two digits
    EXPECT_EQ(decodeClaim(encodeClaim(-3)), 0);
    EXPECT_FALSE(decodeClaim("c"));
    EXPECT_FALSE(decodeClaim("c1x"));
    EXPECT_FALSE(decodeClaim("c1234"));
    EXPECT_FALSE(decodeClaim("x12"));
}

TEST(TeamSay, APassNamesItsReceiver) {
    EXPECT_EQ(encodePass(7), "p7");
    for (int u = 1; u <= 11; ++u) EXPECT_EQ(decodePass(encodePass(u)), u);
    EXPECT_FALSE(decodePass("p0"));
    EXPECT_FALSE(decodePass("p12"));
    EXPECT_FALSE(decodePass("p07"));
    EXPECT_FALSE(decodePass("p"));
    EXPECT_FALSE(decodePass("c7"));
    EXPECT_FALSE(decodeClaim(encodePass(7)));
}

TEST(TeamSay, ABallIsReadBackWithinItsSteps) {
    const BallSay cases[] = {
        {Vec2(0.0, 0.0), Vec2(0.0, 0.0)},
        {Vec2(-52.49, 33.97), Vec2(2.99, -2.99)},
        {Vec2(12.345, -7.891), Vec2(-1.234, 0.567)},
        {Vec2(52.5, -34.0), Vec2(-3.0, 3.0)},
    };
    for (const BallSay& b : cases) {
        const std::string text = encodeBallSay(b);
        EXPECT_EQ(text.size(), 8u);
        EXPECT_LE(text.size(), 10u);  // say_msg_size
        const auto back = decodeBallSay(text);
        ASSERT_TRUE(back) << text;
        EXPECT_NEAR(back->pos.x(), b.pos.x(), 0.025 + 1e-9) << text;
        EXPECT_NEAR(back->pos.y(), b.pos.y(), 0.025 + 1e-9) << text;
        EXPECT_NEAR(back->vel.x(), b.vel.x(), 0.005 + 1e-9) << text;
        EXPECT_NEAR(back->vel.y(), b.vel.y(), 0.005 + 1e-9) << text;
    }
}

TEST(TeamSay, OffTheGridIsClampedToItsEdge) {
    const auto back = decodeBallSay(encodeBallSay({Vec2(80.0, -50.0), Vec2(5.0, -4.0)}));
    ASSERT_TRUE(back);
    EXPECT_NEAR(back->pos.x(), 53.0, 1e-9);
    EXPECT_NEAR(back->pos.y(), -35.0, 1e-9);
    EXPECT_NEAR(back->vel.x(), 3.0, 1e-9);
    EXPECT_NEAR(back->vel.y(), -3.0, 1e-9);
}

TEST(TeamSay, AnythingElseIsNoBall) {
    EXPECT_FALSE(decodeBallSay("b000000"));     // a digit short
    EXPECT_FALSE(decodeBallSay("b00000000"));   // one too many
    EXPECT_FALSE(decodeBallSay("b000-000"));    // not a base-62 digit
    EXPECT_FALSE(decodeBallSay("c0000000"));    // not a ball
    EXPECT_FALSE(decodeBallSay("bZZZZZZZ"));    // beyond the grid
    EXPECT_FALSE(decodeBallSay(""));
}

}  // namespace
}  // namespace fuzzball::core::msg
