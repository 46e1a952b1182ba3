// Sequential reader over the children of one S-expression list, used by the message parsers:
// every accessor returns a typed Error carrying the byte offset of the offending element (or
// of the list's closing parenthesis when an element is missing).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "core/result.hpp"
#include "core/sexp.hpp"

// Evaluates a Result-returning expression; on error returns the error from the enclosing
// function, otherwise moves the value into the existing lvalue `lhs`.
#define FUZZBALL_TRY_ASSIGN(lhs, expr)           \
    do {                                         \
        auto fuzzball_try_r_ = (expr);           \
        if (!fuzzball_try_r_) {                  \
            return fuzzball_try_r_.error();      \
        }                                        \
        lhs = std::move(*fuzzball_try_r_);       \
    } while (0)

// Same, declaring `var` (a reference to the value, valid in the enclosing scope).
#define FUZZBALL_TRY(var, expr)                                 \
    auto var##_result_ = (expr);                                \
    if (!var##_result_) return var##_result_.error();           \
    auto& var = *var##_result_

// Evaluates a Result-returning expression only for its error.
#define FUZZBALL_CHECK(expr)                                    \
    do {                                                        \
        auto fuzzball_check_r_ = (expr);                        \
        if (!fuzzball_check_r_) return fuzzball_check_r_.error(); \
    } while (0)

namespace fuzzball::core::msg {

class ListReader {
public:
    // `context` names the message in errors ("see", "sense_body stamina", ...).
    ListReader(Sexp list, std::string_view context)
        : list_(list), it_(list.begin()), end_(list.end()), context_(context) {}

    bool atEnd() const { return !(it_ != end_); }
    // The next element without consuming it (invalid handle at the end).
    Sexp peek() const { return atEnd() ? Sexp() : *it_; }
    // Consumes the next element (invalid handle at the end).
    Sexp next();
    void skip() { next(); }

    Result<double> number(std::string_view what);
    Result<int> integer(std::string_view what);
    Result<std::string_view> atom(std::string_view what);
    Result<std::string_view> string(std::string_view what);  // a quoted string's content
    Result<Sexp> list(std::string_view what);
    // Consumes an atom that must equal `word`.
    Result<bool> keyword(std::string_view word);
    // True (and consumed) if the next element is the atom `word`.
    bool accept(std::string_view word);
    // True if the next element is an atom that parses as a number.
    bool nextIsNumber() const;
    // The next element's number, consumed; nullopt (nothing consumed) if it is not one.
    std::optional<double> tryNumber();

    // The next element must be a list `(head ...)`; returns a reader positioned after the head.
    Result<ListReader> sublist(std::string_view head);
    // `(head N)` with one integer / one number.
    Result<int> intEntry(std::string_view head);
    Result<double> numberEntry(std::string_view head);

    // Error unless every element was consumed.
    Result<bool> finish();

    Error error(const Sexp& at, std::string_view what) const;
    Error missing(std::string_view what) const;  // at the closing parenthesis
    size_t endOffset() const;

private:
    Sexp list_;
    Sexp::Iterator it_;
    Sexp::Iterator end_;
    std::string_view context_;
};

// parseNumber (same accepted forms) with a fast exact path for plain decimals such as "-62.7":
// up to 15 digits form an exact integer mantissa and one correctly rounded division by an
// exact power of ten gives the same double as strtod. Everything else goes to parseNumber.
std::optional<double> fastNumber(std::string_view t);

// Integer in an atom that fits an int.
Result<int> toInt32(const Sexp& s, std::string_view context, std::string_view what);

// The state flags that end a player entry of fullstate and see_global, in the server's
// serializer order: at most one of t (tackling) / k (kicking) / f (foul charged), then at most
// one of r (red card) / y (yellow card).
template <class Player>
void readPlayerStateFlags(ListReader& r, Player& p) {
    if (r.accept("t")) {
        p.tackling = true;
    } else if (r.accept("k")) {
        p.kicking = true;
    } else if (r.accept("f")) {
        p.foul_charged = true;
    }
    if (r.accept("r")) {
        p.red_card = true;
    } else if (r.accept("y")) {
        p.yellow_card = true;
    }
}

}  // namespace fuzzball::core::msg
