// config/team.yaml and config/formation.yaml: the shipped files load; mistakes are reported
// with the file and the key; every decision name resolves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/decision.hpp"
#include "agent/team_config.hpp"

namespace fuzzball::agent {
namespace {

namespace fs = std::filesystem;

class TempDir {
public:
    TempDir() {
        path_ = fs::temp_directory_path() / ("fuzzball_cfg_" + std::to_string(::getpid()) + "_" +
                                             std::to_string(counter_++));
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name) << text;
        return (path_ / name).string();
    }
    const fs::path& path() const { return path_; }

private:
    static inline int counter_ = 0;
    fs::path path_;
};

std::string shipped(const std::string& name) {
    std::ifstream in(std::string(FUZZBALL_SOURCE_DIR) + "/config/" + name);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AgentConfig, ShippedFilesLoad) {
    auto c = loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_EQ(c->decision, "baseline");
    for (int u = 2; u <= 11; ++u) {
        EXPECT_EQ(c->formation.slot(u).unum, u);
        EXPECT_LE(c->formation.slot(u).kickoff.x(), -0.3);
    }
}

TEST(AgentConfig, ErrorsNameFileAndKey) {
    TempDir d;
    d.write("formation.yaml", shipped("formation.yaml"));
    std::string team = shipped("team.yaml");
    team.replace(team.find("decision: baseline"), 18, "decision: magic");
    team.replace(team.find("see_wait_ms: 30"), 15, "see_wait_ms: 300");
    team += "typo_key: 1\n";
    const std::string path = d.write("team.yaml", team);
    auto c = loadTeamConfig(path);
    ASSERT_FALSE(c);
    const std::string& m = c.error().message;
    EXPECT_NE(m.find(path + ": decision: 'magic' is not one of: baseline"), std::string::npos) << m;
    EXPECT_NE(m.find(path + ": client.see_wait_ms: value 300 outside [0, 90]"), std::string::npos) << m;
    EXPECT_NE(m.find(path + ": typo_key: unknown key"), std::string::npos) << m;
}

TEST(AgentConfig, ServerWaitSecondsIsValidated) {
    TempDir d;
    d.write("formation.yaml", shipped("formation.yaml"));
    auto shippedConfig = loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
    ASSERT_TRUE(shippedConfig) << shippedConfig.error().message;
    EXPECT_EQ(shippedConfig->server_wait_seconds, 5);  // librcsc's default
    std::string team = shipped("team.yaml");
    team.replace(team.find("server_wait_seconds: 5"), 22, "server_wait_seconds: 0");
    const std::string path = d.write("team.yaml", team);
    auto c = loadTeamConfig(path);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().message.find(path + ": client.server_wait_seconds: value 0 outside [1, 3600]"),
              std::string::npos) << c.error().message;
    // The old name is rejected with a pointer to the new one.
    team.replace(team.find("server_wait_seconds: 0"), 22, "silence_timeout_s: 10");
    auto old = loadTeamConfig(d.write("team.yaml", team));
    ASSERT_FALSE(old);
    EXPECT_NE(old.error().message.find("client.silence_timeout_s: renamed: use client.server_wait_seconds"),
              std::string::npos) << old.error().message;
}

