// Reading, validating and writing fuzzball-vectors files (version 2; version 1 read).
#include "learning/vector_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace fuzzball::learning {

namespace {

std::string errorText(const std::string& file, const std::string& field, const std::string& p) {
    return file + ": " + (field.empty() ? "" : "field '" + field + "': ") + p;
}

// Shortest text that reads back as the same double.
void appendNumber(std::string& out, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    out.append(buf, r.ptr);
}

std::string yamlString(const std::string& s) {
    YAML::Emitter e;  // plain when that reads back the same, quoted otherwise
    e << s;
    return e.c_str();
}

void appendVector(std::string& out, const char* key, const std::vector<double>& v, int perLine) {
    out += "    ";
    out += key;
    out += ": [";
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += (perLine > 0 && i % static_cast<std::size_t>(perLine) == 0) ? ",\n      " : ", ";
        appendNumber(out, v[i]);
    }
    out += "]\n";
}

// Dotted path of the block-map keys that enclose 0-based `line`, e.g.
// "activities.pass.q": YAML syntax errors (a file cut short inside a list) come
// with a position only.
std::string fieldAtLine(const std::string& text, int line) {
    std::vector<std::pair<std::size_t, std::string>> open;  // indent, key
    std::istringstream in(text);
    std::string l;
    for (int i = 0; i <= line && std::getline(in, l); ++i) {
        const auto indent = l.find_first_not_of(' ');
        if (indent == std::string::npos || l[indent] == '#') continue;
        const auto colon = l.find(':', indent);
        if (colon == std::string::npos) continue;  // a list continuing from above
        std::string key = l.substr(indent, colon - indent);
        if (key.size() >= 2 && (key.front() == '"' || key.front() == '\'') && key.back() == key.front()) {
            key = key.substr(1, key.size() - 2);
        }
        while (!open.empty() && open.back().first >= indent) open.pop_back();
        open.emplace_back(indent, key);
    }
    std::string path;
    for (const auto& kv : open) path += (path.empty() ? "" : ".") + kv.second;
    return path;
}

class Reader {
public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
        throw VectorFileError(file_, field, problem);
    }

    YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& path) const {
        const YAML::Node n = map[key];
        if (!n) fail(path, "missing");
        return n;
    }

    template <typename T>
    T scalar(const YAML::Node& map, const std::string& key, const std::string& path,
             const char* what) const {
        const YAML::Node n = require(map, key, path);
        if (!n.IsScalar()) fail(path, std::string("must be ") + what);
        try {
            return n.as<T>();
        } catch (const YAML::Exception&) {
            fail(path, std::string("must be ") + what + ", got '" + n.Scalar() + "'");
        }
    }

    double finite(const YAML::Node& map, const std::string& key, const std::string& path) const {
        const double v = scalar<double>(map, key, path, "a number");
        if (!std::isfinite(v)) fail(path, "must be finite, got " + map[key].Scalar());
        return v;
    }

    std::vector<double> numbers(const YAML::Node& map, const std::string& key,
                                const std::string& path) const {
        const YAML::Node n = require(map, key, path);
        if (!n.IsSequence()) fail(path, "must be a list of numbers");
        std::vector<double> out;
        out.reserve(n.size());
        for (std::size_t i = 0; i < n.size(); ++i) {
            const std::string at = path + "[" + std::to_string(i) + "]";
            if (!n[i].IsScalar()) fail(at, "must be a number");
            double v = 0.0;
            try {
                v = n[i].as<double>();
            } catch (const YAML::Exception&) {
                fail(at, "must be a number, got '" + n[i].Scalar() + "'");
            }
            if (!std::isfinite(v)) fail(at, "must be finite, got " + n[i].Scalar());
            out.push_back(v);
        }
        return out;
    }

    // A map key as text; a list or map used as a key is an error, not a YAML throw.
    std::string key(const YAML::Node& k, const std::string& where) const {
        if (!k.IsScalar()) fail(where, "has a key that is not a name");
        return k.Scalar();
    }

    void onlyKeys(const YAML::Node& map, const std::set<std::string>& allowed,
                  const std::string& prefix) const {
        for (const auto& kv : map) {
            const auto name = key(kv.first, prefix.empty() ? "" : prefix.substr(0, prefix.size() - 1));
            if (!allowed.count(name)) fail(prefix + name, "unexpected field");
        }
    }

private:
    std::string file_;
};

