// The skills with the ball, built on Body_KickToPoint: Body_HoldBall (keep it away from
// opponents), Body_Dribble (kick-and-run in a direction), Body_Pass (to a teammate, arriving
// at a speed the receiver can control), Body_Shoot (at a goal point, as hard as possible) and
// Body_Clear (far away from danger).
#pragma once

#include <optional>

#include "skills/body_kick.hpp"
#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::skills {

// Keeps the ball in the kickable area on the side away from the nearest opponent; turns
// toward `face` when the ball is already safe and still.
std::optional<BodyCommand> holdBall(const WorldView& w, const Vec2& face);

struct DribbleOptions {
    double kick_dist_m = 3.0;   // how far ahead each kick sends the ball
    double max_turn_rad = 0.5;  // turn with the ball first when the body is off by more
};
// One cycle of a dribble toward direction dir_rad (team frame): kick the ball ahead when
// kickable and facing, turn when not facing and the ball is safe, else chase the ball.
std::optional<BodyCommand> dribble(const WorldView& w, double dir_rad, const DribbleOptions& opt = {});

// Ball end speed for a pass received comfortably, and the first speed that gives it over dist.
constexpr double kPassEndSpeed = 0.9;
// Pass to a receiver at `receiver` (team frame). Returns the kick plan, or nothing when the
// ball is not kickable.
std::optional<KickPlan> pass(const WorldView& w, const Vec2& receiver,
                             double end_speed = kPassEndSpeed);

// Shoot at a point on or behind the goal line: the highest first speed a kick plan reaches.
std::optional<KickPlan> shoot(const WorldView& w, const Vec2& goal_point);

// The goal point a shot is most likely to beat the goalie at: of the points
// (52.5, -6..6 step 1), the one with the widest angle from the opponents on the way.
Vec2 bestShootPoint(const WorldView& w);

// Clears the ball: one kick now toward a teammate who collects it before any opponent
// (judgePush); else through the most room in the forward half-circle, as fast as possible (in
// one kick when an opponent can play the ball next cycle).
std::optional<KickPlan> clearBall(const WorldView& w);

// Opponents within a cone of half-angle `half_angle_rad` from `from` toward `to`, no farther
// than `to` (plus a margin): the thesis's cone counts.
int opponentsInCone(const WorldView& w, const Vec2& from, const Vec2& to, double half_angle_rad,
                    double extra_m = 0.0);
// For a ball kicked from `from` toward `to` at first_speed (the intercept table of that
// ball): the cycles it needs to get to `to`, and those of the fastest opponent and of the
// receiver (index into w.teammates; -1: none) to have it within reach.
struct PassReach {
    int ball_cycles = 0;
    int opponent_cycles = wm::InterceptTable::kNever;
    int receiver_cycles = wm::InterceptTable::kNever;
};
PassReach passReach(const WorldView& w, const Vec2& from, const Vec2& to, double first_speed,
                    int receiver);
// True when no opponent can reach the ball before it gets to `to` (a "clear line").
bool lineIsClear(const WorldView& w, const Vec2& from, const Vec2& to, double first_speed);

}  // namespace fuzzball::skills
