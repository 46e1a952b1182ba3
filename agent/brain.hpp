// What the client runtime drives: a Brain gets every server message, decides once per cycle
// into an ActionEffector, hears back what was sent, and is told when and why the game ends
// for it. PlayerBrain (field players) and GoalieBrain implement it; tests drive brains
// without any network.
#pragma once

#include <string_view>
#include <vector>

#include "agent/action_effector.hpp"
#include "core/messages/server_message.hpp"

namespace fuzzball::agent {

enum class ShutdownReason {
    TimeOver,      // the referee said time_over
    Signal,        // SIGINT / SIGTERM
    ServerSilent,  // no message within the silence timeout: the server is gone
};
std::string_view shutdownReasonName(ShutdownReason r);

class Brain {
public:
    virtual ~Brain() = default;
    // Every datagram the server sent, parsed, in arrival order (the init reply first).
    virtual void onMessage(const core::ServerMessage& message) = 0;
    // This cycle's commands. Called at most once per server cycle.
    virtual void decide(ActionEffector& out) = 0;
    // What was sent after decide (possibly nothing), so the world model can predict.
    virtual void commandsSent(const std::vector<core::PlayerCommand>& sent) = 0;
    // The end, for whatever reason; last call before the process exits. Learning saves here.
    virtual void shutdown(ShutdownReason reason) = 0;
};

}  // namespace fuzzball::agent
