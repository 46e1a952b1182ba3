// The coach section of config/team.yaml: the shipped file loads with the documented values,
// and every mistake is reported with the file and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "coach/coach_config.hpp"

namespace fuzzball::coach {
namespace {

namespace fs = std::filesystem;

std::string shippedTeamYaml() {
    std::ifstream in(std::string(FUZZBALL_SOURCE_DIR) + "/config/team.yaml");
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// team.yaml with one line of the coach section replaced (the formation next to it).
class EditedConfig {
public:
    EditedConfig(const std::string& from, const std::string& to) {
        dir_ = fs::temp_directory_path() / ("fuzzball_coach_cfg_" + std::to_string(::getpid()) +
                                            "_" + std::to_string(counter_++));
        fs::create_directories(dir_);
        fs::copy_file(std::string(FUZZBALL_SOURCE_DIR) + "/config/formation.yaml", dir_ / "formation.yaml");
        std::string text = shippedTeamYaml();
        const size_t at = text.find(from, text.find("\ncoach:"));
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) text.replace(at, from.size(), to);
        std::ofstream(dir_ / "team.yaml") << text;
    }
    ~EditedConfig() { fs::remove_all(dir_); }
    std::string path() const { return (dir_ / "team.yaml").string(); }

private:
    static inline int counter_ = 0;
    fs::path dir_;
};

std::string errorOf(const std::string& from, const std::string& to) {
    EditedConfig c(from, to);
    auto loaded = loadCoachConfig(c.path());
    return loaded ? "" : loaded.error().message;
}

TEST(CoachConfig, ShippedFileLoads) {
    auto c = loadCoachConfig(std::string(FUZZBALL_SOURCE_DIR) + "/config/team.yaml");
    ASSERT_TRUE(c) << c.error().message;
    const AssignmentParams& a = c->coach.assignment;
    EXPECT_TRUE(a.goalie_keeps_default);
    EXPECT_DOUBLE_EQ(c->coach.wide_min_abs_y_m, 15.0);
    EXPECT_EQ(c->coach.team_wait_cycles, 30);
    ASSERT_EQ(a.pick_order.size(), 4u);
    EXPECT_EQ(a.pick_order.front(), CoachRole::Forward);
    EXPECT_EQ(a.pick_order.back(), CoachRole::Defender);
    EXPECT_DOUBLE_EQ(a.weights.at(CoachRole::Forward).speed, 1.0);
    EXPECT_DOUBLE_EQ(a.weights.at(CoachRole::Midfielder).stamina, 1.0);
    EXPECT_DOUBLE_EQ(a.weights.at(CoachRole::Midfielder).speed, 0.3);
    // The values the file says differ from a changed file's: it is really read.
    EditedConfig edited("midfielder: {speed: 0.3,", "midfielder: {speed: 0.7,");
    auto e = loadCoachConfig(edited.path());
    ASSERT_TRUE(e) << e.error().message;
    EXPECT_DOUBLE_EQ(e->coach.assignment.weights.at(CoachRole::Midfielder).speed, 0.7);
}

TEST(CoachConfig, ErrorsNameTheKey) {
    const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
        {"wide_min_abs_y_m: 15.0", "wide_min_abs_y_m: 50", "coach.wide_min_abs_y_m"},
        {"team_wait_cycles: 30", "team_wait_cycles: many", "coach.team_wait_cycles"},
        {"goalie_keeps_default: true", "goalie_keeps_default: 3", "coach.goalie_keeps_default"},
        {"goalie_keeps_default: true", "goalie_keeps_defaults: true", "coach.goalie_keeps_defaults"},
        {"[forward, wide, midfielder, defender]", "[forward, wide, midfielder]", "coach.pick_order"},
        {"[forward, wide, midfielder, defender]", "[forward, wide, wide, defender]", "coach.pick_order[2]"},
        {"[forward, wide, midfielder, defender]", "[forward, winger, midfielder, defender]",
         "coach.pick_order[1]"},
        {"[forward, wide, midfielder, defender]", "forward", "coach.pick_order"},
        {"forward: {speed: 1.0,", "forward: {speed: -1.0,", "coach.roles.forward.speed"},
        {"defender: {speed: 0.6, stamina: 0.4, kick: 0.0}", "defender: {speed: 0, stamina: 0, kick: 0}",
         "coach.roles.defender"},
        {"wide: {speed: 1.0, stamina: 0.5, kick: 0.0}", "wide: {speed: 1.0, stamna: 0.5}",
         "coach.roles.wide.stamna"},
        {"defender: {speed", "goalie: {speed: 1}\n    defender: {speed", "coach.roles.goalie"},
    };
    for (const auto& [from, to, key] : cases) {
        const std::string err = errorOf(from, to);
        EXPECT_NE(err.find("team.yaml: " + key), std::string::npos)
            << "'" << to << "' gave: " << (err.empty() ? "(no error)" : err);
    }
}

}  // namespace
}  // namespace fuzzball::coach
