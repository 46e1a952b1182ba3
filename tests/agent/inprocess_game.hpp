// An in-process game for agent and goalie tests: one server::Simulation stepped by hand in
// synch-mode order (step, sensors, think), our Brains fed with the datagrams it sends and
// answering with their commands plus (done), exactly as the UDP client does, and a trainer
// connection for drills. No sockets, no clocks: a drill of hundreds of cycles takes a second.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agent/action_effector.hpp"
#include "agent/brain.hpp"
#include "core/messages/server_message.hpp"
#include "server/simulation.hpp"

namespace fuzzball::test {

class InProcessGame : public server::Outbox {
public:
    using Factory = std::function<std::unique_ptr<agent::Brain>(const core::msg::InitReply&)>;

    explicit InProcessGame(const server::SimulationOptions& opt) : sim_(opt, *this) {}

    void send(server::ClientId id, std::string_view message) override {
        inbox_[id].emplace_back(message.substr(0, message.find('\0')));
    }

    // A player driven by a Brain; returns its client id (-1 if refused).
    int addPlayer(const std::string& team, bool goalie, const Factory& factory) {
        const int id = next_id_++;
        std::string init = "(init " + team + " (version 19)" + (goalie ? " (goalie)" : "") + ")";
        if (!sim_.connectPlayer(id, init)) return -1;
        auto msgs = take(id);
        for (size_t i = 0; i < msgs.size(); ++i) {
            auto parsed = core::parseServerMessage(msgs[i]);
            if (!parsed) continue;
            if (const auto* reply = std::get_if<core::msg::InitReply>(&*parsed)) {
                brains_[id] = factory(*reply);
                brains_[id]->onMessage(*parsed);
                for (size_t j = i + 1; j < msgs.size(); ++j) deliver(id, msgs[j]);
                break;
            }
        }
        return id;
    }
    // A player without a brain whose commands the test sends itself (its messages dropped).
    int addScripted(const std::string& team, bool goalie = false) {
        const int id = next_id_++;
        std::string init = "(init " + team + " (version 19)" + (goalie ? " (goalie)" : "") + ")";
        if (!sim_.connectPlayer(id, init)) return -1;
        take(id);
        scripted_.push_back(id);
        return id;
    }
    bool addTrainer() {
        trainer_ = next_id_++;
        const bool ok = sim_.connectTrainer(trainer_, "(init (version 19))");
        take(trainer_);
        return ok;
    }
    void trainer(const std::string& command) {
        sim_.receive(trainer_, command);
        take(trainer_);
    }
    // Commands of a scripted player for this cycle (sent with the brains' commands).
    void scripted(int id, const std::string& commands) { scripted_cmds_[id] += commands; }

    // One synch-mode cycle.
    void cycle() {
        sim_.step();
        sim_.sendSensors();
        sim_.sendThink();
        for (auto& [id, brain] : brains_) {
            for (const auto& m : take(id)) deliver(id, m);
            agent::ActionEffector out;
            brain->decide(out);
            sim_.receive(id, out.datagram() + "(done)");
            brain->commandsSent(out.commands());
        }
        for (int id : scripted_) {
            take(id);
            sim_.receive(id, scripted_cmds_[id] + "(done)");
            scripted_cmds_[id].clear();
        }
        if (trainer_ >= 0) take(trainer_);
    }

    server::Simulation& sim() { return sim_; }
    const server::World& world() const { return sim_.world(); }
    agent::Brain* brain(int id) { return brains_.count(id) ? brains_[id].get() : nullptr; }

    void shutdownAll(agent::ShutdownReason r) {
        for (auto& [id, b] : brains_) b->shutdown(r);
    }

private:
    std::vector<std::string> take(int id) {
        std::vector<std::string> v;
        v.swap(inbox_[id]);
        return v;
    }
    void deliver(int id, const std::string& m) {
        auto parsed = core::parseServerMessage(m);
        if (parsed) brains_[id]->onMessage(*parsed);
    }

    server::Simulation sim_;
    std::map<int, std::vector<std::string>> inbox_;
    std::map<int, std::unique_ptr<agent::Brain>> brains_;
    std::vector<int> scripted_;
    std::map<int, std::string> scripted_cmds_;
    int trainer_ = -1;
    int next_id_ = 1;
};

}  // namespace fuzzball::test
