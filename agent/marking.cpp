// See marking.hpp.
#include "agent/marking.hpp"

#include <algorithm>
#include <vector>

#include "agent/formation.hpp"

namespace fuzzball::agent {

using core::Vec2;

namespace {

struct Marker {
    int unum = 0;
    Vec2 pos{0.0, 0.0};
    bool free = true;
};

// Our field players who may mark: self and the teammates seen recently, less the teammate
// who reaches the ball first (and before self): he goes for it.
std::vector<Marker> markers(const Formation& f, const skills::WorldView& w) {
    std::vector<Marker> out{{w.unum, w.self.pos, true}};
    const wm::InterceptTable& table = w.intercepts();
    int chaser = -1;
    if (table.fastest_teammate >= 0 &&
        table.teammateCycles() < wm::InterceptTable::cycles(table.self_cycles_unturned))
        chaser = table.fastest_teammate;
    for (size_t i = 0; i < w.teammates.size(); ++i) {
        const wm::PlayerState& t = w.teammates[i];
        if (t.goalie || t.unum < 2 || t.age_cycles > f.cover_max_age_cycles) continue;
        if (static_cast<int>(i) == chaser) continue;
        out.push_back({t.unum, t.pos, true});
    }
    return out;
}

bool inGrownZone(const Formation& f, int unum, const Vec2& p) {
    Zone z = f.slot(unum).zone;
    z.half_length += f.mark_zone_margin_m;
    z.half_width += f.mark_zone_margin_m;
    return z.contains(p);
}

}  // namespace

std::optional<size_t> assignedMark(const Formation& f, const skills::WorldView& w) {
    std::vector<size_t> order;
    for (size_t i = 0; i < w.opponents.size(); ++i) {
        const wm::PlayerState& o = w.opponents[i];
        if (o.goalie || o.age_cycles > f.cover_max_age_cycles) continue;
        order.push_back(i);
    }
    const Vec2 goal = skills::WorldView::ourGoal();
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return (w.opponents[a].pos - goal).norm() < (w.opponents[b].pos - goal).norm();
    });
    std::vector<Marker> ms = markers(f, w);
    for (size_t oi : order) {
        const Vec2 opp = w.opponents[oi].pos;
        Marker* best = nullptr;
        for (Marker& m : ms) {
            if (!m.free || !inGrownZone(f, m.unum, opp)) continue;
            // Ties (equal distance) go to the lower uniform number: every view agrees.
            if (!best || (m.pos - opp).norm() < (best->pos - opp).norm() - 1e-9 ||
                ((m.pos - opp).norm() <= (best->pos - opp).norm() + 1e-9 && m.unum < best->unum))
                best = &m;
        }
        if (!best) continue;
        best->free = false;
        if (best->unum == w.unum) return oi;
    }
    return std::nullopt;
}

Vec2 markPoint(const Formation& f, const Vec2& opp, const Vec2& ball) {
    const Vec2 to_goal = (skills::WorldView::ourGoal() - opp).normalized();
    const Vec2 ball_rel = ball - opp;
    const Vec2 to_ball = ball_rel.norm() > 1e-6 ? Vec2(ball_rel.normalized()) : to_goal;
    Vec2 dir = to_goal * (1.0 - f.mark_ball_side_share) + to_ball * f.mark_ball_side_share;
    if (dir.norm() < 1e-6) dir = to_goal;
    return opp + dir.normalized() * f.cover_distance_m;
}

Vec2 keepSpacing(const Formation& f, const skills::WorldView& w, const Vec2& p) {
    Vec2 out = p;
    for (const wm::PlayerState& t : w.teammates) {
        if (t.age_cycles > f.cover_max_age_cycles) continue;
        const Vec2 rel = out - t.pos;
        const double d = rel.norm();
        // The teammate is on the spot already (nearer than we are): we step aside.
        if (d >= f.spacing_m || (w.self.pos - p).norm() < d) continue;
        const Vec2 away = d > 1e-6 ? Vec2(rel / d) : Vec2(0.0, t.unum < w.unum ? 1.0 : -1.0);
        out = t.pos + away * f.spacing_m;
    }
    return out;
}

}  // namespace fuzzball::agent
