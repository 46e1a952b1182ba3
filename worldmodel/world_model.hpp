// The player's world model: the one object the decision layers ask about the game. Fed with
// the server's messages (raw strings or parsed) and with the commands the player sent each
// cycle; touches no socket and no clock, so tests and tools replay recorded traffic.
//
// Cycle protocol (synch or real-time mode alike): every server message goes to onMessage()
// (or the typed on*() calls); after sending a cycle's commands call noteCommandsSent() once
// (an empty list when nothing was sent). A sense_body starts a new simulation step when its
// time is later than the previous one or when noteCommandsSent() was called since the
// previous sense_body (time stands still in before_kick_off and after goals); the commands
// noted are then applied to the own pose (turn, turn_neck, move) and to the ball (kick).
//
// Coordinates are global (the server's: x toward the right goal, y down) for both sides;
// attackSign()/toOurFrame() give the team's own frame. Angles in radians, distances in
// metres, velocities in metres per cycle. When fullstate messages arrive they replace the
// estimates, or only the parts setFullstateParts names (server::fullstate_l/r=true). A
// teammate's kick said with core::msg::encodeBallSay is a ball measurement for its cycle.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/commands/player_command.hpp"
#include "core/messages/server_message.hpp"
#include "core/messages/team_say.hpp"
#include "core/params.hpp"
#include "core/play_mode.hpp"
#include "core/result.hpp"
#include "worldmodel/ball_tracker.hpp"
#include "worldmodel/intercept_table.hpp"
#include "worldmodel/intercept.hpp"
#include "worldmodel/observation_model.hpp"
#include "worldmodel/player_tracker.hpp"
#include "worldmodel/self_localizer.hpp"
#include "worldmodel/self_tracker.hpp"
#include "worldmodel/world_state.hpp"

namespace fuzzball::wm {

// A player message heard this cycle (referee messages change the play mode instead).
struct HeardMessage {
    int time = 0;
    core::msg::HearSender sender = core::msg::HearSender::Teammate;
    int unum = 0;                   // teammate
    std::optional<double> dir_rad;  // relative to our body
    std::string text;
};

// Who has the ball: the player (self included) nearest to it, and whether it can kick it.
struct BallControl {
    enum class Who { Unknown, Self, Teammate, Opponent };
    Who who = Who::Unknown;
    const PlayerState* player = nullptr;  // Teammate / Opponent
    double dist_m = 0.0;
    bool kickable = false;
};

// What a fullstate message replaces. A part not taken keeps its estimate from the see
// messages, so a game with fullstate on measures what each part of perception costs.
struct FullstateParts {
    bool self = true;
    bool ball = true;
    bool players = true;
    bool types = true;  // the other players' types (no see tells them), with players or alone
    bool all() const { return self && ball && players; }
};

class WorldModel {
public:
    WorldModel();
    void setFullstateParts(FullstateParts parts) { fullstate_parts_ = parts; }

    // ---- input -------------------------------------------------------------------------
    // Parses and applies one datagram; a malformed one is returned as an error and ignored.
    core::Result<bool> onMessage(std::string_view datagram);
    void onServerMessage(const core::ServerMessage& m);
    void onInit(const core::msg::InitReply& init);
    void onServerParam(const core::ServerParams& sp);
    void onPlayerParam(const core::PlayerParams& pp);
    void onPlayerType(const core::PlayerType& t);
    void onChangePlayerType(const core::msg::ChangePlayerTypeMessage& m);
    void onSenseBody(const core::msg::SenseBodyMessage& sb);
    void onSee(const core::msg::SeeMessage& see);
    void onHear(const core::msg::HearMessage& hear);
    void onFullState(const core::msg::FullStateMessage& fs);
    void onScore(const core::msg::ScoreMessage& score);
    void onOk(const core::msg::OkReply& ok);

    // Our team's name, to tell teammates from opponents in see messages. Also learned from
    // an `(init NAME ...)` passed to noteCommandsSent.
    void setTeamName(std::string name) { team_name_ = std::move(name); }
    // The commands sent this cycle (call once per cycle, after sending).
    void noteCommandsSent(const std::vector<core::PlayerCommand>& commands);
    // Same from the datagram text(s) sent; `(init NAME ...)` sets the team name.
    void noteCommandsSent(std::string_view datagram);

    // ---- game state ----------------------------------------------------------------------
    int time() const { return time_; }
    core::PlayMode playMode() const { return play_mode_; }
    std::optional<Side> side() const { return side_; }
    int unum() const { return unum_; }
    const std::string& teamName() const { return team_name_; }
    int ourScore() const { return our_score_; }
    int theirScore() const { return their_score_; }
    // +1 when we attack toward +x (left team), -1 for the right team.
    double attackSign() const { return side_ && *side_ == Side::Right ? -1.0 : 1.0; }
    Vec2 toOurFrame(const Vec2& global) const { return global * attackSign(); }
    double toOurFrameAngle(double global_rad) const;
    bool fullstateMode() const { return fullstate_time_ >= 0; }
    const std::vector<HeardMessage>& heardThisCycle() const { return heard_; }