ActivityVectors readActivity(const Reader& r, const YAML::Node& node, const std::string& path,
                             bool hasSlopeFields) {
    if (!node.IsMap()) r.fail(path, "must be a map");
    ActivityVectors a;
    a.algorithm = r.scalar<std::string>(node, "algorithm", path + ".algorithm", "a string");
    if (!isKnownAlgorithm(a.algorithm)) {
        r.fail(path + ".algorithm", "must be q, phc, wolf or pdwolf, got '" + a.algorithm + "'");
    }
    std::set<std::string> allowed{"algorithm", "labels", "variables", "total_reward", "updates", "q"};
    if (algorithmHasPi(a.algorithm)) allowed.insert("pi");
    if (algorithmHasPibar(a.algorithm)) allowed.insert("pibar");
    const bool slopes = hasSlopeFields && algorithmHasSlopes(a.algorithm);
    if (slopes) allowed.insert({"actions", "slope", "slope2"});
    r.onlyKeys(node, allowed, path + ".");
    a.labels = r.scalar<int>(node, "labels", path + ".labels", "an integer");
    a.variables = r.scalar<int>(node, "variables", path + ".variables", "an integer");
    a.totalReward = r.finite(node, "total_reward", path + ".total_reward");
    a.updates = r.scalar<std::int64_t>(node, "updates", path + ".updates", "an integer");
    a.q = r.numbers(node, "q", path + ".q");
    if (algorithmHasPi(a.algorithm)) a.pi = r.numbers(node, "pi", path + ".pi");
    if (algorithmHasPibar(a.algorithm)) a.pibar = r.numbers(node, "pibar", path + ".pibar");
    if (slopes) {
        const auto actions = r.scalar<std::int64_t>(node, "actions", path + ".actions", "an integer");
        if (actions < 0) r.fail(path + ".actions", "must not be negative");
        a.actions = static_cast<std::size_t>(actions);
        a.slope = r.numbers(node, "slope", path + ".slope");
        a.slope2 = r.numbers(node, "slope2", path + ".slope2");
    }
    return a;
}

// Length `expected` (explained by `shape` in the message) and finite values.
void checkVector(const Reader& r, const std::vector<double>& vec, const std::string& field,
                 std::size_t expected, const std::string& shape) {
    if (vec.size() != expected) {
        r.fail(field, "has " + std::to_string(vec.size()) + " values, expected " + shape);
    }
    for (std::size_t i = 0; i < vec.size(); ++i) {
        if (!std::isfinite(vec[i])) r.fail(field + "[" + std::to_string(i) + "]", "must be finite");
    }
}

// PD-WoLF: K x actions slopes each (none when not recorded); nothing elsewhere.
void validateSlopes(const Reader& r, const ActivityVectors& a, const std::string& path,
                    std::size_t k) {
    if (!algorithmHasSlopes(a.algorithm)) {
        const std::string unused = "not used by algorithm " + a.algorithm;
        if (a.actions != 0) r.fail(path + ".actions", unused);
        if (!a.slope.empty()) r.fail(path + ".slope", unused);
        if (!a.slope2.empty()) r.fail(path + ".slope2", unused);
        return;
    }
    if (a.actions > (std::size_t{1} << 24) / k) {
        r.fail(path + ".actions", "labels^variables x actions exceeds 2^24");
    }
    const std::string shape = "labels^variables x actions = " + std::to_string(k) + " x " +
                              std::to_string(a.actions) + " = " + std::to_string(k * a.actions);
    checkVector(r, a.slope, path + ".slope", k * a.actions, shape);
    checkVector(r, a.slope2, path + ".slope2", k * a.actions, shape);
}

// Activity names are identifiers: YAML would re-encode other bytes (invalid UTF-8 becomes
// U+FFFD), so a saved file would not read back as the one loaded.
bool isNameChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
}

// A name for an error message: other bytes as \xHH, cut at 40.
std::string printable(const std::string& text) {
    std::string out;
    for (char c : text.substr(0, 40)) {
        if (c >= 0x20 && c < 0x7f) {
            out += c;
        } else {
            static const char* hex = "0123456789abcdef";
            const auto b = static_cast<unsigned char>(c);
            out += "\\x";
            out += hex[b >> 4];
            out += hex[b & 15];
        }
    }
    return out;
}

}  // namespace

VectorFileError::VectorFileError(std::string file, std::string field, const std::string& problem)
    : std::runtime_error(errorText(file, field, problem)),
      file_(std::move(file)),
      field_(std::move(field)) {}

void validateVectors(const AgentVectors& v, const std::string& source) {
    const Reader r(source);
    if (!std::all_of(v.team.begin(), v.team.end(), [](char c) { return c >= 0x20 && c < 0x7f; }))
        r.fail("team", "must be printable ASCII, not '" + printable(v.team) + "'");
    if (v.unum < 0) r.fail("unum", "must not be negative");
    if (v.games < 0) r.fail("games", "must not be negative");
    for (const auto& entry : v.activities) {  // not a structured binding: the lambda uses a
        const std::string& name = entry.first;
        const ActivityVectors& a = entry.second;
        const std::string path = "activities." + name;
        if (name.empty()) r.fail("activities", "activity name is empty");
        if (name.size() > 64 || !std::all_of(name.begin(), name.end(), isNameChar))
            r.fail("activities", "activity name '" + printable(name) +
                                     "' is not 1-64 letters, digits, '_' or '-'");
        if (!isKnownAlgorithm(a.algorithm)) r.fail(path + ".algorithm", "unknown '" + a.algorithm + "'");
        if (a.labels < 2 || a.labels > 64) r.fail(path + ".labels", "must be in 2..64");
        if (a.variables < 1) r.fail(path + ".variables", "must be at least 1");
        const std::size_t k = fuzzyStateCount(a.labels, a.variables);
        if (k == 0) r.fail(path + ".variables", "labels^variables exceeds 2^24");
        if (!std::isfinite(a.totalReward)) r.fail(path + ".total_reward", "must be finite");
        if (a.updates < 0) r.fail(path + ".updates", "must not be negative");
        const auto check = [&](const std::vector<double>& vec, const char* key, bool wanted) {
            const std::string field = path + "." + key;
            if (!wanted && !vec.empty()) r.fail(field, "not used by algorithm " + a.algorithm);
            checkVector(r, vec, field, wanted ? k : 0,
                        "labels^variables = " + std::to_string(k));
        };
        check(a.q, "q", true);
        check(a.pi, "pi", algorithmHasPi(a.algorithm));
        check(a.pibar, "pibar", algorithmHasPibar(a.algorithm));
        validateSlopes(r, a, path, k);
    }
}

