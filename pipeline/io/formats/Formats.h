#pragma once
// Hand-written readers of point-cloud and mesh files (issue 18 part 1, issue 19 part 1): PLY
// (ascii, binary little/big endian), PCD (ascii, binary, binary_compressed), STL (ascii, binary)
// and OBJ. Each parses a byte buffer, so that it can be fuzzed (tests/fuzz), into a plain struct
// in the file's own units and frame. std + Eigen only: no PCL, VTK or Qt.
//
// Every count in a header is checked against the bytes the buffer holds before anything is
// allocated; more than kMaxPoints points are refused. Anything that cannot be read exactly
// throws FormatError with a one-line reason naming the element, property or line.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pedis::io::formats {

/// The reason a buffer cannot be read (one line, no file name: the caller adds it).
struct FormatError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Issue 18 part 5: inputs beyond this are refused before work starts.
inline constexpr std::size_t kMaxPoints = 50'000'000;

/// What a file holds, in the file's units. normals and colors are empty or one per point.
struct RawGeometry {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3f> normals;
    std::vector<std::array<std::uint8_t, 3>> colors;
    std::vector<Eigen::Vector3i> triangles;  ///< polygons fan-triangulated, in file order
    bool hasFaces = false;                   ///< the file declares faces (PLY element face, OBJ f, STL)
};

/// PLY: vertex x/y/z (any scalar type), nx/ny/nz or normal_x/..., red/green/blue[/alpha] or
/// diffuse_* (integers or float 0-1), packed rgb/rgba (float-packed as PCL writes it, or uint);
/// face vertex_indices/vertex_index lists of any integer type. Other properties and elements are
/// skipped.
RawGeometry parsePly(const char* data, std::size_t size);

/// PCD v0.5-0.7: fields x y z, normal_x/y/z, rgb/rgba; DATA ascii, binary or binary_compressed.
/// Non-finite points are kept (the caller drops them).
RawGeometry parsePcd(const char* data, std::size_t size);

/// STL, binary (84 + 50 n bytes) or ascii; vertices merged by exact position (indexed mesh, in
/// first-seen order); triangles that merging makes degenerate are dropped, as VTK's reader does.
RawGeometry parseStl(const char* data, std::size_t size);

/// OBJ: v (x y z [w] or x y z r g b), vn, f (i, i/t, i//n, i/t/n, negative = relative).
RawGeometry parseObj(const char* data, std::size_t size);

/// LZF decompression (liblzf's format) of `in` into exactly `outSize` bytes; throws FormatError
/// when the stream is damaged or does not decode to exactly `outSize` bytes.
std::vector<unsigned char> decompressLzf(const unsigned char* in, std::size_t inSize, std::size_t outSize);

}  // namespace pedis::io::formats
