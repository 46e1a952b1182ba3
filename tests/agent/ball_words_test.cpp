// The ball said to the teammates, on the in-process fuzzball-server with noise off: our
// number 7 plays a ball at his feet and a teammate hears it the next cycle where the server
// has it; with the setting off he hears no ball. Kicks (client.announce_kicks) and the
// claim that the dribbler says every cycle (client.ball_in_claims).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "core/messages/team_say.hpp"
#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

using core::Vec2;

enum class Words { None, Kicks, Claims };

struct Heard {
    int balls = 0;           // messages with a ball number 8 heard from number 7
    double worst_pos = 0.0;  // their ball against the server's, m
    double worst_vel = 0.0;  // m/cycle
    double worst_sigmas = 0.0;  // the larger of both errors in the message's own sigmas
    double listener_error = 0.0;  // number 8's own ball against the server's, mean over play
};

std::optional<core::msg::BallSay> ballIn(const std::string& text) {
    if (auto b = core::msg::decodeBallSay(text)) return b;
    return core::msg::decodeClaimBall(text);
}

Heard playTheBall(Words words, const Vec2& listener_at, int settle_cycles = 0) {
    test::InProcessGame game(test::noiselessSynchOptions(5));
    for (int u = 1; u <= 6; ++u) game.addScripted("Fuzzball", u == 1);
    agent::TeamConfig config = test::shippedTeamConfig();
    config.announce_kicks = words == Words::Kicks;
    config.ball_in_claims = words == Words::Claims;
    test::addFieldPlayer(game, config);
    const int listener = test::addFieldPlayer(game, config);
    test::startPlayOnWithNumbersOneToSixAway(game);
    game.trainer("(move (player Fuzzball 7) -10 0 0)");
    game.trainer("(move (player Fuzzball 8) " + std::to_string(listener_at.x()) + " " +
                 std::to_string(listener_at.y()) + " 0)");
    game.trainer("(move (ball) -9.4 0)");
    const auto* brain = dynamic_cast<agent::PlayerBrain*>(game.brain(listener));
    EXPECT_NE(brain, nullptr);
    Heard h;
    const int cycles = 40;
    // The trainer's moves leave each player's own velocity wrong until a few sees have shown
    // where he is (no physics moved him): the words of those cycles are not counted.
    for (int c = 0; c < settle_cycles; ++c) game.cycle();
    for (int c = 0; c < cycles && brain; ++c) {
        game.cycle();
        h.listener_error += (brain->worldModel().ball().pos - game.world().ball.pos).norm() / cycles;
        for (const auto& m : brain->worldModel().heardThisCycle()) {
            const auto ball = ballIn(m.text);
            if (!ball || m.unum != 7) continue;
            ++h.balls;
            h.worst_pos = std::max(h.worst_pos, (ball->pos - game.world().ball.pos).norm());
            h.worst_vel = std::max(h.worst_vel, (ball->vel - game.world().ball.vel).norm());
            // Grid steps added: a sigma class of 0.05 m still rounds the position to 0.025 m.
            h.worst_sigmas = std::max({h.worst_sigmas,
                                       (ball->pos - game.world().ball.pos).norm() / (ball->pos_sigma_m + 0.025),
                                       (ball->vel - game.world().ball.vel).norm() / (ball->vel_sigma + 0.005)});
        }
    }
    return h;
}

void print(const char* what, const Heard& on, const Heard& off) {
    std::printf("%s heard: %d, worst %.3f m, %.3f m/cycle; the listener's ball off by %.3f m "
                "(%.3f m without the messages)\n",
                what, on.balls, on.worst_pos, on.worst_vel, on.listener_error, off.listener_error);
}

TEST(AgentBallWords, TheTeammateHearsTheKickWhereTheServerHasIt) {
    const Vec2 near(-12.0, 12.0);
    const Heard on = playTheBall(Words::Kicks, near);
    const Heard off = playTheBall(Words::None, near);
    print("kicks", on, off);
    EXPECT_GE(on.balls, 5);  // a dribble of 40 cycles kicks about every 4
    // What the kicker knows of a ball at his feet (noise off: the sees' quantisation, measured
    // 0.01-0.12 m) plus the message's grid (0.025 m, 0.005 m/cycle).
    EXPECT_LT(on.worst_pos, 0.15);
    EXPECT_LT(on.worst_vel, 0.03);
    EXPECT_EQ(off.balls, 0);
    EXPECT_LT(on.listener_error, off.listener_error);
}

// The listener 30 m away, out of the distance at which he keeps the ball in view, sweeps the
// field: the dribbler's claims (every cycle he sees the ball or kicks it) keep his ball.
TEST(AgentBallWords, TheDribblersClaimKeepsAFarTeammatesBall) {
    const Vec2 far(-35.0, 20.0);
    const Heard on = playTheBall(Words::Claims, far, 5);
    const Heard off = playTheBall(Words::None, far, 5);
    print("claims with the ball", on, off);
    std::printf("the claims' worst error: %.2f of their own sigmas\n", on.worst_sigmas);
    EXPECT_GE(on.balls, 20);  // a see every second cycle, and each kick
    // A ball seen a few metres off is known less well than one at the feet: each word says
    // how well, and its error stays within three of its sigmas.
    EXPECT_LT(on.worst_sigmas, 3.0);
    EXPECT_EQ(off.balls, 0);
    EXPECT_LT(on.listener_error, 0.5 * off.listener_error);
}

}  // namespace
}  // namespace fuzzball
