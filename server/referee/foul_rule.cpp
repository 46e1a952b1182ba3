// FoulRule; see foul_rule.hpp.
#include "server/referee/foul_rule.hpp"

#include <cmath>
#include <random>
#include <string>

#include "core/field.hpp"
#include "server/referee/penalty_rule.hpp"

namespace fuzzball::server {

using core::PlayMode;

namespace {

bool draw(physics::Rng& rng, double probability) {
    if (probability >= 1.0) return true;
    if (!(probability > 0.0)) return false;
    return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < probability;
}

// An opponent running into the tackle: he dashed this cycle or the last, is no farther from
// the tackler than the ball, stands in front of him on his way to the ball within both
// players' sizes of that line, and faces the ball's way.
bool runsIntoTackle(const Player& tackler, const Player& o, const core::Vec2& ball) {
    const bool dashed = o.body.left_leg.active || o.body.right_leg.active || o.dashed;
    if (!dashed) return false;
    const core::Vec2 to_ball = ball - tackler.body.pos;
    const core::Vec2 rel_abs = o.body.pos - tackler.body.pos;
    if (rel_abs.squaredNorm() > to_ball.squaredNorm()) return false;
    const double ball_angle = to_ball.x() == 0.0 && to_ball.y() == 0.0 ? 0.0 : core::angleOf(to_ball);
    const core::Vec2 rel = core::rotate(rel_abs, -ball_angle);
    if (rel.x() < 0.0 || std::abs(rel.y()) > o.body.type->player_size + tackler.body.type->player_size)
        return false;
    return std::abs(core::normalizeAngle(o.body.body - ball_angle)) <= core::kPi * 0.5;
}

// Out of both goal areas along x (rcssserver's moveOutOfGoalArea).
core::Vec2 moveOutOfGoalAreas(core::Vec2 pos) {
    namespace f = core::field;
    const double gx = f::kHalfLength - f::kGoalAreaLength;
    if (std::abs(pos.y()) <= f::kGoalAreaHalfWidth) {
        if (pos.x() <= -gx) pos.x() = -gx + core::kEps;
        if (pos.x() >= gx) pos.x() = gx - core::kEps;
    }
    return pos;
}

}  // namespace

void FoulRule::tackleTaken(GameControl& g, RefereeMemory&, const Player& tackler, bool intentional) {
    const World& w = g.world();
    // No fouls in a shoot-out nor in keepaway.
    if (isPenaltyMode(w.mode) || w.sp.keepaway) return;
    const core::ServerParams& sp = w.sp;
    const double detect = tackler.body.type->foul_detect_probability;
    bool charge = false, yellow = false, red = false;
    physics::Rng rng = w.noise(Noise::Foul, World::index(tackler.side, tackler.unum));
    for (const Player& o : w.players) {
        if (!o.enabled || o.side == tackler.side) continue;
        if ((w.ball.pos - o.body.pos).norm() > o.body.type->kickableArea(sp)) continue;
        bool seen = false;
        if (intentional) {
            g.holdFouledPlayer(World::index(o.side, o.unum));
            seen = draw(rng, detect);
            charge |= seen;
        }
        if (!runsIntoTackle(tackler, o, w.ball.pos)) continue;
        if (intentional) {
            if (!seen) continue;
            yellow = true;
            if (draw(rng, sp.red_card_probability)) {
                yellow = false;
                red = true;
            }
        } else if (draw(rng, detect)) {
            charge = true;
            if (draw(rng, sp.red_card_probability)) yellow = true;
        }
    }
    if (!charge && !yellow && !red) return;
    const int index = World::index(tackler.side, tackler.unum);
    callFoul(g, index);
    if (red) redCard(g, index);
    else if (yellow) yellowCard(g, index);
}

void FoulRule::callFoul(GameControl& g, int index) {
    const Player& tackler = g.world().players[static_cast<size_t>(index)];
    // The free kick is taken where the tackler stood, inside the pitch, out of the goal areas
    // and out of the fouled side's penalty area; in the tackler's own area it is indirect.
    const core::Vec2 spot = moveOutOfPenaltyArea(opposite(tackler.side), moveOutOfGoalAreas(truncateToPitch(tackler.body.pos)));
    g.placeLooseBall(opposite(tackler.side), spot);
    g.changePlayMode(tackler.side == Side::Left ? PlayMode::FoulCharge_L : PlayMode::FoulCharge_R);
}

void FoulRule::yellowCard(GameControl& g, int index) {
    const Player& p = g.world().players[static_cast<size_t>(index)];
    g.refereeSay("yellow_card_" + std::string(1, p.sideChar()) + "_" + std::to_string(p.unum));
    if (p.state & kYellowCard) {
        redCard(g, index);  // the second yellow
        return;
    }
    g.giveYellowCard(index);
}

void FoulRule::redCard(GameControl& g, int index) {
    const Player& p = g.world().players[static_cast<size_t>(index)];
    g.refereeSay("red_card_" + std::string(1, p.sideChar()) + "_" + std::to_string(p.unum));
    g.sendOff(index);
}

}  // namespace fuzzball::server