// The perception settings: shipped at the old play, and a bad value names its key.
TEST(AgentConfig, PerceptionSettingsAreValidated) {
    auto c0 = loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
    ASSERT_TRUE(c0) << c0.error().message;
    EXPECT_FALSE(c0->announce_kicks);
    EXPECT_EQ(c0->opponents.reach_per_age_m, 0.0);
    EXPECT_TRUE(c0->fullstate.all() && c0->fullstate.types);
    TempDir d;
    d.write("formation.yaml", shipped("formation.yaml"));
    std::string team = shipped("team.yaml");
    team.replace(team.find("announce_kicks: false"), 21, "announce_kicks: often");
    team.replace(team.find("reach_per_age_m: 0.0"), 20, "reach_per_age_m: 2.5");
    team.replace(team.find("  ball: true"), 12, "  ball: false");
    team.replace(team.find("  types: true"), 13, "  types: some");
    const std::string path = d.write("team.yaml", team);
    auto c = loadTeamConfig(path);
    ASSERT_FALSE(c);
    const std::string& m = c.error().message;
    EXPECT_NE(m.find(path + ": client.announce_kicks: expected true or false"), std::string::npos) << m;
    EXPECT_NE(m.find(path + ": opponents.reach_per_age_m: value 2.5 outside [0, 1]"), std::string::npos) << m;
    EXPECT_NE(m.find(path + ": fullstate.types: expected true or false"), std::string::npos) << m;
    team.replace(team.find("announce_kicks: often"), 21, "announce_kicks: true");
    team.replace(team.find("reach_per_age_m: 2.5"), 20, "reach_per_age_m: 0.3");
    team.replace(team.find("  types: some"), 13, "  types: false");
    auto ok = loadTeamConfig(d.write("team.yaml", team));
    ASSERT_TRUE(ok) << ok.error().message;
    EXPECT_TRUE(ok->announce_kicks);
    EXPECT_DOUBLE_EQ(ok->opponents.reach_per_age_m, 0.3);
    EXPECT_FALSE(ok->fullstate.ball);
    EXPECT_FALSE(ok->fullstate.types);
    EXPECT_TRUE(ok->fullstate.self && ok->fullstate.players);
}

// Replaces the value on the line "  KEY: value" (the first one).
std::string withValue(std::string yaml, const std::string& key, const std::string& value) {
    const size_t at = yaml.find("  " + key + ": ");
    EXPECT_NE(at, std::string::npos) << key;
    const size_t from = at + key.size() + 4;
    yaml.replace(from, yaml.find('\n', from) - from, value);
    return yaml;
}

TEST(AgentConfig, PassSettingsAreValidated) {
    TempDir d;
    d.write("formation.yaml", shipped("formation.yaml"));
    std::string team = withValue(shipped("team.yaml"), "pass_call_cycles", "60");
    team = withValue(team, "through_passes", "sometimes");
    const std::string path = d.write("team.yaml", team);
    auto c = loadTeamConfig(path);
    ASSERT_FALSE(c);
    const std::string& m = c.error().message;
    EXPECT_NE(m.find(path + ": roles.pass_call_cycles: value 60 outside [0, 50]"), std::string::npos) << m;
    EXPECT_NE(m.find(path + ": baseline.through_passes: expected true or false"), std::string::npos) << m;
    team = withValue(withValue(team, "pass_call_cycles", "12"), "through_passes", "false");
    auto ok = loadTeamConfig(d.write("team.yaml", team));
    ASSERT_TRUE(ok) << ok.error().message;
    EXPECT_EQ(ok->roles.pass_call_cycles, 12);
    EXPECT_FALSE(ok->baseline.options.through_passes);
}

TEST(AgentConfig, ASectionThatIsNotAMapIsAnError) {
    TempDir d;
    d.write("formation.yaml", shipped("formation.yaml"));
    std::string team = shipped("team.yaml");
    const size_t from = team.find("client:");
    const size_t to = team.find("roles:");
    team.replace(from, to - from, "client: 5\n");
    team += "? [complex, key]\n: 1\n";
    const std::string path = d.write("team.yaml", team);
    auto c = loadTeamConfig(path);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().message.find(path + ": client: expected a map of keys"), std::string::npos)
        << c.error().message;
    EXPECT_NE(c.error().message.find(path + ": (top level): a key that is not a plain name"),
              std::string::npos) << c.error().message;
}

// Found by fuzz/team_config_fuzz.cpp: a key with a newline or NUL in it made an error of two
// lines, the second without the file name.
TEST(AgentConfig, ControlCharactersInKeysAreEscaped) {
    TempDir d;
    d.write("formation.yaml", shipped("formation.yaml"));
    const std::string path = d.write("team.yaml", shipped("team.yaml") + "\"bad\\nkey\\0\": 1\n");
    auto c = loadTeamConfig(path);
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error().message, path + ": bad\\nkey\\x00: unknown key");
}

