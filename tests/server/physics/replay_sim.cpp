// The emulated rest of the server for the replay (see replay_sim.hpp).
#include "tests/server/physics/replay_sim.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzball::server::physics::testing {

using core::deg2rad;

bool startsWith(const std::string& s, const char* prefix) {
    return s.rfind(prefix, 0) == 0;
}

bool kickFaultMode(const std::string& pm) {
    static const char* const modes[] = {"before_kick_off",
                                        "goal_l",
                                        "goal_r",
                                        "offside_l",
                                        "offside_r",
                                        "illegal_defense_l",
                                        "illegal_defense_r",
                                        "foul_charge_l",
                                        "foul_charge_r",
                                        "foul_push_l",
                                        "foul_push_r",
                                        "back_pass_l",
                                        "back_pass_r",
                                        "free_kick_fault_l",
                                        "free_kick_fault_r",
                                        "catch_fault_l",
                                        "catch_fault_r",
                                        "time_over"};
    return std::find(std::begin(modes), std::end(modes), pm) != std::end(modes);
}
bool tackleFrozenBall(const std::string& pm) {
    return kickFaultMode(pm) && !startsWith(pm, "catch_fault");
}
bool keepsPlayersAnywhere(const std::string& pm) {
    return startsWith(pm, "free_kick_fault") || startsWith(pm, "back_pass") ||
           startsWith(pm, "catch_fault") || startsWith(pm, "penalty");
}
bool freeKickMode(const std::string& pm) {
    return startsWith(pm, "goalie_catch_ball_") || pm == "free_kick_l" || pm == "free_kick_r";
}

ReplaySim::ReplaySim(const Recording& r, const std::vector<core::PlayerType>& t, bool noise_bounds)
    : rec(r), bounds(noise_bounds), sp(r.init.sp), types(t), rec_types(t) {
    if (bounds) {
        sp.player_rand = sp.ball_rand = sp.kick_rand = 0.0;
        for (auto& type : types) type.kick_rand = 0.0;
    }
    for (const auto& info : rec.scenario.players) {
        Player p;
        p.info = info;
        p.body.side = info.side == 'l' ? 1 : -1;
        p.body.type = &types[0];
        players.push_back(p);
    }
    for (auto& p : players) by_number.push_back(&p);
    std::stable_sort(by_number.begin(), by_number.end(), [](const Player* a, const Player* b) {
        if (a->info.side != b->info.side) return a->info.side == 'l';
        return a->info.unum < b->info.unum;
    });
}

ReplaySim::Player* ReplaySim::find(char side, int unum) {
    for (auto& p : players) {
        if (p.info.side == side && p.info.unum == unum) return &p;
    }
    return nullptr;
}

const PlayerBody* ReplaySim::holder() {
    if (holder_released || !startsWith(mode, "goalie_catch_ball_")) return nullptr;
    const char side = mode.back();
    for (auto& p : players) {
        if (p.info.side == side && p.info.goalie) return &p.body;
    }
    return nullptr;
}

std::vector<PlayerBody*> ReplaySim::bodies() {
    std::vector<PlayerBody*> v;
    for (Player* p : by_number) v.push_back(&p->body);
    return v;
}

