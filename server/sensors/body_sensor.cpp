// sense_body and fullstate builders; see body_sensor.hpp.
#include "server/sensors/body_sensor.hpp"

#include <cmath>

#include "core/geometry.hpp"
#include "server/sensors/message_builder.hpp"

namespace fuzzball::server {

using core::normalizeAngle;
using core::rad2deg;

namespace {

// rcssserver's Rad2IDeg: truncation towards zero.
int rad2ideg(double rad) { return static_cast<int>(rad * 180.0 / core::kPi); }

const char* widthName(core::cmd::ViewWidth w) {
    switch (w) {
        case core::cmd::ViewWidth::Narrow: return "narrow";
        case core::cmd::ViewWidth::Wide: return "wide";
        default: return "normal";
    }
}

void armTarget(const Player& p, double& dist, double& dir_rad) {
    dist = 0.0;
    dir_rad = 0.0;
    if (!p.arm_pointing) return;
    const core::Vec2 rel = p.arm_target - p.body.pos;
    dist = rel.norm();
    dir_rad = normalizeAngle(core::angleOf(rel) - p.body.body - p.body.neck);
}

// The focus point (and its command count) came with protocol 18 (rcssserver's v18 serializer).
bool hasFocusPoint(const Player& receiver) { return receiver.version >= 18.0; }

}  // namespace

std::string senseBodyMessage(const World& w, const Player& p) {
    MessageBuilder m;
    m.raw("(sense_body").integer(w.time);
    m.raw(" (view_mode ").raw(p.view_high ? "high " : "low ").raw(widthName(p.view_width)).ch(')');
    m.raw(" (stamina").num(p.body.stamina).num(p.body.effort).num(p.body.capacity).ch(')');
    const double speed_dir = normalizeAngle(core::angleOf(p.body.vel) - p.body.body - p.body.neck);
    m.raw(" (speed").num(core::quantize(p.body.vel.norm(), 0.01)).integer(rad2ideg(speed_dir)).ch(')');
    m.raw(" (head_angle").integer(rad2ideg(p.body.neck)).ch(')');
    const CommandCounts& c = p.count;
    m.raw(" (kick").integer(c.kick).raw(") (dash").integer(c.dash).raw(") (turn").integer(c.turn);
    m.raw(") (say").integer(c.say).raw(") (turn_neck").integer(c.turn_neck);
    m.raw(") (catch").integer(c.catch_).raw(") (move").integer(c.move);
    m.raw(") (change_view").integer(c.change_view);
    if (hasFocusPoint(p)) m.raw(") (change_focus").integer(c.change_focus);
    m.ch(')');
    double ad = 0.0, adir = 0.0;
    armTarget(p, ad, adir);
    m.raw(" (arm (movable").integer(p.arm_movable).raw(") (expires").integer(p.arm_expires);
    m.raw(") (target").integer(static_cast<long long>(std::rint(ad)))
        .integer(static_cast<long long>(std::rint(rad2deg(adir))));
    m.raw(") (count").integer(c.pointto).raw("))");
    m.raw(" (focus (target ");
    if (p.attention_side == Side::Neutral) {
        m.raw("none");
    } else {
        m.ch(sideText(p.attention_side).front()).integer(p.attention_unum);
    }
    m.raw(") (count").integer(c.attentionto).raw("))");
    m.raw(" (tackle (expires").integer(p.tackle_cycles).raw(") (count").integer(c.tackle).raw("))");
    m.raw(" (collision");
    if (!p.collided_ball && !p.collided_player && !p.collided_post) {
        m.raw(" none");
    } else {
        if (p.collided_ball) m.raw(" (ball)");
        if (p.collided_player) m.raw(" (player)");
        if (p.collided_post) m.raw(" (post)");
    }
    m.ch(')');
    m.raw(" (foul (charged").integer(p.foul_cycles).raw(") (card ");
    m.raw((p.state & kRedCard) ? "red" : (p.state & kYellowCard) ? "yellow" : "none").raw("))");
    if (hasFocusPoint(p)) m.raw(" (focus_point").num(p.focus_dist).num(rad2deg(p.focus_dir)).ch(')');
    m.ch(')');
    return m.take();
}

std::string_view fullstatePlayModeName(const World& w) {
    if (w.ball_holder >= 0) {
        if (w.mode == core::PlayMode::FreeKick_L) return "goalie_catch_ball_l";
        if (w.mode == core::PlayMode::FreeKick_R) return "goalie_catch_ball_r";
    }
    return core::playModeName(w.mode);
}

std::string fullstateMessage(const World& w, const Player& self) {
    MessageBuilder m;
    m.raw("(fullstate").integer(w.time);
    m.raw(" (pmode ").raw(fullstatePlayModeName(w)).ch(')');
    m.raw(" (vmode ").raw(self.view_high ? "high " : "low ").raw(widthName(self.view_width)).ch(')');
    const CommandCounts& c = self.count;
    m.raw(" (count").integer(c.kick).integer(c.dash).integer(c.turn).integer(c.catch_)
        .integer(c.move).integer(c.turn_neck).integer(c.change_view).integer(c.say);
    if (hasFocusPoint(self)) m.integer(c.change_focus);
    m.ch(')');
    double ad = 0.0, adir = 0.0;
    armTarget(self, ad, adir);
    m.raw(" (arm (movable").integer(self.arm_movable).raw(") (expires").integer(self.arm_expires);
    m.raw(") (target").integer(static_cast<long long>(std::rint(ad)))
        .integer(static_cast<long long>(std::rint(rad2deg(adir))));
    m.raw(") (count").integer(c.pointto).raw("))");
    m.raw(" (score").integer(w.team(self.side).score).integer(w.team(opposite(self.side)).score).ch(')');
    m.raw(" ((b)").num(w.ball.pos.x()).num(w.ball.pos.y()).num(w.ball.vel.x()).num(w.ball.vel.y()).ch(')');
    for (const Player& p : w.players) {
        if (!p.enabled) continue;
        m.raw(" ((p ").ch(p.sideChar()).integer(p.unum);
        if (p.goalie) m.raw(" g");
        m.integer(p.type_id).ch(')');
        m.num(p.body.pos.x()).num(p.body.pos.y()).num(p.body.vel.x()).num(p.body.vel.y());
        m.num(rad2deg(p.body.body)).num(rad2deg(p.body.neck));
        if (p.arm_pointing) {
            double d = 0.0, dir = 0.0;
            armTarget(p, d, dir);
            m.num(d).num(dir);
        }
        if (hasFocusPoint(self)) m.raw(" (focus_point").num(p.focus_dist).num(rad2deg(p.focus_dir)).ch(')');
        m.raw(" (stamina").num(p.body.stamina).num(p.body.effort).num(p.body.recovery)
            .num(p.body.capacity).ch(')');
        if (p.tackle_cycles > 0) m.raw(" t");
        else if (p.kicked()) m.raw(" k");
        else if (p.foul_cycles > 0) m.raw(" f");
        if (p.state & kRedCard) m.raw(" r");
        else if (p.state & kYellowCard) m.raw(" y");
        m.ch(')');
    }
    m.ch(')');
    return m.take();
}

}  // namespace fuzzball::server
