// See yaml_reader.hpp.
#include "agent/yaml_reader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace fuzzball::agent {

bool YamlReader::load(YAML::Node& root) {
    std::ifstream in(file_);
    if (!in) {
        errors_.push_back(file_ + ": cannot open the file");
        return false;
    }
    return parse(in, root);
}

bool YamlReader::parse(std::istream& in, YAML::Node& root) {
    try {
        root = YAML::Load(in);
    } catch (const YAML::Exception& e) {
        errors_.push_back(file_ + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
        return false;
    }
    if (!root.IsMap()) {
        errors_.push_back(file_ + ": expected a map at the top level");
        return false;
    }
    return true;
}

namespace {

// Keys and values come from the file: a control character in them (a NUL, a newline in a
// quoted key) is shown escaped, so that every error stays one line starting with the file.
std::string printable(const std::string& s) {
    std::string out;
    for (unsigned char c : s) {
        if (c == '\n') out += "\\n";
        else if (c == '\t') out += "\\t";
        else if (c < 0x20 || c == 0x7f) {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += static_cast<char>(c);
        }
    }
    return out;
}

}  // namespace

void YamlReader::fail(const std::string& path, const std::string& message) {
    errors_.push_back(file_ + ": " + printable(path) + ": " + printable(message));
}

YAML::Node YamlReader::child(const YAML::Node& parent, const std::string& path,
                             const std::string& key, bool required) {
    if (!parent.IsDefined() || !parent.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node n = parent[key];
    if (!n.IsDefined() || n.IsNull()) {
        if (required) fail(joinKey(path, key), "missing");
        return YAML::Node(YAML::NodeType::Undefined);
    }
    return n;
}

void YamlReader::number(const YAML::Node& parent, const std::string& path, const std::string& key,
                        double& value, double min, double max, bool required) {
    YAML::Node n = child(parent, path, key, required);
    if (!n.IsDefined()) return;
    const std::string where = joinKey(path, key);
    double v = 0.0;
    try {
        if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
        v = n.as<double>();
    } catch (const YAML::Exception&) {
        fail(where, "expected a number");
        return;
    }
    if (v < min || v > max) {
        std::ostringstream s;
        s << "value " << v << " outside [" << min << ", " << max << "]";
        fail(where, s.str());
        return;
    }
    value = v;
}

void YamlReader::integer(const YAML::Node& parent, const std::string& path, const std::string& key,
                         int& value, int min, int max, bool required) {
    YAML::Node n = child(parent, path, key, required);
    if (!n.IsDefined()) return;
    const std::string where = joinKey(path, key);
    int v = 0;
    try {
        if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
        v = n.as<int>();
    } catch (const YAML::Exception&) {
        fail(where, "expected an integer");
        return;
    }
    if (v < min || v > max) {
        fail(where, "value " + std::to_string(v) + " outside [" + std::to_string(min) + ", " +
                        std::to_string(max) + "]");
        return;
    }
    value = v;
}

void YamlReader::boolean(const YAML::Node& parent, const std::string& path, const std::string& key,
                         bool& value, bool required) {
    YAML::Node n = child(parent, path, key, required);
    if (!n.IsDefined()) return;
    try {
        if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
        value = n.as<bool>();
    } catch (const YAML::Exception&) {
        fail(joinKey(path, key), "expected true or false");
    }
}

void YamlReader::text(const YAML::Node& parent, const std::string& path, const std::string& key,
                      std::string& value, const std::vector<std::string>& allowed, bool required) {
    YAML::Node n = child(parent, path, key, required);
    if (!n.IsDefined()) return;
    if (!n.IsScalar()) {
        fail(joinKey(path, key), "expected a string");
        return;
    }
    const std::string v = n.as<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(joinKey(path, key), "'" + v + "' is not one of: " + list);
        return;
    }
    value = v;
}

void YamlReader::onlyKeys(const YAML::Node& map, const std::string& path,
                          const std::vector<std::string>& known) {
    if (!map.IsDefined() || map.IsNull()) return;
    if (!map.IsMap()) {
        // e.g. "client: 5": without this its keys would silently keep their defaults.
        fail(path.empty() ? "(top level)" : path, "expected a map of keys");
        return;
    }
    for (const auto& kv : map) {
        if (!kv.first.IsScalar()) {
            fail(path.empty() ? "(top level)" : path, "a key that is not a plain name");
            continue;
        }
        const std::string k = kv.first.as<std::string>();
        if (std::find(known.begin(), known.end(), k) == known.end())
            fail(joinKey(path, k), "unknown key");
    }
}

core::Error YamlReader::error() const {
    std::string all;
    for (const auto& e : errors_) all += (all.empty() ? "" : "\n") + e;
    return core::makeError(all);
}

}  // namespace fuzzball::agent
