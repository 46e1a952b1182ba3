// The if-else decision with the ball ("baseline"): shoot at the goal point the opponents
// reach last when close enough; else the safe pass (receiver first to the ball by the
// intercept table, through passes included) that gains the most ground; clear when pressed
// in our third; else dribble in the direction the dribbler keeps best; pressed with nothing
// safe, any safe pass, a clear in our half, or hold the ball.
#pragma once

#include "agent/decision.hpp"
#include "skills/ball_options.hpp"

namespace fuzzball::agent {

struct BaselineParams {
    double shoot_distance_m = 22.0;   // shoot from closer than this to the goal centre
    double pressed_m = 4.0;           // an opponent this near presses the ball
    double own_area_clear_x = -17.5;  // pressed behind this x with no safe pass: clear
    double pass_gain_m = 3.0;         // unpressed, a pass must gain this much ground over us
    skills::OptionParams options = plainPassesOnly();  // how passes, shots and dribbles are judged

    static skills::OptionParams plainPassesOnly() {
        skills::OptionParams o;
        o.through_passes = false;  // as config/team.yaml ships: through passes lose the ball
        return o;
    }
};

class BaselineDecision : public Decision {
public:
    explicit BaselineDecision(BaselineParams p) : p_(p) {}
    std::string_view name() const override { return "baseline"; }
    BallDecision decide(const DecisionContext& ctx) override;

private:
    BaselineParams p_;
};

}  // namespace fuzzball::agent
