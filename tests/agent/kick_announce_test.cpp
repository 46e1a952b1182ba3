// Kicks said to the teammates (client.announce_kicks): on the in-process fuzzball-server,
// noise off, our number 7 plays a ball at his feet and number 8 hears, the next cycle, the
// ball where the server has it; with the setting off he hears no kick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/messages/team_say.hpp"
#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

using core::Vec2;

struct Heard {
    int kicks = 0;           // kick messages number 8 heard from number 7
    double worst_pos = 0.0;  // their ball against the server's, m
    double worst_vel = 0.0;  // m/cycle
    double listener_error = 0.0;  // number 8's own ball against the server's, mean over play
};

Heard playTheBall(bool announce) {
    test::InProcessGame game(test::noiselessSynchOptions(5));
    for (int u = 1; u <= 6; ++u) game.addScripted("Fuzzball", u == 1);
    agent::TeamConfig config = test::shippedTeamConfig();
    config.announce_kicks = announce;
    test::addFieldPlayer(game, config);
    const int listener = test::addFieldPlayer(game, config);
    test::startPlayOnWithNumbersOneToSixAway(game);
    game.trainer("(move (player Fuzzball 7) -10 0 0)");
    game.trainer("(move (player Fuzzball 8) -12 12 0)");
    game.trainer("(move (ball) -9.4 0)");
    const auto* brain = dynamic_cast<agent::PlayerBrain*>(game.brain(listener));
    EXPECT_NE(brain, nullptr);
    Heard h;
    const int cycles = 40;
    for (int c = 0; c < cycles && brain; ++c) {
        game.cycle();
        h.listener_error += (brain->worldModel().ball().pos - game.world().ball.pos).norm() / cycles;
        for (const auto& m : brain->worldModel().heardThisCycle()) {
            const auto ball = core::msg::decodeBallSay(m.text);
            if (!ball || m.unum != 7) continue;
            ++h.kicks;
            h.worst_pos = std::max(h.worst_pos, (ball->pos - game.world().ball.pos).norm());
            h.worst_vel = std::max(h.worst_vel, (ball->vel - game.world().ball.vel).norm());
        }
    }
    return h;
}

TEST(AgentKickAnnounce, TheTeammateHearsTheBallWhereTheServerHasIt) {
    const Heard on = playTheBall(true);
    const Heard off = playTheBall(false);
    std::printf("kicks heard: %d, worst %.3f m, %.3f m/cycle; the listener's ball off by %.3f m "
                "(%.3f m without the messages)\n",
                on.kicks, on.worst_pos, on.worst_vel, on.listener_error, off.listener_error);
    EXPECT_GE(on.kicks, 5);  // a dribble of 40 cycles kicks about every 4
    // What the kicker knows of a ball at his feet (noise off: the sees' quantisation, measured
    // 0.01-0.12 m) plus the message's grid (0.025 m, 0.005 m/cycle).
    EXPECT_LT(on.worst_pos, 0.15);
    EXPECT_LT(on.worst_vel, 0.03);
    EXPECT_EQ(off.kicks, 0);
    EXPECT_LT(on.listener_error, off.listener_error);
}

}  // namespace
}  // namespace fuzzball
