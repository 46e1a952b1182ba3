// The physics of rcssserver 19 (reference sections 3.3 and 4) as free functions over
// BallBody / PlayerBody. No world, no referee, no sockets: the server's step calls these in
// rcssserver's order; tests call them on states taken from ../shared/rcss-traces/*/truth.jsonl.
// Randomness only from the generator passed in; with all noise parameters 0 no draw changes
// a result.
#pragma once

#include <random>
#include <vector>

#include "server/physics/bodies.hpp"

namespace fuzzball::server::physics {

using Rng = std::mt19937;  // rcssserver uses std::mt19937 for game noise

// ---- commands (effects written when the command is parsed) -----------------------------

// (dash POWER [DIR]) and the leg forms: clamps/rounds and stores the leg commands.
void setDash(PlayerBody& p, const core::ServerParams& sp, double power, double dir_deg);
void setLegDash(LegCommand& leg, const core::ServerParams& sp, double power, double dir_deg);
// (turn MOMENT): writes body_pending (inertia and noise applied now, as the server does).
void turn(PlayerBody& p, const core::ServerParams& sp, double moment_deg, Rng& rng);
// (turn_neck MOMENT): writes neck_pending, clamped to [minneckang, maxneckang].
void turnNeck(PlayerBody& p, const core::ServerParams& sp, double moment_deg);

enum class KickOutcome { Kicked, NotKickable };
// (kick POWER DIR): adds the kick acceleration (with kick noise) to ball.accel.
KickOutcome kick(const PlayerBody& p, BallBody& ball, const core::ServerParams& sp,
                 double power, double dir_deg, Rng& rng);

struct TackleOutcome {
    bool success = false;
    double fail_probability = 1.0;
};
// (tackle POWER_OR_DIR [foul]): success draw and, on success and if the ball may be played,
// the tackle acceleration on the ball. `foul` selects foul_exponent.
TackleOutcome tackle(const PlayerBody& p, BallBody& ball, const core::ServerParams& sp,
                     double dir_deg, bool foul, bool ball_playable, Rng& rng);

enum class CatchOutcome { Caught, Missed /* punched */, OutOfReach };
// (catch DIR) by a goalie whose catch is allowed: rectangle test and probability; on Caught the
// goalie jumps next to the ball (body towards it, velocity 0) and the ball stops.
CatchOutcome goalieCatch(PlayerBody& goalie, BallBody& ball, const core::ServerParams& sp,
                         double dir_deg, Rng& rng);

// ---- one simulation step (reference 4.1) -----------------------------------------------

// Step part 1: the pending leg commands push the player (acceleration, bipedal rotation,
// stamina cost) and are cleared.
void applyLegs(PlayerBody& p, const core::ServerParams& sp, Rng& rng);
// MPObject::_inc for a player: accel limit, velocity limit, commit angles, noise, wind,
// goal posts, move, decay. `post_collision` is set when a post was hit.
void movePlayer(PlayerBody& p, const core::ServerParams& sp, Rng& rng, bool* post_collision);
void moveBall(BallBody& b, const core::ServerParams& sp, Rng& rng);
// Before kick-off nothing moves: commit angles, zero velocity and acceleration.
void freezePlayer(PlayerBody& p);

struct CollisionFlags {
    bool ball = false;
    bool player = false;
};
// Stadium::collisions: separates overlapping player/ball and player/player pairs (up to 10
// iterations), velocity *= -0.1 once per collided object. `players` excludes disabled ones;
// `holder` is a goalie holding the ball (skipped for the ball). Outside play_on the ball stays
// put and only players are pushed. `flags` (same size as players) receives who collided, and
// `ball_touched_by` the indices of players that touched the ball.
void resolveCollisions(std::vector<PlayerBody*>& players, BallBody& ball,
                       const core::ServerParams& sp, bool play_on, const PlayerBody* holder,
                       Rng& rng, std::vector<CollisionFlags>* flags,
                       std::vector<int>* ball_touched_by);

// Step part 4: stamina, effort, recovery, capacity (reference 4.4).
void updateStamina(PlayerBody& p, const core::ServerParams& sp);
// recoverAll: full stamina, recovery 1, effort = type effort_max, full capacity.
void recoverAll(PlayerBody& p, const core::ServerParams& sp);

// ---- heterogeneous types (reference 4.5) ------------------------------------------------

// All player_types (type 0 = defaults, 1..N-1 drawn from std::mt19937(seed)). The result
// must equal the recorded (player_type ...) lines for the same parameters and seed.
std::vector<core::PlayerType> generatePlayerTypes(const core::ServerParams& sp,
                                                  const core::PlayerParams& pp,
                                                  unsigned int seed);

}  // namespace fuzzball::server::physics
