// The saved-vector file, one YAML file per agent (format tag fuzzball-vectors/2):
// team, unum, games and one record of learned vectors per activity. Version 2 adds
// PD-WoLF's slopes (actions, slope, slope2); version-1 files still load, their
// PD-WoLF records without slopes (the learner starts them at 0). Loading validates
// every field and reports the file and the field; saving is atomic and writes
// version 2.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "learning/activity_vectors.hpp"
#include "learning/atomic_file.hpp"

namespace fuzzball::learning {

inline constexpr const char* kVectorFormat = "fuzzball-vectors/2";
inline constexpr const char* kVectorFormatV1 = "fuzzball-vectors/1";  // read only

struct AgentVectors {
    std::string team = "Fuzzball";
    int unum = 0;
    std::int64_t games = 0;  // games these vectors have been trained on
    std::map<std::string, ActivityVectors> activities;

    bool operator==(const AgentVectors& o) const {
        return team == o.team && unum == o.unum && games == o.games && activities == o.activities;
    }
};

// A vector file (or in-memory record about to be saved) that is not valid.
class VectorFileError : public std::runtime_error {
public:
    VectorFileError(std::string file, std::string field, const std::string& problem);
    const std::string& file() const { return file_; }
    const std::string& field() const { return field_; }  // e.g. activities.pass.q; "" if none

private:
    std::string file_;
    std::string field_;
};

// Throws VectorFileError naming `source` and the field if a value or length is wrong.
void validateVectors(const AgentVectors& vectors, const std::string& source);

std::string formatVectors(const AgentVectors& vectors);  // validates first
AgentVectors parseVectors(const std::string& text, const std::string& source);
AgentVectors loadVectors(const std::string& path);
// Validates, then replaces `path` atomically (see atomic_file.hpp).
void saveVectors(const std::string& path, const AgentVectors& vectors,
                 const WriteProgress& progress = {});

}  // namespace fuzzball::learning
