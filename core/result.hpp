// A value or a typed error, for parsers that must never throw at their callers.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <variant>

namespace fuzzball::core {

// What went wrong and where: `offset` is the byte position in the parsed text (npos if none).
struct Error {
    static constexpr size_t npos = static_cast<size_t>(-1);
    std::string message;
    size_t offset = npos;

    std::string describe() const {
        return offset == npos ? message : message + " at byte " + std::to_string(offset);
    }
};

template <class T>
class Result {
public:
    Result(T value) : v_(std::move(value)) {}            // NOLINT: implicit by design
    Result(Error error) : v_(std::move(error)) {}        // NOLINT: implicit by design

    bool ok() const { return v_.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() & { return std::get<0>(v_); }
    const T& value() const& { return std::get<0>(v_); }
    T&& value() && { return std::get<0>(std::move(v_)); }
    T* operator->() { return &std::get<0>(v_); }
    const T* operator->() const { return &std::get<0>(v_); }
    T& operator*() { return value(); }
    const T& operator*() const { return value(); }
    const Error& error() const { return std::get<1>(v_); }

private:
    std::variant<T, Error> v_;
};

inline Error makeError(std::string message, size_t offset = Error::npos) {
    return Error{std::move(message), offset};
}

}  // namespace fuzzball::core
