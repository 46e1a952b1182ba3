// Referee scenarios (reference 5), tackle fouls, foul charges and cards: each checks the play modes, the referee
// messages the players hear, the score and the placement of ball and players.
#include "tests/server/referee_scenario.hpp"

namespace fuzzball::server {
namespace {

using namespace referee_test;

// ---- fouls and cards (reference 5.7) ----

// Play on with TeamB 2 at (10, 0) holding the ball at (10.5, 0) and TeamA 3 behind the ball
// at (11.2, 0) facing it (body 180: p2b.x = 0.7, the foul's fail probability (0.35)^10).
void setUpFoul(Scenario& s) {
    s.trainer("(start)");
    s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
    s.player(leftId(2), "(kick 10 0)");
    ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
    s.cycle();
    s.trainer("(move (player TeamB 2) 10 0 0 0 0)");
    s.trainer("(move (player TeamA 3) 11.2 0 180 0 0)");
    s.trainer("(move (ball) 10.5 0)");
}

SimulationOptions foulOptions(double detect) {
    SimulationOptions o = Scenario::options();
    o.sp.foul_detect_probability = detect;
    return o;
}

// A seen intentional foul on a player who did not run into the tackle: the victim is
// charged, the game stops with foul_charge_l and the ball at the tackler; no card.
TEST(referee_Foul, IntentionalFoulSeenIsAFoulChargeWithoutACard) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_EQ(s.right(2).foul_cycles, 5);
    ASSERT_EQ(s.world().mode, PlayMode::FoulCharge_L);
    EXPECT_TRUE(s.heardMessage(rightId(3), "foul_charge_l"));
    EXPECT_FALSE(s.left(3).state & (kYellowCard | kRedCard));
    EXPECT_NEAR(s.world().ball.pos.x(), 11.2, 1e-9);
    EXPECT_NEAR(s.world().ball.pos.y(), 0.0, 1e-9);
    // The charged victim is frozen: his dash is ignored.
    const int dashes = s.right(2).count.dash;
    s.player(rightId(2), "(dash 100)");
    EXPECT_EQ(s.right(2).count.dash, dashes);
}

// TeamA 3 at (9, 0) facing +x, TeamB 2 between him and the ball at (10.3, 0), facing it and
// dashing: he runs into the tackle.
void setUpRunIntoTackle(Scenario& s) {
    s.trainer("(change_mode play_on)");
    s.trainer("(move (player TeamA 3) 9 0 0 0 0)");
    s.trainer("(move (player TeamB 2) 9.7 0 0 0 0)");
    s.trainer("(move (ball) 10.3 0)");
    s.player(rightId(2), "(dash 50)");
}

TEST(referee_Foul, IntentionalFoulIntoADashingPlayerGivesAYellowCard) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_TRUE(s.heardMessage(rightId(3), "foul_charge_l"));
    EXPECT_TRUE(s.heardMessage(rightId(3), "yellow_card_l_3"));
    EXPECT_TRUE(s.left(3).state & kYellowCard);
    EXPECT_TRUE(s.left(3).enabled);
    EXPECT_EQ(s.world().mode, PlayMode::FoulCharge_L);
}

TEST(referee_Foul, SecondYellowIsRedAndRemovesThePlayer) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    ASSERT_TRUE(s.heardMessage(rightId(3), "yellow_card_l_3"));
    // A successful intentional foul does not freeze the tackler.
    EXPECT_EQ(s.left(3).tackle_cycles, 0);
    // The charged victim cannot dash for foul_cycles (5) cycles: then the same again.
    s.cycle(6);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_TRUE(s.heardMessage(rightId(3), "red_card_l_3"));
    EXPECT_TRUE(s.left(3).state & kRedCard);
    EXPECT_FALSE(s.left(3).state & kYellowCard);
    EXPECT_FALSE(s.left(3).enabled);
    EXPECT_LT((s.left(3).body.pos - parkingSpot(Side::Left, 3)).norm(), 1e-9);
}

