// Set plays (kick-off, kick-in, corner, goal kick, free kick; ours and theirs) and the moves
// before kick-off. Ours: the taker (the field player nearest the ball; everyone near it once
// the play has lasted taker_timeout_cycles) goes to the ball, waits taker_wait_cycles, then
// passes to the most forward open teammate or kicks long; the others take their FLC spots.
// Theirs: FLC spots kept clearance_m away from the ball (and out of their penalty area on
// their goal kick). The taker never dribbles (a second touch after a dash is a free-kick
// fault), and after the kick it leaves the ball alone for a while.
#pragma once

#include <optional>

#include "agent/decision.hpp"
#include "agent/formation.hpp"
#include "agent/play_situation.hpp"
#include "agent/team_config.hpp"
#include "skills/commands.hpp"
#include "skills/world_view.hpp"

namespace fuzzball::agent {

class SetPlays {
public:
    explicit SetPlays(const TeamConfig& config) : config_(config) {}

    // Before kick-off / after a goal: move to the kick-off spot (once), then face the ball.
    std::optional<skills::BodyCommand> beforeKickOff(const skills::WorldView& w);

    // Am I the taker of our set play?
    bool isTaker(const skills::WorldView& w, const GameEvents& e) const;
    // The taker's command: approach, wait, then the kick (a pass or a long kick forward).
    std::optional<skills::BodyCommand> take(const skills::WorldView& w, const GameEvents& e,
                                            const PositioningFlc& flc);
    // A non-taker during a set play (ours or theirs) or an infringement.
    std::optional<skills::BodyCommand> support(const skills::WorldView& w, const PlaySituation& s,
                                               const PositioningFlc& flc,
                                               std::optional<double> offside_x);

    // The taker kicked at this time: do not touch the ball again before someone else.
    int lastTakeTime() const { return last_take_time_; }

    // The kick target of a set play: the most forward open teammate, else long toward the goal.
    BallDecision setPlayKick(const skills::WorldView& w) const;

private:
    const TeamConfig& config_;
    int last_take_time_ = -1000;
    bool moved_ = false;
    core::PlayMode moved_mode_ = core::PlayMode::Null;
};

// Keeps a point out of the circle of `radius` around `centre` (pushed radially out).
core::Vec2 outsideCircle(const core::Vec2& p, const core::Vec2& centre, double radius);

}  // namespace fuzzball::agent
