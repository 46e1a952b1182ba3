// Simulation::step: one simulation cycle in rcssserver's order (reference 4.1).
#include <algorithm>

#include "core/field.hpp"
#include "core/geometry.hpp"
#include "server/log/rcg_writer.hpp"
#include "server/physics/physics.hpp"
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;

namespace {

// Players never leave the pitch plus its 5 m margin (stamina_long: y stops at -39).
void keepInPitchArea(core::Vec2& pos) {
    namespace f = core::field;
    const double mx = f::kHalfLength + f::kMargin, my = f::kHalfWidth + f::kMargin;
    pos.x() = std::clamp(pos.x(), -mx, mx);
    pos.y() = std::clamp(pos.y(), -my, my);
}

}  // namespace

// rcssserver's Stadium::collisions: after the movement of a step, and at once after a trainer's
// or a player's move (so a player put onto another pushes both apart).
void Simulation::resolveAllCollisions(const PlayerBody* holder, int mover, int sub) {
    World& w = world_;
    std::vector<PlayerBody*> bodies;
    std::vector<int> indices;
    for (size_t i = 0; i < w.players.size(); ++i) {
        if (!w.players[i].enabled) continue;
        bodies.push_back(&w.players[i].body);
        indices.push_back(static_cast<int>(i));
    }
    std::vector<physics::CollisionFlags> flags(bodies.size());
    physics::Rng rng = w.noise(Noise::Collisions, mover, sub);
    // The referee hears every touch as it is found; a stopped game pushes players off the ball.
    auto touched = [&](int k) {
        referee_.ballTouched(*this, w.players[indices[k]]);
        return w.mode == PlayMode::PlayOn;
    };
    physics::resolveCollisions(bodies, w.ball, w.sp, w.mode == PlayMode::PlayOn, holder, rng, &flags,
                               nullptr, touched);
    for (size_t k = 0; k < flags.size(); ++k) {
        Player& p = w.players[indices[k]];
        if (flags[k].ball) p.collided_ball = true;
        if (flags[k].player) p.collided_player = true;
    }
}

void Simulation::step() {
    releaseHeld();  // the think phase is over
    World& w = world_;
    const core::ServerParams& sp = w.sp;
    ++w.steps;
    w.trainer_moves = 0;
    for (Player& p : w.players) p.shown_state = 0;

    // 1. dash effects, per-cycle command slots, arm ageing
    for (Player& p : w.players) {
        if (!p.enabled) continue;
        p.dashed = p.body.left_leg.active || p.body.right_leg.active;
        physics::Rng rng = w.noise(Noise::Legs, World::index(p.side, p.unum));
        physics::applyLegs(p.body, sp, rng);
        if (p.tackle_cycles > 0) --p.tackle_cycles;
        if (p.foul_cycles > 0) --p.foul_cycles;
        p.slots.newCycle(p.tackle_cycles > 0 || p.foul_cycles > 0);
        if (p.arm_movable > 0) --p.arm_movable;
        if (p.arm_expires > 0 && --p.arm_expires == 0) p.arm_pointing = false;
    }

    deliverCoachMessages();

    // 3. movement by play mode
    auto moveAll = [&]() {
        physics::Rng ball_rng = w.noise(Noise::MoveBall);
        physics::moveBall(w.ball, sp, w.wind, ball_rng);
        for (Player& p : w.players) {
            if (!p.enabled) continue;
            bool post = false;
            physics::Rng rng = w.noise(Noise::MovePlayer, World::index(p.side, p.unum));
            physics::movePlayer(p.body, sp, w.wind, rng, &post);
            if (post) p.collided_post = true;
            keepInPitchArea(p.body.pos);
        }
        resolveAllCollisions(ballHolder());
        if (w.ball_holder >= 0) {
            physics::placeHeldBall(w.players[w.ball_holder].body, w.ball, sp);
            w.ball.vel = core::Vec2::Zero();
        }
    };

    if (w.mode == PlayMode::BeforeKickOff) {
        for (Player& p : w.players)
            if (p.enabled) physics::freezePlayer(p.body);
        referee_.analyse(*this);
        ++w.stoppage;
    } else if (w.mode == PlayMode::TimeOver) {
        ++w.stoppage;
    } else if (isStoppedMode(w.mode)) {
        moveAll();
        ++w.stoppage;
        referee_.analyse(*this);
        if (!isStoppedMode(w.mode)) {
            ++w.time;
            w.stoppage = 0;
        }
    } else {
        moveAll();
        ++w.time;
        w.stoppage = 0;
        referee_.analyse(*this);
    }
    if (classic_see_phase_ >= 0 && !game_started_ && w.time > 0) {
        game_started_ = true;
        visual_clock_.pin(w.steps, classic_see_phase_);
    }

    // 4. stamina and bans
    for (Player& p : w.players) {
        if (!p.enabled) continue;
        physics::updateStamina(p.body, sp);
        if (p.catch_ban > 0) --p.catch_ban;
    }
    awardFreeformSays();

    // 5. game log
    if (rcg_) rcg_->writeCycle(w);
    sendMonitors();

    checkAutoMode();
}

}  // namespace fuzzball::server
