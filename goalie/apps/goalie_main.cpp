// fuzzball-goalie: the Fuzzball goalie process (connects with (goalie)).
#include "agent/player_app.hpp"
#include "goalie/goalie_brain.hpp"

int main(int argc, char** argv) {
    using namespace fuzzball;
    return agent::runPlayerApp(argc, argv, true,
                               [](const agent::AgentSetup& setup, const core::msg::InitReply& init)
                                   -> std::unique_ptr<agent::Brain> {
                                   return std::make_unique<goalie::GoalieBrain>(setup, init);
                               });
}
