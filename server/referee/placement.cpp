// Referee placement helpers: clearing players from the ball, drop-ball spot, field limits.
#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "server/referee/referee.hpp"

namespace fuzzball::server {

namespace f = core::field;

void clearPlayersFromPoint(World& w, int side, const core::Vec2& center, double radius,
                           bool keep_on_goal_line) {
    for (Player& p : w.players) {
        if (!p.enabled || (side != 0 && p.side != side)) continue;
        if (w.ball_holder >= 0 && &w.players[w.ball_holder] == &p) continue;
        const double r = radius + p.body.type->player_size;
        core::Vec2 rel = p.body.pos - center;
        const double d = rel.norm();
        if (d >= r) continue;
        if (keep_on_goal_line && std::abs(p.body.pos.x()) >= f::kHalfLength) continue;
        const double dir = d < core::kEps ? std::uniform_real_distribution<double>(
                                                -core::kPi, core::kPi)(w.rng)
                                          : core::angleOf(rel);
        core::Vec2 np = center + core::polar(r, dir);
        if (keep_on_goal_line) {
            np.x() = std::clamp(np.x(), -f::kHalfLength, f::kHalfLength);
        }
        p.body.pos = np;
    }
}

bool inPenaltyArea(int side, const core::Vec2& pos, double margin) {
    const double x_edge = f::kHalfLength - f::kPenaltyAreaLength;
    const double hw = f::kPenaltyAreaHalfWidth + margin;
    if (std::abs(pos.y()) > hw) return false;
    if (side > 0) return pos.x() < -x_edge + margin && pos.x() > -f::kHalfLength - margin;
    return pos.x() > x_edge - margin && pos.x() < f::kHalfLength + margin;
}

core::Vec2 dropBallPosition(const core::Vec2& ball) {
    core::Vec2 b = ball;
    const double x_edge = f::kHalfLength - f::kPenaltyAreaLength;
    if (std::abs(b.y()) <= f::kPenaltyAreaHalfWidth) {
        if (b.x() < -x_edge) b.x() = -x_edge;
        if (b.x() > x_edge) b.x() = x_edge;
    }
    b.x() = std::clamp(b.x(), -f::kHalfLength, f::kHalfLength);
    b.y() = std::clamp(b.y(), -f::kHalfWidth, f::kHalfWidth);
    return b;
}

void placePlayersInField(World& w) {
    const double mx = f::kHalfLength + f::kMargin, my = f::kHalfWidth + f::kMargin;
    for (Player& p : w.players) {
        if (!p.enabled) continue;
        p.body.pos.x() = std::clamp(p.body.pos.x(), -mx, mx);
        p.body.pos.y() = std::clamp(p.body.pos.y(), -my, my);
    }
}

}  // namespace fuzzball::server
