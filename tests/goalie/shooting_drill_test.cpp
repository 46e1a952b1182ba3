// The goalie shooting drill: a scripted shooter shoots from 15-25 m at random points of the
// goal with the default noise (sensor and actuator), on the in-process fuzzball-server
// simulation; our GoalieBrain (world model, skills) defends. Reports the save rate over the
// shots on target, 400 shots over eight seeds (docs/team.md has the figure).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "agent/team_config.hpp"
#include "core/field.hpp"
#include "goalie/goalie_brain.hpp"
#include "tests/agent/inprocess_game.hpp"

namespace fuzzball {
namespace {

using core::Vec2;

struct DrillResult {
    int shots = 0;
    int on_target = 0;
    int goals = 0;
    int catches = 0;
};

DrillResult runDrill(int shots, unsigned seed, bool with_goalie = true) {
    auto config = agent::loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
    EXPECT_TRUE(config) << (config ? "" : config.error().message);
    server::SimulationOptions opt;
    opt.sp.coach = true;
    opt.sp.synch_mode = true;
    opt.sp.drop_ball_time = 1000;  // the drill places the ball itself
    opt.write_logs = false;
    opt.seed = seed;
    test::InProcessGame game(opt);
    agent::AgentSetup setup;
    setup.config = *config;
    setup.team = "Fuzzball";
    // Without our goalie: a motionless scripted one, to show the drill can be lost.
    const int goalie = with_goalie
                           ? game.addPlayer("Fuzzball", true,
                                            [&](const core::msg::InitReply& init) {
                                                return std::make_unique<goalie::GoalieBrain>(setup, init);
                                            })
                           : game.addScripted("Fuzzball", true);
    EXPECT_GT(goalie, 0);
    const int shooter = game.addScripted("Shooter");
    EXPECT_GT(shooter, 0);
    EXPECT_TRUE(game.addTrainer());
    game.trainer("(start)");
    for (int c = 0; c < 5; ++c) game.cycle();

    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> dist_u(15.0, 25.0), ang_u(-0.9, 0.9), y_u(-6.5, 6.5);
    DrillResult r;
    const double decay = opt.sp.ball_decay;
    for (int s = 0; s < shots; ++s) {
        const double d = dist_u(rng), a = ang_u(rng);
        const Vec2 goal_pt(-core::field::kHalfLength, y_u(rng));
        Vec2 from = Vec2(-core::field::kHalfLength, 0.0) + core::polar(d, a);
        const Vec2 dir = (goal_pt - from).normalized();
        const Vec2 ball = from + dir * 0.6;
        char buf[256];
        game.trainer("(change_mode play_on)");
        std::snprintf(buf, sizeof buf, "(move (player Shooter 1) %.3f %.3f %.2f)", from.x(), from.y(),
                      core::rad2deg(core::angleOf(dir)));
        game.trainer(buf);
        std::snprintf(buf, sizeof buf, "(move (ball) %.3f %.3f)", ball.x(), ball.y());
        game.trainer(buf);
        std::snprintf(buf, sizeof buf, "(move (player Fuzzball 1) -50 0 0)");
        game.trainer(buf);
        // The goalie sees the set-up for a while (guards the ball line), then the shot.
        for (int c = 0; c < 12; ++c) game.cycle();
        game.scripted(shooter, "(kick 100 0)");
        game.cycle();  // the kick is executed when received ...
        game.cycle();  // ... and moves the ball in the next step
        ++r.shots;
        const server::World& w = game.world();
        // On target if, untouched, it would cross the goal line between the posts.
        const Vec2 p = w.ball.pos, v = w.ball.vel;
        bool target = false;
        if (v.x() < 0) {
            const double dx = p.x() + core::field::kHalfLength;
            if (-v.x() / (1.0 - decay) > dx) {
                const double y = p.y() + v.y() * dx / -v.x();
                target = std::abs(y) < opt.sp.goal_width / 2.0;
            }
        }
        if (target) ++r.on_target;
        if (std::getenv("DRILL_DEBUG") != nullptr)
            std::printf("shot %d from (%.1f,%.1f) ball (%.2f,%.2f) v (%.2f,%.2f) mode %d shooter (%.1f,%.1f) goalie (%.1f,%.1f)\n", s, from.x(), from.y(), p.x(), p.y(), v.x(), v.y(), (int)w.mode,
                w.players[11].body.pos.x(), w.players[11].body.pos.y(), w.players[0].body.pos.x(), w.players[0].body.pos.y());
        bool scored = false, caught = false;
        for (int c = 0; c < 50; ++c) {
            game.cycle();
            // A goal: the referee's, or the ball over the goal line between the posts.
            if (w.mode == core::PlayMode::AfterGoal_R ||
                (w.ball.pos.x() < -core::field::kHalfLength - opt.sp.ball_size &&
                 std::abs(w.ball.pos.y()) < opt.sp.goal_width / 2.0)) {
                scored = true;
                break;
            }
            if (w.ball_holder >= 0 || w.mode == core::PlayMode::FreeKick_L) {
                caught = true;
                break;
            }
            if (w.ball.vel.norm() < 0.05 || w.mode != core::PlayMode::PlayOn) break;
        }
        if (scored && std::getenv("DRILL_DEBUG") != nullptr)
            std::printf("  GOAL: ball (%.2f,%.2f) goalie (%.2f,%.2f)\n", w.ball.pos.x(), w.ball.pos.y(),
                        w.players[0].body.pos.x(), w.players[0].body.pos.y());
        if (scored && target) ++r.goals;
        if (scored && !target) ++r.goals, ++r.on_target;  // deflected in: counts as on target
        if (caught) ++r.catches;
    }
    return r;
}

// Eight drills of 50 shots (400 in all): one seed's rate wanders by several points with any
// change of the goalie, the total is the figure. The bound leaves room for noise.
TEST(GoalieDrill, SavesAtLeastEightyFivePercentOfFourHundredShots) {
    DrillResult all;
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const DrillResult r = runDrill(50, seed);
        ASSERT_EQ(r.shots, 50);
        std::printf("goalie drill, seed %u: %d on target, %d goals, %d catches\n", seed, r.on_target,
                    r.goals, r.catches);
        all.shots += r.shots;
        all.on_target += r.on_target;
        all.goals += r.goals;
        all.catches += r.catches;
    }
    ASSERT_GT(all.on_target, 300);  // the drill must really test the goalie
    const double save_rate = 1.0 - static_cast<double>(all.goals) / all.on_target;
    std::printf("goalie drill: %d shots, %d on target, %d goals, %d catches, save rate %.1f%%\n",
                all.shots, all.on_target, all.goals, all.catches, 100.0 * save_rate);
    RecordProperty("save_rate_percent", static_cast<int>(std::lround(100.0 * save_rate)));
    EXPECT_GE(save_rate, 0.85);
}

}  // namespace
}  // namespace fuzzball

namespace fuzzball {
namespace {

TEST(GoalieDrill, WithoutTheGoalieTheShotsGoIn) {
    const DrillResult r = runDrill(20, 7, false);
    std::printf("no goalie: %d shots, %d on target, %d goals\n", r.shots, r.on_target, r.goals);
    ASSERT_GT(r.on_target, 10);
    EXPECT_GE(r.goals, r.on_target * 8 / 10);
}

}  // namespace
}  // namespace fuzzball