// A sent-off player stays off: his (reconnect TeamA 3) from a new address is refused with
// (error red_carded_player) and he stays disabled; a new (init) for his team gets the next
// free number, not his.
TEST(referee_Foul, RedCardedPlayerCannotReconnect) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    s.cycle(6);
    setUpRunIntoTackle(s);
    s.player(leftId(3), "(tackle 0 on)");
    ASSERT_TRUE(s.left(3).state & kRedCard);
    ASSERT_NE(s.world().mode, PlayMode::PlayOn);  // a reconnect in play_on is refused anyway
    constexpr ClientId kComeback = 60, kNewcomer = 61;
    EXPECT_FALSE(s.sim().connectPlayer(kComeback, "(reconnect TeamA 3)"));
    ASSERT_EQ(s.sent(kComeback).size(), 1u) << s.sent(kComeback).front();
    EXPECT_EQ(s.sent(kComeback).front(), "(error red_carded_player)");
    EXPECT_FALSE(s.left(3).enabled);
    EXPECT_FALSE(s.sim().isClient(kComeback));
    s.cycle();
    EXPECT_FALSE(s.left(3).enabled);
    EXPECT_TRUE(s.sim().connectPlayer(kNewcomer, "(init TeamA (version 19))"));
    ASSERT_FALSE(s.sent(kNewcomer).empty());
    EXPECT_EQ(s.sent(kNewcomer).front().rfind("(init l 4 ", 0), 0u) << s.sent(kNewcomer).front();
    EXPECT_FALSE(s.left(3).enabled);
}

// Only a successful tackle is judged: one that cannot reach the ball charges nobody.
TEST(referee_Foul, FailedTackleIsNotJudged) {
    Scenario s(foulOptions(1.0));
    setUpFoul(s);
    s.trainer("(move (player TeamA 3) 13 0 180 0 0)");  // 2.5 m from the ball: beyond tackle_dist
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_EQ(s.right(2).foul_cycles, 0);
    EXPECT_EQ(s.world().mode, PlayMode::PlayOn);
}

TEST(referee_Foul, UndetectedFoulStillChargesTheVictim) {
    Scenario s(foulOptions(0.0));
    setUpFoul(s);
    s.player(leftId(3), "(tackle 0 on)");
    EXPECT_EQ(s.right(2).foul_cycles, 5);
    EXPECT_FALSE(s.left(3).state & (kYellowCard | kRedCard));
    for (const auto& h : s.heard(rightId(3))) EXPECT_EQ(h.find("card"), std::string::npos) << h;
    s.cycle();
    EXPECT_EQ(s.right(2).foul_cycles, 4);
}

// Without "on" nobody is charged; with an opponent dashing into the tackle from in front the
// referee sees an unintentional foul with the tackler's foul_detect_probability (0.5):
// foul_charge_l with the ball at the tackler, then a free kick for TeamB. Over 200 seeds the
// share of successful tackles called must be 0.5 within four standard deviations (a rule that
// always or never calls, or calls with 0.25 or 0.75, fails).
TEST(referee_Foul, UnintentionalFoulGivesFoulChargeThenFreeKick) {
    int called = 0, tackled = 0;
    for (unsigned seed = 1; seed <= 200; ++seed) {
        SimulationOptions o = Scenario::options();
        o.seed = seed;
        Scenario s(o);
        s.trainer("(start)");
        s.trainer("(move (player TeamA 2) -0.5 0 0 0 0)");
        s.player(leftId(2), "(kick 10 0)");
        ASSERT_EQ(s.world().mode, PlayMode::PlayOn);
        s.cycle();
        // TeamA 3 at (9, 0) facing +x, TeamB 2 between him and the ball, facing it, dashing.
        s.trainer("(move (player TeamA 3) 9 0 0 0 0)");
        s.trainer("(move (player TeamB 2) 9.7 0 0 0 0)");
        s.trainer("(move (ball) 10.3 0)");
        s.player(rightId(2), "(dash 50)");
        s.player(leftId(3), "(tackle 0)");
        EXPECT_EQ(s.right(2).foul_cycles, 0);
        if (!(s.left(3).state & kTackle)) {  // a failed tackle is not judged
            EXPECT_EQ(s.world().mode, PlayMode::PlayOn) << "seed " << seed;
            continue;
        }
        ++tackled;
        if (s.world().mode == PlayMode::PlayOn) continue;
        ++called;
        ASSERT_EQ(s.world().mode, PlayMode::FoulCharge_L) << "seed " << seed;
        EXPECT_TRUE(s.heardMessage(rightId(3), "foul_charge_l"));
        EXPECT_NEAR(s.world().ball.pos.x(), 9.0, 1e-9);
        s.cycle(30);
        EXPECT_EQ(s.world().mode, PlayMode::FoulCharge_L);
        s.cycle();
        EXPECT_EQ(s.world().mode, PlayMode::FreeKick_R);
        EXPECT_TRUE(s.heardMessage(leftId(2), "free_kick_r"));
    }
    std::printf("unintentional foul: %d of %d successful tackles called\n", called, tackled);
    ASSERT_GE(tackled, 150);  // the tackle from 1.3 m succeeds most of the time
    const double sigma = std::sqrt(tackled * 0.5 * 0.5);
    EXPECT_NEAR(called, tackled * 0.5, 4.0 * sigma);
}

}  // namespace
}  // namespace fuzzball::server
