// See team_config.hpp.
#include "agent/team_config.hpp"

#include <filesystem>
#include <fstream>

#include "agent/decision.hpp"
#include "agent/yaml_reader.hpp"

namespace fuzzball::agent {

namespace fs = std::filesystem;

namespace {

// The top-level names, the client timing and the role logic; the formation file's name
// (relative to team.yaml's folder) goes to `formation`.
void readTopAndClient(YamlReader& r, const YAML::Node& root, TeamConfig& c, std::string& formation) {
    r.onlyKeys(root, "", {"decision", "formation", "log_level", "client", "roles", "set_plays",
                          "baseline", "stamina", "goalie", "tackle", "opponents", "fullstate", "coach"});
    // coach: read and validated by fuzzball-coach (coach/coach_config.cpp).
    r.text(root, "", "decision", c.decision, decisionNames(), true);
    r.text(root, "", "formation", formation, {}, true);
    r.text(root, "", "log_level", c.log_level, {"trace", "debug", "info", "warn", "error", "off"});

    const YAML::Node client = r.child(root, "", "client", false);
    r.onlyKeys(client, "client", {"server_wait_seconds", "see_wait_ms", "announce_kicks",
                                  "ball_in_claims", "opponents_in_claims", "focus_on_ball",
                                  "wide_view_beyond_m", "look_at_ball_within_m",
                                  "chaser_look_at_ball_within_m", "silence_timeout_s"});
    if (client.IsMap() && client["silence_timeout_s"])
        r.fail("client.silence_timeout_s", "renamed: use client.server_wait_seconds (whole seconds)");
    r.integer(client, "client", "server_wait_seconds", c.server_wait_seconds, 1, 3600);
    r.integer(client, "client", "see_wait_ms", c.see_wait_ms, 0, 90);
    r.boolean(client, "client", "announce_kicks", c.announce_kicks);
    r.boolean(client, "client", "ball_in_claims", c.ball_in_claims);
    r.boolean(client, "client", "opponents_in_claims", c.opponents_in_claims);
    r.boolean(client, "client", "focus_on_ball", c.focus_on_ball);
    r.number(client, "client", "wide_view_beyond_m", c.wide_view_beyond_m, 0, 200);
    r.number(client, "client", "look_at_ball_within_m", c.look_at_ball_within_m, 0, 200);
    r.number(client, "client", "chaser_look_at_ball_within_m", c.chaser_look_at_ball_within_m, 0, 200);
}

void readRoles(YamlReader& r, const YAML::Node& root, TeamConfig& c) {
    const YAML::Node roles = r.child(root, "", "roles", false);
    r.onlyKeys(roles, "roles", {"position_value_weight_cycles", "tie_margin_cycles",
                                "keep_bonus_cycles", "max_teammate_age_cycles",
                                "second_presser_goal_dist_m", "second_presser_run_speed",
                                "second_presser_reach_m",
                                "contested_clear_x", "pass_call_cycles"});
    r.number(roles, "roles", "contested_clear_x", c.roles.contested_clear_x, -52.5, 52.5);
    r.number(roles, "roles", "second_presser_goal_dist_m", c.roles.second_presser_goal_dist_m, 0, 120);
    r.number(roles, "roles", "second_presser_run_speed", c.roles.second_presser_run_speed, 0, 3);
    r.number(roles, "roles", "second_presser_reach_m", c.roles.second_presser_reach_m, 0.1, 5);
    r.number(roles, "roles", "position_value_weight_cycles", c.roles.position_value_weight_cycles, 0, 50);
    r.number(roles, "roles", "tie_margin_cycles", c.roles.tie_margin_cycles, 0, 20);
    r.number(roles, "roles", "keep_bonus_cycles", c.roles.keep_bonus_cycles, 0, 20);
    r.integer(roles, "roles", "max_teammate_age_cycles", c.roles.max_teammate_age_cycles, 0, 200);
    r.integer(roles, "roles", "pass_call_cycles", c.roles.pass_call_cycles, 0, 50);
}

// Set plays, what we assume of opponents, the fullstate parts used, tackles.
void readPlayAndModels(YamlReader& r, const YAML::Node& root, TeamConfig& c) {
    const YAML::Node sp = r.child(root, "", "set_plays", false);
    r.onlyKeys(sp, "set_plays", {"taker_wait_cycles", "taker_timeout_cycles", "clearance_m"});
    r.integer(sp, "set_plays", "taker_wait_cycles", c.set_plays.taker_wait_cycles, 0, 90);
    r.integer(sp, "set_plays", "taker_timeout_cycles", c.set_plays.taker_timeout_cycles, 1, 95);
    r.number(sp, "set_plays", "clearance_m", c.set_plays.clearance_m, 9.15, 30.0);
    if (c.set_plays.taker_wait_cycles >= c.set_plays.taker_timeout_cycles)
        r.fail("set_plays.taker_wait_cycles", "must be below set_plays.taker_timeout_cycles");

    const YAML::Node opp = r.child(root, "", "opponents", false);
    r.onlyKeys(opp, "opponents", {"unknown_type", "reach_per_age_m"});
    r.number(opp, "opponents", "reach_per_age_m", c.opponents.reach_per_age_m, 0.0, 1.0);
    std::string unknown_type = "default";
    r.text(opp, "opponents", "unknown_type", unknown_type, {"default", "fastest"});
    c.opponents.fastest_unknown_type = unknown_type == "fastest";

    const YAML::Node fs = r.child(root, "", "fullstate", false);
    r.onlyKeys(fs, "fullstate", {"self", "ball", "players", "types"});
    r.boolean(fs, "fullstate", "self", c.fullstate.self);
    r.boolean(fs, "fullstate", "ball", c.fullstate.ball);
    r.boolean(fs, "fullstate", "players", c.fullstate.players);
    r.boolean(fs, "fullstate", "types", c.fullstate.types);

    const YAML::Node tk = r.child(root, "", "tackle", false);
    r.onlyKeys(tk, "tackle", {"min_probability", "through_opponent"});
    r.number(tk, "tackle", "min_probability", c.tackle.min_probability, 0.0, 1.01);
    std::string through = "never";
    r.text(tk, "tackle", "through_opponent", through, {"never", "outside_our_area", "always"});
    c.tackle.through_opponent = through == "always"             ? skills::TackleThrough::Always
                                : through == "outside_our_area" ? skills::TackleThrough::OutsideOurArea
                                                                : skills::TackleThrough::Never;
}

void readBaseline(YamlReader& r, const YAML::Node& root, TeamConfig& c) {
    const YAML::Node b = r.child(root, "", "baseline", false);
    r.onlyKeys(b, "baseline", {"shoot_distance_m", "pass_min_m", "pass_max_m", "pass_back_m",
                               "max_teammate_age", "pressed_m", "own_area_clear_x", "pass_gain_m",
                               "pass_safety_cycles", "through_lead_m", "pass_end_speed",
                               "through_end_speed", "shot_safety_cycles",
                               "dribble_safety_cycles", "dribble_kick_m", "pass_min_end_speed",
                               "multi_kick_delay_cycles", "through_passes",
                               "through_extra_safety_cycles"});
    BaselineParams& bp = c.baseline;
    skills::OptionParams& op = bp.options;
    r.number(b, "baseline", "shoot_distance_m", bp.shoot_distance_m, 0, 60);
    r.number(b, "baseline", "pressed_m", bp.pressed_m, 0, 20);
    r.number(b, "baseline", "own_area_clear_x", bp.own_area_clear_x, -52.5, 52.5);
    r.number(b, "baseline", "pass_gain_m", bp.pass_gain_m, -30, 30);
    r.number(b, "baseline", "pass_min_m", op.pass_min_m, 0, 60);
    r.number(b, "baseline", "pass_max_m", op.pass_max_m, 1, 80);
    r.number(b, "baseline", "pass_back_m", op.pass_back_m, 0, 60);
    r.integer(b, "baseline", "max_teammate_age", op.max_teammate_age, 0, 100);
    r.integer(b, "baseline", "pass_safety_cycles", op.pass_safety_cycles, -5, 20);
    r.boolean(b, "baseline", "through_passes", op.through_passes);
    r.number(b, "baseline", "through_lead_m", op.through_lead_m, 0, 30);
    r.integer(b, "baseline", "through_extra_safety_cycles", op.through_extra_safety_cycles, 0, 20);
    r.number(b, "baseline", "pass_end_speed", op.pass_end_speed, 0.1, 3.0);
    r.number(b, "baseline", "through_end_speed", op.through_end_speed, 0.1, 3.0);
    r.number(b, "baseline", "pass_min_end_speed", op.min_end_speed, 0.0, 3.0);
    r.integer(b, "baseline", "multi_kick_delay_cycles", op.multi_kick_delay_cycles, 0, 5);
    r.integer(b, "baseline", "shot_safety_cycles", op.shot_safety_cycles, -5, 20);
    r.integer(b, "baseline", "dribble_safety_cycles", op.dribble_safety_cycles, -5, 20);
    r.number(b, "baseline", "dribble_kick_m", op.dribble_kick_m, 0.5, 10);
    if (op.pass_min_m >= op.pass_max_m)
        r.fail("baseline.pass_min_m", "must be below baseline.pass_max_m");
}

void readStaminaAndGoalie(YamlReader& r, const YAML::Node& root, TeamConfig& c) {
    const YAML::Node st = r.child(root, "", "stamina", false);
    r.onlyKeys(st, "stamina", {"chase_reserve", "position_reserve", "goalie_guard_reserve",
                               "urgent_ball_dist_m", "capacity_share", "min_position_power"});
    r.number(st, "stamina", "urgent_ball_dist_m", c.stamina.urgent_ball_dist_m, 0, 150);
    r.number(st, "stamina", "capacity_share", c.stamina.capacity_share, 0, 10);
    r.number(st, "stamina", "min_position_power", c.stamina.min_position_power, 0, 100);
    r.number(st, "stamina", "chase_reserve", c.stamina.chase_reserve, 0, 8000);
    r.number(st, "stamina", "position_reserve", c.stamina.position_reserve, 0, 8000);
    r.number(st, "stamina", "goalie_guard_reserve", c.stamina.goalie_guard_reserve, 0, 8000);

    const YAML::Node g = r.child(root, "", "goalie", false);
    r.onlyKeys(g, "goalie", {"line_depth_m", "guard_advance_share", "guard_max_depth_m",
                             "face_ball_within_m", "face_ball_tolerance_deg", "max_advance_m", "leave_goal_margin_cycles",
                             "kick_out_wait_cycles", "watch_ball_within_m", "no_recatch_cycles",
                             "rush_within_m"});
    r.integer(g, "goalie", "no_recatch_cycles", c.goalie.no_recatch_cycles, 0, 100);
    r.number(g, "goalie", "rush_within_m", c.goalie.rush_within_m, 0, 20.0);
    r.number(g, "goalie", "line_depth_m", c.goalie.line_depth_m, 0, 5.5);
    r.number(g, "goalie", "guard_advance_share", c.goalie.guard_advance_share, 0, 1);
    r.number(g, "goalie", "guard_max_depth_m", c.goalie.guard_max_depth_m, 0, 16.0);
    r.number(g, "goalie", "face_ball_within_m", c.goalie.face_ball_within_m, 0, 60.0);
    r.number(g, "goalie", "face_ball_tolerance_deg", c.goalie.face_ball_tolerance_deg, 0, 180.0);
    r.number(g, "goalie", "max_advance_m", c.goalie.max_advance_m, 0, 16.5);
    r.number(g, "goalie", "watch_ball_within_m", c.goalie.watch_ball_within_m, 0, 120);
    r.number(g, "goalie", "leave_goal_margin_cycles", c.goalie.leave_goal_margin_cycles, 0, 20);
    r.integer(g, "goalie", "kick_out_wait_cycles", c.goalie.kick_out_wait_cycles, 0, 90);
}

}  // namespace

core::Result<TeamConfig> readTeamConfig(std::istream& in, const std::string& path) {
    YamlReader r(path);
    YAML::Node root;
    if (!r.parse(in, root)) return r.error();
    TeamConfig c;
    c.file = path;
    std::string formation = "formation.yaml";
    readTopAndClient(r, root, c, formation);
    readRoles(r, root, c);
    readPlayAndModels(r, root, c);
    readBaseline(r, root, c);
    readStaminaAndGoalie(r, root, c);
    if (!r.ok()) return r.error();
    fs::path fp(formation);
    if (fp.is_relative()) fp = fs::path(path).parent_path() / fp;
    c.formation_file = fp.lexically_normal().string();
    return c;
}

core::Result<TeamConfig> loadTeamConfig(const std::string& path) {
    std::ifstream in(path);
    if (!in) return core::makeError(path + ": cannot open the file");
    auto c = readTeamConfig(in, path);
    if (!c) return c;
    auto f = loadFormation(c->formation_file);
    if (!f) return f.error();
    c->formation = *f;
    return c;
}

}  // namespace fuzzball::agent
