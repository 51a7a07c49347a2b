#pragma once
// Private helpers of the io/formats readers: bounds-checked text tokens and binary scalars.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "io/formats/Formats.h"

namespace pedis::io::formats::detail {

[[noreturn]] inline void fail(const std::string& why) { throw FormatError(why); }

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

inline std::string_view trim(std::string_view s) {
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

/// A number in text; false for anything else ("1.5x", "", "--1"). Accepts a leading '+', nan, inf.
inline bool parseDouble(std::string_view s, double& v) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return false;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

inline bool parseInt(std::string_view s, long long& v) {
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty()) return false;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// Whitespace-separated words of a text, with the line number of the last word.
class Words {
public:
    Words(const char* begin, const char* end, long line = 1) : p_(begin), end_(end), line_(line) {}
    /// The next word; empty at the end.
    std::string_view next() {
        while (p_ < end_ && isSpace(*p_)) {
            if (*p_ == '\n') ++line_;
            ++p_;
        }
        const char* b = p_;
        while (p_ < end_ && !isSpace(*p_)) ++p_;
        return {b, std::size_t(p_ - b)};
    }
    long line() const { return line_; }
    std::size_t remaining() const { return std::size_t(end_ - p_); }

private:
    const char* p_;
    const char* end_;
    long line_;
};

/// Lines of a text (without '\n' or a trailing '\r').
class Lines {
public:
    Lines(const char* begin, const char* end) : p_(begin), end_(end) {}
    bool next(std::string_view& line) {
        if (p_ >= end_) return false;
        const char* b = p_;
        const void* nl = std::memchr(p_, '\n', std::size_t(end_ - p_));
        const char* e = nl ? static_cast<const char*>(nl) : end_;
        p_ = nl ? e + 1 : end_;
        line = {b, std::size_t(e - b)};
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++number_;
        return true;
    }
    const char* position() const { return p_; }
    long number() const { return number_; }

private:
    const char* p_;
    const char* end_;
    long number_ = 0;
};

/// Binary scalar types (PLY names and PCD's TYPE/SIZE pairs map onto these).
enum class Scalar { I8, U8, I16, U16, I32, U32, I64, U64, F32, F64 };

inline std::size_t sizeOf(Scalar t) {
    switch (t) {
    case Scalar::I8: case Scalar::U8: return 1;
    case Scalar::I16: case Scalar::U16: return 2;
    case Scalar::I32: case Scalar::U32: case Scalar::F32: return 4;
    default: return 8;
    }
}

inline bool isFloat(Scalar t) { return t == Scalar::F32 || t == Scalar::F64; }

/// The raw bits of a scalar at p (sizeOf(t) bytes), in host order; `swap` for the other endianness.
inline std::uint64_t readBits(const unsigned char* p, Scalar t, bool swap) {
    const std::size_t n = sizeOf(t);
    unsigned char b[8] = {};
    for (std::size_t i = 0; i < n; ++i) b[i] = p[swap ? n - 1 - i : i];
    // Host is little-endian (x86-64, arm64): b holds the value's bytes least significant first.
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= std::uint64_t(b[i]) << (8 * i);
    return v;
}

inline double bitsToDouble(std::uint64_t v, Scalar t) {
    switch (t) {
    case Scalar::I8: return double(std::int8_t(std::uint8_t(v)));
    case Scalar::U8: return double(std::uint8_t(v));
    case Scalar::I16: return double(std::int16_t(std::uint16_t(v)));
    case Scalar::U16: return double(std::uint16_t(v));
    case Scalar::I32: return double(std::int32_t(std::uint32_t(v)));
    case Scalar::U32: return double(std::uint32_t(v));
    case Scalar::I64: return double(std::int64_t(v));
    case Scalar::U64: return double(v);
    case Scalar::F32: {
        const std::uint32_t u = std::uint32_t(v);
        float f;
        std::memcpy(&f, &u, 4);
        return double(f);
    }
    case Scalar::F64: {
        double d;
        std::memcpy(&d, &v, 8);
        return d;
    }
    }
    return 0;
}

/// A colour channel as 0-255: integers as they are (16-bit scaled down), floats as 0-1.
/// False when the value does not fit (negative, NaN, over range).
inline bool toChannel(double v, Scalar t, std::uint8_t& c) {
    if (!(v >= 0)) return false;
    if (isFloat(t)) {
        if (v > 1.0) return false;
        c = std::uint8_t(std::lround(v * 255.0));
    } else if (t == Scalar::U16 || t == Scalar::I16) {
        if (v > 65535) return false;
        c = std::uint8_t(std::lround(v * 255.0 / 65535.0));
    } else {
        if (v > 255) return false;
        c = std::uint8_t(v);
    }
    return true;
}

/// A packed colour 0x00RRGGBB (PCL's rgb/rgba; alpha in the top byte is ignored).
inline std::array<std::uint8_t, 3> unpackRgb(std::uint32_t v) {
    return {std::uint8_t((v >> 16) & 255), std::uint8_t((v >> 8) & 255), std::uint8_t(v & 255)};
}

inline std::string num(std::size_t v) { return std::to_string(v); }

}  // namespace pedis::io::formats::detail
