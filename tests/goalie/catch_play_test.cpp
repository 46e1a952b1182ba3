// The goalie's play around a catch, on the in-process fuzzball-server simulation (noise off,
// synch mode): our GoalieBrain, a scripted teammate and a scripted opponent placed by the
// trainer. A ball a teammate passes back is not caught (the server would call back_pass);
// the same ball from an opponent is; after a catch the ball goes to a free teammate before
// the referee's drop ball.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/field.hpp"
#include "goalie/goalie_brain.hpp"
#include "tests/agent/field_player_scene.hpp"

namespace fuzzball {
namespace {

using core::PlayMode;
using core::Vec2;

constexpr const char* kUs = "Fuzzball";
constexpr const char* kThem = "Other";
constexpr int kGoalieIndex = 0;  // left 1 in the server's player table

// Our goalie (left 1), a scripted teammate (left 2), a scripted opponent (right 1) and the
// trainer, after the kick-off wait; the referee is on, its drop_ball_time the default one.
class GoalieCatchScene {
public:
    explicit GoalieCatchScene(unsigned seed, double rush_within_m = -1.0)
        : game_(options(seed)), config_(test::shippedTeamConfig()) {
        if (rush_within_m >= 0.0) config_.goalie.rush_within_m = rush_within_m;
        agent::AgentSetup setup;
        setup.config = config_;
        setup.team = kUs;
        const int goalie = game_.addPlayer(kUs, true, [setup](const core::msg::InitReply& init) {
            return std::make_unique<goalie::GoalieBrain>(setup, init);
        });
        EXPECT_GT(goalie, 0);
        teammate_ = game_.addScripted(kUs);
        opponent_ = game_.addScripted(kThem);
        EXPECT_GT(teammate_, 0);
        EXPECT_GT(opponent_, 0);
        EXPECT_TRUE(game_.addTrainer());
        game_.trainer("(start)");
        cycles(5);
    }

    static server::SimulationOptions options(unsigned seed) {
        server::SimulationOptions opt = test::noiselessSynchOptions(seed);
        // The referee judges (catches, back passes, drop ball): a trainer alone would not.
        opt.sp.coach_w_referee = true;
        opt.sp.drop_ball_time = core::ServerParams{}.drop_ball_time;
        return opt;
    }

    void trainer(const std::string& command) { game_.trainer(command); }
    void move(const std::string& team, int unum, const Vec2& p, double body_deg) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "(move (player %s %d) %.3f %.3f %.1f 0 0)", team.c_str(),
                      unum, p.x(), p.y(), body_deg);
        game_.trainer(buf);
    }
    void moveBall(const Vec2& p) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "(move (ball) %.3f %.3f)", p.x(), p.y());
        game_.trainer(buf);
    }
    // Commands of the scripted teammate (team kUs) or opponent for the next cycle.
    void scripted(const std::string& team, const std::string& commands) {
        game_.scripted(team == kUs ? teammate_ : opponent_, commands);
    }
    void cycles(int n) {
        for (int i = 0; i < n; ++i) game_.cycle();
    }
    const server::World& world() const { return game_.world(); }
    const agent::TeamConfig& config() const { return config_; }

private:
    test::InProcessGame game_;
    agent::TeamConfig config_;
    int teammate_ = -1;
    int opponent_ = -1;
};

// What became of a ball played toward our goal.
struct BackBallOutcome {
    bool caught = false;         // the goalie held the ball
    bool back_pass = false;      // the referee called back_pass_l
    bool left_the_area = false;  // the ball went back out of our penalty area
    int catch_time = -1;
};

// The goalie at (-50, 0) facing the field; `passer` (our left 2 or their right 1) at
// (-40, 0) facing our goal with the ball at his feet. The goalie watches him for ten cycles
// (he sees who has the ball; he may come out toward it), then the passer rolls it to him and
// steps aside.
// Up to 60 cycles after.
BackBallOutcome playTheBallBack(GoalieCatchScene& s, const std::string& passer) {
    const std::string idle = passer == kUs ? kThem : kUs;
    s.trainer("(change_mode play_on)");
    s.move(kUs, 1, Vec2(-50.0, 0.0), 0.0);
    s.move(passer, passer == kUs ? 2 : 1, Vec2(-40.0, 0.0), 180.0);
    s.move(idle, idle == kUs ? 2 : 1, Vec2(-10.0, 30.0), 0.0);
    s.moveBall(Vec2(-40.7, 0.0));
    s.cycles(10);
    s.scripted(passer, "(kick 35 0)");  // toward our goal: about 0.9 m/cycle
    BackBallOutcome r;
    for (int c = 0; c < 60; ++c) {
        s.cycles(1);
        // The passer steps out of the way, so a ball played back out does not stop at his feet.
        if (c == 0) s.move(passer, passer == kUs ? 2 : 1, Vec2(-40.0, 15.0), 180.0);
        const server::World& w = s.world();
        if (w.mode == PlayMode::BackPass_L) r.back_pass = true;
        if (w.ball_holder == kGoalieIndex && !r.caught) {
            r.caught = true;
            r.catch_time = w.time;
        }
        if (w.mode == PlayMode::PlayOn &&
            !core::field::inOurPenaltyArea(w.ball.pos, -w.sp.ball_size))
            r.left_the_area = true;
        if (r.caught || r.back_pass || r.left_the_area) break;
    }
    return r;
}

