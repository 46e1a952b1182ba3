// The world model fed by the in-process fuzzball-server (its own step, sensors and noise, synch
// mode): dead reckoning of the own pose while no see is delivered, and the other players'
// tracks after a goal, when players may be moved anywhere before the kick-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "server/simulation.hpp"
#include "worldmodel/player_tracker.hpp"
#include "worldmodel/world_model.hpp"

namespace fuzzball::wm {
namespace {

constexpr server::ClientId kMe = 1, kTrainer = 2, kOpponent1 = 3, kOpponent2 = 4;

// One Simulation stepped by hand; client kMe's messages go into a WorldModel (sees only when
// asked), whose commands the test chooses. Two opponents (TeamR 1, 2) only answer (done).
class ServerFedWorldModel : public server::Outbox {
  public:
    explicit ServerFedWorldModel(unsigned seed, bool noise = true)
        : sim_(options(seed, noise), *this) {
        const std::string init = "(init TeamL (version 19))";
        wm_.noteCommandsSent(init);
        EXPECT_TRUE(sim_.connectPlayer(kMe, init));
        deliver(true);
        EXPECT_TRUE(sim_.connectPlayer(kOpponent1, "(init TeamR (version 19))"));
        EXPECT_TRUE(sim_.connectPlayer(kOpponent2, "(init TeamR (version 19))"));
        EXPECT_TRUE(sim_.connectTrainer(kTrainer, "(init (version 19))"));
        inbox_.clear();
    }

    void send(server::ClientId id, std::string_view message) override {
        if (id == kMe) inbox_.emplace_back(message.substr(0, message.find('\0')));
    }

    void trainer(const std::string& command) { sim_.receive(kTrainer, command); }
    // One synch-mode cycle: the commands sent in the last think phase run, then sensors and
    // (think); the world model reads what kMe got (the sees only with `with_sees`) and sends
    // `commands` for the next step.
    void cycle(const std::string& commands, bool with_sees) {
        sim_.endThinkPhase();
        sim_.step();
        sim_.sendSensors();
        sim_.sendThink();
        deliver(with_sees);
        wm_.noteCommandsSent(commands);
        sim_.receive(kMe, commands + "(done)");
        sim_.receive(kOpponent1, "(done)");
        sim_.receive(kOpponent2, "(done)");
    }

    const WorldModel& wm() const { return wm_; }
    const server::Player& me() const { return sim_.world().players[0]; }  // left 1

  private:
    static server::SimulationOptions options(unsigned seed, bool noise) {
        server::SimulationOptions opt;
        if (!noise) opt.sp.player_rand = opt.sp.ball_rand = opt.sp.kick_rand = 0.0;
        opt.sp.synch_mode = true;
        opt.sp.coach = true;
        opt.sp.coach_w_referee = true;  // goals and kick-offs are the referee's
        opt.sp.drop_ball_time = 1000;
        opt.write_logs = false;
        opt.seed = seed;
        return opt;  // noise: the server's default
    }
    void deliver(bool with_sees) {
        for (const std::string& m : inbox_) {
            if (!with_sees && m.rfind("(see ", 0) == 0) continue;
            EXPECT_TRUE(wm_.onMessage(m).ok()) << m;
        }
        inbox_.clear();
    }

