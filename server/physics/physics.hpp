// The physics of rcssserver 19 (reference sections 3.3 and 4) as free functions over
// BallBody / PlayerBody. No world, no referee, no sockets: the server's step calls these in
// rcssserver's order; tests call them on states taken from ../shared/rcss-traces/*/truth.jsonl.
// Randomness only from the generator passed in; with all noise parameters 0 no draw changes
// a result.
//
// One step in rcssserver's order (Stadium::step), as the replay tests run it:
//   1. every player: applyLegs; then free the command slots (body slot stays blocked while
//      tackle cycles remain), neck slot free;
//   2. before_kick_off: freezePlayer for every player (the ball keeps its state);
//      time_over: nothing; every other mode: moveBall and movePlayer for all objects (the
//      server shuffles their order with its generator), resolveCollisions, placeHeldBall for
//      the goalie holding the ball;
//   3. referee analysis (the free-kick referee's keepInField is the one placement that also
//      happens in play_on);
//   4. every enabled player: updateStamina, catch-ban countdown.
// A player's (move X Y) is the world's: pos = (X·side, Y·side), then resolveCollisions in
// before_kick_off / goal_*, no collisions for the goalie's moves in a free kick.
#pragma once

#include <functional>
#include <random>
#include <vector>

#include "server/physics/bodies.hpp"
#include "server/physics/random.hpp"

