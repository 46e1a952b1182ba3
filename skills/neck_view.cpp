// See neck_view.hpp.
#include "skills/neck_view.hpp"

#include <algorithm>
#include <cmath>

#include "skills/body_model.hpp"

namespace fuzzball::skills {

double bodyAfter(const WorldView& w, const std::optional<BodyCommand>& body) {
    if (body) {
        if (const auto* t = std::get_if<core::cmd::Turn>(&*body)) {
            return core::normalizeAngle(
                w.self.body_rad +
                turnEffect(w.type(), core::deg2rad(t->moment), w.self.vel.norm()));
        }
    }
    return w.self.body_rad;
}

core::cmd::TurnNeck neckToPoint(const WorldView& w, double body_after, const Vec2& point) {
    const core::ServerParams& sp = w.params();
    const double want_face = core::angleOf(point - w.self.pos);
    double neck = core::normalizeAngle(want_face - body_after);
    neck = std::clamp(neck, core::deg2rad(sp.minneckang), core::deg2rad(sp.maxneckang));
    return neckCommand(neck - w.self.neck_rad);
}

core::cmd::TurnNeck neckScan(const WorldView& w, double body_after, int ball_max_age,
                             int see_period_cycles, double look_within_m) {
    const core::ServerParams& sp = w.params();
    const bool near = w.ball.known && w.ballDist() < look_within_m;
    if (!w.ball.known || w.ball.pos_age_cycles > ball_max_age || near) {
        if (w.ball.known) {
            const Vec2 next_ball = w.ball.pos + w.ball.vel;
            return neckToPoint(w, body_after, next_ball);
        }
    }
    // Sweep: with the 120 degree view, neck -90, 0, +90, 0 covers the whole half-plane ahead
    // and beside in four sees (with the 180 degree view, all around).
    const double lo = core::deg2rad(sp.minneckang), hi = core::deg2rad(sp.maxneckang);
    const int phase = (w.time / std::max(1, see_period_cycles)) % 4;
    const double targets[4] = {lo, 0.0, hi, 0.0};
    const double neck = std::clamp(targets[phase], lo, hi);
    return neckCommand(neck - w.self.neck_rad);
}

double neckAfter(const WorldView& w, const core::cmd::TurnNeck& neck) {
    const core::ServerParams& sp = w.params();
    return std::clamp(w.self.neck_rad + core::deg2rad(neck.moment), core::deg2rad(sp.minneckang),
                      core::deg2rad(sp.maxneckang));
}

std::optional<core::cmd::ChangeFocus> focusOn(const WorldView& w, double body_after,
                                              double neck_after, double view_half,
                                              const Vec2& point) {
    constexpr double kMaxFocusDist = 40.0;  // the server's bound on focus_dist
    const Vec2 rel = point - (w.self.pos + w.self.vel);
    const double dist = std::min(rel.norm(), kMaxFocusDist);
    const double dir = std::clamp(
        core::normalizeAngle(core::angleOf(rel) - body_after - neck_after), -view_half, view_half);
    const double ddist = dist - w.self.focus_dist_m;
    const double ddir = core::normalizeAngle(dir - w.self.focus_dir_rad);
    if (std::abs(ddist) < 0.05 && std::abs(ddir) < core::deg2rad(0.5)) return std::nullopt;
    return core::cmd::ChangeFocus{ddist, core::rad2deg(ddir)};
}

core::cmd::ViewWidth viewFor(const WorldView& w, double wide_beyond_m) {
    const bool far = wide_beyond_m > 0.0 && w.ball.known && w.ballDist() > wide_beyond_m;
    return far ? core::cmd::ViewWidth::Wide : core::cmd::ViewWidth::Normal;
}

std::optional<core::cmd::ChangeView> changeViewTo(core::cmd::ViewWidth want, core::msg::ViewWidth now) {
    const bool same = (want == core::cmd::ViewWidth::Narrow && now == core::msg::ViewWidth::Narrow) ||
                      (want == core::cmd::ViewWidth::Normal && now == core::msg::ViewWidth::Normal) ||
                      (want == core::cmd::ViewWidth::Wide && now == core::msg::ViewWidth::Wide);
    if (same) return std::nullopt;
    core::cmd::ChangeView v;
    v.width = want;
    return v;
}

int seePeriodCycles(core::msg::ViewWidth width) {
    switch (width) {
        case core::msg::ViewWidth::Narrow: return 1;
        case core::msg::ViewWidth::Wide: return 3;
        default: return 2;
    }
}

}  // namespace fuzzball::skills
