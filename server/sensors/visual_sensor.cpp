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
    m.raw(" ((l ").raw(name).ch(')').num(dist).integer(irint(dir)).ch(')');
}

}  // namespace

double viewAngle(const World& w, const Player& p) {
    const double va = core::deg2rad(w.sp.visible_angle);
    switch (p.view_width) {
        case core::cmd::ViewWidth::Narrow: return va * 2.0 / 3.0;
        case core::cmd::ViewWidth::Wide: return va * 2.0;
        default: return va * 4.0 / 3.0;
    }
}

int seeInterval(const Player& p) {
    switch (p.view_width) {
        case core::cmd::ViewWidth::Narrow: return 1;
        case core::cmd::ViewWidth::Wide: return 3;
        default: return 2;
    }
}

std::string seeMessage(const World& w, const Player& self, physics::Rng& rng) {
    const double head = self.body.body + self.body.neck;
    Observer o{w, self, rng, head,
               self.body.pos + core::polar(self.focus_dist, head + self.focus_dir),
               viewAngle(w, self) / 2.0};
    const core::PlayerType& t = *self.body.type;
    MessageBuilder m;
    m.raw("(see").integer(w.time);

    const auto lms = core::field::landmarks(w.sp.goal_width);
    for (const auto& lm : lms) {
        const Vec2 rel = lm.pos - self.body.pos;
        const double d = rel.norm();
        const double ang = normalizeAngle(core::angleOf(rel) - head);
        if (std::abs(ang) < o.half_va && d < t.flag_max_observation_length) {
            const double dist = o.distance(d, (lm.pos - o.focus).norm(), true);
            m.raw(" ((").raw(lm.name).ch(')').num(dist).integer(irint(rad2deg(ang)));
            const double p = (dist - t.flag_chg_far_length) /
                             (t.flag_chg_too_far_length - t.flag_chg_far_length);
            if (!decide(p, rng)) {
                if (d > 0.0) o.changes(m, rel, d, Vec2::Zero(), dist);
                else m.num(0).num(0);
            }
            m.ch(')');
        } else if (d <= w.sp.visible_distance) {
            const double dist = o.distance(d, (lm.pos - o.focus).norm(), true);
            m.raw(lm.is_goal ? " ((G)" : " ((F)").num(dist).integer(irint(rad2deg(ang))).ch(')');
        }
    }

    {
        const Vec2 rel = w.ball.pos - self.body.pos;
        const double d = rel.norm();
        const double ang = normalizeAngle(core::angleOf(rel) - head);
        if (std::abs(ang) < o.half_va && d < t.ball_max_observation_length) {
            const double dist = o.distance(d, (w.ball.pos - o.focus).norm(), false);
            m.raw(" ((b)").num(dist).integer(irint(rad2deg(ang)));
            const double p = (dist - t.ball_vel_far_length) /
                             (t.ball_vel_too_far_length - t.ball_vel_far_length);
            if (!decide(p, rng)) {
                if (d > 0.0) o.changes(m, rel, d, w.ball.vel, dist);
                else m.num(0).num(0);
            }
            m.ch(')');
        } else if (d <= w.sp.visible_distance) {
            const double dist = o.distance(d, (w.ball.pos - o.focus).norm(), false);
            m.raw(" ((B)").num(dist).integer(irint(rad2deg(ang))).ch(')');
        }
    }

    for (const Player& p : w.players) {
        if (!p.enabled || &p == &self) continue;
        const Vec2 rel = p.body.pos - self.body.pos;
        const double d = rel.norm();
        const double ang = normalizeAngle(core::angleOf(rel) - head);
        const double dist_f = (p.body.pos - o.focus).norm();
        if (std::abs(ang) < o.half_va && d < t.player_max_observation_length) {
            const double dist = o.distance(d, dist_f, false);
            const std::string& team = w.teams[p.sideIndex()].name;
            const bool team_hidden =
                decide((dist - t.team_far_length) / (t.team_too_far_length - t.team_far_length), rng);
            const bool unum_hidden =
                team_hidden ||
                decide((dist - t.unum_far_length) / (t.unum_too_far_length - t.unum_far_length), rng);
            m.raw(" ((p");
            if (!team_hidden) m.raw(" \"").raw(team).ch('"');
            if (!unum_hidden) {
                m.integer(p.unum);
                if (p.goalie) m.raw(" goalie");
            }
            m.ch(')').num(dist).integer(irint(rad2deg(ang)));
            if (!unum_hidden) {
                if (d > 0.0) o.changes(m, rel, d, p.body.vel, dist);
                else m.num(0).num(0);
                m.integer(irint(rad2deg(normalizeAngle(p.body.body - head))));
                m.integer(irint(rad2deg(normalizeAngle(p.body.body + p.body.neck - head))));
            }
            if (p.arm_pointing && p.arm_expires > 0) {
                const Vec2 prel = p.arm_target - p.body.pos;
                const double pdir = normalizeAngle(core::angleOf(prel) - head);
                const double sigma = std::pow(d / t.team_too_far_length, 4.0) *
                                         (core::kPi - core::deg2rad(1.25)) + core::deg2rad(1.25);
                const double noisy = std::normal_distribution<double>(pdir, sigma)(rng);
                m.integer(irint(rad2deg(normalizeAngle(noisy))));
            }
            if (p.tackle_cycles > 0) m.raw(" t");
            else if (p.state & (kKick | kKickFault)) m.raw(" k");
            m.ch(')');
        } else if (d <= w.sp.visible_distance) {
            const double dist = o.distance(d, dist_f, false);
            m.raw(" ((P)").num(dist).integer(irint(rad2deg(ang))).ch(')');
        }
    }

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
