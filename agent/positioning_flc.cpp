// See positioning_flc.hpp.
#include "agent/positioning_flc.hpp"

#include <algorithm>

namespace fuzzball::agent {

namespace {

double leftShoulder(double x, double a, double b) {
    if (x <= a) return 1.0;
    if (x >= b) return 0.0;
    return (b - x) / (b - a);
}
double rightShoulder(double x, double a, double b) {
    if (x <= a) return 0.0;
    if (x >= b) return 1.0;
    return (x - a) / (b - a);
}
double triangle(double x, double a, double b, double c) {
    if (x <= a || x >= c) return 0.0;
    return x <= b ? (x - a) / (b - a) : (c - x) / (c - b);
}

}  // namespace

PositioningFlc::PositioningFlc(FieldLabels ball_labels, FieldLabels agent_labels,
                               PostureOffsets offsets)
    : ball_(ball_labels), agent_(agent_labels), offsets_(offsets) {}

std::array<double, 3> PositioningFlc::memberships(const FieldLabels& l, double x) {
    return {leftShoulder(x, l.near_our_goal[0], l.near_our_goal[1]),
            triangle(x, l.mid_field[0], l.mid_field[1], l.mid_field[2]),
            rightShoulder(x, l.near_their_goal[0], l.near_their_goal[1])};
}

Posture PositioningFlc::rule(int agent_label, int ball_label) {
    // The thesis's table is the sum of the two labels: 0 more defensive ... 4 more offensive.
    return static_cast<Posture>(std::clamp(agent_label + ball_label, 0, 4));
}

double PositioningFlc::offset(double ball_x, double agent_x) const {
    const auto mb = memberships(ball_, ball_x);
    const auto ma = memberships(agent_, agent_x);
    double num = 0.0, den = 0.0;
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            const double w = ma[a] * mb[b];
            if (w <= 0.0) continue;
            num += w * offsets_.x_m[static_cast<int>(rule(a, b))];
            den += w;
        }
    }
    return den > 0.0 ? num / den : 0.0;
}

}  // namespace fuzzball::agent
