// One embedded rcssserver-19 game: world, referee, sensors, client sessions and logs behind a
// transport-independent interface. The UDP server and the timers drive it; tests can drive
// several instances in one process (no globals).
#pragma once

#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/commands/player_command.hpp"
#include "core/commands/trainer_command.hpp"
#include "server/outbox.hpp"
#include "server/referee/referee.hpp"
#include "server/sensors/audio.hpp"
#include "server/timer/visual_clock.hpp"
#include "server/world/world.hpp"

namespace fuzzball::server {

class RcgWriter;
class RclWriter;

enum class ClientKind { Player, Trainer, OnlineCoach, Monitor };

struct ClientInfo {
    ClientKind kind = ClientKind::Player;
    int player = -1;  // World::players index for players
    double version = 19.0;
    bool eye = false;  // trainer: see_global each cycle, (think) in synch mode
    bool ear = false;
    bool done = false;
    Side side = Side::Neutral;  // online coach
};

struct SimulationOptions {
    core::ServerParams sp;
    core::PlayerParams pp;
    unsigned seed = 0;
    bool write_logs = true;  // game_logging / text_logging as in sp, else none
    std::time_t start_time = 0;  // names the logs; 0: now
    // The players' datagrams of a think phase are executed when it ends (before the step, or
    // before a trainer's, coach's or monitor's datagram or a connection), in player order (l 1..11,
    // then r 1..11), each player's in arrival order; replies go out then. rcssserver executes
    // each on arrival, so the order in which 22 processes happen to answer decides who kicks
    // first and which say is heard. fuzzball-server sets it in synch mode.
    bool order_commands = false;
    // Where the first step of the game falls in the period of the classic visual ticks
    // (VisualClock::pin); -1: where the steps since the start put it, as in rcssserver.
    int classic_see_phase = -1;
    // The penalty shoot-out's goal and first taker (World::penalty_goal / penalty_first).
    Side penalty_goal = Side::Neutral;
    Side penalty_first = Side::Neutral;
    // Keepaway's reset spots (World::keepaway_spots).
    std::map<int, std::map<int, core::Vec2>> keepaway_spots;
};

class Simulation : private GameControl {
    friend class PlayerCommandExecutor;  // protocol/player_commands.cpp: one handler per command

public:
    Simulation(const SimulationOptions& options, Outbox& outbox);
    ~Simulation() override;
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // ---- connections (the first datagram of a client on the player / trainer / coach port);
    // true: the client is registered under `id` (its replies went to `id`).
    bool connectPlayer(ClientId id, std::string_view text);
    bool connectTrainer(ClientId id, std::string_view text);
    bool connectOnlineCoach(ClientId id, std::string_view text);
    // A datagram on the player port from the address of a connected player. A repeated
    // (init TEAM ...) of that player's team (its reply was lost) gets the init reply and the
    // parameter burst again on the client's own socket, and true; anything else false (the
    // caller answers (error only_init_allowed_on_init_port), as rcssserver does).
    bool repeatInit(ClientId id, std::string_view text);
    // A datagram on a registered client's own socket (a player's is held until the end of the
    // think phase with SimulationOptions::order_commands; its (done) or (bye) counts at once).
    void receive(ClientId id, std::string_view text);
    bool isClient(ClientId id) const { return clients_.count(id) != 0; }

    // ---- one cycle
    void step();         // Stadium::step (reference 4.1)
    void sendSensors();  // sense_body, fullstate, hear, synch see, see_global
    void sendThink();    // synch mode: (think) to everyone who must answer
    // The classic see timing (players not in synch_see): the ticks of the last step, in ms
    // after it, and one tick (a see to whoever's counter is due).
    std::vector<int> visualTicks() const { return visual_clock_.ticksAfter(world_.steps); }
    void sendVisualTick();
    // Synch mode: every (done) is in; the held commands run before the ticks after the think.
    void endThinkPhase() { releaseHeld(); }
    bool allDone() const;
    // While the synch timer waits for the players before the first step (StartHold): the
    // connected synch-see players get their (ok synch_see) again, which changes nothing for
    // them, so that a player does not take the silence for a server gone away.
    void sendKeepAlive();
    void finish();       // final log lines, close files
    // auto_mode: game_over_wait cycles after time_over the game is over and the server
    // should exit (reference 5.2); the timers stop then.
    bool gameOver() const { return game_over_; }
    // The trainer's (start) / monitor's (dispstart) / auto mode: kick-off if the clock is at
    // the start of a half (reference 5.3).
    void kickOff();

