// The coach's choice of player types on hand-made types: the fastest go to the roles that
// pick first, the staminas to the midfielders, the goalie keeps type 0, pt_max and the
// change budget hold.
#include <gtest/gtest.h>

#include <map>

#include "coach/coach_config.hpp"
#include "coach/type_assignment.hpp"
#include "coach/type_metrics.hpp"

namespace fuzzball::coach {
namespace {

// A type with a chosen top speed (through the dash power rate) and stamina recovery.
core::PlayerType makeType(int id, double dash_power_rate, double stamina_inc_max,
                          double kickable_margin = 0.7) {
    core::PlayerType t;
    t.id = id;
    t.dash_power_rate = dash_power_rate;
    t.stamina_inc_max = stamina_inc_max;
    t.kickable_margin = kickable_margin;
    return t;
}

// Type 0 the default; 1..3 fast (top speed 1.05 vs 1.0) but tiring; 4..6 slow, long-running.
std::vector<core::PlayerType> handMadeTypes() {
    return {makeType(0, 0.006, 45.0),   makeType(1, 0.0068, 38.0), makeType(2, 0.0067, 39.0),
            makeType(3, 0.0066, 40.0),  makeType(4, 0.0052, 60.0), makeType(5, 0.0051, 62.0),
            makeType(6, 0.0050, 64.0)};
}

AssignmentParams speedOrStamina() {
    AssignmentParams p;
    p.weights[CoachRole::Forward] = {1.0, 0.0, 0.0};
    p.weights[CoachRole::Wide] = {1.0, 0.0, 0.0};
    p.weights[CoachRole::Midfielder] = {0.0, 1.0, 0.0};
    p.weights[CoachRole::Defender] = {0.5, 0.5, 0.0};
    p.pick_order = {CoachRole::Forward, CoachRole::Wide, CoachRole::Midfielder, CoachRole::Defender};
    return p;
}

std::map<int, int> byUnum(const std::vector<TypeChange>& changes) {
    std::map<int, int> m;
    for (const TypeChange& c : changes) m[c.unum] = c.type;
    return m;
}

TEST(TypeMetrics, SpeedIsCappedAndStaminaSpeedFollowsTheRecovery) {
    const core::ServerParams sp;
    const TypeMetrics fast = typeMetrics(makeType(1, 0.0068, 38.0), sp);
    EXPECT_DOUBLE_EQ(fast.speed, 1.05);  // 100 * 0.0068 / 0.6 = 1.133, capped
    EXPECT_NEAR(fast.stamina, 38.0 * 0.0068 / 0.6, 1e-9);
    const TypeMetrics slow = typeMetrics(makeType(4, 0.0052, 60.0), sp);
    EXPECT_NEAR(slow.speed, 100 * 0.0052 / 0.6, 1e-9);
    EXPECT_GT(slow.stamina, fast.stamina);
    core::PlayerType tired = makeType(7, 0.006, 45.0);
    tired.effort_max = 0.8;  // less effort: slower on both counts
    EXPECT_LT(typeMetrics(tired, sp).speed, typeMetrics(makeType(0, 0.006, 45.0), sp).speed);
}

TEST(AssignTypes, FastestToForwardsStaminaToMidfieldersGoalieKeepsDefault) {
    AssignmentRequest req;
    req.types = handMadeTypes();
    req.players = {{1, CoachRole::Goalie}, {10, CoachRole::Forward}, {11, CoachRole::Forward},
                   {7, CoachRole::Midfielder}, {8, CoachRole::Midfielder}};
    for (const auto& [unum, role] : req.players) req.current[unum] = 0;
    const auto got = byUnum(assignTypes(req, speedOrStamina(), core::ServerParams{}));
    EXPECT_EQ(got.count(1), 0u) << "the goalie has type 0 already: no change";
    // Types 1..3 all reach 1.05: the forwards get two of them.
    EXPECT_TRUE(got.at(10) >= 1 && got.at(10) <= 3) << got.at(10);
    EXPECT_TRUE(got.at(11) >= 1 && got.at(11) <= 3) << got.at(11);
    // The midfielders take the two best staminas: 6 then 5.
    EXPECT_EQ(got.at(7), 6);
    EXPECT_EQ(got.at(8), 5);
}

TEST(AssignTypes, RespectsPtMaxAndTypesTakenByOthers) {
    AssignmentRequest req;
    req.types = handMadeTypes();
    for (int unum = 2; unum <= 11; ++unum) req.players[unum] = CoachRole::Midfielder;
    req.taken = {{6, 1}};  // someone outside the request holds type 6
    req.pt_max = 2;
    const auto changes = assignTypes(req, speedOrStamina(), core::ServerParams{});
    std::map<int, int> per_type;
    for (const TypeChange& c : changes) ++per_type[c.type];
    for (const auto& [type, n] : per_type) EXPECT_LE(n + (type == 6 ? 1 : 0), 2) << "type " << type;
    EXPECT_EQ(per_type[6], 1);
    EXPECT_EQ(per_type[5], 2);
    EXPECT_EQ(changes.size(), 10u);  // 7 types x 2 = 14 slots, 1 taken: enough for all
    // pt_max 1 and 7 types, type 0 free (no goalie in the request): 7 of the 10 get a type.
    req.pt_max = 1;
    req.taken.clear();
    EXPECT_EQ(assignTypes(req, speedOrStamina(), core::ServerParams{}).size(), 7u);
}

TEST(AssignTypes, NoFieldPlayerTakesTheGoaliesDefaultType) {
    AssignmentRequest req;
    // Type 0 is the best at everything here: only the goalie may have it.
    req.types = {makeType(0, 0.0068, 55.0), makeType(1, 0.005, 40.0), makeType(2, 0.0051, 41.0)};
    req.players = {{1, CoachRole::Goalie}, {9, CoachRole::Forward}};
    req.current = {{1, 3}, {9, 0}};
    const auto got = byUnum(assignTypes(req, speedOrStamina(), core::ServerParams{}));
    EXPECT_EQ(got.at(1), 0);
    EXPECT_EQ(got.at(9), 2);
    // Without the rule the forward takes it (and the goalie keeps what he has).
    AssignmentParams p = speedOrStamina();
    p.goalie_keeps_default = false;
    const auto free = byUnum(assignTypes(req, p, core::ServerParams{}));
    EXPECT_EQ(free.count(1), 0u);
    EXPECT_EQ(free.count(9), 0u) << "type 0 is his already";
}

TEST(AssignTypes, ChangeBudgetGoesToThePickOrderFirst) {
    AssignmentRequest req;
    req.types = handMadeTypes();
    req.players = {{2, CoachRole::Defender}, {7, CoachRole::Midfielder}, {10, CoachRole::Forward}};
    req.max_changes = 2;
    const auto got = byUnum(assignTypes(req, speedOrStamina(), core::ServerParams{}));
    ASSERT_EQ(got.size(), 2u);
    EXPECT_TRUE(got.count(10) && got.count(7)) << "forward and midfielder pick before the defender";
    req.max_changes = 0;
    EXPECT_TRUE(assignTypes(req, speedOrStamina(), core::ServerParams{}).empty());
}

TEST(AssignTypes, PickOrderDecidesWhoGetsTheFastest) {
    AssignmentRequest req;
    req.types = {makeType(0, 0.006, 45.0), makeType(1, 0.0068, 38.0), makeType(2, 0.0050, 54.0)};
    req.players = {{5, CoachRole::Wide}, {10, CoachRole::Forward}};
    AssignmentParams p = speedOrStamina();
    p.goalie_keeps_default = false;
    EXPECT_EQ(byUnum(assignTypes(req, p, core::ServerParams{})).at(10), 1);
    p.pick_order = {CoachRole::Wide, CoachRole::Forward, CoachRole::Midfielder, CoachRole::Defender};
    EXPECT_EQ(byUnum(assignTypes(req, p, core::ServerParams{})).at(5), 1);
}

TEST(CoachRoles, FromTheShippedFormation) {
    auto config = loadCoachConfig(std::string(FUZZBALL_SOURCE_DIR) + "/config/team.yaml");
    ASSERT_TRUE(config) << config.error().message;
    const auto roles = coachRoles(config->team.formation, config->coach.wide_min_abs_y_m);
    EXPECT_EQ(roles.at(1), CoachRole::Goalie);
    EXPECT_EQ(roles.at(2), CoachRole::Wide);        // defender at y -20
    EXPECT_EQ(roles.at(3), CoachRole::Defender);    // centre back at y -7
    EXPECT_EQ(roles.at(6), CoachRole::Wide);        // midfielder at y -20
    EXPECT_EQ(roles.at(7), CoachRole::Midfielder);
    EXPECT_EQ(roles.at(10), CoachRole::Forward);
    EXPECT_EQ(roles.at(11), CoachRole::Forward);
}

}  // namespace
}  // namespace fuzzball::coach
