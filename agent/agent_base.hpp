// What field players and the goalie share: the world model fed with every message and every
// sent command, the team-frame WorldView built from it each cycle, the GameEvents tracker,
// the per-cycle trace (--log-dir) and the shutdown hook. PlayerBrain and GoalieBrain derive.
#pragma once

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "agent/brain.hpp"
#include "agent/decision.hpp"
#include "agent/game_events.hpp"
#include "agent/play_situation.hpp"
#include "agent/team_config.hpp"
#include "skills/world_view.hpp"
#include "worldmodel/world_model.hpp"

namespace fuzzball::agent {

struct AgentSetup {
    TeamConfig config;
    std::string team;
    int version = 19;
    std::string log_dir;  // empty: no trace file
};

class AgentBase : public Brain {
public:
    AgentBase(const AgentSetup& setup, const core::msg::InitReply& init);
    ~AgentBase() override;

    void onMessage(const core::ServerMessage& message) override;
    void decide(ActionEffector& out) final;
    void commandsSent(const std::vector<core::PlayerCommand>& sent) override;
    void shutdown(ShutdownReason reason) override;

    const wm::WorldModel& worldModel() const { return wm_; }
    const skills::WorldView& view() const { return view_; }
    const GameEvents& events() const { return events_; }

protected:
    // The behaviour proper: fill `out` for this cycle from view() / events().
    virtual void act(ActionEffector& out) = 0;
    // Name of what the agent does this cycle, for the trace ("chase", "position", ...).
    void setActivity(std::string_view what) { activity_ = what; }
    virtual void onShutdown(ShutdownReason reason) { (void)reason; }

    const TeamConfig& config() const { return setup_.config; }
    PlaySituation situation() const { return classifyPlayMode(events_.mode, side_); }
    core::msg::Side side() const { return side_; }
    int unum() const { return unum_; }
    // The team-frame offside line (nothing when the ball or the opponents are unknown).
    std::optional<double> offsideLine() const;

private:
    void openTraces(const AgentSetup& setup);
    void buildView();
    void updateEvents();
    void writeTrace();
    void announceKick(ActionEffector& out) const;
    void wordsInClaim(ActionEffector& out) const;
    void focusOnBall(ActionEffector& out) const;

    AgentSetup setup_;
    core::msg::Side side_;
    int unum_;
    wm::WorldModel wm_;
    skills::WorldView view_;
    GameEvents events_;
    std::vector<core::msg::RefereeMessage> pending_referee_;
    core::PlayMode last_mode_ = core::PlayMode::BeforeKickOff;
    int mode_since_ = 0;
    int last_our_score_ = 0, last_their_score_ = 0;
    int catch_ban_until_ = -1000;
    std::string activity_ = "idle";
    std::ofstream trace_;
    std::ofstream players_trace_;
    bool shut_down_ = false;
};

}  // namespace fuzzball::agent
