// The thesis's if-else "Dummy team" decision: shoot when close to the goal with a clear
// line, else pass to the most forward open teammate, else dribble toward the goal. Two
// guards of our own: clear the ball when pressed inside our penalty area, and hold it when
// an opponent blocks the dribble and nobody is open.
#pragma once

#include "agent/decision.hpp"

namespace fuzzball::agent {

struct BaselineParams {
    double shoot_distance_m = 22.0;   // shoot from closer than this to the goal centre
    double pass_min_m = 5.0;          // receivers nearer than this are not worth a pass
    double pass_max_m = 30.0;         // nor farther than this
    double pass_back_m = 5.0;         // a receiver may be this far behind us ("forward": x >= ours - this)
    double max_teammate_age = 10.0;   // only teammates seen within this many cycles
    double pressed_m = 4.0;           // an opponent this near presses the ball
    double own_area_clear_x = -36.0;  // inside our penalty area (x below this) clear when pressed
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
