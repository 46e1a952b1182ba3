// The goalie (fuzzball-goalie): stands on the line between the ball and the goal centre
// inside the goal area; intercepts shots on the ball's path and catches them (catchable
// area, catch ban, only in our penalty area and never a teammate's back pass); leaves the
// goal for a loose ball it reaches clearly first; after a catch waits for the field players
// to spread, moves to a free spot and kicks the ball out to a teammate (a long clear when
// nobody is open); takes our goal kicks the same way.
#pragma once

#include <optional>

#include "agent/agent_base.hpp"
#include "skills/body_intercept.hpp"
#include "skills/commands.hpp"

namespace fuzzball::goalie {

using agent::AgentSetup;

// Geometry the goalie needs, in the team frame.
struct GoalieGeometry {
    // Where the ball crosses our goal line (x = -52.5) on its current path, if it does.
    static std::optional<double> goalLineCrossingY(const core::Vec2& pos, const core::Vec2& vel,
                                                   double decay);
};

class GoalieBrain : public agent::AgentBase {
public:
    GoalieBrain(const AgentSetup& setup, const core::msg::InitReply& init);

    // The guard position for a ball at `ball` (team frame).
    static core::Vec2 guardPoint(const core::Vec2& ball, const agent::GoalieParams& g, double goal_width_m);

protected:
    void act(agent::ActionEffector& out) override;

private:
    std::optional<skills::BodyCommand> playOn();
    std::optional<skills::BodyCommand> kickOut(bool after_catch);
    std::optional<skills::BodyCommand> tryCatch();
    bool rushes(const skills::InterceptPlan& mine) const;
    std::optional<skills::BodyCommand> guard();
    double catchReach() const;
    void lookAtBall(agent::ActionEffector& out, const std::optional<skills::BodyCommand>& body);

    int moves_done_ = 0;
    core::PlayMode last_mode_ = core::PlayMode::Null;
    bool teammate_touched_last_ = false;
    bool self_kicked_last_ = false;  // our kick just now, nobody else touched the ball since
};

}  // namespace fuzzball::goalie
