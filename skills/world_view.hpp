// The snapshot one decision works on: self, ball and the other players in the team's own
// frame (we always attack toward +x; a right-side player sees the pitch turned by 180
// degrees, so every skill is written once). The agent fills it from the world model each
// cycle; tests fill it from the physics bodies. Skills read it and never change it.
#pragma once

#include <optional>
#include <vector>

#include "core/field.hpp"
#include "core/geometry.hpp"
#include "core/params.hpp"
#include "core/play_mode.hpp"
#include "worldmodel/intercept_table.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::skills {

using core::Vec2;

// The view's intercept table, built on first use; a copied view builds its own (its players
// may be changed), and reset() drops it when the view is refilled for a new cycle.
class InterceptCache {
public:
    InterceptCache() = default;
    InterceptCache(const InterceptCache&) {}
    InterceptCache& operator=(const InterceptCache&) {
        table_.reset();
        return *this;
    }
    void reset() { table_.reset(); }
    template <class Build>
    const wm::InterceptTable& get(Build&& build) const {
        if (!table_) table_ = build();
        return *table_;
    }

private:
    mutable std::optional<wm::InterceptTable> table_;
};

struct WorldView {
    const core::ServerParams* sp = nullptr;       // never null once filled
    const core::PlayerType* self_type = nullptr;  // never null once filled
    int time = 0;
    core::PlayMode mode = core::PlayMode::BeforeKickOff;  // as the server names it (l/r)
    core::msg::Side side = core::msg::Side::Left;         // our side
    int unum = 0;
    bool goalie = false;

    wm::SelfState self;  // own frame
    wm::BallState ball;  // own frame
    std::vector<wm::PlayerState> teammates;  // own frame, self excluded
    std::vector<wm::PlayerState> opponents;  // own frame
    int catch_ban_cycles = 0;                // goalie: cycles until a catch is allowed again
    // Player types by id (the server's); null: every other player counted as our own type.
    const std::vector<core::PlayerType>* player_types = nullptr;
    // The type assumed for a player whose type we were not told (opponents); null: type 0.
    const core::PlayerType* unknown_type = nullptr;
    // How much an opponent's reach grows a cycle since he was last seen (intercept tables).
    double opponent_reach_per_age_m = 0.0;
    InterceptCache intercept_cache;
    // Their offside line (team-frame x) as the world model has it; nothing: unknown.
    std::optional<double> offside_x;

    const core::ServerParams& params() const { return *sp; }
    const core::PlayerType& type() const { return *self_type; }

    double kickableArea() const { return self_type->kickableArea(*sp); }
    double ballDist() const { return (ball.pos - self.pos).norm(); }
    // Ball within the kickable area, with a small safety margin for estimation error.
    bool ballKickable(double margin_m = 0.0) const {
        return ball.known && ballDist() <= kickableArea() - margin_m;
    }
    static Vec2 ourGoal() { return Vec2(-core::field::kHalfLength, 0.0); }
    static Vec2 theirGoal() { return Vec2(core::field::kHalfLength, 0.0); }

    // A player's type by id: its own where known (-1: unknown), else the default type (id 0).
    const core::PlayerType& typeOf(int type_id) const;
    // Who reaches the current ball first and where (own frame; self, teammates, opponents).
    const wm::InterceptTable& intercepts() const;
    // The same table for a ball leaving `pos` at `vel` now (a kick under consideration).
    wm::InterceptTable interceptsFor(const Vec2& pos, const Vec2& vel, bool with_self) const;

    // The opponent nearest to a point (nullptr if none is known).
    const wm::PlayerState* nearestOpponent(const Vec2& p) const;
    const wm::PlayerState* nearestTeammate(const Vec2& p) const;
    const wm::PlayerState* opponentGoalie() const;
};

// Converts a global (server frame) position / direction to the team frame and back; the
// transformation is its own inverse.
inline Vec2 toTeamFrame(const Vec2& global, core::msg::Side side) {
    return side == core::msg::Side::Left ? global : Vec2(-global);
}
inline double toTeamFrameAngle(double rad, core::msg::Side side) {
    return side == core::msg::Side::Left ? rad : core::normalizeAngle(rad + core::kPi);
}

}  // namespace fuzzball::skills
