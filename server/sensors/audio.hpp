// Hearing (reference 2.8): referee messages go out at once; player and trainer messages
// are queued and delivered in the next sensor phase with the range and capacity rules.
#pragma once

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "server/world/world.hpp"

namespace fuzzball::server {

class Audio {
public:
    void playerSaid(int speaker_index, std::string message) {
        pending_.push_back({speaker_index, std::move(message)});
    }
    void trainerSaid(std::string message) { coach_.push_back(std::move(message)); }

    // Delivers everything queued since the last call. `send(listener_index, text)`.
    void deliver(const World& w,
                 const std::function<void(int, const std::string&)>& send);

    // What rcssserver makes of the trainer's (say MSG), given MSG: the longest prefix of the
    // characters its scan takes ([-0-9a-zA-Z ().+*/?<>_], the command's closing parenthesis
    // included), cut to `max_size` (say_coach_msg_size), else without a last ')'. Empty: the
    // scan took nothing (illegal_command_form).
    static std::string trainerSayText(std::string_view msg, int max_size);
    // The trainer hears its own say (ear on) at once, in the players' form with "referee".
    static std::string trainerToItself(int time, std::string_view msg);
    static std::string refereeToPlayer(int time, std::string_view msg);
    static std::string refereeToTrainer(int time, std::string_view msg);
    static std::string playerToTrainer(int time, const World& w, const Player& speaker,
                                       std::string_view msg);

private:
    struct Said {
        int speaker;
        std::string text;
    };
    std::vector<Said> pending_;
    std::vector<std::string> coach_;
};

}  // namespace fuzzball::server
