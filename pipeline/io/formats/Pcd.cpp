// PCD reader (Formats.h) and the LZF decoder of its binary_compressed data.
#include <limits>
#include <optional>

#include "io/formats/Scan.h"

namespace pedis::io::formats {
namespace {
using namespace detail;

struct Field {
    std::string name;
    std::size_t size = 4;
    char type = 'F';
    long long count = 1;
    Scalar scalar = Scalar::F32;
    std::size_t offset = 0;  ///< bytes from the point's start (binary) or the column's start / points
};

std::optional<Scalar> scalarOf(char type, std::size_t size) {
    if (type == 'F') return size == 4 ? std::optional(Scalar::F32) : size == 8 ? std::optional(Scalar::F64) : std::nullopt;
    const bool s = type == 'I';
    if (type != 'I' && type != 'U') return std::nullopt;
    switch (size) {
    case 1: return s ? Scalar::I8 : Scalar::U8;
    case 2: return s ? Scalar::I16 : Scalar::U16;
    case 4: return s ? Scalar::I32 : Scalar::U32;
    case 8: return s ? Scalar::I64 : Scalar::U64;
    default: return std::nullopt;
    }
}

std::vector<std::string_view> split(std::string_view line) {
    std::vector<std::string_view> out;
    Words w(line.data(), line.data() + line.size());
    for (std::string_view t = w.next(); !t.empty(); t = w.next()) out.push_back(t);
    return out;
}

std::size_t count(std::string_view key, std::string_view word) {
    long long v = 0;
    if (!parseInt(word, v)) fail(std::string(key) + " '" + std::string(word.substr(0, 40)) + "' is not a whole number");
    if (v < 0) fail(std::string(key) + " is negative (" + std::to_string(v) + ")");
    return std::size_t(v);
}

}  // namespace

std::vector<unsigned char> decompressLzf(const unsigned char* in, std::size_t inSize, std::size_t outSize) {
    // liblzf's lzf_d.c: a control byte below 32 starts a literal run of ctrl + 1 bytes; above,
    // a back reference of length (ctrl >> 5) + 2 (7: one more length byte) at distance
    // ((ctrl & 31) << 8 | next byte) + 1.
    std::vector<unsigned char> out(outSize);
    std::size_t ip = 0, op = 0;
    while (ip < inSize) {
        const unsigned ctrl = in[ip++];
        if (ctrl < 32) {
            const std::size_t len = ctrl + 1;
            if (len > inSize - ip) fail("the LZF data ends inside a literal run");
            if (len > outSize - op) fail("the LZF data decodes to more than the stated uncompressed size");
            std::memcpy(out.data() + op, in + ip, len);
            ip += len;
            op += len;
        } else {
            std::size_t len = ctrl >> 5;
            if (ip >= inSize) fail("the LZF data ends inside a back reference");
            if (len == 7) {
                len += in[ip++];
                if (ip >= inSize) fail("the LZF data ends inside a back reference");
            }
            const std::size_t dist = ((std::size_t(ctrl & 31) << 8) | in[ip++]) + 1;
            len += 2;
            if (dist > op) fail("the LZF data refers before its start (damaged)");
            if (len > outSize - op) fail("the LZF data decodes to more than the stated uncompressed size");
            for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - dist];
        }
    }
    if (op != outSize)
        fail("the LZF data decodes to " + num(op) + " bytes, not the stated " + num(outSize));
    return out;
}

