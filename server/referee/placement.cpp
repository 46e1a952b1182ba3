// Referee placement helpers: clearing players from the ball, drop-ball and free-kick spots,
// players back into their own half, field limits.
#include <algorithm>
#include <cmath>

#include "core/field.hpp"
#include "core/play_mode.hpp"
#include "server/referee/referee.hpp"

namespace fuzzball::server {

namespace f = core::field;
using core::PlayMode;

namespace {

constexpr double kEdgeEps = 1.0e-5;  // players end just outside the cleared circle

// The point of the circle (center, r) nearest to `p` (rcssserver's CArea::nearestEdge: the
// offset scaled to r, so a player straight beside the centre keeps his coordinate exactly; at
// the centre itself the direction (1, 1)).
core::Vec2 nearestOnCircle(const core::Vec2& center, double r, const core::Vec2& p) {
    core::Vec2 rel = p - center;
    if (rel.x() == 0.0 && rel.y() == 0.0) rel = core::Vec2(1.0e-10, 1.0e-10);
    return center + rel * (r / std::max(rel.norm(), 1.0e-10));
}

}  // namespace

void placePlayersAfterOffside(GameControl& g, Side offender, const core::Vec2& offside_pos) {
    const World& w = g.world();
    constexpr double kSpotRadius = 2.5;  // fixed in rcssserver 19, not offside_active_area_size
    // The offenders' side of the offside line, the pitch's width (rcssserver's RArea with its
    // own rounding of centre and size).
    const double cx = -sign(offender) * f::kLength / 4.0 + offside_pos.x() / 2.0;
    const double sx = f::kHalfLength + sign(offender) * offside_pos.x();
    const double left = cx - sx * 0.5, right = cx + sx * 0.5;
    for (const Player& p : w.players) {
        if (!p.enabled || p.side != offender) continue;
        core::Vec2 pos = p.body.pos;
        const bool near_spot = (pos - offside_pos).norm() <= kSpotRadius;
        if (near_spot) pos = nearestOnCircle(offside_pos, kSpotRadius, pos);
        const bool inside = pos.x() >= left && pos.x() <= right && pos.y() >= -f::kHalfWidth &&
                            pos.y() <= f::kHalfWidth;
        if (!inside) {
            const double edge = std::abs(pos.x() - left) < std::abs(pos.x() - right) ? left : right;
            pos = core::Vec2(edge - sign(offender) * w.sp.offside_kick_margin,
                             std::clamp(pos.y(), -f::kHalfWidth, f::kHalfWidth));
        }
        if (near_spot || !inside) g.movePlayer(World::index(p.side, p.unum), pos);
    }
}

void clearPlayersFromBall(GameControl& g, Side side) {
    const World& w = g.world();
    const PlayMode pm = w.mode;
    const core::Vec2 ball = w.ball.pos;
    const bool back_pass = pm == PlayMode::BackPass_L || pm == PlayMode::BackPass_R;
    const bool illegal = pm == PlayMode::IllegalDefense_L || pm == PlayMode::IllegalDefense_R;
    const bool foul_l = pm == PlayMode::FoulCharge_L || pm == PlayMode::FoulPush_L;
    const bool foul_r = pm == PlayMode::FoulCharge_R || pm == PlayMode::FoulPush_R;
    const bool small = back_pass || illegal || (foul_l && inPenaltyArea(Side::Left, ball, w.sp.ball_size)) ||
                       (foul_r && inPenaltyArea(Side::Right, ball, w.sp.ball_size));
    const double clear = small ? f::kGoalAreaLength : f::kCenterCircleRadius;
    const bool indirect = back_pass || foul_l || foul_r || pm == PlayMode::IndFreeKick_L ||
                          pm == PlayMode::IndFreeKick_R;
    const double max_x = f::kHalfLength + f::kMargin, max_y = f::kHalfWidth + f::kMargin;
    const bool ball_at_corner =
        std::abs(ball.x()) > max_x - clear && std::abs(ball.y()) > max_y - clear;
    auto mirror = [&](const core::Vec2& p) { return core::Vec2(2.0 * ball - p); };

    for (int loop = 0; loop < 10; ++loop) {
        bool moved = false;
        for (const Player& p : w.players) {
            if (!p.enabled || (side != Side::Neutral && p.side != side)) continue;
            if (indirect && std::abs(p.body.pos.x()) >= f::kHalfLength) continue;
            const double r = clear + p.body.type->player_size;
            if ((p.body.pos - ball).norm() >= r) continue;
            core::Vec2 np = nearestOnCircle(ball, r + kEdgeEps, p.body.pos);
            if (ball_at_corner && std::abs(np.x()) > f::kHalfLength && std::abs(np.y()) > f::kHalfWidth)
                np = mirror(np);
            if (indirect && std::abs(np.x()) > f::kHalfLength) {
                const double tangent = (np.y() - ball.y()) / (np.x() - ball.x());
                np.x() = np.x() > 0.0 ? f::kHalfLength : -f::kHalfLength;
                np.y() = ball.y() + tangent * (np.x() - ball.x());
            }
            if (std::abs(np.x()) > max_x) {
                const double theta = std::acos(std::clamp((max_x - std::abs(ball.x())) / r, -1.0, 1.0));
                const double dy = std::abs(r * std::sin(theta));
                np.x() = np.x() < 0.0 ? -max_x : max_x;
                np.y() = ball.y() + (np.y() < ball.y() ? -dy - kEdgeEps : dy + kEdgeEps);
            }
            if (std::abs(np.y()) > max_y) {
                const double theta = std::acos(std::clamp((max_y - std::abs(ball.y())) / r, -1.0, 1.0));
                const double dx = std::abs(r * std::sin(theta));
                np.x() = ball.x() + (np.x() < ball.x() ? -dx - kEdgeEps : dx + kEdgeEps);
                np.y() = np.y() < 0.0 ? -max_y : max_y;
            }
            if (std::abs(np.x()) > max_x || std::abs(np.y()) > max_y) np = mirror(np);
            g.placePlayerAtRest(World::index(p.side, p.unum), np);
            moved = true;
        }
        if (!moved) break;
    }
}

void placePlayersInTheirField(GameControl& g) {
    const World& w = g.world();
    const bool kick_off = w.mode == PlayMode::KickOff_L || w.mode == PlayMode::KickOff_R;
    const bool kick_off_offside = w.sp.forbid_kick_off_offside && kick_off;
    std::uniform_real_distribution<double> half_x(0.0, f::kHalfLength);
    std::uniform_real_distribution<double> any_y(-f::kHalfWidth, f::kHalfWidth);
    physics::Rng rng = w.noise(Noise::Placement);
    for (const Player& p : w.players) {
        if (!p.enabled) continue;
        const double size = p.body.type->player_size;
        core::Vec2 pos = p.body.pos;
        const bool in_opponent_half = sign(p.side) * pos.x() > 0.0;
        if (in_opponent_half) {
            if (kick_off_offside) {
                pos.x() = -sign(p.side) * size;
            } else {
                const double x = half_x(rng);
                const double y = any_y(rng);
                pos = core::Vec2(-sign(p.side) * x, y);
            }
        }
        const double r = f::kCenterCircleRadius + size;
        const bool in_circle = p.side != w.kick_off_side && pos.norm() < r;
        if (in_circle) pos = nearestOnCircle(core::Vec2::Zero(), r, pos);
        if (in_opponent_half || in_circle) g.movePlayer(World::index(p.side, p.unum), pos);
    }
}

bool inPenaltyArea(Side side, const core::Vec2& pos, double margin) {
    const double x_edge = f::kHalfLength - f::kPenaltyAreaLength;
    const double hw = f::kPenaltyAreaHalfWidth + margin;
    if (std::abs(pos.y()) > hw) return false;
    if (side == Side::Left) return pos.x() < -x_edge + margin && pos.x() > -f::kHalfLength - margin;
    if (side == Side::Right) return pos.x() > x_edge - margin && pos.x() < f::kHalfLength + margin;
    return inPenaltyArea(Side::Left, pos, margin) || inPenaltyArea(Side::Right, pos, margin);
}

core::Vec2 truncateToPitch(const core::Vec2& pos) {
    return {std::clamp(pos.x(), -f::kHalfLength, f::kHalfLength),
            std::clamp(pos.y(), -f::kHalfWidth, f::kHalfWidth)};
}

core::Vec2 moveOutOfPenaltyArea(Side side, const core::Vec2& pos) {
    core::Vec2 b = pos;
    const double x_edge = f::kHalfLength - f::kPenaltyAreaLength;
    const double hw = f::kPenaltyAreaHalfWidth;
    auto out = [&](double sign) {
        b.x() = sign * (x_edge - core::kEps);
        b.y() = b.y() > 0 ? hw + core::kEps : -hw - core::kEps;
    };
    if (side != Side::Right && b.x() <= -x_edge && std::abs(b.y()) <= hw) out(-1.0);
    if (side != Side::Left && b.x() >= x_edge && std::abs(b.y()) <= hw) out(1.0);
    return b;
}

core::Vec2 dropBallPosition(const core::Vec2& ball) {
    return moveOutOfPenaltyArea(Side::Neutral, truncateToPitch(ball));
}

void placePlayersInField(GameControl& g) {
    const double mx = f::kHalfLength + f::kMargin, my = f::kHalfWidth + f::kMargin;
    for (const Player& p : g.world().players) {
        if (!p.enabled) continue;
        const core::Vec2 pos(std::clamp(p.body.pos.x(), -mx, mx), std::clamp(p.body.pos.y(), -my, my));
        if (pos != p.body.pos) g.movePlayer(World::index(p.side, p.unum), pos);
    }
}

}  // namespace fuzzball::server
