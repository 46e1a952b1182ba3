// libFuzzer target for the S-expression reader (core/sexp.hpp). Besides "no crash", it checks
// invariants: every node lies inside the text, handle access out of range is harmless, a
// canonical re-print of an accepted document parses again to the same canonical text, and the
// message parsers' fast number path (msg::fastNumber) agrees with parseNumber on every atom.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/messages/list_reader.hpp"
#include "core/sexp.hpp"

namespace {

using fuzzball::core::Sexp;
using fuzzball::core::SexpDocument;

void check(bool ok) {
    if (!ok) __builtin_trap();
}

// `depth` counts the lists down to s: at most kMaxDepth of them (an atom in the deepest list
// is one deeper).
void print(const Sexp& s, std::string& out, int depth) {
    if (s.isList()) {
        check(depth <= static_cast<int>(SexpDocument::kMaxDepth));
        out += '(';
        bool first = true;
        size_t n = 0;
        for (Sexp c : s) {
            if (!first) out += ' ';
            first = false;
            print(c, out, depth + 1);
            ++n;
        }
        check(n == s.size());
        check(!s[n].valid());
        out += ')';
    } else if (s.isString()) {
        out += '"';
        out += s.text();
        out += '"';
    } else {
        out += s.text();
        (void)s.toDouble();
        (void)s.toInt();
        // The message parsers' fast number path must agree with parseNumber bit for bit.
        const auto fast = fuzzball::core::msg::fastNumber(s.text());
        const auto slow = fuzzball::core::parseNumber(s.text());
        check(fast.has_value() == slow.has_value());
        if (fast) check(*fast == *slow && std::signbit(*fast) == std::signbit(*slow));
    }
}

void walk(const Sexp& s, std::string_view text) {
    check(s.offset() < text.size());
    check(s.offset() + s.source().size() <= text.size());
    for (Sexp c : s) walk(c, text);
    (void)s.find("x");
    (void)s.head();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    auto doc = SexpDocument::parse(input);
    if (!doc) {
        check(doc.error().offset <= size);
        return 0;
    }
    std::string canonical;
    for (const Sexp& root : doc->roots()) {
        walk(root, doc->text());
        print(root, canonical, 1);
    }
    auto again = SexpDocument::parse(canonical);
    check(again.ok());
    std::string twice;
    for (const Sexp& root : again->roots()) print(root, twice, 1);
    check(twice == canonical);
    return 0;
}