// Our player's pass back to the goalie: he plays the ball (clears it out of the area) and
// never catches it, which the referee would punish with back_pass_l and an indirect free
// kick in the goal area.
TEST(GoalieBackPass, ATeammatesPassIsPlayedNotCaught) {
    GoalieCatchScene s(3);
    const BackBallOutcome r = playTheBallBack(s, kUs);
    EXPECT_FALSE(r.caught) << "caught at " << r.catch_time;
    EXPECT_FALSE(r.back_pass);
    EXPECT_TRUE(r.left_the_area) << "the goalie did not play the ball out of the area";
}

// The same ball from an opponent is caught: the scene does bring the ball into his hands.
TEST(GoalieBackPass, TheSameBallFromAnOpponentIsCaught) {
    GoalieCatchScene s(3);
    const BackBallOutcome r = playTheBallBack(s, kThem);
    EXPECT_TRUE(r.caught);
    EXPECT_FALSE(r.back_pass);
    EXPECT_EQ(s.world().mode, PlayMode::FreeKick_L);
}

// A ball at a teammate's feet in our penalty area is his: the goalie stays on his guard spot
// (measured: 8.1 m from the ball) and does not run out to it and leave the goal empty,
// although he would reach it long before any opponent.
TEST(GoalieLeaveGoal, ABallAtATeammatesFeetIsLeftToHim) {
    GoalieCatchScene s(3);
    s.trainer("(change_mode play_on)");
    s.move(kUs, 1, Vec2(-50.0, 0.0), 0.0);
    s.move(kUs, 2, Vec2(-44.0, 6.0), 0.0);
    s.move(kThem, 1, Vec2(-10.0, 30.0), 0.0);
    s.moveBall(Vec2(-43.4, 6.0));
    const server::World& w = s.world();
    const server::Player& goalie = w.players[kGoalieIndex];
    double closest = 1e9;
    for (int c = 0; c < 20; ++c) {
        s.cycles(1);
        closest = std::min(closest, (w.ball.pos - goalie.body.pos).norm());
    }
    std::printf("the goalie came within %.2f m of the ball; he stands at (%.1f, %.1f)\n", closest,
                goalie.body.pos.x(), goalie.body.pos.y());
    EXPECT_EQ(w.mode, PlayMode::PlayOn);
    EXPECT_GT(closest, 4.0) << "the goalie ran out to his teammate's ball";
}

// After a catch the goalie waits for his team to spread out (goalie.kick_out_wait_cycles),
// then passes to the free teammate (left 2, standing 18 m up the field, the opponent far
// away), well before the referee's drop ball (drop_ball_time after the catch): the kick comes
// at most 5 cycles after the wait (measured: 21 cycles after the catch, the wait 20) and the
// ball passes within 2.5 m of the teammate, a step for him (measured 1.58 m).
TEST(GoalieKickOut, AfterACatchTheBallGoesToTheFreeTeammate) {
    GoalieCatchScene s(3);
    ASSERT_TRUE(playTheBallBack(s, kThem).caught);
    const server::World& w = s.world();
    const int caught_at = w.time;
    s.move(kUs, 2, Vec2(-24.0, 16.0), 180.0);
    s.move(kThem, 1, Vec2(10.0, -25.0), 180.0);
    const server::Player& goalie = w.players[kGoalieIndex];
    const int kicks_before = goalie.count.kick;
    int kicked_at = -1;
    bool dropped = false;
    for (int c = 0; c <= w.sp.drop_ball_time + 5 && kicked_at < 0 && !dropped; ++c) {
        s.cycles(1);
        // The drop ball restarts play_on at once: play_on without a kick of his is one.
        if (goalie.count.kick > kicks_before)
            kicked_at = w.time;
        else if (w.mode != PlayMode::FreeKick_L)
            dropped = true;
    }
    ASSERT_FALSE(dropped) << "the goalie held the ball until the referee's drop ball";
    ASSERT_GE(kicked_at, 0) << "no kick out within " << w.sp.drop_ball_time << " cycles";
    const server::Player* mate = test::findPlayer(w, server::Side::Left, 2);
    ASSERT_NE(mate, nullptr);
    double closest = 1e9;
    for (int c = 0; c < 40; ++c) {
        s.cycles(1);
        closest = std::min(closest, (w.ball.pos - mate->body.pos).norm());
    }
    std::printf(
        "caught at %d, kicked out at %d (%d cycles later); the ball came within %.2f m of "
        "the teammate; ball at (%.1f, %.1f)\n",
        caught_at, kicked_at, kicked_at - caught_at, closest, w.ball.pos.x(), w.ball.pos.y());
    EXPECT_LT(kicked_at - caught_at, w.sp.drop_ball_time);
    EXPECT_LE(kicked_at - caught_at, s.config().goalie.kick_out_wait_cycles + 5);
    EXPECT_LT(closest, 2.5);
}

