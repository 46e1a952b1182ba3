// See message builder; see visual_sensor.hpp.
#include "server/sensors/visual_sensor.hpp"

#include <cmath>

#include "core/field.hpp"
#include "server/sensors/message_builder.hpp"

namespace fuzzball::server {

using core::kEps;
using core::normalizeAngle;
using core::quantize;
using core::rad2deg;
using core::Vec2;

namespace {

long long irint(double v) { return static_cast<long long>(std::rint(v)); }

// decide(p): true with probability p (always for p >= 1, never for p <= 0).
bool decide(double p, physics::Rng& rng) {
    if (p >= 1.0) return true;
    if (p <= 0.0 || std::isnan(p)) return false;
    return std::bernoulli_distribution(p)(rng);
}

double logQuantize(double x, double step) { return std::exp(quantize(std::log(x + kEps), step)); }

struct Observer {
    const World& w;
    const Player& self;
    physics::Rng& rng;
    double head;  // body + neck
    Vec2 focus;
    double half_va;

    // Observed distance (quantise or Gaussian model).
    double distance(double d, double f, bool landmark) {
        if (self.gaussian_see) {
            const core::PlayerType& t = *self.body.type;
            const double rate = landmark ? t.land_dist_noise_rate : t.dist_noise_rate;
            const double frate = landmark ? t.land_focus_dist_noise_rate : t.focus_dist_noise_rate;
            const double sigma = d * rate + f * frate;
            if (sigma <= 0.0) return d;
            return std::max(0.0, std::normal_distribution<double>(d, sigma)(rng));
        }
        const double step = landmark ? w.sp.quantize_step_l : w.sp.quantize_step;
        const double obs = std::max(0.0, d - ((f - logQuantize(f, step)) + (d - logQuantize(d, step))) / 2.0);
        return quantize(obs, 0.1);
    }

    void changes(MessageBuilder& m, const Vec2& rel, double d, const Vec2& vel, double dist) {
        const Vec2 e = rel / d;
        const Vec2 v = vel - self.body.vel;
        const double dist_chg = v.dot(e);
        const double dir_chg = (v.y() * e.x() - v.x() * e.y()) / d * 180.0 / core::kPi;
        double dchg;
        if (self.gaussian_see) dchg = quantize(dist_chg * dist / d, 0.01);
        else dchg = dist * quantize(dist_chg / d, 0.02);
        m.num(dchg).num(dir_chg == 0.0 ? 0.0 : quantize(dir_chg, 0.1));
    }
};

void sendLine(MessageBuilder& m, Observer& o, const char* name, double n_dir, double perp,
              bool vertical, double line_coord) {
    const Vec2& pos = o.self.body.pos;
    const double a = normalizeAngle(n_dir - o.head);
    if (std::abs(a) >= core::kPi / 2.0) return;
    // Where the view axis meets the line must lie on the line.
    const Vec2 axis(std::cos(o.head), std::sin(o.head));
    double t;
    if (vertical) {
        if (std::abs(axis.x()) < kEps) return;
        t = (line_coord - pos.x()) / axis.x();
        const double y = pos.y() + t * axis.y();
        if (std::abs(y) > core::field::kHalfWidth) return;
    } else {
        if (std::abs(axis.y()) < kEps) return;
        t = (line_coord - pos.y()) / axis.y();
        const double x = pos.x() + t * axis.x();
        if (std::abs(x) > core::field::kHalfLength) return;
    }
    const double dist = quantize(logQuantize(std::abs(perp / std::cos(a)), o.w.sp.quantize_step_l), 0.1);
    const double dir = a > 0 ? rad2deg(a - core::kPi / 2.0) : rad2deg(a + core::kPi / 2.0);
    m.raw(" ((l ").raw(name).ch(')');
    if (o.self.view_high) m.num(dist);
    m.integer(irint(dir)).ch(')');
}

}  // namespace

double viewAngle(const World& w, const Player& p) {
    const double va = core::deg2rad(w.sp.visible_angle);
    if (!p.synch_see) {  // the classic timing: half, once, twice the visible angle
        switch (p.view_width) {
            case core::cmd::ViewWidth::Narrow: return va / 2.0;
            case core::cmd::ViewWidth::Wide: return va * 2.0;
            default: return va;
        }
    }
    switch (p.view_width) {
        case core::cmd::ViewWidth::Narrow: return va * 2.0 / 3.0;
        case core::cmd::ViewWidth::Wide: return va * 2.0;
        default: return va * 4.0 / 3.0;
    }
}

int seeInterval(const Player& p) {
    if (!p.synch_see) {  // visual ticks (37.5 ms); low quality sees twice as often
        const int ticks = p.view_width == core::cmd::ViewWidth::Narrow ? 2
                          : p.view_width == core::cmd::ViewWidth::Wide ? 8 : 4;
        return p.view_high ? ticks : ticks / 2;
    }
    switch (p.view_width) {
        case core::cmd::ViewWidth::Narrow: return 1;
        case core::cmd::ViewWidth::Wide: return 3;
        default: return 2;
    }
}

namespace {

// Where the velocity, team and uniform-number fields fade out. Protocol 18 took them from the
// player type (the team always shown); older clients keep the fixed lengths of rcssserver's
// Player (velocities and numbers 20-40 m, the team 40-60 m).
struct FarLengths {
    double flag_far, flag_too_far, ball_far, ball_too_far, team_far, team_too_far, unum_far,
        unum_too_far;
};

FarLengths farLengths(const Player& self) {
    const core::PlayerType& t = *self.body.type;
    if (self.version >= 18.0)
        return {t.flag_chg_far_length, t.flag_chg_too_far_length, t.ball_vel_far_length,
                t.ball_vel_too_far_length, t.team_far_length, t.team_too_far_length,
                t.unum_far_length, t.unum_too_far_length};
    return {20.0, 40.0, 20.0, 40.0, 40.0, 60.0, 20.0, 40.0};
}

double fade(double dist, double far, double too_far) { return (dist - far) / (too_far - far); }

struct See {
    Observer& o;
    MessageBuilder& m;
    FarLengths far;
    bool high;  // low quality: names and directions only

