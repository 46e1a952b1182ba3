// S-expression reader for the rcssserver text protocol. One SexpDocument holds every
// top-level expression of a datagram (`(turn 30)(say "hi")`) as a flat node array; Sexp is a
// cheap handle into it. Malformed input gives an Error with the byte offset, never a throw.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace fuzzball::core {

class SexpDocument;

class Sexp {
public:
    enum class Kind : uint8_t { List, Atom, String };

    class Iterator {
    public:
        Iterator(const SexpDocument* doc, uint32_t index) : doc_(doc), index_(index) {}
        Sexp operator*() const { return Sexp(doc_, index_); }
        Iterator& operator++();
        bool operator!=(const Iterator& o) const { return index_ != o.index_; }
        bool operator==(const Iterator& o) const { return index_ == o.index_; }

    private:
        const SexpDocument* doc_;
        uint32_t index_;
    };

    Sexp() = default;
    Sexp(const SexpDocument* doc, uint32_t index) : doc_(doc), index_(index) {}

    bool valid() const { return doc_ != nullptr; }
    Kind kind() const;
    bool isList() const { return valid() && kind() == Kind::List; }
    bool isAtom() const { return valid() && kind() == Kind::Atom; }
    bool isString() const { return valid() && kind() == Kind::String; }
    // Atom text, or string content without the quotes; empty for lists.
    std::string_view text() const;
    // Byte offset of this node in the source text.
    size_t offset() const;
    // The source text this node spans (a list includes its parentheses).
    std::string_view source() const;

    // Children of a list (0 for atoms).
    size_t size() const;
    bool empty() const { return size() == 0; }
    Sexp operator[](size_t i) const;  // invalid handle when out of range
    Iterator begin() const;
    Iterator end() const;

    // True for an atom whose text equals `s`.
    bool is(std::string_view s) const { return isAtom() && text() == s; }
    // The atom text of the first child of a list, or "" (the "head" of `(see 7 ...)` is "see").
    std::string_view head() const;
    // First child list whose head is `name`, e.g. find("stamina") in a sense_body.
    Sexp find(std::string_view name) const;

    // Finite number in an atom ("-0", "1e-16", ".5", "+3" accepted; nan/inf rejected).
    Result<double> toDouble() const;
    // Integral number in an atom (a real with zero fraction is accepted, as "3.0").
    Result<long long> toInt() const;

private:
    const SexpDocument* doc_ = nullptr;
    uint32_t index_ = 0;
};

class SexpDocument {
public:
    struct Node {
        Sexp::Kind kind;
        uint32_t offset;   // start in source (the '(' for lists, first char for atoms, '"' for strings)
        uint32_t length;   // bytes spanned in source
        uint32_t first_child = kNone;
        uint32_t next = kNone;
        uint32_t child_count = 0;
    };
    static constexpr uint32_t kNone = UINT32_MAX;
    static constexpr size_t kMaxDepth = 128;

    // Parses every top-level list in `text` (up to a NUL byte, which ends a datagram).
    static Result<SexpDocument> parse(std::string_view text);

    const std::vector<Sexp>& roots() const { return roots_; }
    std::string_view text() const { return *text_; }
    const Node& node(uint32_t i) const { return nodes_[i]; }

    SexpDocument(const SexpDocument&) = delete;
    SexpDocument& operator=(const SexpDocument&) = delete;
    SexpDocument(SexpDocument&& o) noexcept;
    SexpDocument& operator=(SexpDocument&& o) noexcept;

private:
    SexpDocument() = default;
    void rebind();

    std::unique_ptr<std::string> text_;  // stable address: handles point into it
    std::vector<Node> nodes_;
    std::vector<Sexp> roots_;
};

// Parses a number atom text with the same rules as Sexp::toDouble.
std::optional<double> parseNumber(std::string_view text);
// v as an int when it is a whole number within +-1e9 (the commands' integer arguments); the
// range comes first, since casting a double beyond an integer type's range is undefined.
std::optional<int> wholeInt(double v);

}  // namespace fuzzball::core
