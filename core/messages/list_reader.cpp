// ListReader: typed, position-carrying access to a list's children; see list_reader.hpp.
#include "core/messages/list_reader.hpp"

#include <climits>
#include <cstdint>

namespace fuzzball::core::msg {

namespace {

std::string describe(std::string_view context, std::string_view what) {
    std::string s(context);
    s += ": ";
    s += what;
    return s;
}

std::string quoteElement(const Sexp& s) {
    std::string_view src = s.source();
    std::string out = " '";
    out += src.substr(0, 32);
    if (src.size() > 32) out += "...";
    out += "'";
    return out;
}

}  // namespace

std::optional<double> fastNumber(std::string_view t) {
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    size_t i = 0;
    const bool negative = !t.empty() && t[0] == '-';
    if (negative) i = 1;
    uint64_t mantissa = 0;
    int digits = 0;
    int fraction_digits = 0;
    bool dot = false;
    for (; i < t.size(); ++i) {
        const char c = t[i];
        if (c >= '0' && c <= '9') {
            if (++digits > 15) return parseNumber(t);
            mantissa = mantissa * 10 + static_cast<uint64_t>(c - '0');
            if (dot) ++fraction_digits;
        } else if (c == '.' && !dot) {
            dot = true;
        } else {
            return parseNumber(t);  // exponent, '+', or not a number at all
        }
    }
    if (digits == 0) return std::nullopt;  // "", "-", ".", "-."
    const double v = static_cast<double>(mantissa) / kPow10[fraction_digits];
    return negative ? -v : v;
}

Sexp ListReader::next() {
    if (atEnd()) return {};
    Sexp s = *it_;
    ++it_;
    return s;
}

size_t ListReader::endOffset() const {
    const std::string_view src = list_.source();
    return src.empty() ? list_.offset() : list_.offset() + src.size() - 1;
}

Error ListReader::error(const Sexp& at, std::string_view what) const {
    if (!at.valid()) return missing(what);
    return makeError(describe(context_, what) + quoteElement(at), at.offset());
}

Error ListReader::missing(std::string_view what) const {
    return makeError(describe(context_, what) + " missing", endOffset());
}

Result<double> ListReader::number(std::string_view what) {
    const Sexp s = next();
    if (!s.valid()) return missing(what);
    if (!s.isAtom()) return error(s, std::string("expected ") + std::string(what) + ", got");
    if (auto v = fastNumber(s.text())) return *v;
    return error(s, std::string(what) + " is not a finite number:");
}

Result<int> toInt32(const Sexp& s, std::string_view context, std::string_view what) {
    const auto v = s.isAtom() ? fastNumber(s.text()) : std::nullopt;
    if (!v || *v > INT_MAX || *v < INT_MIN || *v != static_cast<double>(static_cast<int>(*v))) {
        return makeError(describe(context, std::string("expected integer ") + std::string(what)) +
                             quoteElement(s),
                         s.offset());
    }
    return static_cast<int>(*v);
}

Result<int> ListReader::integer(std::string_view what) {
    const Sexp s = next();
    if (!s.valid()) return missing(what);
    // A range check before the cast: 1e300 must be an error, not undefined behaviour.
    const auto v = s.isAtom() ? fastNumber(s.text()) : std::nullopt;
    if (!v || *v > INT_MAX || *v < INT_MIN || *v != static_cast<double>(static_cast<int>(*v))) {
        return error(s, std::string("expected integer ") + std::string(what) + ", got");
    }
    return static_cast<int>(*v);
}

Result<std::string_view> ListReader::atom(std::string_view what) {
    const Sexp s = next();
    if (!s.valid()) return missing(what);
    if (!s.isAtom()) return error(s, std::string("expected ") + std::string(what) + ", got");
    return s.text();
}

Result<std::string_view> ListReader::string(std::string_view what) {
    const Sexp s = next();
    if (!s.valid()) return missing(what);
    if (!s.isString()) return error(s, std::string("expected quoted ") + std::string(what) + ", got");
    return s.text();
}

Result<Sexp> ListReader::list(std::string_view what) {
    const Sexp s = next();
    if (!s.valid()) return missing(what);
    if (!s.isList()) return error(s, std::string("expected (") + std::string(what) + " ...), got");
    return s;
}

Result<bool> ListReader::keyword(std::string_view word) {
    const Sexp s = next();
    if (!s.valid()) return missing(word);
    if (!s.is(word)) return error(s, std::string("expected '") + std::string(word) + "', got");
    return true;
}

bool ListReader::accept(std::string_view word) {
    if (atEnd() || !peek().is(word)) return false;
    next();
    return true;
}

bool ListReader::nextIsNumber() const {
    const Sexp s = peek();
    return s.isAtom() && fastNumber(s.text()).has_value();
}

std::optional<double> ListReader::tryNumber() {
    const Sexp s = peek();
    if (!s.isAtom()) return std::nullopt;
    const auto v = fastNumber(s.text());
    if (v) next();
    return v;
}

Result<ListReader> ListReader::sublist(std::string_view head) {
    const Sexp s = next();
    if (!s.valid()) return missing("(" + std::string(head) + " ...)");
    if (!s.isList() || s.head() != head) {
        return error(s, "expected (" + std::string(head) + " ...), got");
    }
    ListReader r(s, context_);
    r.skip();
    return r;
}

Result<int> ListReader::intEntry(std::string_view head) {
    FUZZBALL_TRY(r, sublist(head));
    FUZZBALL_TRY(v, r.integer(head));
    FUZZBALL_CHECK(r.finish());
    return v;
}

Result<double> ListReader::numberEntry(std::string_view head) {
    FUZZBALL_TRY(r, sublist(head));
    FUZZBALL_TRY(v, r.number(head));
    FUZZBALL_CHECK(r.finish());
    return v;
}

Result<bool> ListReader::finish() {
    if (atEnd()) return true;
    return error(peek(), "unexpected element");
}

}  // namespace fuzzball::core::msg
