// Bad input for parseServerMessage: truncations of every recorded message, seeded random byte
// flips, NaN / huge numbers in every numeric field, deep nesting, binary garbage and
// oversize datagrams. The parser must return an Error (with a position inside the input),
// never crash, hang or throw.
#include <gtest/gtest.h>

#include <random>

#include "core/commands/player_command.hpp"
#include "core/commands/trainer_command.hpp"
#include "core/messages/server_message.hpp"
#include "core/rcg/rcg_reader.hpp"
#include "tests/core/shared_data.hpp"

namespace fuzzball::core {
namespace {

std::vector<std::string> recordedMessages() {
    std::vector<std::string> out;
    const auto shared = test::sharedDir();
    if (!shared) return out;
    for (const auto& dir : test::scenarioDirs(*shared)) {
        for (const auto& file : test::filesWithExtension(dir, ".log")) {
            for (auto& l : test::readLog(file, nullptr)) {
                if (l.recv) out.push_back(std::move(l.message));
            }
        }
    }
    return out;
}

// Parses without letting anything escape; returns whether it parsed.
bool parses(const std::string& text, size_t* error_offset = nullptr) {
    bool ok = false;
    EXPECT_NO_THROW({
        auto r = parseServerMessage(text);
        ok = r.ok();
        if (!ok) {
            EXPECT_FALSE(r.error().message.empty());
            // Positions point into the input (or just past it for "missing at the end").
            if (r.error().offset != Error::npos) {
                EXPECT_LE(r.error().offset, text.size());
            }
            if (error_offset) *error_offset = r.error().offset;
        }
    });
    return ok;
}

class Malformed : public ::testing::Test {
protected:
    void SetUp() override {
        FUZZBALL_REQUIRE_RECORDINGS();
        messages_ = recordedMessages();
        ASSERT_FALSE(messages_.empty());
    }
    std::vector<std::string> messages_;
};

TEST_F(Malformed, EveryTruncationOfEveryRecordedMessageIsAnError) {
    long cases = 0;
    for (const auto& m : messages_) {
        const size_t n = m.size();
        for (size_t cut : {size_t{0}, size_t{1}, n / 5, n / 3, n / 2, 2 * n / 3, n - 2, n - 1}) {
            if (cut >= n) continue;
            // A strict prefix of one complete expression is always unbalanced (or empty).
            EXPECT_FALSE(parses(m.substr(0, cut))) << "prefix " << cut << " of " << m.substr(0, 200);
            ++cases;
        }
    }
    std::cout << "truncations: " << cases << std::endl;
}

TEST_F(Malformed, SeededRandomByteFlipsNeverCrash) {
    std::mt19937 rng(20261214);
    long cases = 0, rejected = 0;
    for (size_t i = 0; i < messages_.size(); i += 3) {
        std::string m = messages_[i];
        if (m.empty()) continue;
        std::uniform_int_distribution<size_t> pos(0, m.size() - 1);
        std::uniform_int_distribution<int> byte(0, 255);
        const int flips = 1 + static_cast<int>(i % 3);
        for (int f = 0; f < flips; ++f) m[pos(rng)] = static_cast<char>(byte(rng));
        if (!parses(m)) ++rejected;
        ++cases;
    }
    std::cout << "byte flips: " << cases << " cases, " << rejected << " rejected" << std::endl;
    EXPECT_GT(rejected, cases / 10);  // most flips hit structure or numbers
}

// Replaces each numeric token of sampled messages by NaN / inf / a huge number in turn.
TEST_F(Malformed, BadNumbersInEveryNumericFieldAreErrors) {
    long cases = 0;
    size_t sampled = 0;
    for (size_t i = 0; i < messages_.size(); ++i) {
        const std::string& m = messages_[i];
        const bool numeric_message =
            m.rfind("(see ", 0) == 0 || m.rfind("(sense_body ", 0) == 0 ||
            m.rfind("(fullstate ", 0) == 0 || m.rfind("(see_global ", 0) == 0 ||
            m.rfind("(init ", 0) == 0 || m.rfind("(score ", 0) == 0 ||
            m.rfind("(change_player_type ", 0) == 0;
        if (!numeric_message || (i % 97 != 0 && m.rfind("(see ", 0) != 0 &&
                                 m.rfind("(init", 0) != 0 && m.rfind("(score", 0) != 0 &&
                                 m.rfind("(change", 0) != 0)) {
            continue;
        }
        if (m.rfind("(see ", 0) == 0 && i % 41 != 0) continue;
        ++sampled;
        // Numeric tokens outside quoted strings.
        bool in_string = false;
        for (size_t k = 0; k < m.size(); ++k) {
            if (m[k] == '"') in_string = !in_string;
            if (in_string) continue;
            const bool starts = (m[k] == '-' || (m[k] >= '0' && m[k] <= '9')) &&
                                (m[k - 1] == ' ' || m[k - 1] == '(');
            if (!starts) continue;
            size_t e = k;
            while (e < m.size() && m[e] != ' ' && m[e] != ')') ++e;
            for (const char* bad : {"nan", "inf", "-inf", "1e999", "1e", "0x1p3"}) {
                const std::string broken = m.substr(0, k) + bad + m.substr(e);
                EXPECT_FALSE(parses(broken)) << bad << " at " << k << " in " << m.substr(0, 160);
                ++cases;
            }
            k = e;
        }
    }
    std::cout << "bad numbers: " << cases << " cases in " << sampled << " messages" << std::endl;
    EXPECT_GT(cases, 1000);
}

TEST(MalformedSynthetic, HugeIntegersInIntegerFields) {
    for (const char* m :
         {"(see 99999999999 ((b) 1 2))", "(init l 1e10 play_on)", "(score 1 2 3e9)",
          "(sense_body 1e300)", "(change_player_type 2 99999999999)",
          "(see 1 ((p \"A\" 4294967297) 1 2))", "(hear 1e20 referee play_on)",
          "(fullstate 1.5 (pmode play_on))",
          // Found by message_parser_fuzz: an integer parameter far outside int's range.
          "(server_param (half_time 3003333333333333333333333333333333333))",
          "(player_param (random_seed -1e300))"}) {
        EXPECT_FALSE(parses(m)) << m;
    }
    // Long but finite reals are fine where reals are expected.
    EXPECT_TRUE(parses("(see 1 ((b) 1.00000000000000000000000000000000000000000001 2))"));
    EXPECT_TRUE(parses("(see 1 ((b) 1e308 -1e-320))"));
    EXPECT_FALSE(parses("(see 1 ((b) " + std::string(400, '9') + " 2))"));
}

// Found by command_parser_fuzz: an integer argument beyond long long's range was cast before
// its range was checked (undefined; the sanitized build of these tests reports it).
TEST(MalformedSynthetic, HugeIntegersInPlayerCommands) {
    for (const char* c : {"(attentionto our 2222222222222222222222222222222222222222222221)",
                          "(attentionto opp -1e300)", "(attentionto our 1e19)"}) {
        const ParsedCommands p = parsePlayerCommands(c);
        EXPECT_TRUE(p.error) << c;
        EXPECT_TRUE(p.commands.empty()) << c;
    }
    EXPECT_FALSE(parsePlayerCommands("(attentionto our 2)").error);
    // The same in the trainer's commands (also found by command_parser_fuzz).
    for (const char* c : {"(change_player_type loo -88888888888888888888888888885 5)",
                          "(change_player_type loo 1e19 5)"}) {
        const ParsedTrainerCommands p = parseTrainerCommands(c);
        EXPECT_TRUE(p.error) << c;
        EXPECT_TRUE(p.commands.empty()) << c;
    }
    EXPECT_FALSE(parseTrainerCommands("(change_player_type loo 2 5)").error);
}

TEST(MalformedSynthetic, DeepNestingGarbageAndOversize) {
    EXPECT_FALSE(parses("(see 1 " + std::string(200, '(') + std::string(201, ')')));
    EXPECT_FALSE(parses(std::string(100000, '(')));
    EXPECT_FALSE(parses(std::string(100000, ')')));
    EXPECT_FALSE(parses("(see 1 ((b) 1 2)" + std::string(9000, ' ') + "x"));
    std::string big = "(see 1";
    while (big.size() < 20000) big += " ((b) 1 2)";
    big += ")";
    EXPECT_FALSE(parses(big));  // two balls
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> len(0, 300);
    for (int i = 0; i < 3000; ++i) {
        std::string g(static_cast<size_t>(len(rng)), '\0');
        for (char& c : g) c = static_cast<char>(byte(rng));
        parses(g);
        // Structured garbage: random tokens from the protocol's vocabulary.
        static const char* kTokens[] = {"(", ")", "(see", "(hear", "(sense_body", "(fullstate",
                                        "((p", "((b)", " 1", " -0", " nan", " \"x\"", " our",
                                        " opp", " referee", " (l", " t", " k", " goalie",
                                        "(ok", " look", "(init", " l", " 3", "(stamina"};
        std::string s;
        const int n = 1 + len(rng) % 40;
        for (int k = 0; k < n; ++k) s += kTokens[static_cast<size_t>(byte(rng)) % std::size(kTokens)];
        parses(s);
    }
}

TEST(MalformedSynthetic, RcgReaderRejectsWithLineNumbers) {
    const std::string good_show =
        "(show 1 ((b) 0 0 0 0) ((l 1) 0 0x9 -50 0 0 0 0 0 (v h 120) (fp 0 0) (s 8000 1 1 130600) "
        "(c 0 0 0 0 1 0 2 0 0 0 0 0)))";
    auto ok = rcg::readGameLog("ULG6\n" + good_show + "\n");
    ASSERT_TRUE(ok) << ok.error().describe();
    EXPECT_EQ(ok->shows.size(), 1u);
    auto bad = rcg::readGameLog("ULG6\n(playmode 1 play_on)\n(show 1 ((b) 0 0 0))\n");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().message.rfind("line 3:", 0), 0u) << bad.error().message;
    EXPECT_FALSE(rcg::readGameLog("ULG4\n"));
    EXPECT_FALSE(rcg::readGameLog(""));
    EXPECT_FALSE(rcg::readGameLog("ULG6\n(show 1 ((b) 0 0 0 0) ((l 1) 0 0xZZ -50 0 0 0 0 0))\n"));
    EXPECT_FALSE(rcg::readGameLog("ULG6\n(msg 1 1 unquoted)\n"));
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 2000; ++i) {
        std::string text = "ULG6\n" + good_show + "\n(team 1 A B 0 0)\n(msg 5 1 \"(result x)\")\n";
        std::uniform_int_distribution<size_t> pos(5, text.size() - 1);
        text[pos(rng)] = static_cast<char>(byte(rng));
        EXPECT_NO_THROW(rcg::readGameLog(text));
        EXPECT_NO_THROW(rcg::readGameLog(text.substr(0, pos(rng))));
    }
}

}  // namespace
}  // namespace fuzzball::core
