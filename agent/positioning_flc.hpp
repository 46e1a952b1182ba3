// The positioning fuzzy logic controller of the thesis (figure 3.6). Inputs: the ball's x and
// the agent's x (team frame, -52.5 = our goal line), each with the labels {near our goal,
// mid-field, near their goal}; output: a posture {more defensive, less defensive, neutral,
// less offensive, more offensive}, by the rule table
//                      ball: near our goal   mid-field        near their goal
//   agent near our goal      more defensive  less defensive   neutral
//   agent mid-field          less defensive  neutral          less offensive
//   agent near their goal    neutral         less offensive   more offensive
// Inference: product of the memberships as rule strength; defuzzification: the
// strength-weighted mean of the postures' offsets (metres along x from the zone centre).
#pragma once

#include <array>

namespace fuzzball::agent {

// Three labels over x: a left shoulder (1 up to a, 0 from b), a triangle (0 at a, 1 at b,
// 0 at c) and a right shoulder (0 up to a, 1 from b). Memberships of a point sum to 1 when
// the breakpoints interlock (as in the default formation.yaml).
struct FieldLabels {
    std::array<double, 2> near_our_goal{-35.0, 0.0};
    std::array<double, 3> mid_field{-35.0, 0.0, 35.0};
    std::array<double, 2> near_their_goal{0.0, 35.0};
};

enum class Posture { MoreDefensive, LessDefensive, Neutral, LessOffensive, MoreOffensive };

struct PostureOffsets {
    // Offsets along x (m) from the zone centre, in Posture order.
    std::array<double, 5> x_m{-15.0, -7.0, 0.0, 7.0, 15.0};
};

class PositioningFlc {
public:
    PositioningFlc(FieldLabels ball_labels, FieldLabels agent_labels, PostureOffsets offsets);

    // Memberships {near our goal, mid-field, near their goal} of an x.
    static std::array<double, 3> memberships(const FieldLabels& labels, double x);
    // The rule table (row: agent label, column: ball label).
    static Posture rule(int agent_label, int ball_label);

    // Defuzzified x offset for these inputs.
    double offset(double ball_x, double agent_x) const;

    const PostureOffsets& offsets() const { return offsets_; }

private:
    FieldLabels ball_;
    FieldLabels agent_;
    PostureOffsets offsets_;
};

}  // namespace fuzzball::agent
