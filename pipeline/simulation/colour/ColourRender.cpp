#include "simulation/colour/ColourRender.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "simulation/Random.h"

namespace pedis::simulation::colour {
namespace {

// Counter-based random numbers (splitmix64 finaliser): value = f(seed, stream, index).
std::uint64_t mix(std::uint64_t x) { return splitmix64(x); }
std::uint64_t key(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    return mix(mix(seed ^ mix(stream + 0x51ed27eULL)) ^ index);
}
double unit(std::uint64_t h) { return (double(h >> 11) + 0.5) * (1.0 / 9007199254740992.0); }  // (0,1)
double gaussian(std::uint64_t h) {  // Box-Muller from two independent uniforms
    const double u1 = unit(mix(h)), u2 = unit(mix(h ^ 0xa0761d6478bd642fULL));
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// Smooth 3D value noise in [0, 1] (trilinear with smoothstep weights on a hashed lattice).
double valueNoise(const Eigen::Vector3d& p, std::uint64_t seed) {
    const Eigen::Vector3d f(std::floor(p.x()), std::floor(p.y()), std::floor(p.z()));
    const Eigen::Vector3d t = p - f;
    const auto s = [](double x) { return x * x * (3 - 2 * x); };
    const double wx = s(t.x()), wy = s(t.y()), wz = s(t.z());
    const auto lattice = [&](int dx, int dy, int dz) {
        const auto xi = std::uint64_t(std::int64_t(f.x()) + dx), yi = std::uint64_t(std::int64_t(f.y()) + dy),
                   zi = std::uint64_t(std::int64_t(f.z()) + dz);
        return unit(key(seed, 77, mix(xi * 0x8cb92ba72f3d8dd7ULL ^ mix(yi * 0xf1357aea2e62a9c5ULL ^ zi))));
    };
    double v = 0;
    for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx)
                v += (dx ? wx : 1 - wx) * (dy ? wy : 1 - wy) * (dz ? wz : 1 - wz) * lattice(dx, dy, dz);
    return v;
}

Eigen::Vector3d linearRgb(const std::array<int, 3>& srgb) {
    return {srgbToLinear(srgb[0] / 255.0), srgbToLinear(srgb[1] / 255.0), srgbToLinear(srgb[2] / 255.0)};
}

// Noise streams: one per camera and kind of image.
enum Stream : std::uint64_t { kFeetFrame = 0, kLineGrid = 1 };

struct Renderer {
    const geometry::Camera& camera;
    const ColourSimOptions& options;
    BoothLighting lighting;
    std::uint64_t seed;
    Eigen::Matrix3d R;  // world <- camera rotation
    Eigen::Vector3d C;  // camera centre (world)
    cv::Mat linear;     // CV_32FC3, R G B linear light

    Renderer(const geometry::Camera& cam, const ColourSimOptions& o, std::uint64_t s)
        : camera(cam), options(o), lighting(boothLighting(o, s)), seed(s),
          R(cam.T_world_camera.rotation()), C(cam.T_world_camera.translation()) {
        linear.create(cam.intrinsics.height, cam.intrinsics.width, CV_32FC3);
    }

    // World direction (camera z component 1) through the sub-pixel position (u, v).
    Eigen::Vector3d ray(double u, double v) const {
        const auto& K = camera.intrinsics;
        return R * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1);
    }

    void put(int u, int v, const Eigen::Vector3d& c) {
        linear.at<cv::Vec3f>(v, u) = cv::Vec3f(float(c.x()), float(c.y()), float(c.z()));
    }

