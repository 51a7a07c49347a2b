// PLY reader (Formats.h): header checked against the file size before anything is allocated.
#include <optional>

#include "io/formats/Scan.h"

namespace pedis::io::formats {
namespace {
using namespace detail;

struct Property {
    std::string name;
    Scalar type = Scalar::F32;      ///< the value's (or list item's) type
    bool list = false;
    Scalar countType = Scalar::U8;  ///< the list length's type
};

struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<Property> props;
    bool hasList() const {
        for (const auto& p : props)
            if (p.list) return true;
        return false;
    }
    /// Bytes of one element in a binary file: exact without lists, the least possible with them.
    std::size_t minBytes() const {
        std::size_t n = 0;
        for (const auto& p : props) n += sizeOf(p.list ? p.countType : p.type);
        return n;
    }
};

std::optional<Scalar> scalarNamed(std::string_view s) {
    if (s == "char" || s == "int8") return Scalar::I8;
    if (s == "uchar" || s == "uint8") return Scalar::U8;
    if (s == "short" || s == "int16") return Scalar::I16;
    if (s == "ushort" || s == "uint16") return Scalar::U16;
    if (s == "int" || s == "int32") return Scalar::I32;
    if (s == "uint" || s == "uint32") return Scalar::U32;
    if (s == "float" || s == "float32") return Scalar::F32;
    if (s == "double" || s == "float64") return Scalar::F64;
    return std::nullopt;
}

std::string plural(const std::string& element) {
    if (element == "vertex") return "vertices";
    return element + "s";
}

std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> out;
    Words w(line.data(), line.data() + line.size());
    for (std::string_view t = w.next(); !t.empty(); t = w.next()) out.push_back(t);
    return out;
}

enum class Role { None, X, Y, Z, NX, NY, NZ, R, G, B, Packed };

Role roleOf(const std::string& n) {
    if (n == "x") return Role::X;
    if (n == "y") return Role::Y;
    if (n == "z") return Role::Z;
    if (n == "nx" || n == "normal_x") return Role::NX;
    if (n == "ny" || n == "normal_y") return Role::NY;
    if (n == "nz" || n == "normal_z") return Role::NZ;
    if (n == "red" || n == "diffuse_red") return Role::R;
    if (n == "green" || n == "diffuse_green") return Role::G;
    if (n == "blue" || n == "diffuse_blue") return Role::B;
    if (n == "rgb" || n == "rgba") return Role::Packed;
    return Role::None;
}

/// Reads the values of the body, binary or ascii, with the position for messages.
class Body {
public:
    Body(const char* b, const char* e, int format) : p_(reinterpret_cast<const unsigned char*>(b)),
        end_(reinterpret_cast<const unsigned char*>(e)), words_(b, e), format_(format) {}
    bool ascii() const { return format_ == 0; }
    /// One scalar value's bits (binary) or text value (ascii, as double; packed floats as bits).
    /// False at the end of the file; throws when a word is not a number.
    template <class Where>
    bool value(Scalar t, double& v, std::uint64_t& bits, const Where& where) {
        if (ascii()) {
            const std::string_view w = words_.next();
            if (w.empty()) return false;
            if (!parseDouble(w, v))
                fail(where() + " is '" + std::string(w.substr(0, 40)) + "', not a number");
            if (t == Scalar::F32) {
                const float f = float(v);
                std::uint32_t u;
                std::memcpy(&u, &f, 4);
                bits = u;
            } else {
                bits = std::isfinite(v) && v >= 0 && v < 18446744073709551615.0 ? std::uint64_t(v) : 0;
            }
            return true;
        }
        const std::size_t n = sizeOf(t);
        if (std::size_t(end_ - p_) < n) return false;
        bits = readBits(p_, t, format_ == 2);
        v = bitsToDouble(bits, t);
        p_ += n;
        return true;
    }
    /// A list length or index: an integer, or throws.
    template <class Where>
    bool integer(Scalar t, long long& v, const Where& where) {
        double d = 0;
        std::uint64_t bits = 0;
        if (!value(t, d, bits, where)) return false;
        if (isFloat(t) || !(std::floor(d) == d) || std::abs(d) > 9.0e15)
            fail(where() + " is " + std::to_string(d) + ", not an integer");
        v = static_cast<long long>(d);
        return true;
    }
    /// Skips n values of type t; false at the end of the file.
    template <class Where>
    bool skip(Scalar t, std::size_t n, const Where& where) {
        if (!ascii()) {
            if (std::size_t(end_ - p_) / sizeOf(t) < n) return false;
            p_ += n * sizeOf(t);
            return true;
        }
        double d;
        std::uint64_t b;
        for (std::size_t i = 0; i < n; ++i)
            if (!value(t, d, b, where)) return false;
        return true;
    }
    std::size_t remaining() const { return ascii() ? words_.remaining() : std::size_t(end_ - p_); }
    /// Skips n bytes of a binary body; false when fewer are left.
    bool skipBytes(std::size_t n) {
        if (std::size_t(end_ - p_) < n) return false;
        p_ += n;
        return true;
    }

private:
    const unsigned char* p_;
    const unsigned char* end_;
    Words words_;
    int format_;  ///< 0 ascii, 1 binary little endian, 2 binary big endian
};

}  // namespace

