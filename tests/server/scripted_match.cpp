// See scripted_match.hpp.
#include "tests/server/scripted_match.hpp"

#include <algorithm>

#include "core/messages/server_message.hpp"

namespace fuzzball::server::testing {

namespace {
const std::vector<std::string> kNone;
}

ScriptedMatch::ScriptedMatch(const SimulationOptions& options, const std::string& left,
                             const std::string& right, int players_per_side) {
    sim_ = std::make_unique<Simulation>(options, *this);
    ClientId id = 1;
    for (const std::string& team : {left, right}) {
        for (int i = 0; i < players_per_side; ++i, ++id) {
            const bool goalie = i == 0;
            const std::string init =
                "(init " + team + " (version 19)" + (goalie ? " (goalie)" : "") + ")";
            if (!sim_->connectPlayer(id, init)) continue;
            auto burst = std::move(inbox_[id]);
            inbox_[id].clear();
            auto first = core::parseServerMessage(burst.empty() ? std::string() : burst[0]);
            const auto* reply = first ? std::get_if<core::msg::InitReply>(&*first) : nullptr;
            if (!reply) continue;
            auto p = std::make_unique<tools::ScriptedPlayer>(reply->unum, goalie,
                                                             reply->side.value_or(core::msg::Side::Left));
            for (const std::string& m : burst) {
                auto parsed = core::parseServerMessage(m);
                if (parsed) p->observe(*parsed);
            }
            players_[id] = std::move(p);
        }
        id = players_per_side + 1;
    }
}

ScriptedMatch::~ScriptedMatch() { sim_.reset(); }

void ScriptedMatch::send(ClientId client, std::string_view message) {
    inbox_[client].emplace_back(message);
}

const std::vector<std::string>& ScriptedMatch::received(int id) const {
    auto it = kept_.find(id);
    return it == kept_.end() ? kNone : it->second;
}

bool ScriptedMatch::cycle() {
    if (sim_->gameOver()) return false;
    sim_->step();
    ++steps_;
    if (sim_->gameOver()) return false;
    sim_->sendSensors();
    sim_->sendThink();
    // Answers are collected first and delivered afterwards in client order: messages the
    // deliveries cause (a referee call after a kick) reach the players in the next round.
    std::vector<std::pair<ClientId, std::string>> answers;
    for (auto& [id, p] : players_) {
        auto msgs = std::move(inbox_[id]);
        inbox_[id].clear();
        for (const std::string& m : msgs) {
            if (keep_) kept_[id].push_back(m);
            auto parsed = core::parseServerMessage(m);
            if (!parsed) continue;
            p->observe(*parsed);
            if (std::holds_alternative<core::msg::ThinkMessage>(*parsed))
                answers.emplace_back(id, p->decide() + "(done)");
        }
    }
    if (shuffle_) std::shuffle(answers.begin(), answers.end(), order_rng_);
    for (auto& [id, text] : answers) deliver(id, text);
    if (auto it = injected_.find(steps_); it != injected_.end())
        for (auto& [id, text] : it->second) deliver(id, text);
    return true;
}

void ScriptedMatch::deliver(ClientId id, const std::string& text) {
    sim_->receive(id, text + std::string(1, '\0'));
}

bool ScriptedMatch::connectTrainer() {
    const bool ok = sim_->connectTrainer(kTrainer, "(init (version 19))");
    inbox_[kTrainer].clear();
    return ok;
}

void ScriptedMatch::trainer(const std::string& command) {
    deliver(kTrainer, command);
    inbox_[kTrainer].clear();
}

int ScriptedMatch::play(int max_steps) {
    while (steps_ < max_steps && cycle()) {
    }
    return steps_;
}

}  // namespace fuzzball::server::testing
