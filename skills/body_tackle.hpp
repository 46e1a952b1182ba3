// Tackle: the chance that a tackle now reaches the ball (the server's rule), and the tackle
// that sends the ball to a teammate, or else furthest toward their goal. A successful tackle pushes the ball at up
// to max_tackle_power * tackle_power_rate (2.7 m/cycle) and freezes the tackler for
// tackle_cycles (10): worth it only against a ball an opponent is about to play.
#pragma once

#include <optional>

#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::skills {

// The chance that a (non-foul) tackle now hits the ball: 1 - core::tackleFailProbability.
double tackleProbability(const WorldView& w);

// The ball's velocity after a successful tackle toward `dir_rel` (radians, body frame).
Vec2 ballVelocityAfterTackle(const WorldView& w, double dir_rel);

// True if an opponent stands between self and the ball (within both players' sizes of the
// line): the case the referee may call an unintentional foul.
bool opponentInTackleLine(const WorldView& w);

struct TacklePlan {
    BodyCommand command;
    double probability = 0.0;
    Vec2 ball_vel{0.0, 0.0};  // if it succeeds
};

// Where a tackle through an opponent in its line is allowed: the referee may call it an
// unintentional foul (a free kick for them; indirect in our penalty area).
enum class TackleThrough { Never, OutsideOurArea, Always };

// The tackle toward a teammate who reaches the ball before every opponent, the one furthest
// toward their goal; else the one that goes furthest (never back toward our goal). Only if
// its probability reaches `min_probability`, and with an opponent in the tackle line only
// where `through` allows it.
std::optional<TacklePlan> planTackle(const WorldView& w, double min_probability,
                                     TackleThrough through = TackleThrough::Never);

}  // namespace fuzzball::skills
