// Iterative (no recursion, bounded depth) S-expression reader; see sexp.hpp.
#include "core/sexp.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace fuzzball::core {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool isAtomChar(unsigned char c) {
    return c > 0x20 && c < 0x7f && c != '(' && c != ')' && c != '"';
}

std::string byteName(unsigned char c) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%02x", c);
    return buf;
}

}  // namespace

std::optional<double> parseNumber(std::string_view t) {
    if (!t.empty() && t.front() == '+') {
        t.remove_prefix(1);
        if (!t.empty() && t.front() == '-') return std::nullopt;  // "+-3" is not a number
    }
    if (t.empty()) return std::nullopt;
    const char c0 = t.front() == '-' && t.size() > 1 ? t[1] : t.front();
    // Only digits or '.' may start a number: rejects "inf", "nan", "-", "e5".
    if (!((c0 >= '0' && c0 <= '9') || c0 == '.')) return std::nullopt;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// ---- Sexp ------------------------------------------------------------------------------

Sexp::Iterator& Sexp::Iterator::operator++() {
    index_ = doc_->node(index_).next;
    return *this;
}

Sexp::Kind Sexp::kind() const { return doc_->node(index_).kind; }

std::string_view Sexp::text() const {
    if (!valid()) return {};
    const auto& n = doc_->node(index_);
    if (n.kind == Kind::List) return {};
    const std::string_view src = doc_->text();
    if (n.kind == Kind::String) return src.substr(n.offset + 1, n.length - 2);
    return src.substr(n.offset, n.length);
}

size_t Sexp::offset() const { return valid() ? doc_->node(index_).offset : Error::npos; }

std::string_view Sexp::source() const {
    if (!valid()) return {};
    const auto& n = doc_->node(index_);
    return doc_->text().substr(n.offset, n.length);
}

size_t Sexp::size() const { return valid() ? doc_->node(index_).child_count : 0; }

Sexp Sexp::operator[](size_t i) const {
    if (!isList()) return {};
    uint32_t c = doc_->node(index_).first_child;
    while (c != SexpDocument::kNone && i > 0) {
        c = doc_->node(c).next;
        --i;
    }
    return c == SexpDocument::kNone ? Sexp() : Sexp(doc_, c);
}

Sexp::Iterator Sexp::begin() const {
    if (!isList()) return Iterator(doc_, SexpDocument::kNone);
    return Iterator(doc_, doc_->node(index_).first_child);
}

Sexp::Iterator Sexp::end() const { return Iterator(doc_, SexpDocument::kNone); }

std::string_view Sexp::head() const {
    if (!isList() || empty()) return {};
    const Sexp first = (*this)[0];
    return first.isAtom() ? first.text() : std::string_view();
}

Sexp Sexp::find(std::string_view name) const {
    for (Sexp child : *this) {
        if (child.isList() && child.head() == name) return child;
    }
    return {};
}

Result<double> Sexp::toDouble() const {
    if (!isAtom()) return makeError("expected a number", offset());
    if (auto v = parseNumber(text())) return *v;
    return makeError("not a finite number: '" + std::string(text().substr(0, 40)) + "'", offset());
}

Result<long long> Sexp::toInt() const {
    auto d = toDouble();
    if (!d) return d.error();
    if (std::trunc(*d) != *d || std::abs(*d) > 9.0e15) {
        return makeError("expected an integer, got '" + std::string(text().substr(0, 40)) + "'",
                         offset());
    }
    return static_cast<long long>(*d);
}

std::optional<int> wholeInt(double v) {
    if (!(v >= -1e9 && v <= 1e9) || std::trunc(v) != v) return std::nullopt;
    return static_cast<int>(v);
}

// ---- SexpDocument ----------------------------------------------------------------------

SexpDocument::SexpDocument(SexpDocument&& o) noexcept
    : text_(std::move(o.text_)), nodes_(std::move(o.nodes_)), roots_(std::move(o.roots_)) {
    rebind();
}

SexpDocument& SexpDocument::operator=(SexpDocument&& o) noexcept {
    text_ = std::move(o.text_);
    nodes_ = std::move(o.nodes_);
    roots_ = std::move(o.roots_);
    rebind();
    return *this;
}

void SexpDocument::rebind() {
    // Roots are rebuilt from the node chain: root lists are linked through `next` too.
    roots_.clear();
    if (nodes_.empty()) return;
    for (uint32_t i = 0; i != kNone; i = nodes_[i].next) roots_.emplace_back(this, i);
}

Result<SexpDocument> SexpDocument::parse(std::string_view input) {
    if (const auto nul = input.find('\0'); nul != std::string_view::npos) input = input.substr(0, nul);
    if (input.size() >= UINT32_MAX / 2) return makeError("input too large", 0);

    SexpDocument doc;
    doc.text_ = std::make_unique<std::string>(input);
    const std::string& s = *doc.text_;
    auto& nodes = doc.nodes_;
    nodes.reserve(s.size() / 2 + 8);  // see messages hold about one node per 2.4 bytes

    std::vector<uint32_t> open;        // indices of open lists
    std::vector<uint32_t> last_child;  // last child appended to each open list
    uint32_t last_root = kNone;

    auto append = [&](Node n) {
        const auto idx = static_cast<uint32_t>(nodes.size());
        nodes.push_back(n);
        if (open.empty()) {
            if (last_root != kNone) nodes[last_root].next = idx;
            last_root = idx;
        } else {
            Node& parent = nodes[open.back()];
            if (last_child.back() == kNone) {
                parent.first_child = idx;
            } else {
                nodes[last_child.back()].next = idx;
            }
            last_child.back() = idx;
            ++parent.child_count;
        }
        return idx;
    };

    size_t i = 0;
    const size_t n = s.size();
    while (i < n) {
        const auto c = static_cast<unsigned char>(s[i]);
        if (isSpace(static_cast<char>(c))) {
            ++i;
        } else if (c == '(') {
            if (open.size() >= kMaxDepth) return makeError("nesting deeper than 128", i);
            const uint32_t idx = append(Node{Sexp::Kind::List, static_cast<uint32_t>(i), 0});
            open.push_back(idx);
            last_child.push_back(kNone);
            ++i;
        } else if (c == ')') {
            if (open.empty()) return makeError("unexpected ')'", i);
            Node& list = nodes[open.back()];
            list.length = static_cast<uint32_t>(i + 1 - list.offset);
            open.pop_back();
            last_child.pop_back();
            ++i;
        } else if (open.empty()) {
            return makeError("expected '(' but found " +
                                 (isAtomChar(c) ? "'" + std::string(1, static_cast<char>(c)) + "'"
                                                : byteName(c)),
                             i);
        } else if (c == '"') {
            const size_t close = s.find('"', i + 1);
            if (close == std::string::npos) return makeError("unterminated string", i);
            for (size_t k = i + 1; k < close; ++k) {
                const auto b = static_cast<unsigned char>(s[k]);
                if (b < 0x20 || b >= 0x7f) return makeError("invalid byte " + byteName(b), k);
            }
            append(Node{Sexp::Kind::String, static_cast<uint32_t>(i),
                        static_cast<uint32_t>(close + 1 - i)});
            i = close + 1;
        } else if (isAtomChar(c)) {
            const size_t start = i;
            while (i < n && isAtomChar(static_cast<unsigned char>(s[i]))) ++i;
            append(Node{Sexp::Kind::Atom, static_cast<uint32_t>(start),
                        static_cast<uint32_t>(i - start)});
        } else {
            return makeError("invalid byte " + byteName(c), i);
        }
    }
    if (!open.empty()) {
        return makeError("unterminated list (opened at byte " +
                             std::to_string(nodes[open.back()].offset) + ")",
                         n);
    }
    doc.rebind();
    return doc;
}

}  // namespace fuzzball::core
