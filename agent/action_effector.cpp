// See action_effector.hpp.
#include "agent/action_effector.hpp"

#include <algorithm>

namespace fuzzball::agent {

bool ActionEffector::isBodyCommand(const core::PlayerCommand& c) {
    return std::holds_alternative<core::cmd::Dash>(c) ||
           std::holds_alternative<core::cmd::LegDash>(c) ||
           std::holds_alternative<core::cmd::Turn>(c) ||
           std::holds_alternative<core::cmd::Kick>(c) ||
           std::holds_alternative<core::cmd::LongKick>(c) ||
           std::holds_alternative<core::cmd::Catch>(c) ||
           std::holds_alternative<core::cmd::Move>(c) ||
           std::holds_alternative<core::cmd::Tackle>(c);
}

bool ActionEffector::setBody(const core::PlayerCommand& c) {
    if (body_ || !isBodyCommand(c)) return false;
    body_ = c;
    return true;
}

void ActionEffector::setNeck(const core::cmd::TurnNeck& n) {
    // A zero neck turn is no turn; the server clamps the rest.
    if (std::abs(n.moment) < 0.5) return;
    neck_ = n;
}

void ActionEffector::say(const std::string& text) {
    for (auto& c : other_) {
        if (auto* s = std::get_if<core::cmd::Say>(&c)) {
            *s = core::cmd::Say{text, true};
            return;
        }
    }
    other_.push_back(core::cmd::Say{text, true});
}

std::optional<std::string> ActionEffector::said() const {
    for (const auto& c : other_)
        if (const auto* s = std::get_if<core::cmd::Say>(&c)) return s->message;
    return std::nullopt;
}

void ActionEffector::add(const core::PlayerCommand& c) {
    if (isBodyCommand(c)) {
        setBody(c);
    } else if (const auto* n = std::get_if<core::cmd::TurnNeck>(&c)) {
        setNeck(*n);
    } else if (const auto* v = std::get_if<core::cmd::ChangeView>(&c)) {
        setView(*v);
    } else {
        other_.push_back(c);
    }
}

bool ActionEffector::empty() const { return !body_ && !neck_ && !view_ && other_.empty(); }

std::vector<core::PlayerCommand> ActionEffector::commands() const {
    std::vector<core::PlayerCommand> out;
    if (body_) out.push_back(*body_);
    if (neck_) out.push_back(*neck_);
    if (view_) out.push_back(*view_);
    out.insert(out.end(), other_.begin(), other_.end());
    return out;
}

std::string ActionEffector::datagram() const {
    std::string s;
    for (const auto& c : commands()) s += core::toString(c);
    return s;
}

void ActionEffector::clear() {
    body_.reset();
    neck_.reset();
    view_.reset();
    other_.clear();
    alone_.clear();
}

}  // namespace fuzzball::agent
