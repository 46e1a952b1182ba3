// Where the players find team.yaml: --config, then $XDG_CONFIG_HOME/fuzzball (default
// ~/.config/fuzzball), then the installed share folder, then the source tree of a build
// tree; nothing found names every place searched. Checked on fake trees in a temp folder,
// and on the built fuzzball-player with XDG_CONFIG_HOME pointing at a temp folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "agent/config_search.hpp"

namespace fuzzball::agent {
namespace {

namespace fs = std::filesystem;

class ConfigSearchTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("fuzzball_search_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        // An installed tree P/, a build tree B/ of the source tree S/, a user folder X/.
        fs::create_directories(root_ / "P/bin");
        fs::create_directories(root_ / "B/bin");
        std::ofstream(root_ / "B/fuzzball-source-dir") << (root_ / "S").string() << "\n";
    }
    void TearDown() override { fs::remove_all(root_); }

    fs::path put(const std::string& rel) const {
        const fs::path p = root_ / rel;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << "decision: baseline\n";
        return p;
    }
    ConfigSearchInputs installed() const {
        return {"", (root_ / "X").string(), (root_ / "home").string(), root_ / "P/bin/fuzzball-player"};
    }
    ConfigSearchInputs buildTree() const {
        return {"", (root_ / "X").string(), (root_ / "home").string(), root_ / "B/bin/fuzzball-player"};
    }
    fs::path root_;
};

std::string found(const ConfigSearchInputs& in) {
    auto r = findTeamConfig(in);
    return r ? *r : "error: " + r.error().message;
}

TEST_F(ConfigSearchTest, InstalledTreeTakesGivenThenUserThenShare) {
    const auto share = put("P/share/fuzzball/config/team.yaml");
    EXPECT_EQ(found(installed()), share.string());
    const auto user = put("X/fuzzball/team.yaml");
    EXPECT_EQ(found(installed()), user.string());
    const auto given = put("mine/team.yaml");
    auto in = installed();
    in.given = given.string();
    EXPECT_EQ(found(in), given.string());
}

TEST_F(ConfigSearchTest, BuildTreeFallsBackToTheSourceTreeLast) {
    const auto src = put("S/config/team.yaml");
    EXPECT_EQ(found(buildTree()), src.string());
    const auto user = put("X/fuzzball/team.yaml");
    EXPECT_EQ(found(buildTree()), user.string());
    const auto places = configPlaces(buildTree());
    ASSERT_EQ(places.size(), 3u);
    EXPECT_EQ(places[0].file, root_ / "X/fuzzball/team.yaml");
    EXPECT_EQ(places[1].file, root_ / "B/share/fuzzball/config/team.yaml");
    EXPECT_EQ(places[2].file, root_ / "S/config/team.yaml");
}

TEST_F(ConfigSearchTest, UnsetEmptyOrRelativeXdgMeansHomeDotConfig) {
    const auto home_cfg = put("home/.config/fuzzball/team.yaml");
    put("X/fuzzball/team.yaml");
    for (const std::string xdg : {"", "relative/dir"}) {
        auto in = installed();
        in.xdg_config_home = xdg;
        EXPECT_EQ(found(in), home_cfg.string()) << "XDG_CONFIG_HOME='" << xdg << "'";
    }
}

TEST_F(ConfigSearchTest, AMissingGivenFileIsAnErrorNotAFallBack) {
    put("X/fuzzball/team.yaml");
    auto in = installed();
    in.given = (root_ / "nowhere.yaml").string();
    const auto r = findTeamConfig(in);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("nowhere.yaml"), std::string::npos) << r.error().message;
}

TEST_F(ConfigSearchTest, NothingFoundNamesEveryPlaceSearched) {
    const auto r = findTeamConfig(buildTree());
    ASSERT_FALSE(r);
    const std::string& m = r.error().message;
    for (const char* p : {"--config", "X/fuzzball/team.yaml", "B/share/fuzzball/config/team.yaml",
                          "S/config/team.yaml"}) {
        EXPECT_NE(m.find(p), std::string::npos) << p << " not in: " << m;
    }
}

// The real program, from this build tree: XDG_CONFIG_HOME wins over the source tree's config/.
std::string run(const std::string& env, const std::string& args) {
    const std::string cmd = env + " " FUZZBALL_BINARY_DIR "/bin/fuzzball-player " + args + " 2>&1";
    std::string out;
    if (FILE* p = ::popen(cmd.c_str(), "r")) {
        char buf[512];
        while (std::fgets(buf, sizeof buf, p)) out += buf;
        ::pclose(p);
    }
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
}

TEST_F(ConfigSearchTest, PlayerProgramHonoursXdgConfigHome) {
    const std::string xdg = "XDG_CONFIG_HOME=" + (root_ / "X").string();
    const std::string shipped = fs::weakly_canonical(FUZZBALL_SOURCE_DIR "/config/team.yaml").string();
    EXPECT_EQ(run(xdg, "--which-config"), shipped);
    const auto user = put("X/fuzzball/team.yaml");
    EXPECT_EQ(run(xdg, "--which-config"), user.string());
    const auto given = put("mine/team.yaml");
    EXPECT_EQ(run(xdg, "--which-config --config " + given.string()), given.string());
}

}  // namespace
}  // namespace fuzzball::agent