    server::Simulation sim_;
    WorldModel wm_;
    std::vector<std::string> inbox_;
};

struct DeadReckoningError {
    double worst_m = 0.0;         // own position, after the run
    double worst_body_deg = 0.0;  // own body direction
    double shortest_run_m = 1e9;  // how far the player ran
};

// Each seed starts from another spot and direction, in play_on, localised from 8 cycles of sees.
void localizeAtAStartOfThisSeed(ServerFedWorldModel& s, unsigned seed) {
    char move[96];
    std::snprintf(move, sizeof move, "(move (player TeamL 1) %d %d %d 0 0)",
                  -30 + 2 * static_cast<int>(seed), 15 - 2 * static_cast<int>(seed),
                  37 * static_cast<int>(seed) % 360 - 180);
    s.trainer(move);
    s.trainer("(change_mode play_on)");
    for (int c = 0; c < 8; ++c) s.cycle("(turn_neck 0)", true);
}

// Localised from sees first, then 20 cycles of running (dashes, a 40 degree turn every 7th
// cycle) with no see delivered: the world model's own pose against the server's.
DeadReckoningError runWithoutSees(bool noise, unsigned seeds) {
    DeadReckoningError e;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
        ServerFedWorldModel s(seed, noise);
        localizeAtAStartOfThisSeed(s, seed);
        EXPECT_TRUE(s.wm().self().localized);
        const core::Vec2 start = s.me().body.pos;
        for (int c = 0; c < 20; ++c) s.cycle(c % 7 == 3 ? "(turn 40)" : "(dash 100)", false);
        const core::Vec2 truth = s.me().body.pos;
        e.worst_m = std::max(e.worst_m, (s.wm().self().pos - truth).norm());
        const double body_err = core::normalizeAngle(s.wm().self().body_rad - s.me().body.body);
        e.worst_body_deg = std::max(e.worst_body_deg, std::abs(core::rad2deg(body_err)));
        e.shortest_run_m = std::min(e.shortest_run_m, (truth - start).norm());
    }
    std::printf(
        "dead reckoning over 20 cycles (%s, %u seeds): worst %.3f m, body %.2f deg; "
        "the shortest run %.1f m\n",
        noise ? "noise" : "no noise", seeds, e.worst_m, e.worst_body_deg, e.shortest_run_m);
    return e;
}

// Between sees the own pose comes from the sense_body speed and the commands alone. Without
// noise the error is the sense_body's rounding (speed to 0.01 m/cycle, its direction to a
// degree: up to 0.5 degree off each cycle, about 0.009 m of each metre run) and the last
// see's pose: within 0.25 m after 20 cycles and 15 m of running (measured 0.18 m over 20
// starts), the body within 0.5 degree (0.28).
TEST(worldmodel_SelfTracker, DeadReckoningBetweenSeesFollowsTheServer) {
    const DeadReckoningError e = runWithoutSees(false, 20);
    EXPECT_GT(e.shortest_run_m, 10.0);  // the player really ran
    EXPECT_LT(e.worst_m, 0.25);
    EXPECT_LT(e.worst_body_deg, 0.5);
}

// With the server's noise the turns' noise (+-10 % of each turn, which no sense_body shows)
// turns the reckoned heading too: over 20 seeds within 0.6 m (measured 0.42 m) and 4 degrees
// (measured 2.7); a world model that did not reckon would be 15 m off.
TEST(worldmodel_SelfTracker, DeadReckoningUnderTheServersNoise) {
    const DeadReckoningError e = runWithoutSees(true, 20);
    EXPECT_GT(e.shortest_run_m, 10.0);
    EXPECT_LT(e.worst_m, 0.6);
    EXPECT_LT(e.worst_body_deg, 4.0);
}

// Mean body error right after one large turn, no see delivered: walking (dash 40), then
// `(turn 180)`, which turns 70-90 degrees at that speed, give or take the turn's noise
// (+-10 % of it, uniform).
double bodyErrorAfterAWalkingTurn(unsigned seeds) {
    double sum = 0.0;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
        ServerFedWorldModel s(seed, true);
        localizeAtAStartOfThisSeed(s, seed);
        for (int c = 0; c < 6; ++c) s.cycle("(dash 40)", true);
        s.cycle("(turn 180)", false);
        s.cycle("(turn_neck 0)", false);  // the sense_body after the turn's step
        const double err = core::normalizeAngle(s.wm().self().body_rad - s.me().body.body);
        sum += std::abs(core::rad2deg(err));
    }
    const double mean = sum / seeds;
    std::printf("body after a walking turn (%u seeds): %.2f deg off on average\n", seeds, mean);
    return mean;
}

// The turn leaves the velocity's direction as it was, and sense_body tells that direction
// relative to the head: the world model takes the body from it too. The turn model alone left
// 4.6 degrees on average over these 30 starts; with the speed's direction 1.8.
TEST(worldmodel_SelfTracker, TheBodyAfterATurnComesFromTheSpeedsDirectionToo) {
    EXPECT_LT(bodyErrorAfterAWalkingTurn(30), 2.4);
}

