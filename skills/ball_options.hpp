// The options with the ball, judged by the intercept table of the ball each would kick:
// passes (to the receiver or ahead of him: through passes) that the receiver reaches before
// any opponent, dribble directions the dribbler keeps, and the goal point the opponents
// (their goalie first) reach last.
#pragma once

#include <optional>

#include "skills/world_view.hpp"

namespace fuzzball::skills {

struct OptionParams {
    double pass_min_m = 5.0;          // receivers nearer than this are not worth a pass
    double pass_max_m = 30.0;         // nor farther than this
    double pass_back_m = 5.0;         // a forward pass goes no further back than this
    int max_teammate_age = 10;        // only teammates seen within this many cycles
    int pass_safety_cycles = 2;       // the receiver is first by at least this many cycles
    bool through_passes = true;       // also judge the pass ahead of the receiver
    double through_lead_m = 6.0;      // a through pass aims this far ahead of the receiver
    int through_extra_safety_cycles = 0;  // and must be safe by this many cycles more
    double pass_end_speed = 0.9;      // arrival speed of a pass (m/cycle)
    double through_end_speed = 1.4;   // of a through pass: it rolls on for the receiver
    double min_end_speed = 0.4;       // a one-kick pass, slower than wanted, arrives at least this fast
    int multi_kick_delay_cycles = 2;  // a pass of more kicks than one leaves this much later
    int shot_safety_cycles = 1;       // the ball is over the line this many cycles before anyone
    int dribble_safety_cycles = 2;    // the dribbler is first to its next kick by this many
    double dribble_kick_m = 3.0;      // how far ahead each dribble kick goes
};

struct PassOption {
    Vec2 target{0.0, 0.0};
    int unum = 0;
    double first_speed = 0.0;
    double end_speed = 0.0;
    int margin_cycles = 0;  // opponent cycles minus receiver cycles
    bool through = false;
    double value = 0.0;  // the ground it gains (forward, near their goal, safe): what best* rank by
};
// The safe pass that gains the most ground (nothing when none is safe). `forward_only`: no
// receiver behind us by more than pass_back_m. Never to our goalie.
std::optional<PassOption> bestPass(const WorldView& w, const OptionParams& p, bool forward_only);
// The better safe pass to teammate `index`: to him or through, ahead of him. Nothing when
// neither is safe, or he is our goalie, unseen for too long or beyond the offside line.
std::optional<PassOption> bestPassTo(const WorldView& w, const OptionParams& p, size_t index);

struct ShotOption {
    Vec2 point{0.0, 0.0};
    int margin_cycles = 0;  // fastest opponent minus the ball's cycles to the goal line
};
// The goal point with the widest margin over every opponent; nothing when none is > 0.
std::optional<ShotOption> bestShot(const WorldView& w, const OptionParams& p);

struct DribbleOption {
    double dir_rad = 0.0;
    int margin_cycles = 0;
};
// The direction (within 90 degrees of the goal's) the dribbler keeps best, toward the goal
// on ties; nothing when no direction is safe.
std::optional<DribbleOption> bestDribble(const WorldView& w, const OptionParams& p);

}  // namespace fuzzball::skills
