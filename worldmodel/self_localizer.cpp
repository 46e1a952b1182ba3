// Gauss-Newton pose estimate from flags and lines; see self_localizer.hpp.
#include "worldmodel/self_localizer.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "core/geometry.hpp"

namespace fuzzball::wm {

namespace {

using core::normalizeAngle;
using core::field::LineId;

struct LandmarkObs {
    Vec2 global;
    double dist = 0.0;
    double dist_sigma = 0.0;
    bool has_dist = false;
    double dir_rad = 0.0;  // relative to the head
};

struct LineObs {
    LineId id;
    double head_rad;   // implied head assuming the observer is inside
    double dist = 0.0;
    double dist_sigma = 0.0;
    bool has_dist = false;
    double a_rad = 0.0;  // normal direction minus head (|a| < pi/2)
};

// Outward normal (from a player inside the pitch) and a point of each line.
double lineNormal(LineId id) {
    switch (id) {
        case LineId::Left: return core::kPi;
        case LineId::Right: return 0.0;
        case LineId::Top: return -core::kPi / 2.0;
        case LineId::Bottom: return core::kPi / 2.0;
    }
    return 0.0;
}

Vec2 linePoint(LineId id) {
    using namespace core::field;
    switch (id) {
        case LineId::Left: return Vec2(-kHalfLength, 0);
        case LineId::Right: return Vec2(kHalfLength, 0);
        case LineId::Top: return Vec2(0, -kHalfWidth);
        case LineId::Bottom: return Vec2(0, kHalfWidth);
    }
    return Vec2::Zero();
}

// Signed a from the printed DIR: DIR = a - 90 for a > 0, a + 90 otherwise; the sign of a
// printed zero ("-0") tells the two apart.
double lineA(double dir_deg) {
    const bool negative = dir_deg < 0 || (dir_deg == 0.0 && std::signbit(dir_deg));
    return core::deg2rad(negative ? dir_deg + 90.0 : dir_deg - 90.0);
}

constexpr int kMaxIterations = 6;

struct Problem {
    const LandmarkObs* lm;
    int n_lm;
    const LineObs* lines;
    int n_lines;
    const bool* line_flipped;
    double dir_sigma;
    const PosePrior* prior;
    bool use_pos_prior;
    bool use_head_prior;
};

// Normal equations at theta; returns the cost.
double buildNormal(const Problem& pb, const Eigen::Vector3d& th, Eigen::Matrix3d& A,
                   Eigen::Vector3d& b) {
    A.setZero();
    b.setZero();
    double cost = 0.0;
    const Vec2 p(th[0], th[1]);
    const double h = th[2];
    const double wd = 1.0 / (pb.dir_sigma * pb.dir_sigma);
    for (int i = 0; i < pb.n_lm; ++i) {
        const LandmarkObs& o = pb.lm[i];
        const Vec2 u = o.global - p;
        const double rho2 = std::max(u.squaredNorm(), 1e-6);
        const double rho = std::sqrt(rho2);
        if (o.has_dist) {
            const double w = 1.0 / (o.dist_sigma * o.dist_sigma);
            const double r = rho - o.dist;
            const Eigen::Vector3d J(-u.x() / rho, -u.y() / rho, 0.0);
            A += w * J * J.transpose();
            b += w * r * J;
            cost += w * r * r;
        }
        const double r = normalizeAngle(std::atan2(u.y(), u.x()) - h - o.dir_rad);
        const Eigen::Vector3d J(u.y() / rho2, -u.x() / rho2, -1.0);
        A += wd * J * J.transpose();
        b += wd * r * J;
        cost += wd * r * r;
    }
    for (int i = 0; i < pb.n_lines; ++i) {
        const LineObs& l = pb.lines[i];
        const double flip = pb.line_flipped[i] ? core::kPi : 0.0;
        const double r = normalizeAngle(h - l.head_rad - flip);
        A(2, 2) += wd;
        b[2] += wd * r;
        cost += wd * r * r;
        if (l.has_dist && std::abs(l.a_rad) < 1.0) {
            const double n = lineNormal(l.id) + flip;
            const Vec2 nh(std::cos(n), std::sin(n));
            const double a = normalizeAngle(n - h);
            const double c = std::cos(a);
            const double perp = (linePoint(l.id) - p).dot(nh);
            const double w = 1.0 / (l.dist_sigma * l.dist_sigma);
            const double rr = perp / c - l.dist;
            const Eigen::Vector3d J(-nh.x() / c, -nh.y() / c, -perp * std::sin(a) / (c * c));
            A += w * J * J.transpose();
            b += w * rr * J;
            cost += w * rr * rr;
        }
    }
    if (pb.use_pos_prior) {
        const Eigen::Matrix2d info = pb.prior->pos_cov.inverse();
        const Vec2 d = p - pb.prior->pos;
        A.topLeftCorner<2, 2>() += info;
        b.head<2>() += info * d;
        cost += d.dot(info * d);
    }
    if (pb.use_head_prior) {
        const double w = 1.0 / pb.prior->head_var;
        const double r = normalizeAngle(h - pb.prior->head_rad);
        A(2, 2) += w;
        b[2] += w * r;
        cost += w * r * r;
    }
    return cost;
}

bool solve(const Problem& pb, Eigen::Vector3d& th, Eigen::Matrix3d& cov) {
    Eigen::Matrix3d A;
    Eigen::Vector3d b;
    for (int it = 0; it < kMaxIterations; ++it) {
        buildNormal(pb, th, A, b);
        const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
        if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() < 1e-9) return false;
        const Eigen::Vector3d delta = -ldlt.solve(b);
        if (!delta.allFinite()) return false;
        th += delta;
        th[2] = normalizeAngle(th[2]);
        if (delta.head<2>().norm() < 1e-4 && std::abs(delta[2]) < 1e-5) break;
    }
    buildNormal(pb, th, A, b);
    cov = A.inverse();
    return cov.allFinite() && cov(0, 0) > 0 && cov(1, 1) > 0;
}

// Mean of the positions each landmark implies for head h.
Vec2 initialPosition(const LandmarkObs* lm, int n, double h) {
    Vec2 sum = Vec2::Zero();
    double wsum = 0.0;
    for (int i = 0; i < n; ++i) {
        if (!lm[i].has_dist) continue;
        const double w = 1.0 / (0.1 + lm[i].dist);
        sum += w * (lm[i].global - core::polar(lm[i].dist, h + lm[i].dir_rad));
        wsum += w;
    }
    return wsum > 0 ? Vec2(sum / wsum) : Vec2::Zero();
}

}  // namespace

