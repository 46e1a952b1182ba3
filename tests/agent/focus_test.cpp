// The focus point on the ball (client.focus_on_ball): on the in-process fuzzball-server, noise
// off but the sees' quantisation on, our number 7 walks to his spot 30-55 m from the ball at
// their free kick. With the
// setting on, the server's focus point for him stays on the ball and his ball estimate is
// closer to the server's than with the setting off (the quantisation error halves at the
// focus point); off, the focus point stays on him.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/geometry.hpp"
#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

using core::Vec2;

struct Watched {
    double ball_error = 0.0;   // his ball against the server's, mean over the cycles, m
    double focus_to_ball = 0.0;  // the server's focus point at a see with the ball in view
                                 // and within 40 m, against the ball, mean, m
};

Watched watchTheBall(bool focus) {
    test::InProcessGame game(test::noiselessSynchOptions(7));
    for (int u = 1; u <= 6; ++u) game.addScripted("Fuzzball", u == 1);
    agent::TeamConfig config = test::shippedTeamConfig();
    config.focus_on_ball = focus;
    const int id = test::addFieldPlayer(game, config);
    // Their free kick: nobody of ours goes for the ball.
    EXPECT_TRUE(game.addTrainer());
    game.trainer("(start)");
    for (int c = 0; c < 3; ++c) game.cycle();
    game.trainer("(move (ball) 15 20)");
    game.trainer("(change_mode free_kick_r)");
    const auto* brain = dynamic_cast<agent::PlayerBrain*>(game.brain(id));
    EXPECT_NE(brain, nullptr);
    Watched w;
    int counted = 0, focused = 0;
    // The server takes change_focus as it arrives and the neck at the step: the focus point
    // a see used is the one set before the step, from the head after it.
    double focus_dist = 0.0, focus_dir = 0.0;
    for (int c = 0; c < 60 && brain; ++c) {
        game.cycle();
        const server::World& world = game.world();
        const server::Player* me = test::findPlayer(world, server::Side::Left, 7);
        if (!me) break;
        const double head = me->body.body + me->body.neck;
        const Vec2 to_ball = world.ball.pos - me->body.pos;
        const bool in_view = std::abs(core::normalizeAngle(core::angleOf(to_ball) - head)) < core::deg2rad(55.0);
        if (c >= 10 && in_view && to_ball.norm() < 40.0) {
            const Vec2 focus = me->body.pos + core::polar(focus_dist, head + focus_dir);
            w.focus_to_ball += (focus - world.ball.pos).norm();
            ++focused;
        }
        focus_dist = me->focus_dist;
        focus_dir = me->focus_dir;
        if (c < 10) continue;  // the first sees settle the estimates
        w.ball_error += (brain->worldModel().ball().pos - world.ball.pos).norm();
        ++counted;
    }
    EXPECT_GT(focused, 5);
    if (focused > 0) w.focus_to_ball /= focused;
    EXPECT_GT(counted, 40);
    if (counted > 0) w.ball_error /= counted;
    return w;
}

TEST(AgentFocus, TheFocusPointFollowsTheBallAndTheBallIsMeasuredBetter) {
    const Watched on = watchTheBall(true);
    const Watched off = watchTheBall(false);
    std::printf("focus point to ball %.2f m (%.2f m off); ball error %.3f m (%.3f m off)\n",
                on.focus_to_ball, off.focus_to_ball, on.ball_error, off.ball_error);
    // The focus aims at where the ball will be at the next see; a see every second cycle.
    EXPECT_LT(on.focus_to_ball, 1.5);
    EXPECT_GT(off.focus_to_ball, 10.0);  // the observer himself
    EXPECT_LT(on.ball_error, 0.8 * off.ball_error);
}

}  // namespace
}  // namespace fuzzball
