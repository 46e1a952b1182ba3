// See keepaway_rule.hpp.
#include "server/referee/keepaway_rule.hpp"

#include <cmath>
#include <random>

#include "server/physics/random.hpp"

namespace fuzzball::server {

using core::PlayMode;

using physics::uniform;

core::Vec2 keepawaySpot(const World& w, Side side, int corner, physics::Rng& rng) {
    const double hl = w.sp.keepaway_length * 0.5, hw = w.sp.keepaway_width * 0.5;
    if (side == Side::Right) {
        const double x = -hl + uniform(rng, 0.0, 3.0);
        return core::Vec2(x, hw - uniform(rng, 0.0, 3.0));
    }
    switch (corner) {
        case 0: {
            const double x = -hl + uniform(rng, 0.0, 3.0);
            return core::Vec2(x, -hw + uniform(rng, 0.0, 3.0));
        }
        case 1: {
            const double x = hl - uniform(rng, 0.0, 3.0);
            return core::Vec2(x, -hw + uniform(rng, 0.0, 3.0));
        }
        case 2: {
            const double x = hl - uniform(rng, 0.0, 3.0);
            return core::Vec2(x, hw - uniform(rng, 0.0, 3.0));
        }
        default: {
            const double x = uniform(rng, -1.0, 1.0);
            return core::Vec2(x, uniform(rng, -1.0, 1.0));
        }
    }
}

bool KeepawayRule::ballInArea(const World& w) const {
    const core::Vec2& b = w.ball.pos;
    return std::abs(b.x()) < w.sp.keepaway_length * 0.5 && std::abs(b.y()) < w.sp.keepaway_width * 0.5;
}

void KeepawayRule::countPossession(const World& w) {
    const double reach = w.sp.kickableArea();
    bool keeper = false;
    for (const Player& p : w.players) {
        if (!p.enabled || (p.body.pos - w.ball.pos).squaredNorm() >= reach * reach) continue;
        if (p.side == Side::Right) {
            ++take_time_;  // a taker at the ball: whoever else is there
            return;
        }
        keeper = true;
    }
    if (keeper) take_time_ = 0;
}

void KeepawayRule::resetField(GameControl& g) {
    const World& w = g.world();
    physics::Rng rng = w.noise(Noise::Placement, -1, episode_);
    int corner = keepers_ > 0 ? std::uniform_int_distribution<int>(0, keepers_ - 1)(rng) : 0;
    const auto given = w.keepaway_spots.find(w.time);
    for (const Player& p : w.players) {
        if (!p.enabled) continue;
        core::Vec2 spot = keepawaySpot(w, p.side, corner, rng);
        if (p.side == Side::Left && keepers_ > 0) corner = (corner + 1) % keepers_;
        if (given != w.keepaway_spots.end()) {
            const auto it = given->second.find(World::index(p.side, p.unum));
            if (it != given->second.end()) spot = it->second;
        }
        g.placePlayerAtRest(World::index(p.side, p.unum), spot);
    }
    const double hl = w.sp.keepaway_length * 0.5, hw = w.sp.keepaway_width * 0.5;
    g.placeBall(Side::Neutral, core::Vec2(-hl + 4.0, -hw + 4.0));
    g.recoverAll(true);
    take_time_ = 0;
}

void KeepawayRule::endEpisode(GameControl& g) {
    g.refereeSay("training Keepaway 1");
    ++episode_;
    resetField(g);
}

void KeepawayRule::analyse(GameControl& g, RefereeMemory&) {
    const World& w = g.world();
    // keepaway_start (a wall-clock wait before play_on) is not followed: see docs/server.md.
    if (!w.sp.keepaway || w.mode != PlayMode::PlayOn) return;
    if (!ballInArea(w) || take_time_ >= kTurnoverTime) {
        endEpisode(g);
        return;
    }
    countPossession(w);
}

void KeepawayRule::playModeChanged(GameControl& g, RefereeMemory&, PlayMode mode) {
    const World& w = g.world();
    if (!w.sp.keepaway || mode != PlayMode::PlayOn || episode_ != 0) return;
    episode_ = 1;
    keepers_ = 0;
    for (const Player& p : w.players)
        if (p.enabled && p.side == Side::Left) ++keepers_;
    resetField(g);
}

}  // namespace fuzzball::server