std::string formatVectors(const AgentVectors& v) {
    validateVectors(v, "(vectors to save)");
    std::string out;
    out += "# Learned fuzzy-state-aggregation vectors of one agent; see docs/learning.md, section Vector files.\n";
    out += "format: ";
    out += kVectorFormat;
    out += "\nteam: " + yamlString(v.team) + "\n";
    out += "unum: " + std::to_string(v.unum) + "\n";
    out += "games: " + std::to_string(v.games) + "\n";
    out += v.activities.empty() ? "activities: {}\n" : "activities:\n";
    for (const auto& [name, a] : v.activities) {
        out += "  " + yamlString(name) + ":\n";
        out += "    algorithm: " + a.algorithm + "\n";
        out += "    labels: " + std::to_string(a.labels) + "\n";
        out += "    variables: " + std::to_string(a.variables) + "\n";
        out += "    total_reward: ";
        appendNumber(out, a.totalReward);
        out += "\n    updates: " + std::to_string(a.updates) + "\n";
        appendVector(out, "q", a.q, a.labels);
        if (algorithmHasPi(a.algorithm)) appendVector(out, "pi", a.pi, a.labels);
        if (algorithmHasPibar(a.algorithm)) appendVector(out, "pibar", a.pibar, a.labels);
        if (algorithmHasSlopes(a.algorithm)) {
            out += "    actions: " + std::to_string(a.actions) + "\n";
            appendVector(out, "slope", a.slope, a.labels);
            appendVector(out, "slope2", a.slope2, a.labels);
        }
    }
    // Written last: a copy cut short anywhere before it does not load.
    out += "activity_count: " + std::to_string(v.activities.size()) + "\n";
    return out;
}

AgentVectors parseVectors(const std::string& text, const std::string& source) {
    const Reader r(source);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        r.fail(fieldAtLine(text, e.mark.line), std::string("not valid YAML: ") + e.what());
    }
    if (!root.IsMap()) r.fail("", "must be a YAML map");
    const auto format = r.scalar<std::string>(root, "format", "format", "a string");
    if (format != kVectorFormat && format != kVectorFormatV1) {
        r.fail("format", std::string("must be ") + kVectorFormat + " or " + kVectorFormatV1 +
                             ", got '" + format + "'");
    }
    const bool v1 = format == kVectorFormatV1;
    std::set<std::string> keys{"format", "team", "unum", "games", "activities"};
    if (!v1) keys.insert("activity_count");
    r.onlyKeys(root, keys, "");
    AgentVectors v;
    v.team = r.scalar<std::string>(root, "team", "team", "a string");
    v.unum = r.scalar<int>(root, "unum", "unum", "an integer");
    v.games = r.scalar<std::int64_t>(root, "games", "games", "an integer");
    const YAML::Node acts = r.require(root, "activities", "activities");
    if (!acts.IsMap()) r.fail("activities", "must be a map of activity name to vectors");
    for (const auto& kv : acts) {
        const auto name = r.key(kv.first, "activities");
        v.activities[name] = readActivity(r, kv.second, "activities." + name, !v1);
    }
    if (!v1) {
        const auto count = r.scalar<std::int64_t>(root, "activity_count", "activity_count",
                                                  "an integer");
        if (count != static_cast<std::int64_t>(v.activities.size())) {
            r.fail("activity_count", "is " + std::to_string(count) + " but the file has " +
                                         std::to_string(v.activities.size()) +
                                         " activities (cut short or edited?)");
        }
    }
    validateVectors(v, source);
    return v;
}

AgentVectors loadVectors(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw VectorFileError(path, "", "cannot open for reading");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw VectorFileError(path, "", "read failed");
    return parseVectors(text.str(), path);
}

void saveVectors(const std::string& path, const AgentVectors& v, const WriteProgress& progress) {
    validateVectors(v, path);
    atomicWriteFile(path, formatVectors(v), progress);
}

}  // namespace fuzzball::learning
