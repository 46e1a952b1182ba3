// Which heterogeneous type each player gets: every role rates the types with its weights
// (each metric rescaled to 0..1 over the types on offer), the roles choose in pick order
// (players of one role by uniform number), each the best type still free. The goalie keeps
// type 0 (the default) when asked. The server's limits hold: at most pt_max players of one
// type, and at most max_changes changes (unlimited before the first kick-off).
#pragma once

#include <map>
#include <string_view>
#include <vector>

#include "core/params.hpp"

namespace fuzzball::coach {

enum class CoachRole { Goalie, Forward, Wide, Midfielder, Defender };
std::string_view coachRoleName(CoachRole r);

struct RoleWeights {
    double speed = 0.0;
    double stamina = 0.0;
    double kick = 0.0;
};

struct AssignmentParams {
    std::map<CoachRole, RoleWeights> weights;  // every field role
    std::vector<CoachRole> pick_order;         // field roles, first chooses first
    bool goalie_keeps_default = true;          // goalie -> type 0, and type 0 kept for him
};

struct AssignmentRequest {
    std::vector<core::PlayerType> types;  // on offer; types[i].id == i
    std::map<int, CoachRole> players;     // unum -> role: the players to assign
    std::map<int, int> current;           // unum -> type of every player of ours on the field
    // type -> how many of the pt_max are taken by players outside `players` (and, after the
    // first kick-off, by types used before: the server counts those too).
    std::map<int, int> taken;
    int pt_max = 1;
    int max_changes = -1;  // -1: no limit (before the first kick-off)
};

struct TypeChange {
    int unum = 0;
    int type = 0;
    CoachRole role = CoachRole::Midfielder;
    double score = 0.0;  // the role's rating of the type, 0..sum of the weights
};

// The players of the request with their new type, in pick order; players whose type stays
// are left out. Never more than pt_max of a type (with `taken`), nor more than max_changes.
std::vector<TypeChange> assignTypes(const AssignmentRequest& request, const AssignmentParams& params,
                                    const core::ServerParams& sp);

// Each type's rating by a role (index = type id), for the logs and the tests.
std::vector<double> rateTypes(const std::vector<core::PlayerType>& types, const RoleWeights& w,
                              const core::ServerParams& sp);

}  // namespace fuzzball::coach
