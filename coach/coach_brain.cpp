// See coach_brain.hpp.
#include "coach/coach_brain.hpp"

#include "agent/log.hpp"
#include "coach/type_metrics.hpp"

namespace fuzzball::coach {

namespace msg = core::msg;

CoachBrain::CoachBrain(CoachConfig config, std::string team)
    : config_(std::move(config)), team_(std::move(team)),
      formation_roles_(coachRoles(config_.team.formation, config_.coach.wide_min_abs_y_m)),
      log_(agent::logger("coach")) {}

void CoachBrain::onMessage(const core::ServerMessage& m) {
    if (const auto* s = std::get_if<msg::ServerParamMessage>(&m)) {
        sp_ = s->params;
    } else if (const auto* p = std::get_if<msg::PlayerParamMessage>(&m)) {
        pp_ = p->params;
    } else if (const auto* t = std::get_if<msg::PlayerTypeMessage>(&m)) {
        types_[t->type.id] = t->type;
    } else if (const auto* g = std::get_if<msg::SeeGlobalMessage>(&m)) {
        onSeeGlobal(g->view);
    } else if (const auto* c = std::get_if<msg::ChangePlayerTypeMessage>(&m)) {
        if (c->type && !c->goalie) onTypeChanged(c->unum, *c->type);
    } else if (const auto* h = std::get_if<msg::HearMessage>(&m)) {
        if (h->referee && h->referee->play_mode) mode_ = *h->referee->play_mode;
    } else if (const auto* w = std::get_if<msg::WarningReply>(&m)) {
        log_->warn("server: {}", w->reason);  // e.g. no_subs_left, max_of_that_type_on_field
    } else if (const auto* ok = std::get_if<msg::OkReply>(&m)) {
        if (ok->command == "change_player_type") log_->debug("server accepted a change of type");
    }
}

void CoachBrain::onSeeGlobal(const msg::GlobalView& view) {
    time_ = view.time;
    if (time_ > 0 && !kicked_off_) {
        // The server counts pt_max from the first kick-off on over every type used since.
        kicked_off_ = true;
        for (const auto& [unum, type] : type_of_) ++used_since_kickoff_[type];
    }
    present_.clear();
    for (const msg::GlobalPlayer& p : view.players)
        if (p.team == team_) present_[p.unum] = p.goalie;
}

void CoachBrain::onTypeChanged(int unum, int type) {
    type_of_[unum] = type;
    if (!kicked_off_) return;
    ++subs_after_kickoff_;
    ++used_since_kickoff_[type];
}

bool CoachBrain::typesComplete() const {
    for (int id = 0; id < pp_.player_types; ++id)
        if (!types_.count(id)) return false;
    return pp_.player_types > 0;
}

// Everyone there, or no newcomer for team_wait_cycles (the rest are not coming soon);
// never in play_on (the server refuses).
bool CoachBrain::readyToAssign() {
    if (present_.size() != present_seen_) present_seen_ = present_.size(), waited_cycles_ = 0;
    if (!typesComplete() || mode_ == core::PlayMode::PlayOn) return false;
    bool pending = false;
    for (const auto& [unum, goalie] : present_) pending = pending || !assigned_.count(unum);
    if (!pending) return false;
    if (present_.size() >= 11) return true;
    return ++waited_cycles_ > config_.coach.team_wait_cycles;
}

AssignmentRequest CoachBrain::request(const std::set<int>& pending) const {
    AssignmentRequest req;
    for (int id = 0; id < pp_.player_types; ++id) req.types.push_back(types_.at(id));
    for (int unum : pending) {
        const auto role = formation_roles_.find(unum);
        const bool goalie = present_.at(unum);
        req.players[unum] = goalie ? CoachRole::Goalie
                          : role != formation_roles_.end() && role->second != CoachRole::Goalie
                              ? role->second : CoachRole::Midfielder;
    }
    for (const auto& [unum, goalie] : present_) {
        const auto t = type_of_.find(unum);
        const int type = t == type_of_.end() ? 0 : t->second;
        req.current[unum] = type;
        // The players decided on earlier keep their types (the goalie's type 0 too).
        if (!pending.count(unum)) ++req.taken[type];
    }
    for (const auto& [type, used] : used_since_kickoff_)
        req.taken[type] = std::max(req.taken[type], used);
    req.pt_max = pp_.pt_max;
    req.max_changes = kicked_off_ ? std::max(0, pp_.subs_max - subs_after_kickoff_) : -1;
    return req;
}

void CoachBrain::decide(agent::ActionEffector& out) {
    if (!readyToAssign()) return;
    std::set<int> pending;
    for (const auto& [unum, goalie] : present_)
        if (!assigned_.count(unum)) pending.insert(unum);
    const AssignmentRequest req = request(pending);
    for (const TypeChange& c : assignTypes(req, config_.coach.assignment, sp_)) {
        const TypeMetrics m = typeMetrics(req.types[c.type], sp_);
        log_->info("player {} ({}) -> type {}: speed {:.3f}, stamina speed {:.3f}, kickable margin "
                   "{:.3f}, score {:.2f}", c.unum, coachRoleName(c.role), c.type, m.speed,
                   m.stamina, m.kick, c.score);
        out.addAlone("(change_player_type " + std::to_string(c.unum) + " " + std::to_string(c.type) + ")");
        sent_[c.unum] = c.type;
    }
    assigned_.insert(pending.begin(), pending.end());
}

void CoachBrain::shutdown(agent::ShutdownReason reason) {
    log_->info("leaving ({}) after {} type changes", agent::shutdownReasonName(reason), sent_.size());
}

}  // namespace fuzzball::coach
