// Seen object -> global estimate; see seen_object.hpp.
#include "worldmodel/seen_object.hpp"

#include <cmath>

namespace fuzzball::wm {

namespace {

// Covariance with standard deviations sr along `dir` and st across it.
Eigen::Matrix2d radialCov(double dir, double sr, double st) {
    const double c = std::cos(dir), s = std::sin(dir);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    Eigen::Matrix2d d = Eigen::Matrix2d::Zero();
    d(0, 0) = sr * sr;
    d(1, 1) = st * st;
    return r * d * r.transpose();
}

}  // namespace

MovableObservation observeMovable(const ObserverView& self, const ObservationModel& om,
                                  double dist_printed, double dir_deg,
                                  std::optional<double> dist_chg, std::optional<double> dir_chg) {
    MovableObservation o;
    const double rel_dir = core::deg2rad(dir_deg);
    double focus = -1.0;
    if (self.focus_dist_m > 1e-6) {
        focus = (core::polar(dist_printed, rel_dir) - core::polar(self.focus_dist_m, self.focus_dir_rad))
                    .norm();
    }
    const Estimate d = om.distance(dist_printed, ObjectKind::Movable, focus);
    o.dist = d.value;
    o.global_dir_rad = core::normalizeAngle(self.head_rad + rel_dir);
    const Vec2 e = core::polar(1.0, o.global_dir_rad);
    o.pos = self.pos + d.value * e;
    const double ang_sigma = std::sqrt(om.directionSigmaRad() * om.directionSigmaRad() + self.head_var);
    o.pos_cov = radialCov(o.global_dir_rad, d.sigma, d.value * ang_sigma) + self.pos_cov;
    if (dist_chg && dir_chg) {
        const Estimate radial = om.distChange(*dist_chg, dist_printed, d.value);
        const Estimate tang = om.tangentialSpeed(*dir_chg, d.value);
        const Vec2 perp(-e.y(), e.x());
        const Vec2 rel = radial.value * e + tang.value * perp;
        o.has_vel = true;
        o.vel = self.vel + rel;
        // The distance's own error scales the tangential speed; the heading turns both.
        const double t_sigma = std::hypot(tang.sigma, std::abs(tang.value) * d.sigma / std::max(d.value, 0.1));
        o.vel_cov = radialCov(o.global_dir_rad, radial.sigma, t_sigma) +
                    Eigen::Matrix2d::Identity() * (self.vel_sigma * self.vel_sigma +
                                                   rel.squaredNorm() * self.head_var);
    }
    return o;
}

}  // namespace fuzzball::wm
