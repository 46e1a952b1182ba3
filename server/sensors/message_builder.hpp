// Small helpers for building server messages the way rcssserver prints them.
#pragma once

#include <string>
#include <string_view>

#include "core/number_format.hpp"

namespace fuzzball::server {

class MessageBuilder {
public:
    MessageBuilder& raw(std::string_view s) {
        out_ += s;
        return *this;
    }
    MessageBuilder& ch(char c) {
        out_ += c;
        return *this;
    }
    // A space, then the number in iostream-default form.
    MessageBuilder& num(double v) {
        out_ += ' ';
        core::appendNumber(out_, v);
        return *this;
    }
    MessageBuilder& integer(long long v) {
        out_ += ' ';
        out_ += std::to_string(v);
        return *this;
    }
    std::string& str() { return out_; }
    std::string take() { return std::move(out_); }

private:
    std::string out_;
};

}  // namespace fuzzball::server
