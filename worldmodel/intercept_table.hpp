// The intercept table: for one ball (the current one, or a kick under consideration), the
// cycles each player needs to have it within reach and where, from wm::interceptCycles with
// each player's own type where known. Built once a cycle for the current ball by the agent
// (skills::WorldView::intercepts()); roles, passing, dribbling, defence and the goalie read it.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "core/params.hpp"
#include "worldmodel/intercept.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

struct PlayerIntercept {
    int index = -1;     // into the teammates / opponents the table was built from
    int unum = 0;
    bool goalie = false;
    int cycles = -1;    // -1: not within the horizon
    Vec2 point = Vec2::Zero();
};

struct InterceptTable {
    static constexpr int kNever = 1000;  // cycles() of a player who does not get there
    int self_cycles = -1;
    Vec2 self_point = Vec2::Zero();
    // Self as the teammates' tables see us (body direction unknown to them: no turns), to
    // compare with the teammates' rows on equal terms.
    int self_cycles_unturned = -1;
    // Same order as the input, self excluded; teammates without turns (as self_cycles_unturned).
    std::vector<PlayerIntercept> teammates;
    std::vector<PlayerIntercept> opponents;
    int fastest_teammate_cycles = -1;  // excluding self; -1: none gets there
    int fastest_opponent_cycles = -1;
    int fastest_teammate = -1;  // index into teammates, -1: none
    int fastest_opponent = -1;

    // -1 read as "never" for comparisons.
    static int cycles(int c) { return c < 0 ? kNever : c; }
    int selfCycles() const { return cycles(self_cycles); }
    int teammateCycles() const { return cycles(fastest_teammate_cycles); }
    int opponentCycles() const { return cycles(fastest_opponent_cycles); }
    // Our team (self included) gets there before any opponent, by more than `margin` cycles.
    bool oursFirst(int margin = 0) const {
        return std::min(selfCycles(), teammateCycles()) + margin < opponentCycles();
    }
};

struct InterceptInputs {
    const core::ServerParams* sp = nullptr;
    Vec2 ball_pos = Vec2::Zero();
    Vec2 ball_vel = Vec2::Zero();
    const SelfState* self = nullptr;               // null: no self row
    const core::PlayerType* self_type = nullptr;
    const std::vector<PlayerState>* teammates = nullptr;
    const std::vector<PlayerState>* opponents = nullptr;
    std::function<const core::PlayerType&(int type_id)> type_of;  // -1: unknown type
    // Our players aim this far inside their kickable area (noise); opponents get all of it.
    double own_reach_margin_m = 0.2;
    // An opponent not seen for n cycles may have come nearer: his reach grows by this much
    // a cycle of age (at most 10 cycles' worth).
    double opponent_reach_per_age_m = 0.0;
    int max_cycles = 60;
};

InterceptTable buildInterceptTable(const InterceptInputs& in);

}  // namespace fuzzball::wm