    bool inView(double ang, double d, double max_length) const {
        return std::abs(ang) < o.half_va && d < max_length;
    }
    void landmark(const core::field::Landmark& lm);
    void ball();
    void player(const Player& p);
    void playerName(const Player& p, bool team_hidden, bool unum_hidden);
};

void See::landmark(const core::field::Landmark& lm) {
    const Vec2 rel = lm.pos - o.self.body.pos;
    const double d = rel.norm();
    const double ang = normalizeAngle(core::angleOf(rel) - o.head);
    const long long dir = irint(rad2deg(ang));
    const bool seen = inView(ang, d, o.self.body.type->flag_max_observation_length);
    if (!seen && d > o.w.sp.visible_distance) return;
    m.raw(seen ? " ((" : (lm.is_goal ? " ((G" : " ((F"));
    if (seen) m.raw(lm.name);
    m.ch(')');
    if (!high) {
        m.integer(dir).ch(')');
        return;
    }
    const double dist = o.distance(d, (lm.pos - o.focus).norm(), true);
    m.num(dist).integer(dir);
    if (seen && !decide(fade(dist, far.flag_far, far.flag_too_far), o.rng)) {
        if (d > 0.0) o.changes(m, rel, d, Vec2::Zero(), dist);
        else m.num(0).num(0);
    }
    m.ch(')');
}

void See::ball() {
    const World& w = o.w;
    const Vec2 rel = w.ball.pos - o.self.body.pos;
    const double d = rel.norm();
    const double ang = normalizeAngle(core::angleOf(rel) - o.head);
    const bool seen = inView(ang, d, o.self.body.type->ball_max_observation_length);
    if (!seen && d > w.sp.visible_distance) return;
    m.raw(seen ? " ((b)" : " ((B)");
    if (!high) {
        m.integer(irint(rad2deg(ang))).ch(')');
        return;
    }
    const double dist = o.distance(d, (w.ball.pos - o.focus).norm(), false);
    m.num(dist).integer(irint(rad2deg(ang)));
    if (seen && !decide(fade(dist, far.ball_far, far.ball_too_far), o.rng)) {
        if (d > 0.0) o.changes(m, rel, d, w.ball.vel, dist);
        else m.num(0).num(0);
    }
    m.ch(')');
}

void See::playerName(const Player& p, bool team_hidden, bool unum_hidden) {
    m.raw(" ((p");
    if (!team_hidden) m.raw(" \"").raw(o.w.team(p.side).name).ch('"');
    if (!unum_hidden) {
        m.integer(p.unum);
        if (p.goalie) m.raw(" goalie");
    }
    m.ch(')');
}

void See::player(const Player& p) {
    const core::PlayerType& t = *o.self.body.type;
    const Vec2 rel = p.body.pos - o.self.body.pos;
    const double d = rel.norm();
    const double ang = normalizeAngle(core::angleOf(rel) - o.head);
    const bool seen = inView(ang, d, t.player_max_observation_length);
    if (!seen && d > o.w.sp.visible_distance) return;
    const double dist = o.distance(d, (p.body.pos - o.focus).norm(), false);
    if (!seen) {
        m.raw(" ((P)");
        if (high) m.num(dist);
        m.integer(irint(rad2deg(ang))).ch(')');
        return;
    }
    const bool team_hidden = decide(fade(dist, far.team_far, far.team_too_far), o.rng);
    const bool unum_hidden = team_hidden || decide(fade(dist, far.unum_far, far.unum_too_far), o.rng);
    playerName(p, team_hidden, unum_hidden);
    if (!high) {
        m.integer(irint(rad2deg(ang))).ch(')');
        return;
    }
    m.num(dist).integer(irint(rad2deg(ang)));
    if (team_hidden) {
        m.ch(')');
        return;
    }
    if (!unum_hidden) {
        if (d > 0.0) o.changes(m, rel, d, p.body.vel, dist);
        else m.num(0).num(0);
        m.integer(irint(rad2deg(normalizeAngle(p.body.body - o.head))));
        m.integer(irint(rad2deg(normalizeAngle(p.body.body + p.body.neck - o.head))));
    }
    if (p.arm_pointing && p.arm_expires > 0) {
        const Vec2 prel = p.arm_target - p.body.pos;
        const double pdir = normalizeAngle(core::angleOf(prel) - o.head);
        const double sigma = std::pow(d / t.team_too_far_length, 4.0) *
                                 (core::kPi - core::deg2rad(1.25)) + core::deg2rad(1.25);
        const double noisy = std::normal_distribution<double>(pdir, sigma)(o.rng);
        m.integer(irint(rad2deg(normalizeAngle(noisy))));
    }
    if (p.tackle_cycles > 0) m.raw(" t");
    else if (p.kicked()) m.raw(" k");
    m.ch(')');
}

}  // namespace

std::string seeMessage(const World& w, const Player& self, physics::Rng& rng) {
    const double head = self.body.body + self.body.neck;
    // Before protocol 18 there is no focus point: distances are judged from the player himself.
    const Vec2 focus = self.version >= 18.0
                           ? self.body.pos + core::polar(self.focus_dist, head + self.focus_dir)
                           : self.body.pos;
    Observer o{w, self, rng, head, focus, viewAngle(w, self) / 2.0};
    MessageBuilder m;
    m.raw("(see").integer(w.time);
    See see{o, m, farLengths(self), self.view_high};
    for (const auto& lm : core::field::landmarks(w.sp.goal_width)) see.landmark(lm);
    see.ball();
    for (const Player& p : w.players)
        if (p.enabled && &p != &self) see.player(p);

    // Lines in the order l, r, t, b; the normal points from the player towards the line.
    namespace f = core::field;
    const Vec2& pos = self.body.pos;
    sendLine(m, o, "l", pos.x() >= -f::kHalfLength ? core::kPi : 0.0, pos.x() + f::kHalfLength, true,
             -f::kHalfLength);
    sendLine(m, o, "r", pos.x() <= f::kHalfLength ? 0.0 : core::kPi, f::kHalfLength - pos.x(), true,
             f::kHalfLength);
    sendLine(m, o, "t", pos.y() >= -f::kHalfWidth ? -core::kPi / 2.0 : core::kPi / 2.0,
             pos.y() + f::kHalfWidth, false, -f::kHalfWidth);
    sendLine(m, o, "b", pos.y() <= f::kHalfWidth ? core::kPi / 2.0 : -core::kPi / 2.0,
             f::kHalfWidth - pos.y(), false, f::kHalfWidth);
    m.ch(')');
    return m.take();
}

}  // namespace fuzzball::server
