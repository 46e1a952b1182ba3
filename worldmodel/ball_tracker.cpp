// Kalman filter of the ball; see ball_tracker.hpp.
#include "worldmodel/ball_tracker.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace fuzzball::wm {

namespace {

constexpr double kModelSigma = 0.01;  // m per cycle: what the motion model does not know
constexpr double kKickSigma = 1.2;    // m/cycle: an unseen kick's velocity change
constexpr double kGate2 = 16.0;       // chi-square gate (2 dof) for a measurement
constexpr double kGate4 = 25.0;       // (4 dof) with velocity

}  // namespace

void BallTracker::predict(const core::ServerParams& sp, const Vec2& accel, double accel_var) {
    const double decay = sp.ball_decay;
    decay_ = decay;
    Eigen::Vector2d v = x_.tail<2>() + accel;
    if (v.norm() > sp.ball_speed_max) v *= sp.ball_speed_max / v.norm();
    // Polar noise: magnitude U(0, rand*|v|), so per-axis variance (rand|v|)^2 / 6.
    const double n2 = std::pow(sp.ball_rand * v.norm(), 2) / 6.0 + kModelSigma * kModelSigma + accel_var;
    x_.head<2>() += v;
    x_.tail<2>() = decay * v;
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity();
    F.bottomRightCorner<2, 2>() *= decay;
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    Q.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() * n2;
    Q.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * n2 * decay;
    Q.bottomLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() * n2 * decay;
    Q.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * n2 * decay * decay;
    P_ = F * P_ * F.transpose() + Q;
    ++s_.pos_age_cycles;
    ++s_.seen_age_cycles;
    ++s_.vel_age_cycles;
    publish();
}

void BallTracker::age() {
    ++s_.pos_age_cycles;
    ++s_.seen_age_cycles;
    ++s_.vel_age_cycles;
}

void BallTracker::reset(const MovableObservation& obs) {
    x_.head<2>() = obs.pos;
    P_.setZero();
    P_.topLeftCorner<2, 2>() = obs.pos_cov;
    if (obs.has_vel) {
        x_.tail<2>() = obs.vel;
        P_.bottomRightCorner<2, 2>() = obs.vel_cov;
    } else {
        x_.tail<2>().setZero();
        P_.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * kKickSigma * kKickSigma;
    }
}

// Measures position (M = 2) or position and velocity (M = 4). False: not explainable even
// with a kick, the caller resets.
template <int M>
bool BallTracker::correct(const MovableObservation& obs, bool kick_possible) {
    using MatH = Eigen::Matrix<double, M, 4>;
    using VecZ = Eigen::Matrix<double, M, 1>;
    using MatR = Eigen::Matrix<double, M, M>;
    MatH H = MatH::Zero();
    VecZ z;
    MatR R = MatR::Zero();
    H.template block<2, 2>(0, 0).setIdentity();
    z.template head<2>() = obs.pos;
    R.template topLeftCorner<2, 2>() = obs.pos_cov;
    if constexpr (M == 4) {
        H.template block<2, 2>(2, 2).setIdentity();
        z.template tail<2>() = obs.vel;
        R.template bottomRightCorner<2, 2>() = obs.vel_cov;
    }
    const double gate = M == 4 ? kGate4 : kGate2;
    VecZ y = z - H * x_;
    MatR S = H * P_ * H.transpose() + R;
    double m2 = y.dot(S.ldlt().solve(y));
    if (m2 > gate) {
        if (!kick_possible) return false;
        // Someone kicked it in the last step: p and v both moved by the unknown push.
        Eigen::Matrix4d Pk = P_;
        const double k2 = kKickSigma * kKickSigma;
        Pk.topLeftCorner<2, 2>() += Eigen::Matrix2d::Identity() * k2;
        Pk.topRightCorner<2, 2>() += Eigen::Matrix2d::Identity() * k2 * decay_;
        Pk.bottomLeftCorner<2, 2>() += Eigen::Matrix2d::Identity() * k2 * decay_;
        Pk.bottomRightCorner<2, 2>() += Eigen::Matrix2d::Identity() * k2 * decay_ * decay_;
        S = H * Pk * H.transpose() + R;
        m2 = y.dot(S.ldlt().solve(y));
        if (m2 > gate) return false;
        P_ = Pk;
    }
    const Eigen::Matrix<double, 4, M> K = P_ * H.transpose() * S.inverse();
    x_ += K * y;
    P_ = (Eigen::Matrix4d::Identity() - K * H) * P_;
    P_ = 0.5 * (P_ + P_.transpose());
    return true;
}

void BallTracker::update(const MovableObservation& obs, bool seen) {
    if (!s_.known) {
        reset(obs);
    } else {
        const bool ok = obs.has_vel ? correct<4>(obs) : correct<2>(obs);
        if (!ok) reset(obs);
    }
    s_.known = true;
    s_.pos_age_cycles = 0;
    if (seen) s_.seen_age_cycles = 0;
    if (obs.has_vel) s_.vel_age_cycles = 0;
    publish();
}

bool BallTracker::fuse(const MovableObservation& obs) {
    if (!s_.known || !correct<4>(obs, false)) return false;
    publish();
    return true;
}

void BallTracker::markMissing() {
    s_.known = false;
    P_.topLeftCorner<2, 2>() += Eigen::Matrix2d::Identity() * 100.0;
    publish();
}

void BallTracker::setExact(const Vec2& pos, const Vec2& vel) {
    x_ << pos.x(), pos.y(), vel.x(), vel.y();
    P_ = Eigen::Matrix4d::Identity() * 1e-8;
    s_.known = true;
    s_.pos_age_cycles = 0;
    s_.seen_age_cycles = 0;
    s_.vel_age_cycles = 0;
    publish();
}

Vec2 BallTracker::predictPos(int n, double decay) const {
    const double f = std::abs(1.0 - decay) < 1e-9 ? n : (1.0 - std::pow(decay, n)) / (1.0 - decay);
    return Vec2(x_.head<2>() + x_.tail<2>() * f);
}

Vec2 BallTracker::predictVel(int n, double decay) const {
    return Vec2(x_.tail<2>() * std::pow(decay, n));
}

void BallTracker::publish() {
    s_.pos = x_.head<2>();
    s_.vel = x_.tail<2>();
    s_.pos_sigma_m = std::sqrt(std::max(0.0, P_.topLeftCorner<2, 2>().trace() / 2.0));
    s_.vel_sigma_m = std::sqrt(std::max(0.0, P_.bottomRightCorner<2, 2>().trace() / 2.0));
}

}  // namespace fuzzball::wm
