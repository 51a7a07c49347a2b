#pragma once
// Shared by the libFuzzer harnesses (issue 18 part 2): run one io/formats parser on the input,
// accept its FormatError, and abort on any other exception or on a result that breaks the
// RawGeometry contract (a finding).
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "io/formats/Formats.h"

namespace pedis::fuzz {

inline void check(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "fuzz finding: %s\n", what);
        std::abort();
    }
}

template <class Parse>
int run(Parse parse, const std::uint8_t* data, std::size_t size) {
    using namespace pedis::io::formats;
    try {
        const RawGeometry g = parse(reinterpret_cast<const char*>(data), size);
        check(g.points.size() <= kMaxPoints, "more points than kMaxPoints");
        check(g.normals.empty() || g.normals.size() == g.points.size(), "normals not one per point");
        check(g.colors.empty() || g.colors.size() == g.points.size(), "colours not one per point");
        for (const auto& t : g.triangles)
            check(t.minCoeff() >= 0 && std::size_t(t.maxCoeff()) < g.points.size(), "triangle index out of range");
    } catch (const FormatError&) {
        // the parser refused the input: the expected outcome for a bad file
    }
    return 0;  // any other exception escapes and terminates: a finding
}

}  // namespace pedis::fuzz