RawGeometry parsePcd(const char* data, std::size_t size) {
    Lines lines(data, data + size);
    std::string_view line;
    std::vector<Field> fields;
    bool haveSize = false, haveType = false, haveCount = false;
    std::optional<std::size_t> width, height, points;
    std::string format;
    while (lines.next(line)) {
        const auto w = split(line);
        if (w.empty() || w[0].front() == '#') continue;
        const std::string key(w[0]);
        const auto expectFields = [&](const char* what) {
            if (fields.empty()) fail(std::string(what) + " before FIELDS");
            if (w.size() - 1 != fields.size())
                fail(std::string(what) + " has " + num(w.size() - 1) + " entries for " + num(fields.size()) + " fields");
        };
        if (key == "VERSION" || key == "VIEWPOINT") {
            continue;  // VIEWPOINT: the sensor pose; PCL's readers do not apply it either
        } else if (key == "FIELDS" || key == "COLUMNS") {
            if (!fields.empty()) fail("FIELDS is given twice");
            if (w.size() < 2) fail("FIELDS names no field");
            for (std::size_t k = 1; k < w.size(); ++k) fields.push_back({std::string(w[k])});
        } else if (key == "SIZE") {
            expectFields("SIZE");
            for (std::size_t k = 0; k < fields.size(); ++k) fields[k].size = count("SIZE of field " + fields[k].name, w[k + 1]);
            haveSize = true;
        } else if (key == "TYPE") {
            expectFields("TYPE");
            for (std::size_t k = 0; k < fields.size(); ++k) {
                if (w[k + 1].size() != 1) fail("TYPE of field " + fields[k].name + " is '" + std::string(w[k + 1].substr(0, 20)) + "' (I, U or F)");
                fields[k].type = w[k + 1][0];
            }
            haveType = true;
        } else if (key == "COUNT") {
            expectFields("COUNT");
            for (std::size_t k = 0; k < fields.size(); ++k) {
                long long c = 0;
                if (!parseInt(w[k + 1], c)) fail("COUNT of field " + fields[k].name + " is not a whole number");
                if (c <= 0 || c > 1'000'000)
                    fail("COUNT of field " + fields[k].name + " is " + std::to_string(c) + " (must be 1 to 1000000)");
                fields[k].count = c;
            }
            haveCount = true;
        } else if (key == "WIDTH") {
            if (w.size() != 2) fail("damaged WIDTH line");
            width = count("WIDTH", w[1]);
        } else if (key == "HEIGHT") {
            if (w.size() != 2) fail("damaged HEIGHT line");
            height = count("HEIGHT", w[1]);
        } else if (key == "POINTS") {
            if (w.size() != 2) fail("damaged POINTS line");
            points = count("POINTS", w[1]);
        } else if (key == "DATA") {
            if (w.size() != 2) fail("damaged DATA line");
            format = std::string(w[1]);
            break;
        } else {
            fail("unknown header line '" + std::string(trim(line).substr(0, 60)) + "'");
        }
    }
    if (format.empty()) fail("not a PCD file: the header has no DATA line (empty or damaged)");
    if (format != "ascii" && format != "binary" && format != "binary_compressed")
        fail("unknown DATA '" + format.substr(0, 40) + "' (ascii, binary or binary_compressed)");
    if (fields.empty()) fail("the header has no FIELDS line");
    if (!haveSize || !haveType) fail("the header lacks SIZE or TYPE");
    (void)haveCount;  // COUNT is optional (1 each)
    if (!width) fail("the header has no WIDTH line");
    const std::size_t h = height.value_or(1);
    if (h != 0 && *width > kMaxPoints / h + 1) fail("WIDTH x HEIGHT is more than 50 M points: refused");
    const std::size_t n = points.value_or(*width * h);
    if (n != *width * h)
        fail("POINTS (" + num(n) + ") is not WIDTH x HEIGHT (" + num(*width) + " x " + num(h) + ")");
    if (n > kMaxPoints) fail("POINTS claims " + num(n) + ", more than 50 M points: refused");

    std::size_t pointBytes = 0, numbers = 0;
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, irgb = -1;
    for (std::size_t k = 0; k < fields.size(); ++k) {
        Field& f = fields[k];
        const auto s = scalarOf(f.type, f.size);
        if (!s) fail("field " + f.name + " has TYPE " + std::string(1, f.type) + " SIZE " + num(f.size) + ", which PCD does not define");
        f.scalar = *s;
        f.offset = pointBytes;
        pointBytes += f.size * std::size_t(f.count);
        numbers += std::size_t(f.count);
        int* role = f.name == "x" ? &ix : f.name == "y" ? &iy : f.name == "z" ? &iz
                  : f.name == "normal_x" ? &inx : f.name == "normal_y" ? &iny : f.name == "normal_z" ? &inz
                  : (f.name == "rgb" || f.name == "rgba") ? &irgb : nullptr;
        if (!role) continue;  // other fields (curvature, FPFH histograms, padding "_") are skipped
        if (*role >= 0) fail("field " + f.name + " is given twice (or both rgb and rgba)");
        if (f.count != 1) fail("field " + f.name + " has COUNT " + std::to_string(f.count) + " (must be 1)");
        if (role == &irgb && f.size != 4) fail("field " + f.name + " has SIZE " + num(f.size) + "; a packed colour has 4 bytes");
        *role = int(k);
    }
    if (ix < 0 || iy < 0 || iz < 0) fail("the cloud has no x, y, z fields");
    const bool withNormals = inx >= 0 && iny >= 0 && inz >= 0;
    if (!withNormals && (inx >= 0 || iny >= 0 || inz >= 0)) fail("the cloud has only some of normal_x, normal_y, normal_z");

    const char* body = lines.position();
    const std::size_t bodySize = std::size_t(data + size - body);
    RawGeometry out;
    const auto reserve = [&] {
        out.points.reserve(n);
        if (withNormals) out.normals.reserve(n);
        if (irgb >= 0) out.colors.reserve(n);
    };

    if (format == "ascii") {
        if (numbers != 0 && n > bodySize / numbers)
            fail("the file ends after " + num(bodySize / numbers) + " of " + num(n) + " points (truncated, or POINTS is wrong)");
        reserve();
        Words words(body, data + size);
        std::vector<double> v(fields.size());
        std::uint32_t packed = 0;
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t k = 0; k < fields.size(); ++k) {
                for (long long c = 0; c < fields[k].count; ++c) {
                    const std::string_view t = words.next();
                    if (t.empty()) fail("the file ends after " + num(i) + " of " + num(n) + " points (truncated)");
                    const bool known = int(k) == ix || int(k) == iy || int(k) == iz || int(k) == inx ||
                                       int(k) == iny || int(k) == inz || int(k) == irgb;
                    if (!known) continue;
                    double d = 0;
                    if (!parseDouble(t, d))
                        fail("point " + num(i) + ": field " + fields[k].name + " is '" + std::string(t.substr(0, 40)) + "', not a number");
                    v[k] = d;
                    if (int(k) == irgb) {
                        // PCL writes a float-packed rgb as its integer bits in ascii files; a
                        // written float (e.g. 2.35e-38) is its bits too.
                        const bool integral = t.find_first_of(".eE") == std::string_view::npos && d >= 0 && d <= 4294967295.0;
                        if (integral) {
                            packed = std::uint32_t(d);
                        } else if (fields[k].type == 'F') {
                            const float f = float(d);
                            std::memcpy(&packed, &f, 4);
                        } else {
                            fail("point " + num(i) + ": field " + fields[k].name + " is not a packed colour");
                        }
                    }
                }
            }
            out.points.emplace_back(v[std::size_t(ix)], v[std::size_t(iy)], v[std::size_t(iz)]);
            if (withNormals) out.normals.emplace_back(float(v[std::size_t(inx)]), float(v[std::size_t(iny)]), float(v[std::size_t(inz)]));
            if (irgb >= 0) out.colors.push_back(unpackRgb(packed));
        }
        return out;
    }

    if (pointBytes != 0 && n > std::numeric_limits<std::size_t>::max() / pointBytes)
        fail("the header's point size times POINTS overflows");
    const std::size_t total = n * pointBytes;
    std::vector<unsigned char> decompressed;
    const unsigned char* bytes = reinterpret_cast<const unsigned char*>(body);
    bool columns = false;
    if (format == "binary") {
        if (total > bodySize)
            fail("the file ends after " + num(pointBytes ? bodySize / pointBytes : 0) + " of " + num(n) +
                 " points (truncated, or POINTS is wrong)");
    } else {
        if (bodySize < 8) fail("the binary_compressed data has no sizes (truncated file)");
        const std::uint32_t packedSize = std::uint32_t(readBits(bytes, Scalar::U32, false));
        const std::uint32_t rawSize = std::uint32_t(readBits(bytes + 4, Scalar::U32, false));
        if (packedSize > bodySize - 8)
            fail("the binary_compressed sizes lie: " + num(packedSize) + " compressed bytes stated, " +
                 num(bodySize - 8) + " in the file");
        if (rawSize != total)
            fail("the binary_compressed sizes lie: " + num(rawSize) + " uncompressed bytes stated, " + num(total) +
                 " needed for " + num(n) + " points of " + num(pointBytes) + " bytes");
        if (total / 88 > packedSize)  // LZF expands at most 264 bytes from 3
            fail("the binary_compressed sizes lie: " + num(packedSize) + " compressed bytes cannot hold " + num(total));
        decompressed = decompressLzf(bytes + 8, packedSize, total);
        bytes = decompressed.data();
        columns = true;  // PCL stores each field's values together (column-wise)
    }
    reserve();
    const auto at = [&](int k, std::size_t i) {
        const Field& f = fields[std::size_t(k)];
        const unsigned char* p = columns ? bytes + f.offset * n + i * f.size : bytes + i * pointBytes + f.offset;
        return readBits(p, f.scalar, false);
    };
    const auto value = [&](int k, std::size_t i) { return bitsToDouble(at(k, i), fields[std::size_t(k)].scalar); };
    for (std::size_t i = 0; i < n; ++i) {
        out.points.emplace_back(value(ix, i), value(iy, i), value(iz, i));
        if (withNormals) out.normals.emplace_back(float(value(inx, i)), float(value(iny, i)), float(value(inz, i)));
        if (irgb >= 0) out.colors.push_back(unpackRgb(std::uint32_t(at(irgb, i))));
    }
    return out;
}

}  // namespace pedis::io::formats
