// OBJ reader (Formats.h): v, vn and f lines; other statements (vt, g, o, s, usemtl, l, ...) skipped.
#include <algorithm>

#include "io/formats/Scan.h"

namespace pedis::io::formats {
namespace {
using namespace detail;

std::string at(long line) { return "line " + std::to_string(line) + ": "; }

}  // namespace

RawGeometry parseObj(const char* data, std::size_t size) {
    RawGeometry out;
    std::vector<Eigen::Vector3f> vn;
    std::vector<Eigen::Vector3f> vertexNormal;  // from the faces' normal indices
    std::vector<char> hasNormal;
    std::size_t coloured = 0;
    std::vector<int> polygon;
    Lines lines(data, data + size);
    std::string_view line;
    while (lines.next(line)) {
        if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        Words w(line.data(), line.data() + line.size());
        const std::string_view key = w.next();
        const long ln = lines.number();
        if (key == "v" || key == "vn") {
            double v[8];
            int k = 0;
            for (std::string_view t = w.next(); !t.empty(); t = w.next()) {
                if (k == 8 || !parseDouble(t, v[k]))
                    fail(at(ln) + "'" + std::string(key) + "' has a bad number '" + std::string(t.substr(0, 40)) + "'");
                ++k;
            }
            if (key == "vn") {
                if (k != 3) fail(at(ln) + "a normal 'vn' needs 3 numbers, not " + std::to_string(k));
                vn.emplace_back(float(v[0]), float(v[1]), float(v[2]));
                continue;
            }
            if (k != 3 && k != 4 && k != 6)
                fail(at(ln) + "a vertex 'v' needs x y z [w] or x y z r g b, not " + std::to_string(k) + " numbers");
            if (out.points.size() >= kMaxPoints) fail("more than 50 M vertices: refused");
            out.points.emplace_back(v[0], v[1], v[2]);
            std::array<std::uint8_t, 3> c{0, 0, 0};
            if (k == 6) {
                for (int j = 0; j < 3; ++j)
                    if (!toChannel(v[3 + j], Scalar::F64, c[std::size_t(j)]))
                        fail(at(ln) + "the vertex colour " + std::to_string(v[3 + j]) + " is outside 0-1");
                ++coloured;
            }
            out.colors.push_back(c);
        } else if (key == "f") {
            out.hasFaces = true;
            polygon.clear();
            const long long nv = static_cast<long long>(out.points.size());
            for (std::string_view t = w.next(); !t.empty(); t = w.next()) {
                // i, i/t, i//n or i/t/n; negative indices count back from the last vertex so far.
                const auto s1 = t.find('/');
                long long i = 0;
                if (!parseInt(t.substr(0, s1), i))
                    fail(at(ln) + "face vertex '" + std::string(t.substr(0, 40)) + "' is not an index");
                const long long v = i > 0 ? i - 1 : nv + i;
                if (i == 0 || v < 0 || v >= nv)
                    fail(at(ln) + "face vertex index " + std::to_string(i) + " is out of range (" +
                         std::to_string(nv) + " vertices so far)");
                polygon.push_back(int(v));
                if (s1 == std::string_view::npos) continue;
                const auto s2 = t.find('/', s1 + 1);
                if (s2 == std::string_view::npos) continue;  // i/t
                long long j = 0;
                if (!parseInt(t.substr(s2 + 1), j))
                    fail(at(ln) + "face normal in '" + std::string(t.substr(0, 40)) + "' is not an index");
                const long long nn = static_cast<long long>(vn.size());
                const long long n = j > 0 ? j - 1 : nn + j;
                if (j == 0 || n < 0 || n >= nn)
                    fail(at(ln) + "face normal index " + std::to_string(j) + " is out of range (" +
                         std::to_string(nn) + " normals so far)");
                if (vertexNormal.size() < out.points.size()) {
                    vertexNormal.resize(out.points.size(), Eigen::Vector3f::Zero());
                    hasNormal.resize(out.points.size(), 0);
                }
                vertexNormal[std::size_t(v)] = vn[std::size_t(n)];
                hasNormal[std::size_t(v)] = 1;
            }
            if (polygon.size() < 3) fail(at(ln) + "a face needs at least 3 vertices");
            for (std::size_t j = 2; j < polygon.size(); ++j)
                out.triangles.emplace_back(polygon[0], polygon[j - 1], polygon[j]);
        }
    }
    // Colours and normals only when every vertex has one.
    if (coloured != out.points.size() || out.points.empty()) out.colors.clear();
    if (!out.points.empty() && hasNormal.size() == out.points.size() &&
        std::all_of(hasNormal.begin(), hasNormal.end(), [](char h) { return h != 0; }))
        out.normals = std::move(vertexNormal);
    return out;
}

}  // namespace pedis::io::formats