void ReplaySim::load(const TruthStep& t) {
    ball.pos = Vec2(t.ball.x, t.ball.y);
    ball.vel = Vec2(t.ball.vx, t.ball.vy);
    ball.accel = Vec2(0.0, 0.0);
    for (auto& p : players) {
        const TruthPlayer* tp = t.find(p.info.side, p.info.unum);
        if (!tp) continue;
        PlayerBody& b = p.body;
        b.type = &types.at(static_cast<size_t>(tp->type));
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
}

void ReplaySim::trainerCommand(const std::string& text) {
    auto doc = core::SexpDocument::parse(text);
    if (!doc || doc->roots().empty()) {
        skip = "trainer command unreadable";
        return;
    }
    const core::Sexp c = doc->roots().front();
    const std::string head(c.head());
    if (head == "change_mode") {
        mode = std::string(c[1].text());
        return;
    }
    if (head == "move") {
        trainerMove(c);
        return;
    }
    if (head == "look" || head == "eye" || head == "ear" || head == "team_names" ||
        head == "check_ball" || head == "done" || head == "start") {
        return;
    }
    skip = "trainer " + head;  // change_player_type, recover, ...: state the physics does not set
}

void ReplaySim::trainerMove(const core::Sexp& c) {
    const core::Sexp obj = c[1];
    std::vector<double> nums;
    for (size_t i = 2; i < c.size(); ++i) {
        auto v = c[i].toDouble();
        if (!v) {
            skip = "trainer move unreadable";
            return;
        }
        nums.push_back(*v);
    }
    if (nums.size() < 2) {
        skip = "trainer move unreadable";
        return;
    }
    trainer_moved = true;
    if (obj.head() == "ball") {
        holder_released = true;
        ball.pos = Vec2(nums[0], nums[1]);
        ball.vel = nums.size() >= 5 ? Vec2(nums[3], nums[4]) : Vec2(0.0, 0.0);
        ball.accel = Vec2(0.0, 0.0);
        return;
    }
    if (obj.head() != "player" || obj.size() < 3) {
        skip = "trainer move unreadable";
        return;
    }
    const std::string team(obj[1].text());
    auto unum = obj[2].toInt();
    char side = 0;
    for (const auto& [s, name] : rec.scenario.team_names) {
        if (name == team) side = s[0];
    }
    Player* p = unum ? find(side, static_cast<int>(*unum)) : nullptr;
    if (!p) {
        skip = "trainer move of an unknown player";
        return;
    }
    // Stadium::movePlayer: position, optionally body and velocity; then collisions.
    p->body.pos = Vec2(nums[0], nums[1]);
    if (nums.size() >= 3) {
        const double ang = deg2rad(std::clamp(nums[2], sp.minmoment, sp.maxmoment));
        p->body.body = p->body.body_pending = ang;
    }
    if (nums.size() >= 5) p->body.vel = Vec2(nums[3], nums[4]);
    auto v = bodies();
    resolveCollisions(v, ball, sp, mode == "play_on", holder(), rng, nullptr, nullptr);
}

bool ReplaySim::anyOpponentKickable(const Player& self) {
    for (auto& p : players) {
        if (p.info.side != self.info.side && ballKickable(p.body, ball, sp)) return true;
    }
    return false;
}

void ReplaySim::playerCommand(Player& p, const std::string& text) {
    auto doc = core::SexpDocument::parse(text);
    if (!doc) {
        skip = "player command unreadable";
        return;
    }
    for (const core::Sexp& c : doc->roots()) playerCommand(p, c);
}

double ReplaySim::num(const core::Sexp& s, double fallback) {
    auto v = s.toDouble();
    return v ? *v : fallback;
}

void ReplaySim::playerCommand(Player& p, const core::Sexp& c) {
    const std::string head(c.head());
    PlayerBody& b = p.body;
    using core::SlotCommand;
    if (head == "dash") {
        if (c.size() >= 2 && c[1].isList()) {
            // Leg form: each leg checks only its own slot.
            for (size_t i = 1; i < c.size(); ++i) {
                const core::Sexp leg = c[i];
                const bool left = leg.head() == "l";
                if (!p.slots.tryTake(left ? SlotCommand::LeftLegDash : SlotCommand::RightLegDash)) continue;
                setLegDash(left ? b.left_leg : b.right_leg, sp, num(leg[1]), num(leg[2]));
            }
            return;
        }
        if (!p.slots.tryTake(SlotCommand::Dash)) return;
        setDash(b, sp, num(c[1]), c.size() >= 3 ? num(c[2]) : 0.0);
        return;
    }
    if (head == "turn_neck") {
        if (p.slots.tryTake(SlotCommand::TurnNeck)) turnNeck(b, sp, num(c[1]));
        return;
    }
    if (head == "turn") {
        if (p.slots.tryTake(SlotCommand::Turn)) turn(b, sp, num(c[1]), rng);
        return;
    }
    if (head == "kick") {
        if (!p.slots.tryTake(SlotCommand::Kick) || kickFaultMode(mode)) return;
        kickCommand(p, c);
        return;
    }
    if (head == "tackle") {
        if (!p.slots.tryTake(SlotCommand::Tackle)) return;
        tackleCommand(p, c);
        return;
    }
    if (head == "catch") {
        if (!p.slots.tryTake(SlotCommand::Catch)) return;
        catchCommand(p, c);
        return;
    }
    if (head == "move") {
        if (!p.slots.available(SlotCommand::Move)) return;
        moveCommand(p, c);
        return;
    }
    // say, change_view, change_focus, pointto, attentionto, sense_body, score, ...: no physics.
}

void ReplaySim::kickCommand(Player& p, const core::Sexp& c) {
    PlayerBody& b = p.body;
    if (bounds && ballKickable(b, ball, sp)) {
        PlayerBody recorded = b;
        recorded.type = &rec_types[static_cast<size_t>(b.type - types.data())];
        ball_accel_budget += kickMaxRand(recorded, ball, rec.init.sp, num(c[1]));
    }
    if (kick(b, ball, sp, num(c[1]), num(c[2]), rng) == KickOutcome::Kicked) holder_released = true;
}

void ReplaySim::tackleCommand(Player& p, const core::Sexp& c) {
    PlayerBody& b = p.body;
    p.tackle_cycles = sp.tackle_cycles;
    bool foul = false;
    if (c.size() >= 3) {
        const auto flag = c[2].text();
        foul = (flag == "on" || flag == "true") && anyOpponentKickable(p);
    }
    const double fail = tackleFailProbability(b, ball, sp, foul);
    if (bounds && fail > 0.0 && fail < 1.0) p.random_outcome = true;
    if (bounds && fail < 1.0) {
        const double speed_rate = 0.5 + 0.5 * ball.vel.norm() / (sp.ball_speed_max * sp.ball_decay);
        ball_accel_budget += rec_types[static_cast<size_t>(b.type - types.data())].kick_rand *
                             rec.init.sp.tackle_rand_factor * ((0.5 + 0.5 * (1.0 - fail)) + speed_rate);
    }
    const TackleOutcome out = tackle(b, ball, sp, num(c[1]), foul, !tackleFrozenBall(mode), rng);
    if (out.success && foul && out.ball_pushed) p.tackle_cycles = 0;
    if (out.ball_pushed) holder_released = true;
}

void ReplaySim::catchCommand(Player& p, const core::Sexp& c) {
    PlayerBody& b = p.body;
    if (!p.info.goalie || p.catch_ban > 0 || mode != "play_on") return;
    p.catch_ban = sp.catch_ban_cycle;
    if (bounds && (sp.catch_probability < 1.0 || b.type->catchable_area_l_stretch > 1.0)) {
        p.random_outcome = true;  // may be a real draw: not judged
    }
    const CatchOutcome out = goalieCatch(b, ball, sp, num(c[1]), rng);
    if (out == CatchOutcome::OutOfReach) return;
    p.moves_since_catch = 0;
    if (out == CatchOutcome::Caught) {
        auto v = bodies();
        resolveCollisions(v, ball, sp, mode == "play_on", nullptr, rng, nullptr, nullptr);
    }
}

void ReplaySim::moveCommand(Player& p, const core::Sexp& c) {
    PlayerBody& b = p.body;
    const Vec2 target(num(c[1]) * b.side, num(c[2]) * b.side);
    if (mode == "before_kick_off" || mode == "goal_l" || mode == "goal_r") {
        b.pos = target;
        auto v = bodies();
        resolveCollisions(v, ball, sp, mode == "play_on", holder(), rng, nullptr, nullptr);
    } else if (freeKickMode(mode) && holder() == &b) {
        if (sp.goalie_max_moves < 0 || p.moves_since_catch < sp.goalie_max_moves) {
            b.pos = target;
            ++p.moves_since_catch;
        }
    } else {
        return;  // not allowed: the body slot stays free
    }
    p.slots.take(core::SlotCommand::Move);
}

void ReplaySim::computeBudgets() {
    const core::ServerParams& rsp = rec.init.sp;
    for (auto& p : players) {
        const PlayerBody& b = p.body;
        // Turn and dash rotation: (1 + U(-rand, rand)) times the noise-free change.
        p.body_budget = rsp.player_rand * std::fabs(core::normalizeAngle(b.body_pending - b.body));
        const Vec2 v =
            velocityBeforeNoise(b.vel, b.accel, sp.player_accel_max, b.type->player_speed_max);
        p.pos_budget = rsp.player_rand * v.norm();
    }
    const Vec2 v = velocityBeforeNoise(ball.vel, ball.accel, sp.ball_accel_max, sp.ball_speed_max);
    ball_pos_budget = ball_accel_budget + rsp.ball_rand * (v.norm() + ball_accel_budget);
}

void ReplaySim::simulate() {
    for (auto& p : players) {
        applyLegs(p.body, sp, rng);
        if (p.tackle_cycles > 0) --p.tackle_cycles;
        p.slots.newCycle(p.tackle_cycles > 0);
    }
    if (bounds) computeBudgets();
    if (mode == "before_kick_off") {
        for (auto& p : players) freezePlayer(p.body);
    } else if (mode != "time_over") {
        moveBall(ball, sp, rng);
        for (auto& p : players) movePlayer(p.body, sp, rng, nullptr);
        auto v = bodies();
        const PlayerBody* h = holder();
        std::vector<CollisionFlags> flags;
        resolveCollisions(v, ball, sp, mode == "play_on", h, rng, &flags, nullptr);
        for (const auto& f : flags) collided |= f.ball || f.player;
        if (h) placeHeldBall(*h, ball, sp);
    }
    if (!keepsPlayersAnywhere(mode)) {
        for (auto& p : players) keepInField(p.body);
    }
    for (auto& p : players) {
        updateStamina(p.body, sp);
        if (p.catch_ban > 0) --p.catch_ban;
    }
}

}  // namespace fuzzball::server::physics::testing