    // The booth: an axis-aligned box around the rig with blue walls, evenly lit (a wall seen
    // face-on is a little brighter than one seen at grazing incidence).
    void background() {
        const Eigen::Vector3d blue = linearRgb(options.backgroundSrgb());
        const double half = std::max(1000.0, C.cwiseAbs().maxCoeff() + 300.0);
        for (int v = 0; v < linear.rows; ++v)
            for (int u = 0; u < linear.cols; ++u) {
                const Eigen::Vector3d d = ray(u, v).normalized();
                double tBest = 1e30, cosine = 1;
                for (int i = 0; i < 3; ++i) {
                    if (std::abs(d[i]) < 1e-12) continue;
                    const double t = ((d[i] > 0 ? half : -half) - C[i]) / d[i];
                    if (t > 0 && t < tBest) {
                        tBest = t;
                        cosine = std::abs(d[i]);
                    }
                }
                put(u, v, blue * (0.84 + 0.16 * cosine));
            }
    }

    // Lens vignetting, optics blur, sRGB encoding, sensor noise, quantisation.
    io::RgbImage finish(std::uint64_t stream) {
        const int w = linear.cols, h = linear.rows;
        const double cx = camera.intrinsics.cx, cy = camera.intrinsics.cy;
        const double rr = cx * cx + cy * cy;
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u) {
                const double r2 = ((u - cx) * (u - cx) + (v - cy) * (v - cy)) / rr;
                linear.at<cv::Vec3f>(v, u) *= float(1.0 - options.vignetting * r2);
            }
        if (options.blurSigma_px > 0)
            cv::GaussianBlur(linear, linear, cv::Size(0, 0), options.blurSigma_px, options.blurSigma_px,
                             cv::BORDER_REFLECT);
        io::RgbImage img;
        img.width = w;
        img.height = h;
        img.channels = 3;
        img.pixels.resize(std::size_t(w) * h * 3);
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u) {
                const cv::Vec3f c = linear.at<cv::Vec3f>(v, u);
                for (int ch = 0; ch < 3; ++ch) {
                    const std::size_t i = (std::size_t(v) * w + u) * 3 + ch;
                    double value = 255.0 * linearToSrgb(std::clamp(double(c[ch]), 0.0, 1.0));
                    if (options.noiseSigma_dn > 0) value += options.noiseSigma_dn * gaussian(key(seed, stream, i));
                    img.pixels[i] = std::uint8_t(std::clamp(std::lround(value), 0L, 255L));
                }
            }
        return img;
    }
};

std::uint64_t streamOf(int cameraIndex, Stream kind) { return std::uint64_t(cameraIndex) * 16 + kind; }

}  // namespace

double srgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linearToSrgb(double l) {
    return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

double BoothLighting::shade(const Eigen::Vector3d& n) const {
    double s = ambient;
    for (const Lamp& l : lamps) s += l.intensity * std::max(0.0, (n.dot(l.towards) + wrap) / (1 + wrap));
    return s;
}

BoothLighting boothLighting(const ColourSimOptions& o, std::uint64_t seed) {
    BoothLighting b;
    const auto dir = [](double azimuthDeg, double elevationDeg) {
        const double a = azimuthDeg * M_PI / 180, e = elevationDeg * M_PI / 180;
        return Eigen::Vector3d(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
    };
    // Four soft boxes above at the booth's corners, two lamps in the pit under the glass.
    for (int i = 0; i < 4; ++i) b.lamps.push_back({dir(45 + 90 * i, 50), 0.2});
    b.lamps.push_back({dir(0, -55), 0.28});
    b.lamps.push_back({dir(180, -55), 0.28});
    for (std::size_t i = 0; i < b.lamps.size(); ++i)
        b.lamps[i].intensity *= 1 + o.lightJitter * (2 * unit(key(seed, 991, i)) - 1);
    return b;
}

io::GrayImage coverageMask(const render::RasterFrame& f) {
    io::GrayImage m;
    m.width = f.width;
    m.height = f.height;
    m.channels = 1;
    m.pixels.resize(f.triangle.size());
    for (std::size_t i = 0; i < f.triangle.size(); ++i) m.pixels[i] = f.triangle[i] >= 0 ? 255 : 0;
    return m;
}

FeetView renderFeetView(const geometry::TriangleMesh& feet, const geometry::Camera& camera,
                        const ColourSimOptions& o, std::uint64_t seed, int cameraIndex) {
    const render::RasterFrame f = render::rasterize(feet, camera);
    Renderer r(camera, o, seed);
    r.background();
    const Eigen::Vector3d skin = linearRgb(skinToneSrgb(o.skinTone));
    const bool smooth = feet.normals.size() == feet.vertices_mm.size();
    for (int v = 0; v < f.height; ++v)
        for (int u = 0; u < f.width; ++u) {
            const std::size_t i = f.index(u, v);
            const int t = f.triangle[i];
            if (t < 0) continue;
            const Eigen::Vector3d faceNormal = r.R * f.normal_camera[i].cast<double>();
            Eigen::Vector3d n = faceNormal;
            if (smooth) {
                const auto& tri = feet.triangles[std::size_t(t)];
                const Eigen::Vector2f b = f.bary[i];
                const Eigen::Vector3d m = ((1 - b.x() - b.y()) * feet.normals[tri[0]] +
                                           b.x() * feet.normals[tri[1]] + b.y() * feet.normals[tri[2]])
                                              .cast<double>();
                if (m.norm() > 1e-6) n = m.dot(faceNormal) < 0 ? Eigen::Vector3d(-m.normalized()) : m.normalized();
            }
            const Eigen::Vector3d p = f.worldPointAt(feet, u, v).cast<double>();
            // Skin texture: two octaves of value noise (6 mm and 2 mm), mean 1.
            const double tex = 0.6 * valueNoise(p / 6.0, seed) + 0.4 * valueNoise(p / 2.0, seed ^ 0x5eed);
            const double albedoScale = 1 + o.skinTextureContrast * (2 * tex - 1);
            r.put(u, v, skin * (albedoScale * r.lighting.shade(n)));
        }
    FeetView view;
    view.image = r.finish(streamOf(cameraIndex, kFeetFrame));
    view.silhouette = coverageMask(f);
    return view;
}

io::RgbImage renderLineGridView(const LineGridPattern& pattern, const geometry::Camera& camera,
                                const ColourSimOptions& o, std::uint64_t seed, int cameraIndex,
                                const render::RasterFrame* frame) {
    render::RasterFrame own;
    if (!frame) {
        own = render::rasterize(pattern.mesh, camera);
        frame = &own;
    }
    const render::RasterFrame& f = *frame;
    Renderer r(camera, o, seed);
    r.background();
    const Eigen::Vector3d paper = linearRgb(pattern.paperSrgb), ink = linearRgb(pattern.inkSrgb);
    constexpr int kSub = 4;  // 4 x 4 samples per pixel for the ink coverage
    for (int v = 0; v < f.height; ++v)
        for (int u = 0; u < f.width; ++u) {
            const int t = f.triangle[f.index(u, v)];
            if (t < 0) continue;
            const int fi = pattern.triangleFace[std::size_t(t)];
            if (fi < 0) {  // a triangle added to the mesh that belongs to no face: plain paper
                r.put(u, v, paper * r.lighting.shade(r.R * f.normal_camera[f.index(u, v)].cast<double>()));
                continue;
            }
            const LineGridFace& face = pattern.faces[std::size_t(fi)];
            const Eigen::Vector3d n = face.normal();
            int covered = 0;
            for (int sy = 0; sy < kSub; ++sy)
                for (int sx = 0; sx < kSub; ++sx) {
                    const Eigen::Vector3d d = r.ray(u + (sx + 0.5) / kSub - 0.5, v + (sy + 0.5) / kSub - 0.5);
                    const double denom = n.dot(d);
                    if (std::abs(denom) < 1e-12) continue;
                    const Eigen::Vector3d p = r.C + d * (n.dot(face.origin_mm - r.C) / denom) - face.origin_mm;
                    covered += pattern.onLine(fi, p.dot(face.axisA), p.dot(face.axisB));
                }
            const double c = double(covered) / (kSub * kSub);
            r.put(u, v, (paper * (1 - c) + ink * c) * r.lighting.shade(n));
        }
    return r.finish(streamOf(cameraIndex, kLineGrid));
}

}  // namespace pedis::simulation::colour
