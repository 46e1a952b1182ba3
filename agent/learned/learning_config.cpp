// See learning_config.hpp.
#include "agent/learned/learning_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "agent/yaml_reader.hpp"
#include "learning/learner_factory.hpp"

namespace fuzzball::agent::learned {

namespace fs = std::filesystem;

namespace {

void range(YamlReader& r, const YAML::Node& parent, const std::string& path, const std::string& key,
           Range& out, double lo, double hi) {
    YAML::Node n = r.child(parent, path, key, false);
    if (!n.IsDefined()) return;
    const std::string where = joinKey(path, key);
    if (!n.IsSequence() || n.size() != 2) {
        r.fail(where, "expected [min, max]");
        return;
    }
    Range v;
    try {
        v.min = n[0].as<double>();
        v.max = n[1].as<double>();
    } catch (const YAML::Exception&) {
        r.fail(where, "expected two numbers [min, max]");
        return;
    }
    if (!(v.min < v.max) || v.min < lo || v.max > hi) {
        r.fail(where, "need min < max within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return;
    }
    out = v;
}

std::string folder(const std::string& value, const fs::path& base) {
    if (value.empty()) return {};
    fs::path p(value);
    if (p.is_relative()) p = base / p;
    return fs::absolute(p).lexically_normal().string();
}

}  // namespace

core::Result<LearningConfig> loadLearningConfig(const std::string& path) {
    YamlReader r(path);
    YAML::Node root;
    if (!r.load(root)) return r.error();
    LearningConfig c;
    c.file = path;
    r.onlyKeys(root, "", {"learning", "algorithm", "labels", "learner", "initial_return", "heuristic_bonus", "vectors_dir",
                          "decisions_dir", "checkpoint_cycles", "outcome_timeout_cycles", "seed",
                          "pass", "dribble", "shoot", "rewards"});
    std::string on = "on";
    r.text(root, "", "learning", on, {"on", "off"});
    c.learning = on == "on";
    r.text(root, "", "algorithm", c.algorithm, learning::learnerNames());
    r.integer(root, "", "labels", c.labels, 2, 9);
    if (YAML::Node l = r.child(root, "", "learner", false); l.IsDefined()) {
        if (l.IsMap() && static_cast<const YAML::Node&>(l)["initial_q"])
            r.fail("learner.initial_q", "the decision sets q(k) per activity: use initial_return");
        try {
            c.learner = learning::learnerParamsFromYaml(l, path + ": learner");
            learning::validate(c.learner);
        } catch (const std::exception& e) {
            r.fail("learner", e.what());
        }
    }
    r.number(root, "", "initial_return", c.initial_return, -1000, 1000);
    r.number(root, "", "heuristic_bonus", c.heuristic_bonus, 0, 1000);
    std::string vectors = c.vectors_dir, decisions = c.decisions_dir;
    r.text(root, "", "vectors_dir", vectors, {});
    r.text(root, "", "decisions_dir", decisions, {});
    r.integer(root, "", "checkpoint_cycles", c.checkpoint_cycles, 0, 1000000);
    r.integer(root, "", "outcome_timeout_cycles", c.outcome_timeout_cycles, 1, 10000);
    int seed = static_cast<int>(c.seed);
    r.integer(root, "", "seed", seed, 0, 2000000000);
    c.seed = static_cast<unsigned>(seed);

    const YAML::Node p = r.child(root, "", "pass", false);
    r.onlyKeys(p, "pass", {"max_teammate_age_cycles", "min_distance_m", "max_distance_m",
                           "clear_line_m", "cone_deg", "cone_beyond_m", "opponents", "distance_m",
                           "forward_m", "safe_margin_cycles", "through_passes"});
    r.integer(p, "pass", "max_teammate_age_cycles", c.pass.max_teammate_age_cycles, 0, 1000);
    r.number(p, "pass", "min_distance_m", c.pass.min_distance_m, 0, 120);
    r.number(p, "pass", "max_distance_m", c.pass.max_distance_m, 0, 120);
    r.number(p, "pass", "clear_line_m", c.pass.clear_line_m, 0, 10);
    r.number(p, "pass", "cone_deg", c.pass.cone_deg, 1, 180);
    r.number(p, "pass", "cone_beyond_m", c.pass.cone_beyond_m, 0, 50);
    r.integer(p, "pass", "safe_margin_cycles", c.pass.safe_margin_cycles, kNoMarginCheck, 50);
    r.boolean(p, "pass", "through_passes", c.pass.through_passes);
    range(r, p, "pass", "opponents", c.pass.opponents, 0, 11);
    range(r, p, "pass", "distance_m", c.pass.distance_m, 0, 130);
    range(r, p, "pass", "forward_m", c.pass.forward_m, -110, 110);
    if (c.pass.min_distance_m >= c.pass.max_distance_m)
        r.fail("pass.min_distance_m", "must be below pass.max_distance_m");

    const YAML::Node d = r.child(root, "", "dribble", false);
    r.onlyKeys(d, "dribble", {"cone_deg", "look_ahead_m", "off_pitch_check_m", "opponents",
                              "goal_angle_deg", "safe_margin_cycles", "max_goal_angle_deg",
                              "unsafe_when_none_safe", "field_position", "field_x_m",
                              "pressure", "pressure_m"});
    r.number(d, "dribble", "cone_deg", c.dribble.cone_deg, 1, 180);
    r.number(d, "dribble", "look_ahead_m", c.dribble.look_ahead_m, 1, 50);
    r.number(d, "dribble", "off_pitch_check_m", c.dribble.off_pitch_check_m, 0, 50);
    r.integer(d, "dribble", "safe_margin_cycles", c.dribble.safe_margin_cycles, kNoMarginCheck, 50);
    r.number(d, "dribble", "max_goal_angle_deg", c.dribble.max_goal_angle_deg, 0, 180);
    r.boolean(d, "dribble", "unsafe_when_none_safe", c.dribble.unsafe_when_none_safe);
    range(r, d, "dribble", "opponents", c.dribble.opponents, 0, 11);
    range(r, d, "dribble", "goal_angle_deg", c.dribble.goal_angle_deg, 0, 180);
    r.boolean(d, "dribble", "field_position", c.dribble.field_position);
    range(r, d, "dribble", "field_x_m", c.dribble.field_x_m, -52.5, 52.5);
    r.boolean(d, "dribble", "pressure", c.dribble.pressure);
    range(r, d, "dribble", "pressure_m", c.dribble.pressure_m, 0, 120);

    const YAML::Node s = r.child(root, "", "shoot", false);
    r.onlyKeys(s, "shoot", {"max_distance_m", "cone_deg", "goal_x_m", "point_spacing_m",
                            "opponents", "goalie_dy_m", "distance_m", "safe_margin_cycles"});
    r.number(s, "shoot", "max_distance_m", c.shoot.max_distance_m, 1, 130);
    r.number(s, "shoot", "cone_deg", c.shoot.cone_deg, 1, 180);
    r.number(s, "shoot", "goal_x_m", c.shoot.goal_x_m, 50, 60);
    r.number(s, "shoot", "point_spacing_m", c.shoot.point_spacing_m, 0.1, 3);
    r.integer(s, "shoot", "safe_margin_cycles", c.shoot.safe_margin_cycles, kNoMarginCheck, 50);
    range(r, s, "shoot", "opponents", c.shoot.opponents, 0, 11);
    range(r, s, "shoot", "goalie_dy_m", c.shoot.goalie_dy_m, 0, 70);
    range(r, s, "shoot", "distance_m", c.shoot.distance_m, 0, 130);

    const YAML::Node w = r.child(root, "", "rewards", false);
    r.onlyKeys(w, "rewards", {"pass_forward_max", "pass_backward_start", "pass_backward_min",
                              "pass_full_gain_m", "pass_intercepted", "dribble_max",
                              "dribble_lost", "shoot_goal", "shoot_lost", "timeout",
                              "progress_per_m", "lost_depth_extra"});
    RewardConfig& rw = c.rewards;
    r.number(w, "rewards", "pass_forward_max", rw.pass_forward_max, -1000, 1000);
    r.number(w, "rewards", "pass_backward_start", rw.pass_backward_start, -1000, 1000);
    r.number(w, "rewards", "pass_backward_min", rw.pass_backward_min, -1000, 1000);
    r.number(w, "rewards", "pass_full_gain_m", rw.pass_full_gain_m, 0.1, 110);
    r.number(w, "rewards", "pass_intercepted", rw.pass_intercepted, -1000, 1000);
    r.number(w, "rewards", "dribble_max", rw.dribble_max, -1000, 1000);
    r.number(w, "rewards", "dribble_lost", rw.dribble_lost, -1000, 1000);
    r.number(w, "rewards", "shoot_goal", rw.shoot_goal, -1000, 1000);
    r.number(w, "rewards", "shoot_lost", rw.shoot_lost, -1000, 1000);
    r.number(w, "rewards", "timeout", rw.timeout, -1000, 1000);
    r.number(w, "rewards", "progress_per_m", rw.progress_per_m, -100, 100);
    r.number(w, "rewards", "lost_depth_extra", rw.lost_depth_extra, -1000, 1000);

    if (!r.ok()) return r.error();
    const fs::path base = fs::path(path).parent_path();
    c.vectors_dir = folder(vectors, base);
    c.decisions_dir = folder(decisions, base);
    return c;
}

core::Result<LearningConfig> applyEnvironment(LearningConfig c) {
    const fs::path cwd = fs::current_path();
    if (const char* v = std::getenv("FUZZBALL_LEARNING"); v && *v) {
        const std::string s(v);
        if (s != "on" && s != "off")
            return core::makeError("FUZZBALL_LEARNING (--learning) must be on or off, not '" + s + "'");
        c.learning = s == "on";
    }
    if (const char* v = std::getenv("FUZZBALL_VECTORS_DIR"); v && *v) c.vectors_dir = folder(v, cwd);
    if (const char* v = std::getenv("FUZZBALL_DECISIONS_DIR"); v && *v) c.decisions_dir = folder(v, cwd);
    if (const char* v = std::getenv("FUZZBALL_ALGORITHM"); v && *v) {
        const std::string s(v);
        const auto& names = learning::learnerNames();
        if (std::find(names.begin(), names.end(), s) == names.end())
            return core::makeError("FUZZBALL_ALGORITHM must be one of q, phc, wolf, pdwolf, not '" + s + "'");
        c.algorithm = s;
    }
    return c;
}

std::string learningConfigPath(const std::string& team_config_file) {
    if (const char* v = std::getenv("FUZZBALL_LEARNING_CONFIG"); v && *v) return v;
    return (fs::path(team_config_file).parent_path() / "learning.yaml").string();
}

}  // namespace fuzzball::agent::learned
