// See coach_config.hpp.
#include "coach/coach_config.hpp"

#include <algorithm>
#include <cmath>

#include "agent/yaml_reader.hpp"

namespace fuzzball::coach {

namespace {

const std::vector<std::pair<std::string, CoachRole>>& fieldRoles() {
    static const std::vector<std::pair<std::string, CoachRole>> roles = {
        {"forward", CoachRole::Forward}, {"wide", CoachRole::Wide},
        {"midfielder", CoachRole::Midfielder}, {"defender", CoachRole::Defender}};
    return roles;
}

void readWeights(agent::YamlReader& r, const YAML::Node& roles, const std::string& name,
                 RoleWeights& w) {
    const std::string path = "coach.roles." + name;
    const YAML::Node n = r.child(roles, "coach.roles", name, false);
    r.onlyKeys(n, path, {"speed", "stamina", "kick"});
    r.number(n, path, "speed", w.speed, 0.0, 100.0);
    r.number(n, path, "stamina", w.stamina, 0.0, 100.0);
    r.number(n, path, "kick", w.kick, 0.0, 100.0);
    if (w.speed + w.stamina + w.kick <= 0.0) r.fail(path, "at least one weight must be above 0");
}

// coach.pick_order: every field role once.
void readPickOrder(agent::YamlReader& r, const YAML::Node& coach, std::vector<CoachRole>& order) {
    const YAML::Node n = coach.IsMap() ? coach["pick_order"] : YAML::Node();
    if (!n.IsDefined() || n.IsNull()) return;
    if (!n.IsSequence()) {
        r.fail("coach.pick_order", "expected a list of roles (forward, wide, midfielder, defender)");
        return;
    }
    std::vector<CoachRole> read;
    for (size_t i = 0; i < n.size(); ++i) {
        const std::string at = "coach.pick_order[" + std::to_string(i) + "]";
        const std::string name = n[i].IsScalar() ? n[i].Scalar() : "";
        const auto& roles = fieldRoles();
        const auto it = std::find_if(roles.begin(), roles.end(), [&](const auto& e) { return e.first == name; });
        if (it == roles.end()) {
            r.fail(at, "unknown role '" + name + "' (known: forward, wide, midfielder, defender)");
        } else if (std::find(read.begin(), read.end(), it->second) != read.end()) {
            r.fail(at, "role '" + name + "' is listed twice");
        } else {
            read.push_back(it->second);
        }
    }
    if (r.ok() && read.size() != fieldRoles().size())
        r.fail("coach.pick_order", "must list each of forward, wide, midfielder, defender once");
    order = read;
}

}  // namespace

core::Result<CoachConfig> loadCoachConfig(const std::string& path) {
    auto team = agent::loadTeamConfig(path);
    if (!team) return team.error();
    agent::YamlReader r(path);
    YAML::Node root;
    if (!r.load(root)) return r.error();
    CoachConfig c;
    c.team = *team;
    CoachParams& p = c.coach;
    const YAML::Node coach = r.child(root, "", "coach", false);
    r.onlyKeys(coach, "coach", {"goalie_keeps_default", "wide_min_abs_y_m", "team_wait_cycles",
                                "pick_order", "roles"});
    r.boolean(coach, "coach", "goalie_keeps_default", p.assignment.goalie_keeps_default);
    r.number(coach, "coach", "wide_min_abs_y_m", p.wide_min_abs_y_m, 0.0, 34.0);
    r.integer(coach, "coach", "team_wait_cycles", p.team_wait_cycles, 0, 6000);
    readPickOrder(r, coach, p.assignment.pick_order);
    const YAML::Node roles = r.child(coach, "coach", "roles", false);
    std::vector<std::string> names;
    for (const auto& [name, role] : fieldRoles()) names.push_back(name);
    r.onlyKeys(roles, "coach.roles", names);
    for (const auto& [name, role] : fieldRoles()) readWeights(r, roles, name, p.assignment.weights[role]);
    if (!r.ok()) return r.error();
    return c;
}

std::map<int, CoachRole> coachRoles(const agent::Formation& formation, double wide_min_abs_y_m) {
    std::map<int, CoachRole> roles{{1, CoachRole::Goalie}};
    for (int unum = 2; unum <= 11; ++unum) {
        const agent::FormationSlot& s = formation.slot(unum);
        const bool wide = std::abs(s.zone.centre.y()) >= wide_min_abs_y_m;
        switch (s.role) {
            case agent::Role::Goalie: roles[unum] = CoachRole::Goalie; break;
            case agent::Role::Forward: roles[unum] = CoachRole::Forward; break;
            case agent::Role::Midfielder: roles[unum] = wide ? CoachRole::Wide : CoachRole::Midfielder; break;
            case agent::Role::Defender: roles[unum] = wide ? CoachRole::Wide : CoachRole::Defender; break;
        }
    }
    return roles;
}

}  // namespace fuzzball::coach
