// The server the replay runs (see replay_server.hpp): connection, loading a truth line, the
// recorded commands as datagrams, and the noise bounds of the commands and the step.
#include "tests/server/physics/replay_server.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/sexp.hpp"
#include "server/physics/physics.hpp"

namespace fuzzball::server::physics::testing {

using core::deg2rad;
using core::PlayMode;

namespace {

constexpr ClientId kTrainer = 1000;

// The replay reads the world, not the replies.
struct DiscardingOutbox : Outbox {
    void send(ClientId, std::string_view) override {}
};

std::string datagram(std::string_view text) { return std::string(text) + '\0'; }

double number(const core::Sexp& s) {
    auto v = s.toDouble();
    return v ? *v : 0.0;
}

}  // namespace

Vec2 velocityBeforeNoise(Vec2 vel, Vec2 accel, double max_accel, double max_speed) {
    if (accel.x() == 0.0 && accel.y() == 0.0) return vel;
    if (accel.norm() > max_accel) accel *= max_accel / accel.norm();
    vel += accel;
    if (vel.norm() > max_speed) vel *= max_speed / vel.norm();
    return vel;
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

ReplayServer::ReplayServer(const Recording& rec, bool noise_bounds)
    : rec_(rec), bounds_(noise_bounds), outbox_(std::make_unique<DiscardingOutbox>()) {
    SimulationOptions o;
    o.sp = rec.init.sp;
    o.pp = rec.init.pp;
    o.seed = 1;
    o.write_logs = false;
    sim_ = std::make_unique<Simulation>(o, *outbox_);
    rec_types_ = world().types;
    // Left team first (it takes the left side), each side by uniform number.
    std::vector<ScenarioPlayer> order = rec.scenario.players;
    std::stable_sort(order.begin(), order.end(), [](const ScenarioPlayer& a, const ScenarioPlayer& b) {
        if (a.side != b.side) return a.side == 'l';
        return a.unum < b.unum;
    });
    for (const ScenarioPlayer& info : order) {
        const int index = World::index(info.side == 'l' ? Side::Left : Side::Right, info.unum);
        const std::string team = rec.scenario.team_names.at(std::string(1, info.side));
        sim_->connectPlayer(index + 1, "(init " + team + " (version 19)" +
                                            (info.goalie ? " (goalie))" : ")"));
        if (!world().players[index].enabled)
            throw std::runtime_error("replay: player " + info.id + " did not get his number");
    }
    for (const ScenarioPlayer& info : rec.scenario.players) {
        const int index = World::index(info.side == 'l' ? Side::Left : Side::Right, info.unum);
        players.push_back(Player{info, index + 1, index});
    }
    sim_->connectTrainer(kTrainer, "(init (version 19))");
    if (bounds_) {
        core::ServerParams& sp = world().sp;
        sp.player_rand = sp.ball_rand = sp.kick_rand = 0.0;
        for (auto& type : world().types) type.kick_rand = 0.0;
    }
}

ReplayServer::~ReplayServer() = default;

World& ReplayServer::world() { return sim_->worldToLoad(); }
const World& ReplayServer::world() const { return sim_->world(); }
const core::ServerParams& ReplayServer::params() const { return world().sp; }
const BallBody& ReplayServer::ball() const { return world().ball; }
const PlayerBody& ReplayServer::body(const Player& p) const { return world().players[p.index].body; }

ReplayServer::Player* ReplayServer::find(char side, int unum) {
    for (auto& p : players)
        if (p.info.side == side && p.info.unum == unum) return &p;
    return nullptr;
}

void ReplayServer::load(const TruthStep& t) {
    World& w = world();
    w.ball.pos = Vec2(t.ball.x, t.ball.y);
    w.ball.vel = Vec2(t.ball.vx, t.ball.vy);
    w.ball.accel = Vec2(0.0, 0.0);
    for (auto& p : players) {
        const TruthPlayer* tp = t.find(p.info.side, p.info.unum);
        if (!tp) continue;
        server::Player& wp = w.players[p.index];
        w.setType(wp, tp->type);
        PlayerBody& b = wp.body;
        b.pos = Vec2(tp->x, tp->y);
        b.vel = Vec2(tp->vx, tp->vy);
        b.accel = Vec2(0.0, 0.0);
        b.body = b.body_pending = deg2rad(tp->body);
        b.neck = b.neck_pending = deg2rad(tp->neck);
        b.stamina = tp->stamina;
        b.effort = tp->effort;
        b.recovery = tp->recovery;
        b.capacity = tp->capacity;
    }
    w.time = t.time;
    loadMode(t);
}

void ReplayServer::loadMode(const TruthStep& t) {
    World& w = world();
    const bool held = startsWith(t.playmode, "goalie_catch_ball_");
    const std::string name = held ? "free_kick_" + t.playmode.substr(t.playmode.size() - 1) : t.playmode;
    if (auto m = core::playModeFromName(name)) w.mode = *m;
    else skip = "play mode " + t.playmode + " unknown";
    w.ball_holder = -1;
    if (!held) return;
    for (const auto& p : players)
        if (p.info.goalie && p.info.side == t.playmode.back()) w.ball_holder = p.index;
}

std::string ReplayServer::mode() const {
    const World& w = world();
    const std::string name(core::playModeName(w.mode));
    if (w.ball_holder >= 0 && (w.mode == PlayMode::FreeKick_L || w.mode == PlayMode::FreeKick_R))
        return "goalie_catch_ball_" + name.substr(name.size() - 1);
    return name;
}

void ReplayServer::beginStep() {
    skip.clear();
    trainer_moved = false;
    collided = false;
    ball_accel_budget = ball_pos_budget = 0.0;
    for (auto& p : players) p.random_outcome = false;
}

void ReplayServer::trainerCommand(const std::string& text) {
    auto doc = core::SexpDocument::parse(text);
    if (!doc || doc->roots().empty()) {
        skip = "trainer command unreadable";
        return;
    }
    const std::string head(doc->roots().front().head());
    sim_->receive(kTrainer, datagram(text));
    if (head == "move") trainer_moved = true;
    static const char* const physics_only[] = {"change_mode", "move", "look", "eye", "ear",
                                               "team_names", "check_ball", "done", "start"};
    if (std::find(std::begin(physics_only), std::end(physics_only), head) == std::end(physics_only))
        skip = "trainer " + head;  // change_player_type, recover, ...: state the truth does not show
}

void ReplayServer::playerCommand(Player& p, const std::string& text) {
    auto doc = core::SexpDocument::parse(text);
    if (!doc) {
        skip = "player command unreadable";
        return;
    }
    // One datagram per command, so the noise bounds see the state each command met.
    for (const core::Sexp& c : doc->roots()) {
        const std::string head(c.head());
        const Vec2 accel_before = world().ball.accel;
        if (bounds_ && head == "tackle") tackleBudget(p, c);
        if (bounds_ && head == "catch") catchOutcome(p);
        sim_->receive(p.client, datagram(c.source()));
        if (bounds_ && head == "kick") kickBudget(p, c, accel_before);
    }
}

void ReplayServer::step() {
    World& w = world();
    for (auto& p : w.players) p.collided_ball = p.collided_player = false;
    if (bounds_) computeBudgets();
    sim_->step();
    for (const auto& p : w.players) collided |= p.collided_ball || p.collided_player;
    sim_->sendSensors();
}

PlayerBody ReplayServer::afterLegs(const Player& p) const {
    PlayerBody b = body(p);
    Rng rng(1);  // noise-free parameters: no draw changes the result
    applyLegs(b, params(), rng);
    return b;
}

// ---- noise bounds -------------------------------------------------------------------

// A kick that reached the ball: the kick noise the server could have added (max_rand).
void ReplayServer::kickBudget(const Player& p, const core::Sexp& c, const Vec2& accel_before) {
    const World& w = world();
    if (w.ball.accel == accel_before) return;
    PlayerBody recorded = body(p);
    recorded.type = &rec_types_.at(static_cast<size_t>(w.players[p.index].type_id));
    BallBody ball = w.ball;
    ball.accel = accel_before;
    ball_accel_budget += kickMaxRand(recorded, ball, rec_.init.sp, number(c[1]));
}

// The tackle noise bound, and whether its success is a real draw.
void ReplayServer::tackleBudget(Player& p, const core::Sexp& c) {
    const World& w = world();
    const server::Player& wp = w.players[p.index];
    if (!wp.slots.available(core::SlotCommand::Tackle)) return;
    bool foul = false;
    if (c.size() >= 3 && (c[2].text() == "on" || c[2].text() == "true")) {
        for (const auto& o : w.players)
            foul |= o.enabled && o.side != wp.side && ballKickable(o.body, w.ball, params());
    }
    const double fail = tackleFailProbability(wp.body, w.ball, params(), foul);
    if (fail > 0.0 && fail < 1.0) p.random_outcome = true;
    if (fail >= 1.0) return;
    const core::ServerParams& sp = params();
    const double speed_rate = 0.5 + 0.5 * w.ball.vel.norm() / (sp.ball_speed_max * sp.ball_decay);
    ball_accel_budget += rec_types_.at(static_cast<size_t>(wp.type_id)).kick_rand *
                         rec_.init.sp.tackle_rand_factor * ((0.5 + 0.5 * (1.0 - fail)) + speed_rate);
}

// A catch the server may draw (catch_probability below 1, or a stretched catchable area).
void ReplayServer::catchOutcome(Player& p) {
    const World& w = world();
    const server::Player& wp = w.players[p.index];
    if (!wp.slots.available(core::SlotCommand::Catch)) return;
    if (!wp.goalie || wp.catch_ban > 0 || w.mode != PlayMode::PlayOn) return;
    if (params().catch_probability < 1.0 || wp.body.type->catchable_area_l_stretch > 1.0)
        p.random_outcome = true;
}

void ReplayServer::computeBudgets() {
    const core::ServerParams& rsp = rec_.init.sp;
    for (auto& p : players) {
        const PlayerBody b = afterLegs(p);
        // Turn and dash rotation: (1 + U(-rand, rand)) times the noise-free change.
        p.body_budget = rsp.player_rand * std::fabs(core::normalizeAngle(b.body_pending - b.body));
        const Vec2 v = velocityBeforeNoise(b.vel, b.accel, params().player_accel_max, b.type->player_speed_max);
        p.pos_budget = rsp.player_rand * v.norm();
    }
    const BallBody& ball = world().ball;
    const Vec2 v = velocityBeforeNoise(ball.vel, ball.accel, params().ball_accel_max, params().ball_speed_max);
    ball_pos_budget = ball_accel_budget + rsp.ball_rand * (v.norm() + ball_accel_budget);
}

}  // namespace fuzzball::server::physics::testing