TEST(AgentConfig, FormationErrorsNameTheKey) {
    TempDir d;
    d.write("team.yaml", shipped("team.yaml"));
    std::string f = shipped("formation.yaml");
    f.replace(f.find("kickoff: {x: -35.0, y: -20.0}"), 29, "kickoff: {x: 5.0, y: -20.0}");
    f.replace(f.find("cover_distance_m: 1.5"), 21, "cover_distance_m: far");
    const std::string fpath = d.write("formation.yaml", f);
    auto c = loadTeamConfig((d.path() / "team.yaml").string());
    ASSERT_FALSE(c);
    const std::string& m = c.error().message;
    EXPECT_NE(m.find(fpath + ": players.2.kickoff.x: must be in our half"), std::string::npos) << m;
    EXPECT_NE(m.find(fpath + ": positioning.cover_distance_m: expected a number"), std::string::npos) << m;
}

// readTeamConfig is loadTeamConfig's reader of team.yaml (the fuzz target's entry): from a
// stream it gives the same settings, names the file it is told in errors, and leaves the
// formation to loadTeamConfig.
TEST(AgentConfig, TheStreamReaderIsTheFileReadersFirstPart) {
    const std::string path = FUZZBALL_SOURCE_DIR "/config/team.yaml";
    std::istringstream text(shipped("team.yaml"));
    auto streamed = readTeamConfig(text, path);
    auto loaded = loadTeamConfig(path);
    ASSERT_TRUE(streamed) << streamed.error().message;
    ASSERT_TRUE(loaded) << loaded.error().message;
    EXPECT_EQ(streamed->formation_file, loaded->formation_file);
    EXPECT_EQ(streamed->decision, loaded->decision);
    EXPECT_EQ(streamed->server_wait_seconds, loaded->server_wait_seconds);
    EXPECT_EQ(streamed->baseline.options.pass_max_m, loaded->baseline.options.pass_max_m);
    EXPECT_EQ(streamed->goalie.kick_out_wait_cycles, loaded->goalie.kick_out_wait_cycles);
    EXPECT_EQ(streamed->formation.slot(2).unum, 0);  // not read
    EXPECT_EQ(loaded->formation.slot(2).unum, 2);

    std::istringstream bad("decision: baseline\nformation: f.yaml\nclient: {see_wait_ms: 300}\n");
    auto c = readTeamConfig(bad, "/elsewhere/team.yaml");
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error().message, "/elsewhere/team.yaml: client.see_wait_ms: value 300 outside [0, 90]");
}

TEST(AgentConfig, MissingAndMalformedFiles) {
    auto c = loadTeamConfig("/nonexistent/team.yaml");
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().message.find("/nonexistent/team.yaml: cannot open"), std::string::npos);
    TempDir d;
    const std::string p = d.write("team.yaml", "decision: [unclosed\n");
    auto c2 = loadTeamConfig(p);
    ASSERT_FALSE(c2);
    EXPECT_NE(c2.error().message.find(p + ": line"), std::string::npos) << c2.error().message;
}

TEST(AgentConfig, EveryDecisionNameResolves) {
    auto c = loadTeamConfig(FUZZBALL_SOURCE_DIR "/config/team.yaml");
    ASSERT_TRUE(c);
    // The learned decision loads vectors if they exist: point it at an empty folder, so the
    // test does not depend on what a training left in out/vectors.
    char folder[] = "/tmp/fuzzball-config-test-XXXXXX";
    ASSERT_NE(::mkdtemp(folder), nullptr);
    setenv("FUZZBALL_VECTORS_DIR", folder, 1);
    setenv("FUZZBALL_LEARNING", "off", 1);
    for (const auto& name : decisionNames()) {
        auto d = makeDecision(name, *c, 7);
        ASSERT_TRUE(d) << name << ": " << d.error().message;
        EXPECT_EQ((*d)->name(), name);
    }
    unsetenv("FUZZBALL_VECTORS_DIR");
    unsetenv("FUZZBALL_LEARNING");
    ::rmdir(folder);
    EXPECT_FALSE(makeDecision("nope", *c, 7));
}

}  // namespace
}  // namespace fuzzball::agent
