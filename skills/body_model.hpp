// Forward models of the server's physics (reference 3.3 and 4.2) without noise, as the
// skills need them: ball travel under decay, a player's dash acceleration and reach, the kick
// power rate at a ball position, the turn a moment produces. All in the team frame.
#pragma once

#include "core/geometry.hpp"
#include "core/params.hpp"

namespace fuzzball::skills {

using core::Vec2;

// Ball position after `cycles` steps with no kick: pos + vel (1 - d^n)/(1 - d).
Vec2 ballPositionAfter(const Vec2& pos, const Vec2& vel, double decay, int cycles);
// Total distance a ball with speed v still travels: v / (1 - d).
inline double ballTravelLimit(double speed, double decay) { return speed / (1.0 - decay); }
// First speed for a ball to cover dist_m and arrive with end_speed: dist (1 - d) + end_speed
// (exact for an integer number of cycles, a fraction of a cycle otherwise).
inline double firstSpeedFor(double dist_m, double end_speed, double decay) {
    return dist_m * (1.0 - decay) + end_speed;
}
// Cycles a ball kicked at first_speed needs to cover dist_m (-1 if it never gets there).
int ballCyclesToTravel(double dist_m, double first_speed, double decay);

// Kick acceleration per unit power at this relative ball position (rad relative to the body,
// dist centre to centre): kick_power_rate (1 - 0.25 dir/pi - 0.25 dist_ball/kickable_margin).
double kickRate(const core::PlayerType& t, const core::ServerParams& sp, double ball_dist_m,
                double ball_dir_rel_rad);
// Largest ball acceleration a kick can give here (capped by ball_accel_max).
double maxKickAccel(const core::PlayerType& t, const core::ServerParams& sp, double ball_dist_m,
                    double ball_dir_rel_rad);

// Turn a moment actually produces at speed |vel| (inertia), and the moment needed for an
// angle (clamped to the command range).
double turnEffect(const core::PlayerType& t, double moment_rad, double speed);
double momentFor(const core::PlayerType& t, double angle_rad, double speed);
// Largest angle one turn can give at this speed.
double maxTurnAngle(const core::PlayerType& t, double speed);

// Acceleration of a (dash power dir) for this type and effort (reference 3.3 dash).
double dashDirRate(const core::ServerParams& sp, double dir_rad);
Vec2 dashAccel(const core::PlayerType& t, const core::ServerParams& sp, double effort,
               double power, double body_rad, double dir_rad = 0.0);

// Cycles a player needs to get within `reach_m` of `target` (turns included; dashes at full
// power), or a number above max_cycles if not within max_cycles.
struct ReachEstimate {
    int cycles = 0;
    int turns = 0;
};
ReachEstimate cyclesToReach(const core::PlayerType& t, const core::ServerParams& sp,
                            const Vec2& pos, const Vec2& vel, double body_rad, double effort,
                            const Vec2& target, double reach_m, int max_cycles);

// The same for another player whose body direction is unknown: straight-line running at the
// type's top speed after one turn cycle when it faces away (a cheap, slightly optimistic bound).
int cyclesToReachSimple(const core::PlayerType& t, const Vec2& pos, const Vec2& target,
                        double reach_m);

}  // namespace fuzzball::skills
