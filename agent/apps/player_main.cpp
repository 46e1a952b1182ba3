// fuzzball-player: one Fuzzball field player process.
#include "agent/decision.hpp"
#include "agent/log.hpp"
#include "agent/player_app.hpp"
#include "agent/player_brain.hpp"

int main(int argc, char** argv) {
    using namespace fuzzball::agent;
    return runPlayerApp(argc, argv, false,
                        [](const AgentSetup& setup, const fuzzball::core::msg::InitReply& init)
                            -> std::unique_ptr<Brain> {
                            auto d = makeDecision(setup.config.decision, setup.config, init.unum);
                            if (!d) {
                                logger("agent")->error("{}", d.error().message);
                                d = makeDecision("baseline", setup.config, init.unum);
                            }
                            return std::make_unique<PlayerBrain>(setup, init, std::move(*d));
                        });
}
