// One player slot of the world: its physical body (owned by physics/) plus everything the
// protocol, sensors and referee keep about it (counters, view, arm, focus, ears, bans).
#pragma once

#include <cstdint>
#include <string>

#include "core/commands/command_slots.hpp"
#include "core/commands/player_command.hpp"
#include "server/physics/bodies.hpp"

namespace fuzzball::server {

using ClientId = int;
constexpr ClientId kNoClient = -1;

// PlayerState bits of rcssserver (monitor/rcg STATE field).
enum StateBit : uint32_t {
    kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalieBit = 0x8, kCatch = 0x10,
    kCatchFault = 0x20, kBallToPlayer = 0x40, kBallCollide = 0x400, kPlayerCollide = 0x800,
    kTackle = 0x1000, kTackleFault = 0x2000, kBackPass = 0x4000, kFreeKickFault = 0x8000,
    kPostCollide = 0x10000, kFoulCharged = 0x20000, kYellowCard = 0x40000, kRedCard = 0x80000,
};

struct CommandCounts {
    int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, change_view = 0,
        say = 0, tackle = 0, pointto = 0, attentionto = 0, change_focus = 0;
};

struct Player {
    PlayerBody body;
    Side side = Side::Left;
    int unum = 0;
    bool goalie = false;
    bool enabled = false;  // connected and on the field
    ClientId client = kNoClient;
    double version = 19.0;
    int type_id = 0;

    core::cmd::ViewWidth view_width = core::cmd::ViewWidth::Normal;
    bool view_high = true;
    int see_counter = 0;
    bool synch_see = true;
    bool gaussian_see = false;
    double focus_dist = 0.0;
    double focus_dir = 0.0;  // radians, relative to the head

    CommandCounts count;
    core::CommandSlots slots;  // which commands of this cycle may still take effect
    int tackle_cycles = 0;
    int foul_cycles = 0;
    int catch_ban = 0;
    int goalie_moves = 0;
    bool substituted = false;  // got a type from a coach (kept at the automatic assignment)
    uint32_t state = 0;       // StateBit set of the current cycle
    // The last step's kick / catch / tackle bits after the sensors: still shown to the see
    // messages of the classic timing until the next step (rcssserver resets them in its step).
    uint32_t shown_state = 0;
    bool kicked() const { return ((state | shown_state) & (kKick | kKickFault)) != 0; }
    bool dashed = false;      // a dash reached this step (free-kick-fault rule)
    bool collided_ball = false, collided_player = false, collided_post = false;

    // pointto
    bool arm_pointing = false;
    core::Vec2 arm_target{0.0, 0.0};
    int arm_movable = 0;
    int arm_expires = 0;

    // attentionto: the attended player's side, Neutral for none
    Side attention_side = Side::Neutral;
    int attention_unum = 0;

    // ears (complete/partial for own team and opponents)
    bool ear_our_complete = true, ear_opp_complete = true;
    bool ear_our_partial = false, ear_opp_partial = false;

    // CLANG versions the player announced ((clang (ver MIN MAX))); 0 0: none
    int clang_min = 0, clang_max = 0;

    char sideChar() const { return sideText(side).front(); }
};

// The spot where rcssserver parks a disabled player.
inline core::Vec2 parkingSpot(Side side, int unum) { return {-3.0 * unum * sign(side), -37.0}; }

}  // namespace fuzzball::server
