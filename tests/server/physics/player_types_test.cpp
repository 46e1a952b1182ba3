// generatePlayerTypes against the 18 recorded (player_type ...) lines of the real server
// (player::random_seed=1) for the noise_off and default parameter sets.
#include <gtest/gtest.h>

#include <random>

#include "server/physics/physics.hpp"
#include "tests/core/shared_data.hpp"
#include "tests/server/physics/trace_data.hpp"

namespace fuzzball::server::physics {
namespace {

using testing::readInitBurst;
using testing::tracesDir;

void expectRecordedTypes(const std::string& log_name) {
    FUZZBALL_REQUIRE_RECORDINGS();
    const auto dir = tracesDir();
    std::string error;
    auto burst = readInitBurst(*dir + "/init_messages/" + log_name, &error);
    ASSERT_TRUE(burst) << error;
    ASSERT_EQ(burst->player_type_lines.size(), 18u);
    ASSERT_EQ(burst->pp.random_seed, 1);
    const auto types =
        generatePlayerTypes(burst->sp, burst->pp, static_cast<unsigned int>(burst->pp.random_seed));
    ASSERT_EQ(types.size(), 18u);
    for (size_t i = 0; i < types.size(); ++i) {
        EXPECT_EQ(static_cast<size_t>(types[i].id), i);
        EXPECT_EQ(core::serializePlayerType(types[i]), burst->player_type_lines[i]) << "type " << i;
    }
}

TEST(ServerPhysicsTypes, NoiseOffSetMatchesRecording) {
    expectRecordedTypes("player_l_noise_off.log");
}
TEST(ServerPhysicsTypes, DefaultSetMatchesRecording) {
    expectRecordedTypes("player_l_default.log");
}
TEST(ServerPhysicsTypes, RightSideAndGoalieBurstsAreTheSame) {
    expectRecordedTypes("player_r_noise_off.log");
    expectRecordedTypes("goalie_l_default.log");
}

TEST(ServerPhysicsTypes, TypeZeroIsTheServerDefaults) {
    core::ServerParams sp;
    core::PlayerParams pp;
    const auto types = generatePlayerTypes(sp, pp, 7);
    ASSERT_EQ(types.size(), static_cast<size_t>(pp.player_types));
    EXPECT_EQ(core::serializePlayerType(types[0]),
              core::serializePlayerType(core::defaultPlayerType(sp)));
}

// Every generated type obeys the trade-offs of reference 4.5 and the acceptance rule.
TEST(ServerPhysicsTypes, GeneratedTypesFollowTheTradeOffs) {
    core::ServerParams sp;
    core::PlayerParams pp;
    for (unsigned seed : {1u, 2u, 12345u}) {
        const auto types = generatePlayerTypes(sp, pp, seed);
        for (size_t i = 1; i < types.size(); ++i) {
            const auto& t = types[i];
            const double d1 = t.player_decay - sp.player_decay;
            EXPECT_NEAR(t.inertia_moment, sp.inertia_moment + 25.0 * d1, 1e-9);
            EXPECT_GE(d1, -0.1);
            EXPECT_LE(d1, 0.1);
            const double d2 = t.dash_power_rate - sp.dash_power_rate;
            EXPECT_NEAR(t.stamina_inc_max, sp.stamina_inc_max - 6000.0 * d2, 1e-9);
            const double d3 = t.kickable_margin - sp.kickable_margin;
            EXPECT_NEAR(t.kick_rand, sp.kick_rand + d3, 1e-12);
            const double d4 = t.extra_stamina - sp.extra_stamina;
            EXPECT_NEAR(t.effort_max, 1.0 - 0.004 * d4, 1e-12);
            EXPECT_NEAR(t.effort_min, 0.6 - 0.004 * d4, 1e-12);
            EXPECT_GE(t.catchable_area_l_stretch, 1.0);
            EXPECT_LE(t.catchable_area_l_stretch, 1.3);
            const double top = 100.0 * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
            EXPECT_GT(top, 0.75 - 1e-10);
            EXPECT_LT(top, 1.05 + 1e-10);
        }
    }
}

TEST(ServerPhysicsTypes, SameSeedSameTypes) {
    core::ServerParams sp;
    core::PlayerParams pp;
    const auto a = generatePlayerTypes(sp, pp, 99);
    const auto b = generatePlayerTypes(sp, pp, 99);
    const auto c = generatePlayerTypes(sp, pp, 100);
    ASSERT_EQ(a.size(), b.size());
    bool differs = false;
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(core::serializePlayerType(a[i]), core::serializePlayerType(b[i]));
        differs |= core::serializePlayerType(a[i]) != core::serializePlayerType(c[i]);
    }
    EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace fuzzball::server::physics
