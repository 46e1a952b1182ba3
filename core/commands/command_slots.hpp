// Which player commands may take effect together in one cycle: the one rule the server and the
// physics replay harness share. It models rcssserver 19's bookkeeping: one "command done" flag
// for the body, one command per leg, and one neck turn.
//
//   * Body commands (dash, turn, kick, long_kick, tackle, catch, move) need the body slot free
//     and take it. Dash, turn, tackle and move also occupy both legs; kick and catch do not.
//   * A leg dash, (dash (l P D)) or (dash (r P D)), needs only its own leg free; it occupies
//     that leg and takes the body slot. So a leg dash followed by any body command (a turn, a
//     dash, a kick) runs alone; a turn or dash followed by a leg dash runs alone; a kick
//     followed by a leg dash runs both; left and right leg dashes may come in separate commands
//     of one cycle.
//   * A tackle or a foul charge keeps the body slot taken for the cycles it lasts, but the legs
//     are free again every cycle (so a leg dash still takes effect then).
//   * turn_neck: one per cycle. change_view, change_focus, say, pointto, attentionto and the
//     information commands have no slot (their own conditions, like the arm's ban, live with
//     their state).
//   * A command refused by its own condition (a move in a play mode that forbids it) leaves
//     the slots as they were; a catch by a field player, a kick in a kick-forbidden mode, a
//     goalie move beyond goalie_max_moves still take the slot.
#pragma once

namespace fuzzball::core {

enum class SlotCommand {
    Dash,
    LeftLegDash,
    RightLegDash,
    Turn,
    Kick,
    LongKick,
    Tackle,
    Catch,
    Move,
    TurnNeck,
    Free,  // change_view, change_focus, say, pointto, attentionto, sense_body, score, ...
};

class CommandSlots {
public:
    // Start of a cycle (after the legs' dash effect): every slot free, except the body slot
    // while a tackle or foul charge still lasts.
    void newCycle(bool body_locked) {
        body_done_ = body_locked;
        left_leg_busy_ = right_leg_busy_ = neck_done_ = false;
    }

    // A foul charge: no body command for the rest of this cycle (and the following ones, by
    // newCycle(true)).
    void lockBody() { body_done_ = true; }

    bool available(SlotCommand c) const {
        switch (c) {
            case SlotCommand::LeftLegDash: return !left_leg_busy_;
            case SlotCommand::RightLegDash: return !right_leg_busy_;
            case SlotCommand::TurnNeck: return !neck_done_;
            case SlotCommand::Free: return true;
            default: return !body_done_;
        }
    }

    // Marks what `c` occupies (call after available(c), when the command is executed).
    void take(SlotCommand c) {
        switch (c) {
            case SlotCommand::LeftLegDash: left_leg_busy_ = body_done_ = true; return;
            case SlotCommand::RightLegDash: right_leg_busy_ = body_done_ = true; return;
            case SlotCommand::TurnNeck: neck_done_ = true; return;
            case SlotCommand::Free: return;
            case SlotCommand::Kick:
            case SlotCommand::LongKick:
            case SlotCommand::Catch: body_done_ = true; return;
            default: body_done_ = left_leg_busy_ = right_leg_busy_ = true; return;
        }
    }

    // available(c), and if so take(c).
    bool tryTake(SlotCommand c) {
        if (!available(c)) return false;
        take(c);
        return true;
    }

    bool bodyDone() const { return body_done_; }
    bool legBusy(bool left) const { return left ? left_leg_busy_ : right_leg_busy_; }
    bool neckDone() const { return neck_done_; }

private:
    bool body_done_ = false;
    bool left_leg_busy_ = false;
    bool right_leg_busy_ = false;
    bool neck_done_ = false;
};

}  // namespace fuzzball::core
