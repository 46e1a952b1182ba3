// 2D geometry shared by server and clients. Inside the code angles are radians; degrees only
// at the protocol edge. Global frame as in rcssserver: x to the right goal, y downwards.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace fuzzball::core {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = 1e-10;  // rcssserver's EPS

inline double deg2rad(double deg) { return deg * kPi / 180.0; }
inline double rad2deg(double rad) { return rad * 180.0 / kPi; }

// Normalises an angle into (-pi, pi], as rcssserver's normalize_angle.
inline double normalizeAngle(double rad) {
    if (std::abs(rad) > 2.0 * kPi) rad = std::fmod(rad, 2.0 * kPi);
    if (rad < -kPi) rad += 2.0 * kPi;
    if (rad > kPi) rad -= 2.0 * kPi;
    return rad;
}

inline Vec2 polar(double r, double theta_rad) {
    return Vec2(r * std::cos(theta_rad), r * std::sin(theta_rad));
}

// Direction of a vector; 0 for the zero vector (as rcssserver's PVector::th()).
inline double angleOf(const Vec2& v) {
    return (v.x() == 0.0 && v.y() == 0.0) ? 0.0 : std::atan2(v.y(), v.x());
}

// rcssserver's Quantize: round to the nearest multiple of q (ties to even); q < EPS: unchanged.
inline double quantize(double v, double q) {
    if (q < kEps) return v;
    return std::rint(v / q) * q;
}

// Rotates v by angle (radians).
inline Vec2 rotate(const Vec2& v, double rad) {
    const double c = std::cos(rad), s = std::sin(rad);
    return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace fuzzball::core
