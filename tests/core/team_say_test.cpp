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

TEST(TeamSay, AClaimCarriesTheBallAndHowWellItIsKnown) {
    const BallSay b{Vec2(12.345, -7.891), Vec2(-1.234, 0.567), 0.15, 0.03};
    const std::string text = encodeClaimWithBall(7, b);
    EXPECT_EQ(text.size(), 10u);  // say_msg_size
    EXPECT_EQ(decodeClaim(text), 7);
    const auto back = decodeClaimBall(text);
    ASSERT_TRUE(back) << text;
    EXPECT_NEAR(back->pos.x(), b.pos.x(), 0.025 + 1e-9);
    EXPECT_NEAR(back->pos.y(), b.pos.y(), 0.025 + 1e-9);
    EXPECT_NEAR(back->vel.x(), b.vel.x(), 0.005 + 1e-9);
    EXPECT_NEAR(back->vel.y(), b.vel.y(), 0.005 + 1e-9);
    // The sigmas come back as their class, rounded up: never more sure than the speaker.
    EXPECT_DOUBLE_EQ(back->pos_sigma_m, 0.2);
    EXPECT_DOUBLE_EQ(back->vel_sigma, 0.04);
    const auto vague = decodeClaimBall(encodeClaimWithBall(3, {b.pos, b.vel, 50.0, 9.0}));
    ASSERT_TRUE(vague);
    EXPECT_DOUBLE_EQ(vague->pos_sigma_m, 6.4);
    EXPECT_DOUBLE_EQ(vague->vel_sigma, 1.28);
    EXPECT_EQ(decodeClaim(encodeClaimWithBall(75, b)), 61);  // one base-62 digit
    EXPECT_EQ(decodeClaim(encodeClaimWithBall(-2, b)), 0);
}

TEST(TeamSay, APlainClaimOrAMangledOneCarriesNoBall) {
    const std::string text = encodeClaimWithBall(7, {Vec2(1.0, 2.0), Vec2(), 0.1, 0.1});
    EXPECT_FALSE(decodeClaimBall("c12"));
    EXPECT_FALSE(decodeClaimBall(encodeBallSay({Vec2(1.0, 2.0), Vec2()})));
    std::string bad_sigma = text;
    bad_sigma[2] = 'Z';  // 61: beyond the 8 x 7 classes
    EXPECT_FALSE(decodeClaimBall(bad_sigma));
    EXPECT_FALSE(decodeClaim(bad_sigma));
    std::string bad_digit = text;
    bad_digit[5] = '-';
    EXPECT_FALSE(decodeClaimBall(bad_digit));
    EXPECT_FALSE(decodeClaim(bad_digit));
    EXPECT_FALSE(decodeClaimBall("p" + text.substr(1)));
}

TEST(TeamSay, AClaimCarriesOneOrTwoOpponents) {
    const std::vector<PlayerSay> two = {{11, Vec2(-52.9, 34.9)}, {3, Vec2(10.07, -4.33)}};
    const std::string text = encodeClaimWithOpponents(4, two);
    EXPECT_EQ(text.size(), 10u);  // say_msg_size
    EXPECT_EQ(decodeClaim(text), 4);
    const std::vector<PlayerSay> back = decodeClaimOpponents(text);
    ASSERT_EQ(back.size(), 2u) << text;
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(back[i].unum, two[i].unum);
        EXPECT_NEAR(back[i].pos.x(), two[i].pos.x(), 0.1 + 1e-9);
        EXPECT_NEAR(back[i].pos.y(), two[i].pos.y(), 0.1 + 1e-9);
    }
    const std::string one = encodeClaimWithOpponents(0, {{7, Vec2(0.0, 0.0)}});
    EXPECT_EQ(one.size(), 6u);
    ASSERT_EQ(decodeClaimOpponents(one).size(), 1u);
    EXPECT_EQ(decodeClaimOpponents(one)[0].unum, 7);
    // A third is not written: the message would be too long.
    EXPECT_EQ(encodeClaimWithOpponents(0, {{1, Vec2::Zero()}, {2, Vec2::Zero()}, {3, Vec2::Zero()}}).size(), 10u);
}

TEST(TeamSay, AMangledOpponentClaimIsNoMessage) {
    const std::string text = encodeClaimWithOpponents(4, {{9, Vec2(1.0, 2.0)}, {10, Vec2(-3.0, 4.0)}});
    EXPECT_TRUE(decodeClaimOpponents("C4").empty());           // nobody in it
    EXPECT_TRUE(decodeClaimOpponents(text.substr(0, 9)).empty());  // a digit short
    std::string no_player = text;
    no_player[2] = '0';  // number 0
    EXPECT_TRUE(decodeClaimOpponents(no_player).empty());
    EXPECT_FALSE(decodeClaim(no_player));
    std::string off_grid = text;
    off_grid.replace(3, 3, "ZZZ");  // beyond 531 x 351
    EXPECT_TRUE(decodeClaimOpponents(off_grid).empty());
    EXPECT_TRUE(decodeClaimOpponents("c" + text.substr(1)).empty());
}

}  // namespace
}  // namespace fuzzball::core::msg