    const World& world() const override { return world_; }
    // The world itself, for a test that puts a recorded state into it between steps (the
    // physics replay runs this server's step on rcssserver's states); the server never does.
    World& worldToLoad() { return world_; }
    int connectedPlayers() const;
    // Current paths of the logs (after finish(): the final names); empty without logs.
    std::string gameLogPath() const;
    std::string textLogPath() const;

private:
    // GameControl (used by the referee)
    void placeLooseBall(Side kicker, const core::Vec2& pos) override;
    void placeBall(Side kicker, const core::Vec2& pos) override;
    void movePlayer(int index, const core::Vec2& pos) override;
    void placePlayerAtRest(int index, const core::Vec2& pos) override;
    void holdFouledPlayer(int index) override;
    void giveYellowCard(int index) override;
    void sendOff(int index) override;
    void addGoal(Side scorer) override;
    void recordPenaltyKick(Side taker, bool scored) override;
    void setPenaltyWinner(Side winner) override;
    void changePlayMode(core::PlayMode mode) override;
    void refereeSay(std::string_view message) override;
    void recoverAll(bool restore_recovery) override;
    bool refereeActive() const override;
    void callHalfTime(Side kick_off_side, int half_count) override;
    void checkAutoMode();  // after each step (rcssserver's Stadium::checkAutoMode)

    // handshake (protocol/handshake.cpp)
    void sendInitBurst(ClientId id, double version, bool player);
    bool reconnectPlayer(ClientId id, const core::Sexp& e);
    bool connectMonitor(ClientId id, const core::Sexp& e);
    void receiveMonitor(ClientId id, std::string_view text);
    void receiveOnlineCoach(ClientId id, ClientInfo& info, std::string_view text);
    // online coach (protocol/online_coach.cpp)
    void coachChangePlayerType(ClientId id, const ClientInfo& info, const core::Sexp& e);
    void coachSay(ClientId id, const ClientInfo& info, std::string_view text);
    void coachSayClassic(ClientId id, const ClientInfo& info, std::string_view text);
    void deliverCoachMessages();  // at the start of a step
    void awardFreeformSays();     // at the end of a step
    void sendClangVersions(ClientId coach, const Player& p);
    void playerClangChanged(const Player& p);
    // (change_player_type UNUM goalie) of an online coach (protocol/coach_goalie.cpp)
    void coachChangeToGoalie(ClientId id, const ClientInfo& info, const core::Sexp& unum_atom);
    void broadcastGoalieChange(const Player& p);
    void sendDueSees(bool synch_see);
    void sendMonitors();  // after each step (reference 4.1 step 5)
    // player commands (protocol/player_commands.cpp)
    void executePlayer(ClientId id, Player& p, const ClientInfo& info,
                       const core::PlayerCommand& c);
    // trainer commands (protocol/trainer_commands.cpp)
    void executeTrainer(ClientId id, ClientInfo& info, const core::TrainerCommand& c);
    // (say MSG): what rcssserver's scan keeps goes to the players (next sensor phase) and,
    // with ear on, to the trainer at once.
    void trainerSay(ClientId id, const ClientInfo& info, std::string_view message);
    void trainerMovePlayer(ClientId id, const core::trainer::MovePlayer& m);
    void changePlayerType(Player& p, int type);
    void assignPlayerTypes();

    void send(ClientId id, std::string_view msg) { outbox_.send(id, msg); }
    // A player's datagram: log it, execute its commands, reply.
    void executeDatagram(ClientId id, std::string_view text, const core::ParsedCommands& parsed);
    // order_commands: executes the held datagrams in player order.
    void releaseHeld();
    void sendToPlayers(std::string_view msg);
    void logRecv(const std::string& who, std::string_view text);
    std::string clientName(const ClientInfo& info) const;
    // Stadium::collisions (step.cpp); `holder`: the goalie holding the ball, or null. `mover`
    // (a player index after his move, else -1) and `sub` key its random stream.
    void resolveAllCollisions(const PlayerBody* holder, int mover = -1, int sub = 0);
    const PlayerBody* ballHolder() const {
        return world_.ball_holder >= 0 ? &world_.players[world_.ball_holder].body : nullptr;
    }

    World world_;
    Outbox& outbox_;
    Referee referee_;
    Audio audio_;
    std::map<ClientId, ClientInfo> clients_;
    std::unique_ptr<RcgWriter> rcg_;
    std::unique_ptr<RclWriter> rcl_;
    bool finished_ = false;
    bool game_over_ = false;
    int kick_off_wait_ = 0;
    int connect_wait_ = 0;
    int game_over_wait_ = 0;
    struct HeldDatagram {
        int player;  // World::players index: the execution order
        ClientId id;
        std::string text;
        core::ParsedCommands parsed;
    };
    bool order_commands_ = false;
    std::vector<HeldDatagram> held_;
    VisualClock visual_clock_;
    int classic_see_phase_ = -1;
    bool game_started_ = false;  // the clock has left 0 (pins the visual clock once)
};

}  // namespace fuzzball::server
