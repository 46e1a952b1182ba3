// The field player (thesis figure 3.5): a deliberator that picks one behaviour per cycle —
// the set play, the ball action (the Decision, carried out with the skills), the chase, or
// the FLC positioning — plus the neck and view control.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "agent/agent_base.hpp"
#include "agent/ball_roles.hpp"
#include "agent/positioning_flc.hpp"
#include "agent/set_plays.hpp"

namespace fuzzball::agent {

class PlayerBrain : public AgentBase {
public:
    PlayerBrain(const AgentSetup& setup, const core::msg::InitReply& init,
                std::unique_ptr<Decision> decision);

    const Decision& decision() const { return *decision_; }

protected:
    void act(ActionEffector& out) override;
    void onShutdown(ShutdownReason reason) override;

private:
    std::optional<skills::BodyCommand> openPlay(DecisionContext& ctx);
    // The second presser: to where he meets the holder's run at our goal, in his way.
    std::optional<skills::BodyCommand> blockRun(const skills::WorldView& w) const;
    // Without the ball: tackle a ball an opponent plays before us (nothing if not worth it).
    std::optional<skills::BodyCommand> contestBall(const skills::WorldView& w);
    // An opponent controls the ball near our goal, and we meet his run at our goal first
    // (but the chaser): sets block_spot_.
    bool secondPresser(const skills::WorldView& w, const ChaseJudgement& j);
    std::optional<skills::BodyCommand> ballAction(DecisionContext& ctx);
    std::optional<skills::BodyCommand> execute(const BallDecision& d);
    std::optional<skills::BodyCommand> position(bool ball_ours);
    std::optional<skills::BodyCommand> searchBall();

    std::unique_ptr<Decision> decision_;
    PositioningFlc flc_;
    SetPlays set_plays_;
    // A teammate's claim on the ball heard this cycle ("c<cycles>"): the best one.
    struct Claim {
        int unum = 0;
        int cycles = 1000;
    };
    Claim heardClaim() const;
    // A teammate's pass heard this cycle ("p<unum>"): its receiver, 0 if none.
    int heardPass() const;
    // The pass calls in force: +1 the pass is ours to take, -1 we passed and leave it to the
    // receiver, 0 neither (or someone else has played the ball since).
    int passCall(const DecisionContext& ctx);

    bool chasing_ = false;
    core::Vec2 block_spot_ = core::Vec2::Zero();  // where the second presser blocks
    std::string say_;  // said at the end of act() (one message per cycle)
    // A decision being carried out over several kicks.
    std::optional<BallDecision> committed_;
    int committed_time_ = -100;
    int pass_sent_time_ = -100;   // our last pass kick
    int pass_heard_time_ = -100;  // a teammate's pass to us was heard then
};

}  // namespace fuzzball::agent