    // ---- objects -------------------------------------------------------------------------
    const SelfState& self() const { return self_.state(); }
    const BallState& ball() const { return ball_.state(); }
    // Ball after n more cycles with no kick (decay applied).
    Vec2 ballPosAfter(int n) const { return ball_.predictPos(n, sp_.ball_decay); }
    Vec2 ballVelAfter(int n) const { return ball_.predictVel(n, sp_.ball_decay); }
    bool ballKickable() const;
    // Where our kick this cycle sends the ball: its state one cycle later (global frame);
    // nothing when the ball is not kickable or the play mode forbids the kick.
    std::optional<core::msg::BallSay> ballAfterKick(const core::cmd::Kick& kick) const;
    // The ball as we expect it next cycle, with its sigmas, for a teammate to hear then: after
    // our kick when `kick` is one, else the estimate a step on. Nothing unless we saw the ball
    // this cycle or kick it: a stale ball said could overwrite a listener's fresher one.
    std::optional<core::msg::BallSay> ballToSay(const core::cmd::Kick* kick) const;
    // The (at most two) opponents nearest the ball that we saw in the last cycle within
    // kSayPlayersWithinM of us, where they will be next cycle, for a teammate to hear then.
    std::vector<core::msg::PlayerSay> opponentsToSay() const;
    // Every tracked player (identified first). See PlayerState::age_cycles / confidence.
    const std::vector<PlayerState>& players() const { return players_.players(); }
    const PlayerState* teammate(int unum) const;
    const PlayerState* opponent(int unum) const;
    // Players of a team seen within the last max_age cycles and not lost (unnamed included).
    std::vector<const PlayerState*> teammates(int max_age = 30) const;
    std::vector<const PlayerState*> opponents(int max_age = 30) const;

    // ---- derived -------------------------------------------------------------------------
    // x (global) of the offside line for our attackers: the second-last opponent (their goalie
    // assumed on the goal line if not seen), the ball if further, never behind half-way.
    double offsideLineX(int max_age = 30) const;
    // x (global) of our own last-but-one defender: the opponents' offside line.
    double defenseLineX(int max_age = 30) const;
    BallControl ballControl(int max_age = 5) const;
    // Global frame; every identified player seen within max_age cycles (self: no reach margin).
    InterceptTable intercepts(int max_cycles = 100, int max_age = 30) const;

    // ---- parameters ----------------------------------------------------------------------
    const core::ServerParams& serverParams() const { return sp_; }
    const core::PlayerParams& playerParams() const { return pp_; }
    // The type with this id (type 0 if unknown).
    const core::PlayerType& playerType(int id) const;
    const core::PlayerType& selfType() const { return self_.type(); }
    const std::vector<core::PlayerType>& playerTypes() const { return types_; }
    const ObservationModel& observationModel() const { return om_; }
    // Half of the current view angle (synch see: 30/60/90 degrees).
    double viewHalfAngleRad() const { return view_half_angle_; }
    core::msg::ViewWidth viewWidth() const { return view_width_; }  // the last sense_body's
    // The latest see's localisation diagnostics.
    const PoseEstimate& lastPose() const { return last_pose_; }

private:
    // Our kick's push on the ball, as the server computes it, and its noise variance.
    struct KickPush {
        Vec2 accel = Vec2::Zero();
        double var = 0.0;
    };
    struct HeardBall {
        int time = 0;
        core::msg::BallSay ball;
    };
    struct HeardOpponents {
        int time = 0;
        std::vector<core::msg::PlayerSay> players;
    };
    // A player seen within this distance is known to about kHeardPlayerSigmaM (the see's 5 %
    // distance steps and a cycle of running).
    static constexpr double kSayPlayersWithinM = 20.0;
    static constexpr double kHeardPlayerSigmaM = 0.8;
    std::optional<KickPush> kickPush(const core::cmd::Kick& kick, core::PlayMode mode) const;
    void applyHeardBall();
    void applyHeardOpponents();
    void step(bool moving);
    void observeBall(const core::msg::SeeMessage& see, const ObserverView& view);
    void observePlayers(const core::msg::SeeMessage& see, const ObserverView& view);
    std::optional<Side> sideOfTeam(std::string_view team) const;
    ObserverView observer() const;
    void setPlayMode(core::PlayMode m);

    core::ServerParams sp_;
    core::PlayerParams pp_;
    std::vector<core::PlayerType> types_;
    ObservationModel om_;
    SelfLocalizer localizer_;
    SelfTracker self_;
    BallTracker ball_;
    PlayerTracker players_;
    PoseEstimate last_pose_;

    int time_ = -1;
    core::PlayMode play_mode_ = core::PlayMode::BeforeKickOff;
    std::optional<Side> side_;
    int unum_ = 0;
    std::string team_name_;
    int our_score_ = 0;
    int their_score_ = 0;
    double view_half_angle_ = core::deg2rad(60.0);
    core::msg::ViewWidth view_width_ = core::msg::ViewWidth::Normal;
    int fullstate_time_ = -1;
    std::optional<HeardBall> heard_ball_;  // a teammate's kick, for the cycle it names
    std::optional<HeardOpponents> heard_opponents_;  // likewise
    FullstateParts fullstate_parts_;
    std::vector<HeardMessage> heard_;

    std::vector<core::PlayerCommand> commands_;  // sent since the last sense_body
    core::PlayMode commands_mode_ = core::PlayMode::BeforeKickOff;
    bool cycle_closed_ = false;
    bool had_sense_body_ = false;
};

}  // namespace fuzzball::wm
