// World construction and play-mode classification; see world.hpp.
#include "server/world/world.hpp"

#include "server/physics/physics.hpp"

namespace fuzzball::server {

using core::PlayMode;

World::World(const core::ServerParams& s, const core::PlayerParams& p, unsigned game_seed)
    : sp(s), pp(p), seed(game_seed) {
    // player::random_seed < 0 takes the server seed, as rcssserver does with its clock seed.
    const unsigned type_seed = pp.random_seed >= 0 ? static_cast<unsigned>(pp.random_seed) : game_seed;
    types = physics::generatePlayerTypes(sp, pp, type_seed);
    if (pp.random_seed < 0) pp.random_seed = static_cast<int>(type_seed & 0x7fffffff);
    physics::Rng weather = noise(Noise::Weather);
    wind = physics::makeWind(sp, weather);
    for (Team& t : teams) t.freeform_allowed = sp.say_coach_cnt_max;
    for (int si = 0; si < 2; ++si) {
        for (int u = 1; u <= 11; ++u) {
            Player& pl = players[si * 11 + u - 1];
            pl.side = si == 0 ? Side::Left : Side::Right;
            pl.unum = u;
            pl.body.side = pl.side;
            pl.body.type = &types[0];
            pl.body.pos = parkingSpot(pl.side, u);
            pl.body.effort = types[0].effort_max;
            pl.body.stamina = sp.stamina_max;
            pl.body.capacity = sp.stamina_capacity;
        }
    }
}

Side World::sideOfTeam(const std::string& name) const {
    if (!name.empty() && teams[0].name == name) return Side::Left;
    if (!name.empty() && teams[1].name == name) return Side::Right;
    return Side::Neutral;
}

void World::setType(Player& p, int type_id) {
    p.type_id = type_id;
    p.body.type = &types.at(type_id);
}

bool isStoppedMode(PlayMode m) {
    switch (m) {
        case PlayMode::AfterGoal_L: case PlayMode::AfterGoal_R:
        case PlayMode::OffSide_L: case PlayMode::OffSide_R:
        case PlayMode::IllegalDefense_L: case PlayMode::IllegalDefense_R:
        case PlayMode::FoulCharge_L: case PlayMode::FoulCharge_R:
        case PlayMode::FoulPush_L: case PlayMode::FoulPush_R:
        case PlayMode::BackPass_L: case PlayMode::BackPass_R:
        case PlayMode::FreeKickFault_L: case PlayMode::FreeKickFault_R:
        case PlayMode::CatchFault_L: case PlayMode::CatchFault_R:
            return true;
        default:
            return false;
    }
}

bool kickForbidden(PlayMode m) {
    return m == PlayMode::BeforeKickOff || m == PlayMode::TimeOver || isStoppedMode(m);
}

}  // namespace fuzzball::server
