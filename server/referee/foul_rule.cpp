// FoulRule; see foul_rule.hpp.
#include "server/referee/foul_rule.hpp"

#include <cmath>
#include <random>
#include <string>

namespace fuzzball::server {

using core::PlayMode;

namespace {

// The same chance of detection as rcssserver uses for unintentional fouls.
constexpr double kUnintentionalDetectProbability = 0.5;
constexpr double kHalfPi = 1.57079632679489661923;

bool draw(World& w, double probability) {
    if (probability >= 1.0) return true;
    if (!(probability > 0.0)) return false;
    return std::uniform_real_distribution<double>(0.0, 1.0)(w.rng) < probability;
}

// An opponent running into the tackle: he dashed this cycle, stands in front of the tackler
// on his way to the ball, within both players' sizes of that line, and faces the ball's way.
bool runsIntoTackle(const Player& tackler, const Player& o, const core::Vec2& ball) {
    const bool dashed = o.body.left_leg.active || o.body.right_leg.active || o.dashed;
    if (!dashed) return false;
    const core::Vec2 to_ball = ball - tackler.body.pos;
    const double len = to_ball.norm();
    if (len < core::kEps) return false;
    const core::Vec2 u = to_ball / len;
    const core::Vec2 r = o.body.pos - tackler.body.pos;
    const double along = r.dot(u);
    const double across = std::abs(u.x() * r.y() - u.y() * r.x());
    if (along <= 0.0 || across > tackler.body.type->player_size + o.body.type->player_size) return false;
    return std::abs(core::normalizeAngle(o.body.body - core::angleOf(u))) < kHalfPi;
}

}  // namespace

void FoulRule::tackleTaken(GameControl& g, RefereeMemory&, const Player& tackler, bool intentional) {
    World& w = g.gameWorld();
    if (isStoppedMode(w.mode) || w.mode == PlayMode::BeforeKickOff || w.mode == PlayMode::TimeOver) return;
    const core::ServerParams& sp = w.sp;
    for (size_t i = 0; i < w.players.size(); ++i) {
        Player& o = w.players[i];
        if (!o.enabled || o.side == tackler.side) continue;
        if ((w.ball.pos - o.body.pos).norm() > o.body.type->kickableArea(sp)) continue;
        if (intentional) {
            o.foul_cycles = sp.foul_cycles;
            o.slots.lockBody();
            if (draw(w, tackler.body.type->foul_detect_probability))
                card(g, World::index(tackler.side, tackler.unum));
        } else if (runsIntoTackle(tackler, o, w.ball.pos) && draw(w, kUnintentionalDetectProbability)) {
            g.changePlayMode(tackler.side > 0 ? PlayMode::FoulCharge_L : PlayMode::FoulCharge_R);
            return;
        }
        if (!tackler.enabled) return;  // sent off
    }
}

void FoulRule::card(GameControl& g, int index) {
    World& w = g.gameWorld();
    Player& p = w.players[static_cast<size_t>(index)];
    const std::string who = std::string(1, p.sideChar()) + "_" + std::to_string(p.unum);
    const bool red = (p.state & kYellowCard) || draw(w, w.sp.red_card_probability);
    if (!red) {
        p.state |= kYellowCard;
        g.refereeSay("yellow_card_" + who);
        return;
    }
    p.state |= kRedCard;
    g.refereeSay("red_card_" + who);
    // Sent off: disabled and parked as after (bye); the connection stays so that a
    // reconnect is refused with red_carded_player.
    p.enabled = false;
    p.body.pos = parkingSpot(p.side, p.unum);
    p.body.vel = p.body.accel = core::Vec2::Zero();
    p.foul_cycles = p.tackle_cycles = 0;
    if (w.ball_holder == index) w.ball_holder = -1;
}

}  // namespace fuzzball::server
