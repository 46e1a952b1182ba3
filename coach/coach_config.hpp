// The coach's part of config/team.yaml (the `coach:` section) with the rest of the team
// configuration (client timing, the formation the roles come from). Validated on load:
// every error names the file and the key.
#pragma once

#include <map>
#include <string>

#include "agent/team_config.hpp"
#include "coach/type_assignment.hpp"
#include "core/result.hpp"

namespace fuzzball::coach {

struct CoachParams {
    AssignmentParams assignment{
        {{CoachRole::Forward, {1.0, 0.3, 0.2}},
         {CoachRole::Wide, {1.0, 0.5, 0.0}},
         {CoachRole::Midfielder, {0.3, 1.0, 0.1}},
         {CoachRole::Defender, {0.6, 0.4, 0.0}}},
        {CoachRole::Forward, CoachRole::Wide, CoachRole::Midfielder, CoachRole::Defender},
        true};
    // A defender or midfielder whose zone centre is this far from the long axis (|y|, m) or
    // further plays wide.
    double wide_min_abs_y_m = 15.0;
    // Cycles (see_global messages) to wait for the whole team before assigning the players
    // that are there; later arrivals get a type when they appear.
    int team_wait_cycles = 30;
};

struct CoachConfig {
    agent::TeamConfig team;
    CoachParams coach;
};

core::Result<CoachConfig> loadCoachConfig(const std::string& path);

// The role the coach sees in each formation slot (unum 1..11; 1 is the goalie).
std::map<int, CoachRole> coachRoles(const agent::Formation& formation, double wide_min_abs_y_m);

}  // namespace fuzzball::coach
