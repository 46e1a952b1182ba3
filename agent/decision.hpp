// The decision with the ball: when the ball is kickable in play, a Decision chooses one
// activity (pass / dribble / shoot, or hold / clear) and its candidate; the deliberator
// carries it out with the skills. The if-else baseline (the thesis's "Dummy team") is
// BaselineDecision; the learned FSA+PHC decision implements the same interface:
//   observe()   every cycle, before anything else: outcome detection (events + view),
//   decide()    at each decision point (the ball is kickable and it is our play),
//   executed()  the kick carrying out a choice was sent (the possession's start),
//   shutdown()  time over / signal / server gone: save vectors.
// config/team.yaml's `decision:` selects the implementation through makeDecision().
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "agent/brain.hpp"
#include "agent/game_events.hpp"
#include "core/geometry.hpp"
#include "core/result.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::agent {

struct TeamConfig;

enum class Activity { Pass, Dribble, Shoot, Hold, Clear };
std::string_view activityName(Activity a);

struct BallDecision {
    Activity activity = Activity::Dribble;
    core::Vec2 target{0.0, 0.0};  // team frame: receiver, dribble point, goal point, ...
    int candidate = -1;           // pass: receiver unum; dribble: direction index; shoot: point
    double value = 0.0;           // the decision's value of this choice (learned: Q(s,a))
    double end_speed = -1.0;      // pass: wanted arrival speed (< 0: the skill's default)
};

struct DecisionContext {
    const skills::WorldView& view;
    const GameEvents& events;
};

class Decision {
public:
    virtual ~Decision() = default;
    virtual std::string_view name() const = 0;
    virtual void observe(const DecisionContext& ctx) { (void)ctx; }
    virtual BallDecision decide(const DecisionContext& ctx) = 0;
    virtual void executed(const BallDecision& choice, const DecisionContext& ctx) {
        (void)choice;
        (void)ctx;
    }
    virtual void shutdown(ShutdownReason reason) { (void)reason; }
};

// The names makeDecision knows (each must resolve; a test checks).
std::vector<std::string> decisionNames();
// Builds the decision `name` for player `unum`; an error for an unknown name.
core::Result<std::unique_ptr<Decision>> makeDecision(const std::string& name,
                                                     const TeamConfig& config, int unum);

}  // namespace fuzzball::agent
