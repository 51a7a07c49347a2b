// STL reader (Formats.h): binary when the size is exactly 84 + 50 n, else ascii "solid ...".
#include <unordered_map>

#include "io/formats/Scan.h"

namespace pedis::io::formats {
namespace {
using namespace detail;

/// Merges vertices by exact position (as VTK's STL reader does with its point locator).
class Merger {
public:
    explicit Merger(RawGeometry& out) : out_(out) {}
    int add(float x, float y, float z) {
        const auto key = [](float v) {
            if (v == 0.f) v = 0.f;  // -0 and +0 are one position
            std::uint32_t u;
            std::memcpy(&u, &v, 4);
            return u;
        };
        const Key k{key(x), key(y), key(z)};
        const auto [it, added] = index_.try_emplace(k, int(out_.points.size()));
        if (added) {
            if (out_.points.size() >= kMaxPoints) fail("more than 50 M vertices: refused");
            out_.points.emplace_back(x, y, z);
        }
        return it->second;
    }
    void triangle(int a, int b, int c) {
        if (a != b && b != c && a != c) out_.triangles.emplace_back(a, b, c);
    }

private:
    struct Key {
        std::uint32_t x, y, z;
        bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            return (std::size_t(k.x) * 73856093u) ^ (std::size_t(k.y) * 19349663u) ^ (std::size_t(k.z) * 83492791u);
        }
    };
    RawGeometry& out_;
    std::unordered_map<Key, int, Hash> index_;
};

bool startsWithSolid(const char* data, std::size_t size) {
    std::size_t i = 0;
    while (i < size && isSpace(data[i])) ++i;
    return size - i >= 5 && std::memcmp(data + i, "solid", 5) == 0;
}

RawGeometry parseBinary(const char* data, std::size_t n) {
    RawGeometry out;
    out.hasFaces = true;
    out.triangles.reserve(n);
    Merger merge(out);
    const auto* p = reinterpret_cast<const unsigned char*>(data) + 84;
    for (std::size_t i = 0; i < n; ++i, p += 50) {
        int id[3];
        for (int v = 0; v < 3; ++v) {
            float c[3];
            for (int k = 0; k < 3; ++k) c[k] = float(bitsToDouble(readBits(p + 12 + 12 * v + 4 * k, Scalar::F32, false), Scalar::F32));
            id[v] = merge.add(c[0], c[1], c[2]);
        }
        merge.triangle(id[0], id[1], id[2]);
    }
    return out;
}

RawGeometry parseAscii(const char* data, std::size_t size) {
    RawGeometry out;
    out.hasFaces = true;
    Merger merge(out);
    Words words(data, data + size);
    words.next();  // "solid"
    std::vector<int> loop;
    bool inLoop = false, started = false;
    std::size_t facets = 0;
    const auto number = [&](const char* what) {
        const std::string_view t = words.next();
        double v = 0;
        if (t.empty()) fail("the file ends inside facet " + num(facets) + " (truncated)");
        if (!parseDouble(t, v))
            fail("line " + std::to_string(words.line()) + ": " + what + " '" + std::string(t.substr(0, 40)) + "' is not a number");
        return float(v);
    };
    for (std::string_view w = words.next(); !w.empty(); w = words.next()) {
        if (w == "facet") {
            if (inLoop) fail("line " + std::to_string(words.line()) + ": facet " + num(facets) + " has no endloop");
            started = true;
        } else if (!started) {
            if (w == "endsolid") return out;
            continue;  // the solid's name
        } else if (w == "normal") {
            for (int k = 0; k < 3; ++k) number("normal");
        } else if (w == "outer") {
            if (words.next() != "loop") fail("line " + std::to_string(words.line()) + ": 'outer' without 'loop'");
            inLoop = true;
            loop.clear();
        } else if (w == "vertex") {
            if (!inLoop) fail("line " + std::to_string(words.line()) + ": vertex outside an outer loop");
            const float x = number("vertex"), y = number("vertex"), z = number("vertex");
            loop.push_back(merge.add(x, y, z));
        } else if (w == "endloop") {
            if (!inLoop) fail("line " + std::to_string(words.line()) + ": endloop without outer loop");
            if (loop.size() < 3) fail("facet " + num(facets) + " has " + num(loop.size()) + " vertices (at least 3)");
            for (std::size_t j = 2; j < loop.size(); ++j) merge.triangle(loop[0], loop[j - 1], loop[j]);
            inLoop = false;
        } else if (w == "endfacet") {
            if (inLoop) fail("line " + std::to_string(words.line()) + ": endfacet inside a loop");
            ++facets;
        } else if (w == "endsolid") {
            if (inLoop) fail("line " + std::to_string(words.line()) + ": endsolid inside a loop");
            return out;
        } else {
            fail("line " + std::to_string(words.line()) + ": unexpected '" + std::string(w.substr(0, 40)) + "' in an ascii STL");
        }
    }
    fail("the file ends after " + num(facets) + " facets without 'endsolid' (truncated)");
}

}  // namespace

RawGeometry parseStl(const char* data, std::size_t size) {
    if (size >= 84) {
        const std::size_t n = std::size_t(readBits(reinterpret_cast<const unsigned char*>(data) + 80, Scalar::U32, false));
        if (84 + 50 * n == size) return parseBinary(data, n);
        const std::string lie = "the binary header claims " + num(n) + " triangles (" + num(84 + 50 * n) +
                                " bytes) but the file has " + num(size) + " bytes";
        if (!startsWithSolid(data, size)) fail(lie + " (truncated or damaged)");
        try {  // binary files may begin with "solid" too
            return parseAscii(data, size);
        } catch (const FormatError& e) {
            fail(lie + ", and as ascii STL: " + e.what());
        }
    } else if (!startsWithSolid(data, size)) {
        fail("the file has " + num(size) + " bytes: too short for a binary STL and not an ascii 'solid'");
    }
    return parseAscii(data, size);
}

}  // namespace pedis::io::formats
