// Reading validated YAML: every lookup names the file and the key path in its error
// ("config/team.yaml: roles.chase_margin_cycles: expected a number"). Errors are collected,
// not thrown, so a config with three mistakes reports all three.
#pragma once

#include <yaml-cpp/yaml.h>

#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace fuzzball::agent {

class YamlReader {
public:
    explicit YamlReader(std::string file) : file_(std::move(file)) {}

    // Loads the file; false (and an error) if missing or malformed.
    bool load(YAML::Node& root);
    // The same from text already read (errors still name the file).
    bool parse(std::istream& in, YAML::Node& root);

    // A child map (absent -> an undefined node; required -> error when absent).
    YAML::Node child(const YAML::Node& parent, const std::string& path, const std::string& key,
                     bool required = true);
    // Scalars: keep `value` (the default) when the key is absent and not required.
    void number(const YAML::Node& parent, const std::string& path, const std::string& key,
                double& value, double min, double max, bool required = false);
    void integer(const YAML::Node& parent, const std::string& path, const std::string& key,
                 int& value, int min, int max, bool required = false);
    void boolean(const YAML::Node& parent, const std::string& path, const std::string& key,
                 bool& value, bool required = false);
    void text(const YAML::Node& parent, const std::string& path, const std::string& key,
              std::string& value, const std::vector<std::string>& allowed, bool required = false);

    // Flags keys of a map that are not in `known` (typos would otherwise go unnoticed).
    void onlyKeys(const YAML::Node& map, const std::string& path,
                  const std::vector<std::string>& known);

    void fail(const std::string& path, const std::string& message);
    bool ok() const { return errors_.empty(); }
    const std::vector<std::string>& errors() const { return errors_; }
    // All errors, one per line.
    core::Error error() const;
    const std::string& file() const { return file_; }

private:
    std::string file_;
    std::vector<std::string> errors_;
};

inline std::string joinKey(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

}  // namespace fuzzball::agent
