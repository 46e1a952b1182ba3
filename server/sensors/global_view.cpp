// see_global / look builders; see global_view.hpp.
#include "server/sensors/global_view.hpp"

#include <cmath>

#include "core/geometry.hpp"
#include "server/sensors/message_builder.hpp"

namespace fuzzball::server {

namespace {

long long irint(double v) { return static_cast<long long>(std::rint(v)); }

void body(MessageBuilder& m, const World& w) {
    m.raw(" ((g r) 52.5 0) ((g l) -52.5 0)");
    m.raw(" ((b)").num(w.ball.pos.x()).num(w.ball.pos.y()).num(w.ball.vel.x()).num(w.ball.vel.y()).ch(')');
    for (const Player& p : w.players) {
        if (!p.enabled) continue;
        m.raw(" ((p \"").raw(w.team(p.side).name).ch('"').integer(p.unum);
        if (p.goalie) m.raw(" goalie");
        m.ch(')');
        m.num(p.body.pos.x()).num(p.body.pos.y()).num(p.body.vel.x()).num(p.body.vel.y());
        m.integer(irint(core::rad2deg(p.body.body))).integer(irint(core::rad2deg(p.body.neck)));
        const bool pointing = p.arm_pointing && p.arm_expires > 0;
        if (pointing) m.integer(irint(core::rad2deg(core::angleOf(p.arm_target - p.body.pos))));
        if (p.tackle_cycles > 0) m.raw(" t");
        else if (p.kicked()) m.raw(" k");
        else if (p.foul_cycles > 0 && !pointing) m.raw(" f");  // rcssserver omits it when pointing
        if (p.state & kRedCard) m.raw(" r");
        else if (p.state & kYellowCard) m.raw(" y");
        m.ch(')');
    }
    m.ch(')');
}

}  // namespace

std::string seeGlobalMessage(const World& w) {
    MessageBuilder m;
    m.raw("(see_global").integer(w.time);
    body(m, w);
    return m.take();
}

std::string lookMessage(const World& w) {
    MessageBuilder m;
    m.raw("(ok look").integer(w.time);
    body(m, w);
    return m.take();
}

}  // namespace fuzzball::server
