// The game flow around the referee (reference 5.2, 5.3): kick-off with the automatic player
// types at time 0, half time, auto mode (kick-off after kick_off_wait / connect_wait, the end
// game_over_wait cycles after time_over).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <vector>

#include "server/physics/physics.hpp"
#include "server/simulation.hpp"

namespace fuzzball::server {

using core::PlayMode;

void Simulation::assignPlayerTypes() {
    World& w = world_;
    if (w.pp.allow_mult_default_type) return;
    // Goalie first, then by uniform number, each the lowest type the team has not used up
    // (pt_max each); players a coach already substituted keep their type.
    for (Side side : {Side::Left, Side::Right}) {
        std::vector<int> order;
        for (int u = 1; u <= 11; ++u)
            if (w.player(side, u).enabled && w.player(side, u).goalie) order.push_back(u);
        for (int u = 1; u <= 11; ++u)
            if (w.player(side, u).enabled && !w.player(side, u).goalie) order.push_back(u);
        std::vector<int> used(w.types.size(), 0);
        for (int u : order)
            if (w.player(side, u).substituted) ++used[w.player(side, u).type_id];
        for (int u : order) {
            Player& p = w.player(side, u);
            if (p.substituted) continue;
            for (size_t t = 0; t < used.size(); ++t) {
                if (used[t] < w.pp.pt_max) {
                    ++used[t];
                    if (static_cast<int>(t) != p.type_id) {
                        changePlayerType(p, static_cast<int>(t));
                        p.substituted = false;
                    }
                    break;
                }
            }
        }
    }
}

void Simulation::kickOff() {
    World& w = world_;
    const core::ServerParams& sp = w.sp;
    // Keepaway has no kick-offs: straight to play_on (its first play_on resets the field).
    if (sp.keepaway) {
        changePlayMode(PlayMode::PlayOn);
        return;
    }
    const int half = sp.halfTimeCycles(), extra = sp.extraHalfTimeCycles();
    const int normal_time = half * sp.nr_normal_halfs;
    // Only at the start of a half (or with no clock at all).
    const bool at_half_start = sp.half_time <= 0 || (w.time <= normal_time && half > 0 && w.time % half == 0) ||
                               (w.time > normal_time && extra > 0 && (w.time - normal_time) % extra == 0);
    if (!at_half_start) return;
    int t = w.time, length = half;
    if (t > normal_time) {
        t -= normal_time;
        length = extra;
    }
    const bool left = length <= 0 || (t / length) % 2 == 0;
    if (sp.nr_normal_halfs >= 0 && w.time < normal_time) recoverAll(true);
    placeLooseBall(left ? Side::Left : Side::Right, core::Vec2::Zero());
    if (left && w.time == 0) assignPlayerTypes();
    if (auto log = spdlog::get("server")) log->info("Kick-off at time {}", w.time);
    changePlayMode(left ? PlayMode::KickOff_L : PlayMode::KickOff_R);
}

void Simulation::callHalfTime(Side kick_off_side, int half_count) {
    World& w = world_;
    const core::ServerParams& sp = w.sp;
    placeLooseBall(kick_off_side, core::Vec2::Zero());
    changePlayMode(PlayMode::BeforeKickOff);
    if (half_count < sp.nr_normal_halfs) {
        w.time = sp.halfTimeCycles() * half_count;
    } else {
        w.time = sp.halfTimeCycles() * sp.nr_normal_halfs +
                 sp.extraHalfTimeCycles() * (half_count - sp.nr_normal_halfs);
    }
    // Extra time starts with the stamina capacity restored, nothing else.
    if (half_count == sp.nr_normal_halfs) recoverAll(false);
    // The teams change ends, the wind does not (rcssserver's Weather::halfTime).
    w.wind.vector = -w.wind.vector;
    placePlayersInTheirField(*this);
}

void Simulation::checkAutoMode() {
    World& w = world_;
    const core::ServerParams& sp = w.sp;
    if (!sp.auto_mode) return;
    auto log = spdlog::get("server");
    const int maximum_time = sp.halfTimeCycles() * sp.nr_normal_halfs +
                             sp.extraHalfTimeCycles() * sp.nr_extra_halfs;
    if (w.mode == PlayMode::BeforeKickOff && w.time < maximum_time) {
        if (connectedPlayers() == 22 || w.time > 0) {
            if (kick_off_wait_ == sp.kick_off_wait && log) log->info("Waiting to kick off");
            if (kick_off_wait_ > 0) --kick_off_wait_;
        } else {
            if (connect_wait_ == sp.connect_wait && log) log->info("Waiting for players to connect");
            if (connect_wait_ > 0) --connect_wait_;
        }
        if (kick_off_wait_ <= 0 || connect_wait_ <= 0) kickOff();
    } else {
        kick_off_wait_ = std::max(0, sp.kick_off_wait);
        connect_wait_ = std::max(0, sp.connect_wait);
    }
    if (w.mode == PlayMode::TimeOver) {
        if (game_over_wait_ == sp.game_over_wait && log) log->info("Waiting after end of match");
        if (game_over_wait_ > 0) --game_over_wait_;
        if (game_over_wait_ <= 0 && !game_over_) {
            game_over_ = true;
            if (log) log->info("Game Over. Exiting...");
        }
    } else {
        game_over_wait_ = sp.game_over_wait;
    }
}

}  // namespace fuzzball::server
