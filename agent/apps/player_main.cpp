// fuzzball-player: one Fuzzball field player process.
#include <iostream>

#include "agent/decision.hpp"
#include "agent/player_app.hpp"
#include "agent/player_brain.hpp"

int main(int argc, char** argv) {
    using namespace fuzzball::agent;
    return runPlayerApp(argc, argv, false,
                        [](const AgentSetup& setup, const fuzzball::core::msg::InitReply& init)
                            -> std::unique_ptr<Brain> {
                            auto d = makeDecision(setup.config.decision, setup.config, init.unum);
                            if (!d) {
                                // Playing on with another decision would hide the fault and
                                // waste a training game: stop, and leave the file alone.
                                std::cerr << "fuzzball-player " << init.unum << ": cannot build the '"
                                          << setup.config.decision
                                          << "' decision: " << d.error().message << "\n";
                                return nullptr;
                            }
                            return std::make_unique<PlayerBrain>(setup, init, std::move(*d));
                        });
}