RawGeometry parsePly(const char* data, std::size_t size) {
    Lines lines(data, data + size);
    std::string_view line;
    if (!lines.next(line) || trim(line) != "ply") fail("not a PLY file (the first line is not 'ply')");
    int format = -1;
    std::vector<Element> elements;
    bool ended = false;
    while (lines.next(line)) {
        const auto w = split(line);
        if (w.empty()) continue;
        const std::string_view key = w[0];
        if (key == "comment" || key == "obj_info") continue;
        if (key == "end_header") {
            ended = true;
            break;
        }
        if (key == "format") {
            if (w.size() != 3) fail("damaged format line '" + std::string(trim(line)) + "'");
            if (w[1] == "ascii") format = 0;
            else if (w[1] == "binary_little_endian") format = 1;
            else if (w[1] == "binary_big_endian") format = 2;
            else fail("unknown PLY format '" + std::string(w[1]) + "' (ascii, binary_little_endian or binary_big_endian)");
        } else if (key == "element") {
            long long count = 0;
            if (w.size() != 3 || !parseInt(w[2], count))
                fail("damaged element line '" + std::string(trim(line).substr(0, 80)) +
                     "' (expected 'element NAME COUNT')");
            const std::string name(w[1]);
            if (count < 0) fail("element " + name + " has a negative count (" + std::to_string(count) + ")");
            for (const auto& e : elements)
                if (e.name == name) fail("element " + name + " is declared twice");
            if (name == "vertex" && std::size_t(count) > kMaxPoints)
                fail("element vertex claims " + std::to_string(count) +
                     " vertices, more than 50 M points: refused");
            elements.push_back({name, std::size_t(count), {}});
        } else if (key == "property") {
            if (elements.empty()) fail("property line '" + std::string(trim(line).substr(0, 80)) + "' before any element");
            Element& e = elements.back();
            Property p;
            if (w.size() == 5 && w[1] == "list") {
                const auto c = scalarNamed(w[2]);
                const auto t = scalarNamed(w[3]);
                p.name = std::string(w[4]);
                if (!c || isFloat(*c))
                    fail("list property " + p.name + " of element " + e.name + " has an unknown or non-integer count type '" + std::string(w[2]) + "'");
                if (!t) fail("list property " + p.name + " of element " + e.name + " has an unknown type '" + std::string(w[3]) + "'");
                p.list = true;
                p.countType = *c;
                p.type = *t;
            } else if (w.size() == 3) {
                const auto t = scalarNamed(w[1]);
                p.name = std::string(w[2]);
                if (!t) fail("property " + p.name + " of element " + e.name + " has an unknown type '" + std::string(w[1]) + "'");
                p.type = *t;
            } else {
                fail("damaged property line '" + std::string(trim(line).substr(0, 80)) + "' of element " + e.name);
            }
            for (const auto& q : e.props)
                if (q.name == p.name) fail("property " + p.name + " of element " + e.name + " is declared twice");
            e.props.push_back(p);
        } else {
            fail("unknown header line '" + std::string(trim(line).substr(0, 80)) + "'");
        }
    }
    if (!ended) fail("the header has no end_header line (truncated or not a PLY file)");
    if (format < 0) fail("the header has no format line");

    const char* bodyBegin = lines.position();
    const std::size_t bodySize = std::size_t(data + size - bodyBegin);
    // Every count against the bytes the file has, before allocating (issue 18 part 1).
    {
        std::size_t left = bodySize;
        for (const Element& e : elements) {
            // Binary: exact bytes per element (the least with lists); ascii: a byte per number.
            const std::size_t per = format == 0 ? e.props.size() : e.minBytes();
            if (per == 0) continue;
            if (e.count > left / per)
                fail("the file ends after " + num(left / per) + " of " + num(e.count) + " " + plural(e.name) +
                     " (truncated, or the header's count is wrong)");
            left -= e.count * per;
        }
    }

    RawGeometry out;
    const Element* vertex = nullptr;
    for (const auto& e : elements)
        if (e.name == "vertex") vertex = &e;
    if (!vertex) fail("the file has no vertex element");
    // The vertex properties' roles.
    std::vector<Role> roles;
    bool seen[11] = {};
    for (const Property& p : vertex->props) {
        const Role r = roleOf(p.name);
        if (r != Role::None && p.list) fail("property " + p.name + " of element vertex is a list, not a number");
        if (r == Role::Packed && !(p.type == Scalar::F32 || p.type == Scalar::U32 || p.type == Scalar::I32))
            fail("property " + p.name + " of element vertex is not 32 bits: a packed colour is a float or uint");
        if (r != Role::None && seen[int(r)])
            fail("element vertex has two colour or coordinate properties for " + p.name);
        seen[int(r)] = true;
        roles.push_back(r);
    }
    for (Role r : {Role::X, Role::Y, Role::Z})
        if (!seen[int(r)]) fail(std::string("element vertex has no property ") + "xyz"[int(r) - 1]);
    const int nNormals = seen[int(Role::NX)] + seen[int(Role::NY)] + seen[int(Role::NZ)];
    const int nChannels = seen[int(Role::R)] + seen[int(Role::G)] + seen[int(Role::B)];
    if (nNormals != 0 && nNormals != 3) fail("element vertex has only some of nx, ny, nz");
    if (nChannels != 0 && nChannels != 3) fail("element vertex has only some of red, green, blue");
    if (nChannels == 3 && seen[int(Role::Packed)]) fail("element vertex has both red/green/blue and a packed rgb");
    const bool withNormals = nNormals == 3, withColours = nChannels == 3 || seen[int(Role::Packed)];

    out.points.reserve(vertex->count);
    if (withNormals) out.normals.reserve(vertex->count);
    if (withColours) out.colors.reserve(vertex->count);
    Body body(bodyBegin, data + size, format);
    std::vector<long long> polygon;
    for (const Element& e : elements) {
        const bool isVertex = &e == vertex;
        const bool isFace = e.name == "face";
        int indexProp = -1;
        if (isFace && e.count == 0) continue;  // PCL writes "element face 0" with no property
        if (isFace) {
            out.hasFaces = true;
            for (std::size_t k = 0; k < e.props.size(); ++k)
                if (e.props[k].list && (e.props[k].name == "vertex_indices" || e.props[k].name == "vertex_index"))
                    indexProp = int(k);
            if (indexProp < 0) fail("element face has no vertex_indices list");
            if (isFloat(e.props[std::size_t(indexProp)].type))
                fail("list property " + e.props[std::size_t(indexProp)].name + " of element face is not an integer list");
        }
        if (!isVertex && !isFace) {
            if (e.props.empty()) continue;
            if (format != 0 && !e.hasList()) {  // fixed size (elements with lists before may have used more)
                if (!body.skipBytes(e.count * e.minBytes()))
                    fail("the file ends before the " + num(e.count) + " " + plural(e.name) + " (truncated file)");
                continue;
            }
        }
        const std::string truncated = " of " + num(e.count) + " " + plural(e.name) + " (truncated file)";
        for (std::size_t i = 0; i < e.count; ++i) {
            Eigen::Vector3d p(0, 0, 0);
            Eigen::Vector3f n(0, 0, 0);
            std::array<std::uint8_t, 3> c{0, 0, 0};
            for (std::size_t k = 0; k < e.props.size(); ++k) {
                const Property& prop = e.props[k];
                const auto where = [&] { return e.name + " " + num(i) + ": property " + prop.name; };
                if (prop.list) {
                    long long len = 0;
                    if (!body.integer(prop.countType, len, [&] { return e.name + " " + num(i) + ": the length of " + prop.name; }))
                        fail("the file ends after " + num(i) + truncated);
                    if (len < 0) fail(where() + " has a negative length (" + std::to_string(len) + ")");
                    if (std::size_t(len) > body.remaining()) fail("the file ends after " + num(i) + truncated);
                    if (isFace && int(k) == indexProp) {
                        polygon.resize(std::size_t(len));
                        for (auto& v : polygon) {
                            if (!body.integer(prop.type, v, where)) fail("the file ends after " + num(i) + truncated);
                            if (v < 0 || std::size_t(v) >= vertex->count)
                                fail("face " + num(i) + ": vertex index " + std::to_string(v) +
                                     " is out of range (the file has " + num(vertex->count) + " vertices)");
                        }
                        for (std::size_t j = 2; j < polygon.size(); ++j)
                            out.triangles.emplace_back(int(polygon[0]), int(polygon[j - 1]), int(polygon[j]));
                    } else if (!body.skip(prop.type, std::size_t(len), where)) {
                        fail("the file ends after " + num(i) + truncated);
                    }
                    continue;
                }
                double v = 0;
                std::uint64_t bits = 0;
                if (!body.value(prop.type, v, bits, where)) fail("the file ends after " + num(i) + truncated);
                if (!isVertex) continue;
                switch (roles[k]) {
                case Role::X: p.x() = v; break;
                case Role::Y: p.y() = v; break;
                case Role::Z: p.z() = v; break;
                case Role::NX: n.x() = float(v); break;
                case Role::NY: n.y() = float(v); break;
                case Role::NZ: n.z() = float(v); break;
                case Role::R: case Role::G: case Role::B:
                    if (!toChannel(v, prop.type, c[std::size_t(int(roles[k]) - int(Role::R))]))
                        fail(where() + " is " + std::to_string(v) +
                             (isFloat(prop.type) ? ", outside 0-1 (a float colour)" : ", not a colour value"));
                    break;
                case Role::Packed:
                    if (format == 0 && !(v >= -2147483648.0 && v <= 4294967295.0 && std::floor(v) == v) && !isFloat(prop.type))
                        fail(where() + " is " + std::to_string(v) + ", not a packed colour");
                    if (prop.type == Scalar::I32 && format == 0 && v < 0) bits = std::uint32_t(std::int32_t(v));
                    c = unpackRgb(std::uint32_t(bits));
                    break;
                case Role::None: break;
                }
            }
            if (isVertex) {
                out.points.push_back(p);
                if (withNormals) out.normals.push_back(n);
                if (withColours) out.colors.push_back(c);
            }
        }
    }
    return out;
}

}  // namespace pedis::io::formats
