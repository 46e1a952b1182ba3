// See intercept_table.hpp.
#include "worldmodel/intercept_table.hpp"

#include <algorithm>

namespace fuzzball::wm {

namespace {

double controlRadius(const core::PlayerType& t, const core::ServerParams& sp, bool goalie) {
    const double kick = t.kickableArea(sp);
    return goalie ? std::max(kick, sp.catchable_area_l * t.catchable_area_l_stretch) : kick;
}

// Rows for one side; returns the index of the fastest (-1: none) and its cycles.
void fillSide(const InterceptInputs& in, const std::vector<PlayerState>& players, bool ours,
              std::vector<PlayerIntercept>& rows, int& fastest, int& fastest_cycles) {
    for (size_t i = 0; i < players.size(); ++i) {
        const PlayerState& p = players[i];
        const core::PlayerType& t = in.type_of(p.type_id);
        InterceptQuery q;
        q.pos = p.pos;
        q.vel = p.vel_known ? p.vel : Vec2::Zero();
        if (!ours && p.age_cycles <= 2) q.body_rad = p.body_rad;
        q.effort = t.effort_max;
        q.control_radius = controlRadius(t, *in.sp, p.goalie) +
                           (ours ? -in.own_reach_margin_m
                                 : in.opponent_reach_per_age_m * std::min(p.age_cycles, 10));
        const InterceptResult r =
            interceptCycles(q, t, *in.sp, in.ball_pos, in.ball_vel, in.max_cycles);
        rows.push_back({static_cast<int>(i), p.unum, p.goalie, r.cycles, r.point});
        if (r.cycles >= 0 && (fastest_cycles < 0 || r.cycles < fastest_cycles)) {
            fastest_cycles = r.cycles;
            fastest = static_cast<int>(i);
        }
    }
}

}  // namespace

InterceptTable buildInterceptTable(const InterceptInputs& in) {
    InterceptTable table;
    if (in.self && in.self_type) {
        InterceptQuery q;
        q.pos = in.self->pos;
        q.vel = in.self->vel;
        q.body_rad = in.self->body_rad;
        q.effort = in.self->effort;
        q.control_radius = controlRadius(*in.self_type, *in.sp, in.self->goalie) - in.own_reach_margin_m;
        const InterceptResult r =
            interceptCycles(q, *in.self_type, *in.sp, in.ball_pos, in.ball_vel, in.max_cycles);
        table.self_cycles = r.cycles;
        table.self_point = r.point;
        q.body_rad.reset();
        table.self_cycles_unturned =
            interceptCycles(q, *in.self_type, *in.sp, in.ball_pos, in.ball_vel, in.max_cycles).cycles;
    }
    if (in.teammates)
        fillSide(in, *in.teammates, true, table.teammates, table.fastest_teammate,
                 table.fastest_teammate_cycles);
    if (in.opponents)
        fillSide(in, *in.opponents, false, table.opponents, table.fastest_opponent,
                 table.fastest_opponent_cycles);
    return table;
}

}  // namespace fuzzball::wm
