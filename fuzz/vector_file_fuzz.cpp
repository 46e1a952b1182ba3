// libFuzzer target for saved-vector files (learning/vector_file.hpp). Besides "no crash", it
// checks invariants: bad input is reported only as a VectorFileError naming the source, an
// accepted file re-formats and re-parses to the same vectors and the same text, and every
// accepted activity can be handed to a learner of its algorithm, labels, variables and |A|.
#include <cstddef>
#include <cstdint>
#include <string>

#include "learning/learner_factory.hpp"
#include "learning/vector_file.hpp"

namespace {

namespace fl = fuzzball::learning;

void check(bool ok) {
    if (!ok) __builtin_trap();
}

const char* const kSource = "fuzz.yaml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    fl::AgentVectors v;
    try {
        v = fl::parseVectors(text, kSource);
    } catch (const fl::VectorFileError& e) {
        check(e.file() == kSource);
        check(std::string(e.what()).rfind(kSource, 0) == 0);
        return 0;
    }
    const std::string again = fl::formatVectors(v);
    const fl::AgentVectors back = fl::parseVectors(again, kSource);
    check(back == v);
    check(fl::formatVectors(back) == again);
    for (const auto& [name, a] : v.activities) {
        // Version-1 PD-WoLF records have no |A|; any |A| fits them.
        const std::size_t actions = a.actions > 0 ? a.actions : 3;
        auto learner = fl::makeLearner(a.algorithm, a.labels, a.variables, actions);
        learner->setVectors(a);
        check(learner->vectors().q == a.q);
    }
    return 0;
}