namespace fuzzball::server::physics {

// Rng (random.hpp): rcssserver draws game noise from one std::mt19937; fuzzball-server from
// keyed streams, so that the order of events inside a cycle does not change a draw.

// ---- commands (effects written when the command is parsed) -----------------------------

// (dash POWER [DIR]) and the leg forms: clamps/rounds and stores the leg commands.
void setDash(PlayerBody& p, const core::ServerParams& sp, double power, double dir_deg);
void setLegDash(LegCommand& leg, const core::ServerParams& sp, double power, double dir_deg);
// (turn MOMENT): writes body_pending (inertia and noise applied now, as the server does).
void turn(PlayerBody& p, const core::ServerParams& sp, double moment_deg, Rng& rng);
// (turn_neck MOMENT): writes neck_pending, clamped to [minneckang, maxneckang].
void turnNeck(PlayerBody& p, const core::ServerParams& sp, double moment_deg);

enum class KickOutcome { Kicked, NotKickable };
// (kick POWER DIR): adds the kick acceleration (with kick noise) to ball.accel. The caller
// rejects kicks in the fault modes (reference 3.3) first. `applied` (optional) receives the
// acceleration added to the ball (the referee's kickTaken uses its length).
KickOutcome kick(const PlayerBody& p, BallBody& ball, const core::ServerParams& sp, double power,
                 double dir_deg, Rng& rng, Vec2* applied = nullptr);

struct TackleOutcome {
    bool success = false;
    double fail_probability = 1.0;
    bool ball_pushed = false;  // success in a mode where the ball may be played
    Vec2 accel{0.0, 0.0};      // what was added to ball.accel (noise included)
};
// (tackle POWER_OR_DIR [foul]): success draw and, on success and if the ball may be played,
// the tackle acceleration on the ball. `foul` selects foul_exponent (the caller passes it
// only for `on`/`true` with an opponent that has the ball kickable). The tackle cycles, and
// their cancellation by a successful foul, are the caller's.
TackleOutcome tackle(const PlayerBody& p, BallBody& ball, const core::ServerParams& sp,
                     double dir_deg, bool foul, bool ball_playable, Rng& rng);

enum class CatchOutcome { Caught, Missed /* punched */, OutOfReach };
// (catch DIR) by a goalie whose catch is allowed: rectangle test and probability; on Caught
// the goalie jumps next to the ball (pending body towards it, velocity 0) and the ball stops
// (in the server the referee's free-kick award stops it in the same cycle).
// The caller checks goalie / catch ban / play mode first and starts the catch ban
// (catch_ban_cycle) for every outcome, OutOfReach included, as rcssserver does. On Missed
// the "punch" (velocity component along the catch direction mirrored) is added to
// ball.accel, so it is capped by ball_accel_max in moveBall.
CatchOutcome goalieCatch(PlayerBody& goalie, BallBody& ball, const core::ServerParams& sp,
                         double dir_deg, Rng& rng);

// ---- one simulation step (reference 4.1) -----------------------------------------------

// Step part 1: the pending leg commands push the player (acceleration, bipedal rotation,
// stamina cost) and are cleared. Returns true when a leg held a dash: the server counts the
// dash then (sense_body dash count), even for a zero-power dash that does nothing else.
bool applyLegs(PlayerBody& p, const core::ServerParams& sp, Rng& rng);
// MPObject::_inc for a player: accel limit, velocity limit, commit angles, noise, wind,
// goal posts, move, decay. `post_collision` is set when a post was hit.
void movePlayer(PlayerBody& p, const core::ServerParams& sp, Rng& rng, bool* post_collision);
void moveBall(BallBody& b, const core::ServerParams& sp, Rng& rng);

// The weather (rcssserver's Weather): fixed for a match, drawn once at server start when
// wind_random is on; inverted at half time. Disabled (rand < EPS) with the defaults, and then
// wind adds nothing and draws nothing.
struct Wind {
    Vec2 vector{0.0, 0.0};
    double rand = 0.0;
};
Wind makeWind(const core::ServerParams& sp, Rng& rng);
// The same two steps with a wind; the overloads above use makeWind's non-random form
// (wind_force / wind_dir / wind_rand, or nothing with wind_none or wind_random).
void movePlayer(PlayerBody& p, const core::ServerParams& sp, const Wind& wind, Rng& rng,
                bool* post_collision);
void moveBall(BallBody& b, const core::ServerParams& sp, const Wind& wind, Rng& rng);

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
// `players` must be in the server's fixed order (left team by uniform number, then the right
// team): the order decides the result when several objects overlap.
// `on_ball_touch`, if given, is called with a player's index each time he is found on the
// ball, before that overlap is resolved (rcssserver's referee hears the touch there and may
// stop play and place the ball); it answers whether play is still on, which decides how that
// overlap is resolved.
using BallTouchHandler = std::function<bool(int)>;
void resolveCollisions(std::vector<PlayerBody*>& players, BallBody& ball,
                       const core::ServerParams& sp, bool play_on, const PlayerBody* holder,
                       Rng& rng, std::vector<CollisionFlags>* flags,
                       std::vector<int>* ball_touched_by,
                       const BallTouchHandler& on_ball_touch = nullptr);

// Where the ball held by a goalie is put after collisions (step part 2): in front of him at
// player_size + ball_size along his committed body direction. Velocity unchanged, as in the
// server (the referee stopped the ball when the free kick was awarded).
void placeHeldBall(const PlayerBody& goalie, BallBody& ball, const core::ServerParams& sp);

// rcssserver's Stadium::placePlayersInField, run by the free-kick referee after the movement
// in every mode except free_kick_fault_*, back_pass_*, catch_fault_* and penalties: a player
// outside the pitch + 5 m margin is put on the nearest edge of that rectangle (velocity
// kept). The recordings show it (stamina_long: y held at -39). Returns true if moved.
bool keepInField(PlayerBody& p);

// Step part 4: stamina, effort, recovery, capacity (reference 4.4).
void updateStamina(PlayerBody& p, const core::ServerParams& sp);
// recoverAll: full stamina, recovery 1, effort = type effort_max, full capacity.
void recoverAll(PlayerBody& p, const core::ServerParams& sp);

// ---- formulas for the referee, sensors and tests ---------------------------------------

// Per-player noise levels (team_actuator_noise scales them by the side's factor).
double playerRand(const PlayerBody& p, const core::ServerParams& sp);
double kickRand(const PlayerBody& p, const core::ServerParams& sp);
// Dash direction rate (reference 3.3) for a direction already clamped/rounded, degrees.
double dashDirRate(const core::ServerParams& sp, double dir_deg);
// Centre distance <= the type's kickable area.
bool ballKickable(const PlayerBody& p, const BallBody& ball, const core::ServerParams& sp);
// Effective kick power and the noise bound max_rand for a kick of `power` (clamped).
double kickEffectivePower(const PlayerBody& p, const BallBody& ball, const core::ServerParams& sp,
                          double power);
double kickMaxRand(const PlayerBody& p, const BallBody& ball, const core::ServerParams& sp,
                   double power);
// Tackle failure probability (>= 1: cannot succeed) for the current positions.
double tackleFailProbability(const PlayerBody& p, const BallBody& ball,
                             const core::ServerParams& sp, bool foul);

// ---- heterogeneous types (reference 4.5) ------------------------------------------------

// All player_types (type 0 = defaults, 1..N-1 drawn from std::mt19937(seed)). The result
// equals the recorded (player_type ...) lines for the same parameters and seed. The caller
// picks the seed: player::random_seed if >= 0, else its own (rcssserver: the clock).
std::vector<core::PlayerType> generatePlayerTypes(const core::ServerParams& sp,
                                                  const core::PlayerParams& pp, unsigned int seed);

}  // namespace fuzzball::server::physics
