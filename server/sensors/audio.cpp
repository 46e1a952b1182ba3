// Hear message delivery; see audio.hpp.
#include "server/sensors/audio.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "core/geometry.hpp"

namespace fuzzball::server {

std::string Audio::trainerSayText(std::string_view msg, int max_size) {
    auto taken = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("- ().+*/?<>_", c) != nullptr;
    };
    std::string s;
    for (char c : std::string(msg) + ")") {
        if (c == '\0' || !taken(c)) break;
        s += c;
    }
    if (static_cast<int>(s.size()) > max_size) {
        s.resize(static_cast<size_t>(std::max(0, max_size)));
    } else if (!s.empty() && s.back() == ')') {
        s.pop_back();
    }
    return s;
}

std::string Audio::trainerToItself(int time, std::string_view msg) {
    return "(hear " + std::to_string(time) + " referee \"" + std::string(msg) + "\")";
}

std::string Audio::refereeToPlayer(int time, std::string_view msg) {
    return "(hear " + std::to_string(time) + " referee " + std::string(msg) + ")";
}

std::string Audio::refereeToTrainer(int time, std::string_view msg) {
    return "(hear referee " + std::to_string(time) + " " + std::string(msg) + ")";
}

std::string Audio::playerToTrainer(int time, const World& w, const Player& speaker,
                                   std::string_view msg) {
    return "(hear " + std::to_string(time) + " (p \"" + w.team(speaker.side).name +
           "\" " + std::to_string(speaker.unum) + ") \"" + std::string(msg) + "\")";
}

void Audio::deliver(const World& w,
                    const std::function<void(int, const std::string&)>& send) {
    const std::string t = std::to_string(w.time);
    for (const std::string& c : coach_) {
        for (size_t i = 0; i < w.players.size(); ++i)
            if (w.players[i].enabled) send(static_cast<int>(i), "(hear " + t + " coach \"" + c + "\")");
    }
    coach_.clear();
    if (pending_.empty()) return;
    for (size_t li = 0; li < w.players.size(); ++li) {
        const Player& l = w.players[li];
        if (!l.enabled) continue;
        // Candidates per team (own / opponent), at most one full message each per cycle.
        std::vector<const Said*> ours, theirs;
        for (const Said& s : pending_) {
            const Player& sp = w.players[s.speaker];
            if (s.speaker == static_cast<int>(li)) {
                send(static_cast<int>(li), "(hear " + t + " self \"" + s.text + "\")");
                continue;
            }
            if ((sp.body.pos - l.body.pos).norm() > w.sp.audio_cut_dist) continue;
            (sp.side == l.side ? ours : theirs).push_back(&s);
        }
        auto pick = [&](std::vector<const Said*>& v) -> const Said* {
            if (v.empty()) return nullptr;
            for (const Said* s : v) {
                const Player& sp = w.players[s->speaker];
                if (l.attention_side == sp.side && l.attention_unum == sp.unum) return s;
            }
            if (v.size() == 1) return v[0];
            // By speaker, so the order in which the says came does not matter.
            std::sort(v.begin(), v.end(), [](const Said* a, const Said* b) { return a->speaker < b->speaker; });
            physics::Rng rng = w.noise(Noise::Hear, static_cast<int>(li), &v == &ours ? 0 : 1);
            return v[std::uniform_int_distribution<size_t>(0, v.size() - 1)(rng)];
        };
        auto emit = [&](const Said* s, bool our) {
            const Player& sp = w.players[s->speaker];
            const double dir = core::normalizeAngle(core::angleOf(sp.body.pos - l.body.pos) - l.body.body);
            const int idir = static_cast<int>(dir * 180.0 / core::kPi);
            if (our) {
                send(static_cast<int>(li), "(hear " + t + " " + std::to_string(idir) + " our " +
                                               std::to_string(sp.unum) + " \"" + s->text + "\")");
            } else {
                send(static_cast<int>(li), "(hear " + t + " " + std::to_string(idir) + " opp \"" +
                                               s->text + "\")");
            }
        };
        if (l.ear_our_complete) {
            if (const Said* s = pick(ours)) emit(s, true);
        } else if (l.ear_our_partial && !ours.empty()) {
            send(static_cast<int>(li), "(hear " + t + " our " +
                                           std::to_string(w.players[ours[0]->speaker].unum) + ")");
        }
        if (l.ear_opp_complete) {
            if (const Said* s = pick(theirs)) emit(s, false);
        } else if (l.ear_opp_partial && !theirs.empty()) {
            send(static_cast<int>(li), "(hear " + t + " opp)");
        }
    }
    pending_.clear();
}

}  // namespace fuzzball::server