double headFromLine(LineId line, double dir_deg) {
    return normalizeAngle(lineNormal(line) - lineA(dir_deg));
}

SelfLocalizer::SelfLocalizer(double goal_width) { setGoalWidth(goal_width); }

void SelfLocalizer::setGoalWidth(double goal_width) {
    const auto table = core::field::landmarks(goal_width);
    for (int i = 0; i < core::field::kLandmarkCount; ++i) {
        landmarks_[i] = table[i].pos;
        goal_[i] = table[i].is_goal;
    }
}

PoseEstimate SelfLocalizer::localize(const core::msg::SeeMessage& see, const ObservationModel& om,
                                     const PosePrior& prior) const {
    PoseEstimate est;
    std::array<LandmarkObs, core::field::kLandmarkCount> lm;
    int n = 0;
    const bool focus = prior.focus_dist_m > 1e-6;
    const Vec2 focus_rel = core::polar(prior.focus_dist_m, prior.focus_dir_rad);
    for (const auto& s : see.landmarks) {
        if (s.index < 0 || s.index >= core::field::kLandmarkCount || n >= core::field::kLandmarkCount)
            continue;
        LandmarkObs& o = lm[n++];
        o.global = landmarks_[s.index];
        o.dir_rad = core::deg2rad(s.dir_deg);
        if (s.dist_m) {
            const double f =
                focus ? (core::polar(*s.dist_m, o.dir_rad) - focus_rel).norm() : -1.0;
            const Estimate e = om.distance(*s.dist_m, ObjectKind::Landmark, f);
            o.has_dist = true;
            o.dist = e.value;
            o.dist_sigma = e.sigma;
        }
    }
    // Unnamed close flags/goals (F)/(G): the landmark nearest to where the prior puts them.
    if (prior.has_pos) {
        for (const auto& c : see.close_landmarks) {
            if (n >= core::field::kLandmarkCount) break;
            const double dir = core::deg2rad(c.dir_deg);
            const Vec2 guess = prior.pos + core::polar(c.dist_m, prior.head_rad + dir);
            int best = -1;
            double d1 = 1e9, d2 = 1e9;
            for (int i = 0; i < core::field::kLandmarkCount; ++i) {
                if (goal_[i] != c.goal) continue;
                const double d = (landmarks_[i] - guess).norm();
                if (d < d1) {
                    d2 = d1;
                    d1 = d;
                    best = i;
                } else if (d < d2) {
                    d2 = d;
                }
            }
            const double tolerance = 1.0 + 3.0 * std::sqrt(prior.pos_cov.trace() / 2.0);
            if (best < 0 || d1 > tolerance || d2 < 2.0 * d1 + 1.0) continue;
            LandmarkObs& o = lm[n++];
            o.global = landmarks_[best];
            o.dir_rad = dir;
            const Estimate e = om.distance(c.dist_m, ObjectKind::Landmark);
            o.has_dist = true;
            o.dist = e.value;
            o.dist_sigma = e.sigma;
        }
    }
    std::array<LineObs, 4> lines{};
    std::array<bool, 4> flipped{};
    int nl = 0;
    for (const auto& s : see.lines) {
        if (nl >= 4) break;
        LineObs& l = lines[nl++];
        l.id = s.line;
        l.head_rad = headFromLine(s.line, s.dir_deg);
        l.a_rad = lineA(s.dir_deg);
        if (s.dist_m) {
            const Estimate e = om.distance(*s.dist_m, ObjectKind::Landmark);
            l.has_dist = true;
            l.dist = e.value;
            l.dist_sigma = e.sigma;
        }
    }
    int n_dist = 0;
    for (int i = 0; i < n; ++i) n_dist += lm[i].has_dist ? 1 : 0;
    if (n == 0 && nl == 0) return est;

    // Heading from the most separated pair of landmarks (unambiguous), if any.
    std::optional<double> pair_head;
    {
        std::array<Vec2, core::field::kLandmarkCount> rel;
        for (int i = 0; i < n; ++i) rel[i] = core::polar(lm[i].dist, lm[i].dir_rad);
        double best = 25.0;  // m^2: pairs closer than 5 m give a poor angle
        int bi = -1, bj = -1;
        for (int i = 0; i < n; ++i) {
            if (!lm[i].has_dist) continue;
            for (int j = i + 1; j < n; ++j) {
                if (!lm[j].has_dist) continue;
                const double sep = (rel[j] - rel[i]).squaredNorm();
                if (sep > best) {
                    best = sep;
                    bi = i;
                    bj = j;
                }
            }
        }
        if (bi >= 0) {
            pair_head = normalizeAngle(core::angleOf(lm[bj].global - lm[bi].global) -
                                       core::angleOf(rel[bj] - rel[bi]));
        }
    }
    std::optional<double> ref_head = pair_head;
    if (!ref_head && prior.has_head) ref_head = prior.head_rad;
    double head0 = 0.0;
    if (nl > 0) {
        for (int i = 0; i < nl; ++i) {
            if (ref_head) {
                flipped[i] = std::abs(normalizeAngle(lines[i].head_rad - *ref_head)) > core::kPi / 2;
            } else if (prior.has_pos) {
                // Beyond this line? Then the normal toward it points the other way.
                const double n_dir = lineNormal(lines[i].id);
                flipped[i] = (linePoint(lines[i].id) - prior.pos).dot(core::polar(1.0, n_dir)) < 0;
            }
        }
        head0 = normalizeAngle(lines[0].head_rad + (flipped[0] ? core::kPi : 0.0));
    } else if (ref_head) {
        head0 = *ref_head;
    } else {
        return est;
    }

    Problem pb{lm.data(), n, lines.data(), nl, flipped.data(), om.directionSigmaRad(),
               &prior, false, false};
    // Without two landmark distances (or one and a line) the see alone does not fix the pose.
    const bool determined = n_dist >= 2 || (n_dist >= 1 && nl >= 1);
    if (!determined) {
        if (!prior.has_pos) return est;
        pb.use_pos_prior = true;
        pb.use_head_prior = prior.has_head;
    } else if (nl == 0 && !pair_head) {
        pb.use_head_prior = prior.has_head;
    }
    Eigen::Vector3d th;
    th.head<2>() = n_dist > 0 ? initialPosition(lm.data(), n, head0) : prior.pos;
    th[2] = head0;
    Eigen::Matrix3d cov;
    if (!solve(pb, th, cov)) return est;

    if (determined && prior.has_pos) {
        const Vec2 d = Vec2(th[0], th[1]) - prior.pos;
        const Eigen::Matrix2d s = cov.topLeftCorner<2, 2>() + prior.pos_cov;
        const double m2 = d.dot(s.inverse() * d);
        if (m2 < 16.0) {  // chi-square 2 dof, p ~ 3e-4
            Problem fused = pb;
            fused.use_pos_prior = true;
            fused.use_head_prior = prior.has_head;
            Eigen::Vector3d th2 = th;
            Eigen::Matrix3d cov2;
            if (solve(fused, th2, cov2)) {
                th = th2;
                cov = cov2;
                est.prior_used = true;
            }
        } else {
            est.prior_rejected = true;
        }
    } else if (pb.use_pos_prior) {
        est.prior_used = true;
    }
    est.ok = true;
    est.pos = Vec2(th[0], th[1]);
    est.head_rad = normalizeAngle(th[2]);
    est.cov = cov;
    est.landmarks_used = n;
    est.lines_used = nl;
    return est;
}

}  // namespace fuzzball::wm
