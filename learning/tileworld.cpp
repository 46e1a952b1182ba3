// Tileworld dynamics: movement, rewards, deformation fields.
#include "learning/tileworld.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fuzzball::learning {

namespace {

// The eight moves, counter-clockwise from east, so neighbours in the array are 45
// degrees apart.
constexpr double kPi = 3.14159265358979323846;

constexpr std::array<Cell, 8> kMoves{{{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

long squaredDistance(Cell a, Cell b) {
    const long dx = a.x - b.x;
    const long dy = a.y - b.y;
    return dx * dx + dy * dy;
}

}  // namespace

Tileworld::Tileworld(const TileworldConfig& config, std::mt19937_64& rng) : config_(config) {
    if (config_.size < 2 || config_.rewards < 1 || config_.deformations < 0 ||
        config_.rewards + config_.deformations + 1 > config_.size * config_.size ||
        config_.lifeMin < 1 || config_.lifeMax < config_.lifeMin) {
        throw std::invalid_argument("tileworld: inconsistent configuration");
    }
    const auto n = static_cast<std::size_t>(config_.size);
    falloff_.resize(n * n);
    for (std::size_t dy = 0; dy < n; ++dy) {
        for (std::size_t dx = 0; dx < n; ++dx) {
            const double d = std::hypot(static_cast<double>(dx), static_cast<double>(dy));
            falloff_[dy * n + dx] = 1.0 / ((d + 1.0) * (d + 1.0));
        }
    }
    cost_.assign(n * n, 0.0);
    sat_.assign((n + 1) * (n + 1), 0.0);

    std::uniform_int_distribution<int> coord(0, config_.size - 1);
    agent_ = {coord(rng), coord(rng)};
    std::uniform_real_distribution<double> penalty(config_.penaltyMin, config_.penaltyMax);
    for (int i = 0; i < config_.deformations; ++i) {
        Deformation d;
        d.pos = freeCell(rng);
        d.value = penalty(rng);
        deformations_.push_back(d);
    }
    for (int i = 0; i < config_.rewards; ++i) rewards_.push_back(newReward(rng));
    recomputeCosts();
}

bool Tileworld::occupied(Cell c) const {
    if (c == agent_) return true;
    for (const auto& r : rewards_) {
        if (r.pos == c) return true;
    }
    for (const auto& d : deformations_) {
        if (d.pos == c) return true;
    }
    return false;
}

Cell Tileworld::freeCell(std::mt19937_64& rng) const {
    // Rejection sampling: at most 11 of 400 cells are taken.
    std::uniform_int_distribution<int> coord(0, config_.size - 1);
    for (;;) {
        const Cell c{coord(rng), coord(rng)};
        if (!occupied(c)) return c;
    }
}

TileReward Tileworld::newReward(std::mt19937_64& rng) const {
    TileReward r;
    r.pos = freeCell(rng);
    r.value = std::uniform_real_distribution<double>(config_.rewardMin, config_.rewardMax)(rng);
    r.lifespan = std::uniform_int_distribution<int>(config_.lifeMin, config_.lifeMax)(rng);
    r.age = 0;
    return r;
}

void Tileworld::recomputeCosts() {
    const int n = config_.size;
    const auto un = static_cast<std::size_t>(n);
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            double c = 0.0;
            for (const auto& d : deformations_) {
                const auto dx = static_cast<std::size_t>(std::abs(x - d.pos.x));
                const auto dy = static_cast<std::size_t>(std::abs(y - d.pos.y));
                c += d.value * falloff_[dy * un + dx];
            }
            cost_[static_cast<std::size_t>(y) * un + static_cast<std::size_t>(x)] = c;
        }
    }
    // sat_(x+1, y+1) = sum of cost over [0..x] x [0..y]
    const std::size_t w = un + 1;
    for (std::size_t y = 0; y < un; ++y) {
        double row = 0.0;
        for (std::size_t x = 0; x < un; ++x) {
            row += cost_[y * un + x];
            sat_[(y + 1) * w + (x + 1)] = sat_[y * w + (x + 1)] + row;
        }
    }
}

double Tileworld::roughness(Cell a, Cell b) const {
    const auto x0 = static_cast<std::size_t>(std::min(a.x, b.x));
    const auto x1 = static_cast<std::size_t>(std::max(a.x, b.x)) + 1;
    const auto y0 = static_cast<std::size_t>(std::min(a.y, b.y));
    const auto y1 = static_cast<std::size_t>(std::max(a.y, b.y)) + 1;
    const std::size_t w = static_cast<std::size_t>(config_.size) + 1;
    const double sum = sat_[y1 * w + x1] - sat_[y0 * w + x1] - sat_[y1 * w + x0] + sat_[y0 * w + x0];
    return sum / static_cast<double>((x1 - x0) * (y1 - y0));
}

void Tileworld::observe(std::size_t i, double* out) const {
    const TileReward& r = rewards_[i];
    out[0] = std::sqrt(static_cast<double>(squaredDistance(agent_, r.pos)));
    out[1] = r.value;
    out[2] = config_.meanLife - r.age;
    out[3] = roughness(agent_, r.pos);
}

double Tileworld::step(std::size_t target, std::mt19937_64& rng) {
    const Cell goal = rewards_.at(target).pos;
    // The move closest in angle to the goal direction and its two 45-degree
    // neighbours; keep those that strictly reduce the distance (the closest always
    // does), so the agent cannot circle a reward; take the cheapest.
    const double angle = std::atan2(goal.y - agent_.y, goal.x - agent_.x);
    int primary = static_cast<int>(std::lround(angle / (kPi / 4.0)));
    primary = ((primary % 8) + 8) % 8;
    const long before = squaredDistance(agent_, goal);
    Cell best = agent_;
    double bestCost = 0.0;
    bool found = false;
    for (int offset : {0, -1, 1}) {
        const Cell m = kMoves[static_cast<std::size_t>((primary + offset + 8) % 8)];
        const Cell c{agent_.x + m.x, agent_.y + m.y};
        if (!inside(c) || squaredDistance(c, goal) >= before) continue;
        // Field values are negative penalties: the cheapest cell is the least negative.
        const double cost = cellCost(c);
        if (!found || cost > bestCost) {
            best = c;
            bestCost = cost;
            found = true;
        }
    }
    agent_ = best;
    double reinforcement = cellCost(agent_);

    for (auto& r : rewards_) {
        if (r.pos == agent_) {
            reinforcement += r.value;
            r = newReward(rng);
        }
    }
    for (auto& r : rewards_) {
        if (++r.age >= r.lifespan) r = newReward(rng);
    }
    std::bernoulli_distribution drift(config_.driftProbability);
    std::uniform_int_distribution<std::size_t> direction(0, kMoves.size() - 1);
    bool moved = false;
    for (auto& d : deformations_) {
        if (!drift(rng)) continue;
        const Cell m = kMoves[direction(rng)];
        const Cell c{d.pos.x + m.x, d.pos.y + m.y};
        if (inside(c)) {  // at the edge a move off the grid is simply lost
            d.pos = c;
            moved = true;
        }
    }
    if (moved) recomputeCosts();
    return reinforcement;
}

void Tileworld::setState(Cell agent, std::vector<TileReward> rewards,
                         std::vector<Deformation> deformations) {
    agent_ = agent;
    rewards_ = std::move(rewards);
    deformations_ = std::move(deformations);
    recomputeCosts();
}

std::vector<FuzzyVariable> Tileworld::fuzzyVariables(int labels, const TileworldConfig& c) {
    // Each range is what the variable can actually take, so the labels "evenly divide
    // the range of possible values" (thesis 3.4):
    //  - distance: a reward is never on the agent's cell, so 1 .. the grid diagonal.
    //  - value: the uniform draw's bounds.
    //  - life expectancy m - age: age runs 0 .. lifeMax - 1 while a reward exists.
    //  - roughness: cell costs are sums of negative fields, so the rectangle mean is
    //    below 0; in theory it reaches -100 (all deformations on one cell), but over
    //    500 random-policy games (500,000 observations) the median was -1.5, the 1st
    //    percentile -6.4, the 0.1th -9.8 and the highest -0.17. Labels over [-6, 0]
    //    split the values that occur; the rare rougher paths saturate at "very rough"
    //    instead of leaving the lowest label almost never used.
    //    (tests/learning checks that at least 98% of observations fall in the range.)
    const double diagonal = std::hypot(c.size - 1.0, c.size - 1.0);
    return {
        FuzzyVariable("distance", 1.0, diagonal, labels),
        FuzzyVariable("value", c.rewardMin, c.rewardMax, labels),
        FuzzyVariable("life_expectancy", c.meanLife - (c.lifeMax - 1), c.meanLife, labels),
        FuzzyVariable("roughness", kRoughnessMin, 0.0, labels),
    };
}

}  // namespace fuzzball::learning