// After a goal the players may be moved anywhere before the kick-off (move commands, the
// referee's placement): when the kick-off is heard the tracks not seen since are lost (their
// position uncertain: pos_sigma_m = kMaxSigma, identified tracks are kept as such) and come
// back with the next see that shows them. We stand at (-12, 0) (outside the centre circle,
// where the kick-off placement leaves us) facing the right goal and see TeamR 1 at (6, 1)
// and TeamR 2 at (1, 12); after the goal we turn the neck to +y (TeamR 2 still in view,
// TeamR 1's spot not) and the trainer moves TeamR 1 away. (The referee's
// message comes after that cycle's sense_body, which has aged every track, and before its
// see: at that moment TeamR 2 counts as unseen too.)
TEST(worldmodel_PlayerTracks, UnseenTracksAreLostAtTheKickOffAfterAGoal) {
    ServerFedWorldModel s(1);
    s.trainer("(move (player TeamL 1) -12 0 0 0 0)");
    s.trainer("(move (player TeamR 1) 6 1 180 0 0)");
    s.trainer("(move (player TeamR 2) 1 12 180 0 0)");
    s.trainer("(change_mode play_on)");
    for (int c = 0; c < 4; ++c) s.cycle("(turn_neck 0)", true);
    const PlayerState* seen = s.wm().opponent(1);
    ASSERT_NE(seen, nullptr);
    ASSERT_LT((seen->pos - core::Vec2(6.0, 1.0)).norm(), 1.0);
    ASSERT_NE(s.wm().opponent(2), nullptr);
    s.trainer("(move (ball) 52 0 0 1.5 0)");  // into the right goal: goal_l_1
    for (int c = 0; c < 5 && s.wm().playMode() != core::PlayMode::AfterGoal_L; ++c)
        s.cycle("(turn_neck 0)", true);
    ASSERT_EQ(s.wm().playMode(), core::PlayMode::AfterGoal_L);
    s.cycle("(turn_neck 90)", true);
    s.trainer("(move (player TeamR 1) 20 -20 180 0 0)");
    double sigma_before = -1.0;
    for (int c = 0; c < 200 && s.wm().playMode() == core::PlayMode::AfterGoal_L; ++c) {
        if (const PlayerState* p = s.wm().opponent(1)) sigma_before = p->pos_sigma_m;
        s.cycle("(turn_neck 0)", true);
    }
    ASSERT_EQ(s.wm().playMode(), core::PlayMode::KickOff_R);
    const PlayerState* moved = s.wm().opponent(1);
    ASSERT_NE(moved, nullptr);  // identified tracks are kept, their position lost
    const double sigma_at_kick_off = moved->pos_sigma_m;
    for (int c = 0; c < 2; ++c) s.cycle("(turn_neck 0)", true);  // the next see (every 2 cycles)
    moved = s.wm().opponent(1);
    const PlayerState* in_view = s.wm().opponent(2);
    ASSERT_NE(moved, nullptr);
    ASSERT_NE(in_view, nullptr);
    std::printf(
        "TeamR 1: sigma %.2f m before the kick-off, %.2f at it, %.2f after the next see; "
        "TeamR 2 (in view) %.2f\n",
        sigma_before, sigma_at_kick_off, moved->pos_sigma_m, in_view->pos_sigma_m);
    EXPECT_GE(sigma_before, 0.0);
    EXPECT_LT(sigma_before, PlayerTracker::kMaxSigma / 2);
    EXPECT_GE(sigma_at_kick_off, PlayerTracker::kMaxSigma);
    EXPECT_GE(moved->pos_sigma_m, PlayerTracker::kMaxSigma);
    EXPECT_LT(in_view->pos_sigma_m, 1.0);
    EXPECT_LT((in_view->pos - core::Vec2(1.0, 12.0)).norm(), 1.0);
}

}  // namespace
}  // namespace fuzzball::wm
