// A tiny stepped world for skill tests: one or more players and the ball moved by the
// server's own physics functions (server/physics), in rcssserver's step order. The skills see
// a perfect WorldView built from the bodies (world-model accuracy is tested elsewhere).
#pragma once

#include <random>
#include <variant>
#include <vector>

#include "core/params.hpp"
#include "server/physics/physics.hpp"
#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::test {

namespace phys = server::physics;

class PhysicsHarness {
public:
    explicit PhysicsHarness(bool noise, unsigned seed = 1) : rng_(seed) {
        if (!noise) {
            sp.ball_rand = 0.0;
            sp.player_rand = 0.0;
            sp.kick_rand = 0.0;
        }
        type = core::defaultPlayerType(sp);
        if (!noise) type.kick_rand = 0.0;
        opp_type = type;
    }

    // Adds a player (index 0 is the one under test); opponents are on the right.
    server::PlayerBody& addPlayer(const core::Vec2& pos, double body_rad, bool opponent = false) {
        server::PlayerBody p;
        p.type = opponent ? &opp_type : &type;
        p.side = opponent ? server::Side::Right : server::Side::Left;
        p.pos = pos;
        p.body = p.body_pending = body_rad;
        players_.push_back(p);
        return players_.back();
    }
    server::PlayerBody& player(size_t i = 0) { return players_.at(i); }
    server::BallBody ball;

    // The perfect view of player i (team frame = global for the left side).
    skills::WorldView view(size_t i = 0) const {
        skills::WorldView w;
        w.sp = &sp;
        w.self_type = players_[i].type;
        w.time = time_;
        w.mode = core::PlayMode::PlayOn;
        w.unum = static_cast<int>(i) + 1;
        const server::PlayerBody& me = players_[i];
        w.self.pos = me.pos;
        w.self.vel = me.vel;
        w.self.body_rad = me.body;
        w.self.neck_rad = me.neck;
        w.self.stamina = me.stamina;
        w.self.effort = me.effort;
        w.self.recovery = me.recovery;
        w.self.localized = true;
        w.self.pos_sigma_m = 0.0;
        w.ball.pos = ball.pos;
        w.ball.vel = ball.vel;
        w.ball.known = true;
        w.ball.pos_age_cycles = 0;
        w.ball.vel_age_cycles = 0;
        w.ball.pos_sigma_m = 0.0;
        for (size_t j = 0; j < players_.size(); ++j) {
            if (j == i) continue;
            wm::PlayerState s;
            s.side = players_[j].side;
            s.unum = static_cast<int>(j) + 1;
            s.pos = players_[j].pos;
            s.vel = players_[j].vel;
            s.vel_known = true;
            s.body_rad = players_[j].body;
            s.pos_sigma_m = 0.0;
            s.age_cycles = 0;
            (players_[j].side == players_[i].side ? w.teammates : w.opponents).push_back(s);
        }
        return w;
    }

    // Applies a body command of player i (as the server does when it parses it).
    void command(const skills::BodyCommand& c, size_t i = 0) {
        server::PlayerBody& p = players_.at(i);
        if (const auto* d = std::get_if<core::cmd::Dash>(&c)) {
            phys::setDash(p, sp, d->power, d->dir.value_or(0.0));
        } else if (const auto* t = std::get_if<core::cmd::Turn>(&c)) {
            phys::turn(p, sp, t->moment, rng_);
        } else if (const auto* k = std::get_if<core::cmd::Kick>(&c)) {
            if (phys::kick(p, ball, sp, k->power, k->dir, rng_) == phys::KickOutcome::Kicked)
                ++kicks;
            else
                ++kick_faults;
        } else if (const auto* t = std::get_if<core::cmd::Tackle>(&c)) {
            if (phys::tackle(p, ball, sp, t->power_or_dir, t->foul.value_or(false), true, rng_).success)
                ++tackles;
        }
    }
    void neck(const core::cmd::TurnNeck& n, size_t i = 0) {
        phys::turnNeck(players_.at(i), sp, n.moment);
    }

    // One simulation step: legs, movement, collisions, stamina.
    void step() {
        for (auto& p : players_) phys::applyLegs(p, sp, rng_);
        for (auto& p : players_) {
            bool post = false;
            phys::movePlayer(p, sp, rng_, &post);
        }
        phys::moveBall(ball, sp, rng_);
        std::vector<server::PlayerBody*> ptrs;
        for (auto& p : players_) ptrs.push_back(&p);
        std::vector<phys::CollisionFlags> flags(players_.size());
        std::vector<int> touched;
        phys::resolveCollisions(ptrs, ball, sp, true, nullptr, rng_, &flags, &touched);
        last_ball_collision = false;
        for (const auto& f : flags) last_ball_collision = last_ball_collision || f.ball;
        if (last_ball_collision) ++ball_collisions;
        for (auto& p : players_) phys::updateStamina(p, sp);
        ++time_;
    }

    int time() const { return time_; }

    core::ServerParams sp;
    core::PlayerType type;
    core::PlayerType opp_type;
    int kicks = 0;
    int kick_faults = 0;
    int tackles = 0;  // successful ones
    int ball_collisions = 0;
    bool last_ball_collision = false;

private:
    phys::Rng rng_;  // the server's generator type
    std::vector<server::PlayerBody> players_;
    int time_ = 0;
};

}  // namespace fuzzball::test