// An opponent dribbles at our goal from 16 m, the ball kept 0.6 m in front of him (the
// trainer carries it: a dribble as tight as helios-base's), and shoots from 8 m. How near the
// goal he got with the ball, and whether the goalie caught it first.
struct DribbleOutcome {
    bool caught = false;
    double closest_to_goal_m = 1e9;  // the ball's nearest approach before the shot
    double goalie_furthest_m = 0.0;  // the goalie's furthest point from the goal centre
};

DribbleOutcome dribbleAtGoal(GoalieCatchScene& s) {
    s.trainer("(change_mode play_on)");
    s.move(kUs, 1, Vec2(-50.0, 0.0), 0.0);
    s.move(kUs, 2, Vec2(-10.0, -30.0), 0.0);
    s.move(kThem, 1, Vec2(-36.0, 2.0), 180.0);
    const server::World& w = s.world();
    const Vec2 goal(-core::field::kHalfLength, 0.0);
    const server::Player* opp = test::findPlayer(w, server::Side::Right, 1);
    const server::Player& goalie = w.players[kGoalieIndex];
    DribbleOutcome r;
    bool shot = false;
    for (int c = 0; c < 60 && !r.caught && w.mode == PlayMode::PlayOn; ++c) {
        if (!shot) {
            const Vec2 ball = opp->body.pos + Vec2(-0.6, 0.0);
            r.closest_to_goal_m = std::min(r.closest_to_goal_m, (ball - goal).norm());
            char m[96];
            std::snprintf(m, sizeof m, "(move (ball) %.3f %.3f)", ball.x(), ball.y());
            s.trainer(m);
            shot = (ball - goal).norm() < 8.0;
            const double dir = core::rad2deg(core::normalizeAngle(core::angleOf(goal - ball) - opp->body.body));
            std::snprintf(m, sizeof m, shot ? "(kick 100 %.1f)" : "(dash 60)", dir);
            s.scripted(kThem, m);
        }
        s.cycles(1);
        r.goalie_furthest_m = std::max(r.goalie_furthest_m, (goalie.body.pos - goal).norm());
        if (w.ball_holder == kGoalieIndex) r.caught = true;
    }
    return r;
}

// goalie.rush_within_m 12: the goalie runs at the dribbler once the ball is 12 m from the
// goal and catches it before the shot; as shipped (0) he keeps his guard spot near the line
// and the dribbler gets to shoot from 8 m.
TEST(GoalieRush, TheGoalieTakesTheBallFromADribblerNearTheGoal) {
    GoalieCatchScene rushing(3, 12.0);
    const DribbleOutcome r = dribbleAtGoal(rushing);
    std::printf("rushing: caught %d, the ball's nearest approach %.1f m, the goalie out to %.1f m\n",
                r.caught, r.closest_to_goal_m, r.goalie_furthest_m);
    EXPECT_TRUE(r.caught);
    EXPECT_GT(r.closest_to_goal_m, 8.0) << "the dribbler got to shoot";
    GoalieCatchScene guarding(3, 0.0);
    const DribbleOutcome g = dribbleAtGoal(guarding);
    std::printf("guarding: caught %d, the ball's nearest approach %.1f m, the goalie out to %.1f m\n",
                g.caught, g.closest_to_goal_m, g.goalie_furthest_m);
    EXPECT_LT(g.closest_to_goal_m, 8.0) << "the scripted dribbler did not reach his shot";
    EXPECT_LT(g.goalie_furthest_m, r.goalie_furthest_m);
}

}  // namespace
}  // namespace fuzzball
