// The online coach's behaviour on the agent's client runtime: it follows the server's
// parameters and player types, which of our players are on the field (see_global, eye on)
// and their types (change_player_type), and before the first kick-off gives every player a
// heterogeneous type by role (type_assignment.hpp). A player who connects later gets his
// type when he appears; after the first kick-off only subs_max changes remain, never in
// play_on.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>

#include <spdlog/spdlog.h>

#include "agent/brain.hpp"
#include "coach/coach_config.hpp"
#include "core/messages/server_message.hpp"

namespace fuzzball::coach {

class CoachBrain : public agent::Brain {
public:
    CoachBrain(CoachConfig config, std::string team);

    void onMessage(const core::ServerMessage& message) override;
    void decide(agent::ActionEffector& out) override;
    void commandsSent(const std::vector<core::PlayerCommand>&) override {}
    void shutdown(agent::ShutdownReason reason) override;

    // What it has changed so far (unum -> type), for the logs and tests.
    const std::map<int, int>& changesSent() const { return sent_; }

private:
    void onSeeGlobal(const core::msg::GlobalView& view);
    void onTypeChanged(int unum, int type);
    bool typesComplete() const;
    bool readyToAssign();
    AssignmentRequest request(const std::set<int>& pending) const;

    CoachConfig config_;
    std::string team_;
    std::map<int, CoachRole> formation_roles_;
    std::shared_ptr<spdlog::logger> log_;
    core::ServerParams sp_;
    core::PlayerParams pp_;
    std::map<int, core::PlayerType> types_;
    std::map<int, bool> present_;      // our players on the field: unum -> goalie
    std::map<int, int> type_of_;       // unum -> current type (0 until told otherwise)
    std::set<int> assigned_;           // players the coach has decided for
    std::map<int, int> sent_;          // unum -> type we asked for
    std::map<int, int> used_since_kickoff_;  // type -> uses counted by the server's pt_max
    int time_ = 0;
    bool kicked_off_ = false;          // time > 0: substitutions count against subs_max
    int subs_after_kickoff_ = 0;
    core::PlayMode mode_ = core::PlayMode::BeforeKickOff;
    int waited_cycles_ = 0;           // cycles since the last newcomer
    size_t present_seen_ = 0;
};

}  // namespace fuzzball::coach
