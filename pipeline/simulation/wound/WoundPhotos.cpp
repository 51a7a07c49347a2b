#include "simulation/wound/WoundPhotos.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <thread>

#include "core/Error.h"
#include "render/Rasterizer.h"
#include "simulation/wound/Noise.h"

namespace pedis::simulation::wound {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Clock = std::chrono::steady_clock;
using Eigen::Vector2f;
using Eigen::Vector3d;
using Eigen::Vector3f;

// ------------------------------------------------------------------------------ utilities

template <class F>
void parallelFor(int n, F&& body) {
    const int threads = std::clamp(int(std::thread::hardware_concurrency()), 1, 4);
    std::atomic<int> next{0};
    auto work = [&] {
        for (int i = next++; i < n; i = next++) body(i);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min(threads, n); ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
}

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
Vector3f linear(int r, int g, int b) {
    return {srgbToLinear(r / 255.f), srgbToLinear(g / 255.f), srgbToLinear(b / 255.f)};
}
Vector3f linear(const geometry::Rgb8& c) { return linear(c[0], c[1], c[2]); }
Vector3f mix(const Vector3f& a, const Vector3f& b, float t) { return a + t * (b - a); }

// Linear [0, 1] -> sRGB [0, 255] (float), by table.
struct SrgbTable {
    static constexpr int kSize = 8192;
    std::vector<float> v;
    SrgbTable() : v(kSize + 2) {
        for (int i = 0; i <= kSize + 1; ++i) {
            const double c = std::min(1.0, double(i) / kSize);
            v[std::size_t(i)] = float(255.0 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055));
        }
    }
    float operator()(float x) const {
        x = std::clamp(x, 0.f, 1.f) * kSize;
        const int i = int(x);
        const float f = x - float(i);
        return v[std::size_t(i)] + f * (v[std::size_t(i) + 1] - v[std::size_t(i)]);
    }
};
const SrgbTable& srgbTable() {
    static const SrgbTable table;
    return table;
}

// Albedos (linear RGB) of the phantom's materials, from sRGB values.
struct Palette {
    Vector3f rim = linear(228, 176, 168);  // tint of the pale rim at the wound edge
    Vector3f granulationDark = linear(150, 26, 34), granulationBright = linear(200, 62, 62);
    Vector3f slough = linear(224, 198, 112), sloughDeep = linear(205, 170, 80);
    Vector3f necrosis = linear(40, 29, 24), maceration = linear(230, 224, 210);
    Vector3f card = linear(243, 243, 238), board = linear(240, 240, 234), ink = linear(22, 22, 25);
    Vector3f background = linear(38, 40, 44), cap = linear(206, 204, 196);
    Vector3f drape = linear(64, 122, 138), table = linear(176, 158, 136);
};
const Palette& palette() {
    static const Palette p;
    return p;
}

// Standard normal variates by table (inverse CDF at 2^16 quantiles): four per 64-bit draw.
struct NormalTable {
    std::vector<float> v;
    NormalTable() : v(65536) {
        for (int i = 0; i < 65536; ++i) {
            const double p = (i + 0.5) / 65536.0;
            double x = std::sqrt(2.0) * inverseErf(2 * p - 1);
            v[std::size_t(i)] = float(x);
        }
    }
    // Winitzki's approximation of erf^-1, refined by Newton steps.
    static double inverseErf(double y) {
        double x = 0;
        const double a = 0.147, l = std::log(1 - y * y), t = 2 / (kPi * a) + l / 2;
        x = std::copysign(std::sqrt(std::sqrt(t * t - l / a) - t), y);
        for (int it = 0; it < 4; ++it) x -= (std::erf(x) - y) / (2 / std::sqrt(kPi) * std::exp(-x * x));
        return x;
    }
};
const NormalTable& normalTable() {
    static const NormalTable t;
    return t;
}

// ------------------------------------------------------------------------------ lens

// For every output (distorted) pixel, the ideal (pinhole) pixel it sees, as coordinates into a
// canvas that covers all of them: canvas pixel (0, 0) is ideal pixel (u0, v0).
struct Lens {
    geometry::Intrinsics k;
    int u0 = 0, v0 = 0, canvasWidth = 0, canvasHeight = 0;
    cv::Mat mapX, mapY;  // CV_32F, output size
};

bool sameIntrinsics(const geometry::Intrinsics& a, const geometry::Intrinsics& b) {
    return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx &&
           a.cy == b.cy && a.k1 == b.k1 && a.k2 == b.k2 && a.p1 == b.p1 && a.p2 == b.p2 && a.k3 == b.k3;
}

std::shared_ptr<const Lens> computeLens(const geometry::Intrinsics& k) {
    auto lens = std::make_shared<Lens>();
    lens->k = k;
    lens->mapX.create(k.height, k.width, CV_32F);
    lens->mapY.create(k.height, k.width, CV_32F);
    const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    const cv::Vec<double, 5> D(k.k1, k.k2, k.p1, k.p2, k.k3);
    constexpr int kRows = 32;
    const int chunks = (k.height + kRows - 1) / kRows;
    parallelFor(chunks, [&](int c) {
        const int r0 = c * kRows, r1 = std::min(k.height, r0 + kRows);
        cv::Mat src(1, (r1 - r0) * k.width, CV_64FC2), dst;
        auto* p = src.ptr<cv::Vec2d>();
        for (int v = r0; v < r1; ++v)
            for (int u = 0; u < k.width; ++u) *p++ = cv::Vec2d(u, v);
        if (k.hasDistortion())
            cv::undistortPoints(src, dst, K, D, cv::noArray(), K,
                                cv::TermCriteria(cv::TermCriteria::COUNT, 8, 0));  // < 1e-8 px
        else
            dst = src;
        const auto* q = dst.ptr<cv::Vec2d>();
        for (int v = r0; v < r1; ++v) {
            float* mx = lens->mapX.ptr<float>(v);
            float* my = lens->mapY.ptr<float>(v);
            for (int u = 0; u < k.width; ++u, ++q) {
                mx[u] = float((*q)[0]);
                my[u] = float((*q)[1]);
            }
        }
    });
    double minX, maxX, minY, maxY;
    cv::minMaxLoc(lens->mapX, &minX, &maxX);
    cv::minMaxLoc(lens->mapY, &minY, &maxY);
    lens->u0 = int(std::floor(minX)) - 3;
    lens->v0 = int(std::floor(minY)) - 3;
    lens->canvasWidth = int(std::ceil(maxX)) + 4 - lens->u0;
    lens->canvasHeight = int(std::ceil(maxY)) + 4 - lens->v0;
    lens->mapX -= lens->u0;
    lens->mapY -= lens->v0;
    return lens;
}

// The same camera is used for all photos of a session: keep the last lens.
std::shared_ptr<const Lens> lensFor(const geometry::Intrinsics& k) {
    static std::mutex mutex;
    static std::shared_ptr<const Lens> last;
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (last && sameIntrinsics(last->k, k)) return last;
    }
    auto lens = computeLens(k);
    std::lock_guard<std::mutex> lock(mutex);
    last = lens;
    return lens;
}

// ------------------------------------------------------------------------------ scene

enum class Material : std::uint8_t { Skin, Bed, Cap, Card, Drape, Board, Table };

struct Scene {
    geometry::TriangleMesh mesh;     // world mm, normals per vertex
    std::vector<Vector2f> uv;        // per vertex: texture coordinates in mm
    std::vector<Material> material;  // per triangle
    const WoundPhantom* phantom = nullptr;
    const MarkerGeometry* card = nullptr;
    const ChessboardTarget* board = nullptr;
    Vector3f skin = linear(210, 158, 122);
    Vector3f chartX = Vector3f::UnitX(), chartY = Vector3f::UnitZ();
    std::uint32_t seed = 0;

    template <class UvOf>
    void add(const geometry::TriangleMesh& part, Material m, UvOf uvOf) {
        const int base = int(mesh.vertices_mm.size());
        for (std::size_t i = 0; i < part.vertices_mm.size(); ++i) {
            mesh.vertices_mm.push_back(part.vertices_mm[i]);
            mesh.normals.push_back(part.normals.empty() ? Vector3f::UnitY() : part.normals[i]);
            uv.push_back(uvOf(i));
        }
        for (const auto& t : part.triangles) {
            mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
            material.push_back(m);
        }
    }
};

// A horizontal plane at height y, [-half, half]^2 in x and z, cells of `cell` mm (small cells:
// the rasterizer drops triangles that reach behind the camera).
geometry::TriangleMesh planeMesh(double y, double half, double cell) {
    geometry::TriangleMesh m;
    const int n = int(std::ceil(2 * half / cell));
    for (int k = 0; k <= n; ++k)
        for (int i = 0; i <= n; ++i) {
            m.vertices_mm.emplace_back(float(-half + 2 * half * i / n), float(y), float(-half + 2 * half * k / n));
            m.normals.push_back(Vector3f::UnitY());
        }
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i) {
            const int a = k * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            m.triangles.emplace_back(a, c, b);  // (x, z) -> normal +Y
            m.triangles.emplace_back(b, c, d);
        }
    return m;
}

Scene woundScene(const WoundPhantom& ph) {
    Scene s;
    s.phantom = &ph;
    s.card = &ph.marker();
    s.skin = linear(ph.skinToneRgb());
    s.seed = ph.tissueFields().textureSeed;
    s.chartX = ph.chartAxisX().cast<float>();
    s.chartY = ph.chartAxisY().cast<float>();
    s.add(ph.skinMesh(), Material::Skin, [&](std::size_t i) { return ph.skinChart()[i]; });
    s.add(ph.bedMesh(), Material::Bed, [&](std::size_t i) { return ph.bedChart()[i]; });
    const auto& caps = ph.capMesh();
    s.add(caps, Material::Cap, [&](std::size_t i) {
        return Vector2f(caps.vertices_mm[i].x(), caps.vertices_mm[i].y());
    });
    const auto& card = ph.cardMesh();
    const MarkerGeometry& mk = ph.marker();
    s.add(card, Material::Card, [&](std::size_t i) {
        const Vector3d d = card.vertices_mm[i].cast<double>() - mk.centre_mm;
        return Vector2f(float(d.dot(mk.axisS)), float(d.dot(mk.axisT)));
    });
    const auto drape = planeMesh(ph.drapeY_mm(), 600, 40);
    s.add(drape, Material::Drape, [&](std::size_t i) {
        return Vector2f(drape.vertices_mm[i].x(), drape.vertices_mm[i].z());
    });
    return s;
}

Scene chessboardScene(const ChessboardTarget& target, std::uint32_t seed) {
    Scene s;
    s.board = &target;
    s.seed = seed;
    geometry::TriangleMesh paper;
    for (const auto& p : target.paperCorners()) {
        paper.vertices_mm.push_back(p.cast<float>());
        paper.normals.push_back(Vector3f::UnitY());
    }
    paper.triangles = {Eigen::Vector3i(0, 3, 1), Eigen::Vector3i(1, 3, 2)};
    s.add(paper, Material::Board, [&](std::size_t i) {
        return Vector2f(paper.vertices_mm[i].x(), paper.vertices_mm[i].z());
    });
    const auto table = planeMesh(-0.5, 1500, 60);
    s.add(table, Material::Table, [&](std::size_t i) {
        return Vector2f(table.vertices_mm[i].x(), table.vertices_mm[i].z());
    });
    return s;
}

// ------------------------------------------------------------------------------ shading

struct Surface {
    Vector3f albedo = Vector3f::Constant(0.5f);  // linear
    float ks = 0.03f;                            // Blinn-Phong specular
    int shininessLog2 = 4;                       // exponent 2^4 = 16
    Vector3f bump = Vector3f::Zero();            // world-space normal perturbation
    float occlusion = 1;                         // share of the room light that arrives
    float inkShare = -1;                         // printed planes: share of the pixel inked
    std::uint8_t label = 0;                      // Tissue of bed pixels
};

float soft(float field, float threshold, float width) {
    if (threshold >= 1e30f) return 0;
    if (threshold <= -1e30f) return 1;
    return noise::smoothstep(threshold - width, threshold + width, field);
}

void shadeSkin(const Scene& s, Vector2f uv, float fp, Surface& out) {
    const float x = uv.x(), y = uv.y(), cut = 2 * fp;
    const std::uint32_t seed = s.seed;
    // Mottling at two scales, pores, and the fine furrows of the skin's surface.
    const float m = noise::fbm(x, y, 14, 4, seed + 11, cut);
    const float m2 = noise::fbm(x, y, 3.5f, 3, seed + 12, cut);
    Vector3f a = s.skin.cwiseProduct(Vector3f(1 + 0.18f * m + 0.06f * m2, 1 + 0.12f * m - 0.05f * m2,
                                              1 + 0.10f * m - 0.03f * m2));
    if (0.45f >= cut) a *= 1 + 0.05f * noise::fbm(x, y, 0.45f, 2, seed + 13, cut);
    if (0.35f >= cut) {
        const float f1 = noise::cellular(x / 0.35f, y / 0.35f, seed + 15);
        a *= 1 - 0.12f * noise::smoothstep(0.25f, 0.08f, f1);
    }
    if (0.8f >= cut) {
        const float warp = 0.6f * noise::gradient(0.3f * x, 0.3f * y, seed + 17);
        const float ridge = std::abs(noise::gradient(x / 1.6f + warp, y / 1.6f - warp, seed + 16));
        a *= 1 - 0.07f * noise::smoothstep(0.10f, 0.0f, ridge);
    }
    if (s.phantom && std::abs(x) < 90 && std::abs(y) < 90) {
        // Peri-wound skin: erythema fading over ~6 mm, patchy haemosiderin staining (brown)
        // over ~15 mm, and a pale rim at the edge.
        const double rho = std::hypot(double(x), double(y));
        const float dist = std::max(0.f, float(rho - s.phantom->outlineRadius(std::atan2(double(y), double(x)))));
        const float e = std::exp(-dist / 6.f) * (0.7f + 0.3f * noise::fbm(x, y, 3, 2, seed + 14, cut));
        a = mix(a, a.cwiseProduct(Vector3f(1.05f, 0.55f, 0.52f)), 0.6f * std::clamp(e, 0.f, 1.f));
        const float h = std::exp(-dist / 15.f) * noise::smoothstep(-0.1f, 0.4f, noise::fbm(x, y, 9, 3, seed + 18, cut));
        a = mix(a, a.cwiseProduct(Vector3f(0.72f, 0.52f, 0.42f)), 0.55f * h);
        const Vector3f rim = (s.skin.cwiseProduct(Vector3f(1.5f, 1.25f, 1.25f)) + 0.25f * palette().rim).cwiseMin(1.f);
        a = mix(a, rim, 0.35f * std::exp(-dist / 0.7f));
    }
    out.albedo = a;
    out.ks = 0.05f;
    out.shininessLog2 = 4;
}

void shadeBed(const Scene& s, Vector2f uv, float fp, Surface& out) {
    const WoundPhantom& ph = *s.phantom;
    const auto& F = ph.tissueFields();
    const double x = uv.x(), y = uv.y();
    const double q = std::min(ph.relativeRadius(x, y), 0.999999);
    const float fm = ph.macerationField(x, y, q), fn = ph.necrosisField(x, y, q), fs = ph.sloughField(x, y, q);
    // The label follows WoundPhantom::tissueAt exactly (q clamped: bed pixels are all wound).
    Tissue t = Tissue::Granulation;
    if (fm > F.macerationThreshold) t = Tissue::Maceration;
    else if (fn > F.necrosisThreshold) t = Tissue::Necrosis;
    else if (fs > F.sloughThreshold) t = Tissue::Slough;
    out.label = std::uint8_t(t);
    const float wm = soft(fm, F.macerationThreshold, 0.006f);
    const float wn = soft(fn, F.necrosisThreshold, 0.02f);
    const float ws = soft(fs, F.sloughThreshold, 0.03f);

    const float xf = float(x), yf = float(y), cut = 2 * fp;
    const std::uint32_t seed = s.seed;
    // Granulation: beefy red, finely granular (cellular noise, also bump-mapped), patches of
    // darker and pinker tissue.
    const float cell = 0.5f;
    auto granuleHeight = [&](float gx, float gy) {
        const float f1 = noise::cellular(gx / cell, gy / cell, seed + 21);
        return 0.08f * std::max(0.f, 1 - f1 * f1);  // mm
    };
    const float hG = cell >= cut ? granuleHeight(xf, yf) : 0.04f;
    const Palette& pal = palette();
    Vector3f gran = mix(pal.granulationDark, pal.granulationBright, 0.3f + 0.5f * hG / 0.08f);
    const float patch = noise::fbm(xf, yf, 5, 3, seed + 26, cut);
    gran = gran.cwiseProduct(Vector3f(1 + 0.15f * patch, 1 + 0.35f * patch, 1 + 0.3f * patch));
    // Slough: yellow fibrin, stringy.
    const float fibre = noise::fbm(0.5f * xf + 0.3f * yf, 2.2f * yf - 0.4f * xf, 1.5f, 3, seed + 22, cut);
    Vector3f slough = pal.slough * (0.85f + 0.3f * fibre);
    slough = mix(slough, pal.sloughDeep, 0.5f * std::max(0.f, noise::fbm(xf, yf, 4, 2, seed + 27, cut)));
    // Necrosis: black-brown eschar, leathery, with cracks.
    Vector3f necrosis = pal.necrosis * (0.7f + 0.5f * noise::fbm(xf, yf, 1.5f, 3, seed + 23, cut));
    const float crack = noise::smoothstep(0.06f, 0.f, std::abs(noise::fbm(xf, yf, 4, 2, seed + 24, cut)));
    necrosis *= 1 - 0.55f * crack;
    // Maceration: white, soggy.
    const Vector3f macer = pal.maceration * (0.9f + 0.1f * noise::fbm(xf, yf, 2, 3, seed + 25, cut));

    Vector3f a = gran;
    a = mix(a, slough, ws);
    a = mix(a, necrosis, wn);
    a = mix(a, macer, wm);
    out.albedo = a;
    // Wet tissue: sharp highlights (on the granules' tops), dry eschar duller.
    float ks = 0.14f;
    ks += ws * (0.08f - ks);
    ks += wn * (0.04f - ks);
    ks += wm * (0.10f - ks);
    out.ks = ks;
    out.shininessLog2 = 7;
    // Less room light reaches the bottom of the crater; moist tissue there looks darker too.
    const float depthShare = float(ph.depthAt(x, y) / ph.options().woundDepthMm);
    out.occlusion = 1 - 0.55f * depthShare;
    out.albedo *= 1 - 0.12f * depthShare;
    const float granuleShare = (1 - ws) * (1 - wn) * (1 - wm);
    if (granuleShare > 0.01f && cell >= cut) {
        const float e = 0.03f;
        const float dx = (granuleHeight(xf + e, yf) - granuleHeight(xf - e, yf)) / (2 * e);
        const float dy = (granuleHeight(xf, yf + e) - granuleHeight(xf, yf - e)) / (2 * e);
        out.bump = granuleShare * (dx * s.chartX + dy * s.chartY);
    }
}

// Share of the pixel covered by ink (0 paper, 1 ink).
float inkCoverage(const Scene& s, Material m, const Vector3f& eye, const Eigen::Matrix3f& R, float fx, float fy,
                  float cx, float cy, int u, int v, Vector2f uvCentre) {
    // Printed planes: 4 x 4 rays per pixel intersected with the exact plane (anti-aliased ink).
    Vector3f origin, axisA, axisB, normal;
    if (m == Material::Card) {
        origin = s.card->centre_mm.cast<float>();
        axisA = s.card->axisS.cast<float>();
        axisB = s.card->axisT.cast<float>();
        normal = s.card->normal.cast<float>();
    } else {
        origin = Vector3f::Zero();
        axisA = Vector3f::UnitX();
        axisB = Vector3f::UnitZ();
        normal = Vector3f::UnitY();
    }
    const float reach = (origin - eye).dot(normal);
    auto inkAt = [&](float du, float dv) {
        const Vector3f dc((float(u) + du - cx) / fx, (float(v) + dv - cy) / fy, 1.f);
        const Vector3f dw = R * dc;
        const float den = dw.dot(normal);
        Vector2f st = uvCentre;
        if (std::abs(den) > 1e-9f) {
            const Vector3f p = eye + (reach / den) * dw - origin;
            st = Vector2f(p.dot(axisA), p.dot(axisB));
        }
        return m == Material::Card ? s.card->isBlackAt(st.x(), st.y()) : s.board->isBlackAt(st.x(), st.y());
    };
    // The four corner samples first: where they agree the pixel is (almost surely) uniform.
    const int corners = int(inkAt(-0.5f, -0.5f)) + int(inkAt(0.5f, -0.5f)) + int(inkAt(-0.5f, 0.5f)) +
                        int(inkAt(0.5f, 0.5f));
    int black = 0, samples = 0;
    if (corners == 0 || corners == 4) {
        black = corners;
        samples = 4;
    } else {
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                black += inkAt((float(i) + 0.5f) / 4 - 0.5f, (float(j) + 0.5f) / 4 - 0.5f) ? 1 : 0;
                ++samples;
            }
    }
    return float(black) / float(samples);
}

struct View {
    geometry::Camera camera;  // ideal pinhole of the whole canvas
    Vector3f eye, flash;
    Eigen::Matrix3f R;        // world from camera
    float exposureDistance = 220;
    float vignetteScale = 0;  // 1 / r^2 at the image corner
};

// Renders the canvas (sRGB-encoded RGB 0-255, CV_32FC3) and per-pixel labels (CV_8UC1); the
// shading is computed in linear light.
void renderCanvas(const Scene& s, const View& view, const Lens& lens, cv::Mat& rgb, cv::Mat& labels) {
    rgb.create(lens.canvasHeight, lens.canvasWidth, CV_32FC3);
    labels.create(lens.canvasHeight, lens.canvasWidth, CV_8UC1);
    // Tiles of 256 x 256 px, each rasterized with only the triangles whose projected bounding
    // box meets it (in the scene's order, so depth ties resolve as for the whole mesh).
    constexpr int kTile = 256;
    const int tilesX = (lens.canvasWidth + kTile - 1) / kTile, tilesY = (lens.canvasHeight + kTile - 1) / kTile;
    const Vector3f background = palette().background;
    const SrgbTable& srgb = srgbTable();
    const geometry::Intrinsics& K = view.camera.intrinsics;
    std::vector<std::vector<int>> bins(std::size_t(tilesX) * std::size_t(tilesY));
    {
        const Eigen::Isometry3f T_camera_world = view.camera.T_world_camera.inverse().cast<float>();
        const float fx = float(K.fx), fy = float(K.fy), cx = float(K.cx - lens.u0), cy = float(K.cy - lens.v0);
        std::vector<Vector3f> px(s.mesh.vertices_mm.size());
        for (std::size_t i = 0; i < px.size(); ++i) {
            const Vector3f pc = T_camera_world * s.mesh.vertices_mm[i];
            px[i] = Vector3f(fx * pc.x() / pc.z() + cx, fy * pc.y() / pc.z() + cy, pc.z());
        }
        for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t) {
            const auto& tri = s.mesh.triangles[t];
            const Vector3f &a = px[tri[0]], &b = px[tri[1]], &c = px[tri[2]];
            if (a.z() < 1 || b.z() < 1 || c.z() < 1) continue;  // the rasterizer skips these too
            const float minX = std::min({a.x(), b.x(), c.x()}), maxX = std::max({a.x(), b.x(), c.x()});
            const float minY = std::min({a.y(), b.y(), c.y()}), maxY = std::max({a.y(), b.y(), c.y()});
            if (maxX < -1 || maxY < -1 || minX > float(lens.canvasWidth) || minY > float(lens.canvasHeight))
                continue;
            const int u0 = std::max(0, int(std::max(minX, 0.f)) / kTile);
            const int u1 = std::min(tilesX - 1, int(std::min(maxX + 1, float(lens.canvasWidth))) / kTile);
            const int v0 = std::max(0, int(std::max(minY, 0.f)) / kTile);
            const int v1 = std::min(tilesY - 1, int(std::min(maxY + 1, float(lens.canvasHeight))) / kTile);
            for (int tv = v0; tv <= v1; ++tv)
                for (int tu = u0; tu <= u1; ++tu) bins[std::size_t(tv * tilesX + tu)].push_back(int(t));
        }
    }
    parallelFor(tilesX * tilesY, [&](int tile) {
        const int tu = (tile % tilesX) * kTile, tv = (tile / tilesX) * kTile;
        geometry::Camera cam = view.camera;
        cam.intrinsics.width = std::min(kTile, lens.canvasWidth - tu);
        cam.intrinsics.height = std::min(kTile, lens.canvasHeight - tv);
        cam.intrinsics.cx = K.cx - lens.u0 - tu;
        cam.intrinsics.cy = K.cy - lens.v0 - tv;
        const std::vector<int>& bin = bins[std::size_t(tile)];
        geometry::TriangleMesh part;
        part.vertices_mm.reserve(bin.size() * 3);
        part.triangles.reserve(bin.size());
        for (std::size_t k = 0; k < bin.size(); ++k) {
            const auto& tri = s.mesh.triangles[std::size_t(bin[k])];
            for (int j = 0; j < 3; ++j) part.vertices_mm.push_back(s.mesh.vertices_mm[tri[j]]);
            part.triangles.emplace_back(int(3 * k), int(3 * k + 1), int(3 * k + 2));
        }
        render::RasterFrame f = render::rasterize(part, cam);
        for (auto& t : f.triangle)
            if (t >= 0) t = bin[std::size_t(t)];
        const float fx = float(K.fx), fy = float(K.fy);
        const float cx = float(cam.intrinsics.cx), cy = float(cam.intrinsics.cy);
        for (int v = 0; v < f.height; ++v) {
            auto* out = rgb.ptr<cv::Vec3f>(tv + v) + tu;
            auto* lab = labels.ptr<std::uint8_t>(tv + v) + tu;
            for (int u = 0; u < f.width; ++u) {
                const std::size_t i = f.index(u, v);
                const int t = f.triangle[i];
                Vector3f c = background, ink = Vector3f::Zero();
                float inkShare = -1;
                lab[u] = 0;
                if (t >= 0) {
                    const auto& tri = s.mesh.triangles[std::size_t(t)];
                    const float w1 = f.bary[i].x(), w2 = f.bary[i].y(), w0 = 1 - w1 - w2;
                    const Vector3f p = w0 * s.mesh.vertices_mm[tri[0]] + w1 * s.mesh.vertices_mm[tri[1]] +
                                       w2 * s.mesh.vertices_mm[tri[2]];
                    const Vector2f uv = w0 * s.uv[tri[0]] + w1 * s.uv[tri[1]] + w2 * s.uv[tri[2]];
                    Vector3f n = (w0 * s.mesh.normals[tri[0]] + w1 * s.mesh.normals[tri[1]] +
                                  w2 * s.mesh.normals[tri[2]]).normalized();
                    const Vector3f toEye = (view.eye - p).normalized();
                    if (n.dot(toEye) < 0) n = -n;
                    const float fp = f.depth_mm[i] / fx;  // mm per pixel
                    Surface sf;
                    const Material m = s.material[std::size_t(t)];
                    switch (m) {
                        case Material::Skin: shadeSkin(s, uv, fp, sf); break;
                        case Material::Bed: shadeBed(s, uv, fp, sf); break;
                        case Material::Cap:
                            sf.albedo = palette().cap *
                                        (0.9f + 0.1f * noise::fbm(uv.x(), uv.y(), 1.2f, 3, s.seed + 31, 2 * fp));
                            break;
                        case Material::Drape:
                            sf.albedo = palette().drape *
                                        (0.86f + 0.1f * noise::fbm(uv.x(), uv.y(), 70, 2, s.seed + 32, 2 * fp) +
                                         0.06f * noise::fbm(uv.x(), uv.y(), 0.9f, 1, s.seed + 33, 2 * fp));
                            sf.ks = 0.02f;
                            break;
                        case Material::Table:
                            sf.albedo = palette().table *
                                        (0.88f + 0.12f * noise::fbm(0.15f * uv.x(), 2.5f * uv.y(), 3, 3, s.seed + 34, 2 * fp));
                            break;
                        case Material::Card:
                        case Material::Board:
                            sf.inkShare = inkCoverage(s, m, view.eye, view.R, fx, fy, cx, cy, u, v, uv);
                            sf.albedo = m == Material::Card ? palette().card : palette().board;
                            if (sf.inkShare >= 1) sf.albedo = palette().ink;
                            sf.ks = 0.03f;
                            break;
                    }
                    if (sf.label) lab[u] = sf.label;
                    if (!sf.bump.isZero()) n = (n - sf.bump + sf.bump.dot(n) * n).normalized();
                    // Flash beside the lens, ambient room light, a ceiling light from +Y.
                    Vector3f l = view.flash - p;
                    const float dist = l.norm();
                    l /= dist;
                    const float r = view.exposureDistance / dist;
                    const float flash = 0.75f * r * r;
                    const float ambient = (0.10f + 0.15f * (0.5f + 0.5f * n.y())) * sf.occlusion;
                    const float ndl = std::max(0.f, n.dot(l));
                    const Vector3f hv = (l + toEye).normalized();
                    const float nh = n.dot(hv);  // below 0.8 the highlight is negligible
                    float spec = 0;
                    if (ndl > 0 && nh > 0.8f) {
                        spec = nh;
                        for (int k = 0; k < sf.shininessLog2; ++k) spec *= spec;  // nh^(2^k)
                        spec *= sf.ks * flash;
                    }
                    c = sf.albedo * (ambient + flash * ndl) + Vector3f::Constant(spec);
                    if (sf.inkShare > 0 && sf.inkShare < 1)
                        ink = palette().ink * (ambient + flash * ndl) + Vector3f::Constant(spec);
                    inkShare = sf.inkShare;
                }
                // Lens vignetting (ideal pixel position), then the sRGB encoding. A partly inked
                // pixel mixes paper and ink in the encoded values (see develop()).
                const float xn = (float(u) - cx) / fx, yn = (float(v) - cy) / fy;
                const float vignette = 1 - 0.25f * (xn * xn + yn * yn) * view.vignetteScale;
                cv::Vec3f e(srgb(vignette * c.x()), srgb(vignette * c.y()), srgb(vignette * c.z()));
                if (inkShare > 0 && inkShare < 1)
                    for (int k = 0; k < 3; ++k) e[k] += inkShare * (srgb(vignette * ink[k]) - e[k]);
                out[u] = e;
            }
        }
    });
}

// Blur, distort and add sensor noise: the canvas (sRGB, 0-255) becomes the phone's 8-bit photo.
// The optical blur and the resampling act on the display-encoded image, as after the phone's
// processing: blurring linear light before the sRGB curve would erode dark print by about
// 0.45 px per edge (a 20 mm marker would look 1 px smaller: a scale bias).
io::RgbImage develop(cv::Mat& canvas, const Lens& lens, double blurSigmaPx, double readNoiseDn, std::uint64_t seed) {
    if (blurSigmaPx > 0) cv::GaussianBlur(canvas, canvas, cv::Size(0, 0), blurSigmaPx, blurSigmaPx, cv::BORDER_REPLICATE);
    cv::Mat distorted;
    cv::remap(canvas, distorted, lens.mapX, lens.mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    canvas.release();
    io::RgbImage img;
    img.width = lens.k.width;
    img.height = lens.k.height;
    img.channels = 3;
    img.pixels.resize(std::size_t(img.width) * std::size_t(img.height) * 3);
    const float read2 = float(readNoiseDn * readNoiseDn);
    parallelFor(img.height, [&](int v) {
        std::mt19937_64 gen(noise::subSeed(seed, std::uint64_t(v)));
        const float* table = normalTable().v.data();
        std::uint64_t bits = 0;
        int left = 0;
        auto normal = [&] {
            if (left == 0) {
                bits = gen();
                left = 4;
            }
            const float z = table[bits & 0xffffu];
            bits >>= 16;
            --left;
            return z;
        };
        const auto* in = distorted.ptr<cv::Vec3f>(v);
        std::uint8_t* out = img.pixels.data() + std::size_t(v) * std::size_t(img.width) * 3;
        for (int u = 0; u < img.width; ++u)
            for (int ch = 0; ch < 3; ++ch) {
                const float s = in[u][ch];
                const float sigma = std::sqrt(read2 + 0.02f * s);
                const float value = s + sigma * normal();
                out[std::size_t(u) * 3 + std::size_t(ch)] = std::uint8_t(std::clamp(value, 0.f, 255.f) + 0.5f);
            }
    });
    return img;
}

View makeView(const geometry::Camera& camera, const Vector3d& target) {
    View view;
    view.camera = camera;
    view.camera.intrinsics.k1 = view.camera.intrinsics.k2 = view.camera.intrinsics.k3 = 0;
    view.camera.intrinsics.p1 = view.camera.intrinsics.p2 = 0;
    view.eye = camera.T_world_camera.translation().cast<float>();
    view.R = camera.T_world_camera.linear().cast<float>();
    view.flash = (camera.T_world_camera * Vector3d(12, 0, 0)).cast<float>();
    view.exposureDistance = float((target - camera.T_world_camera.translation()).norm());
    const geometry::Intrinsics& k = camera.intrinsics;
    const double xc = 0.5 * k.width / k.fx, yc = 0.5 * k.height / k.fy;
    view.vignetteScale = float(1 / (xc * xc + yc * yc));
    return view;
}

// Camera with optical axis along `forward`, image right close to `right`, at `eye`.
Eigen::Isometry3d poseFrom(const Vector3d& eye, const Vector3d& forward, const Vector3d& right) {
    const Vector3d z = forward.normalized();
    const Vector3d x = (right - right.dot(z) * z).normalized();
    const Vector3d y = z.cross(x);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = x;
    T.linear().col(1) = y;
    T.linear().col(2) = z;
    T.translation() = eye;
    return T;
}

bool inFrame(const geometry::Camera& cam, const Vector3d& p, double marginFraction) {
    const auto px = cam.projectWorld(p);
    if (!px) return false;
    const auto& k = cam.intrinsics;
    const double mu = marginFraction * k.width, mv = marginFraction * k.height;
    return px->x() >= mu && px->x() <= k.width - 1 - mu && px->y() >= mv && px->y() <= k.height - 1 - mv;
}

}  // namespace

// ------------------------------------------------------------------------------ public API

geometry::Camera phoneCamera(const WoundSimOptions& o) {
    geometry::Camera cam;
    cam.name = QStringLiteral("phone");
    cam.serial = QStringLiteral("sim-phone-1");
    geometry::Intrinsics& k = cam.intrinsics;
    k.width = o.imageWidthPx;
    k.height = o.imageHeightPx;
    k.fx = k.fy = o.focalPx;
    k.cx = 0.5 * (k.width - 1) + 0.0015 * k.width;
    k.cy = 0.5 * (k.height - 1) - 0.001 * k.height;
    k.k1 = o.k1;
    k.k2 = o.k2;
    return cam;
}

std::vector<geometry::Camera> woundPhotoCameras(const WoundPhantom& ph, std::uint64_t seed, int count) {
    const WoundSimOptions& o = ph.options();
    std::mt19937_64 rng(noise::subSeed(seed, 100));
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const Vector3d c = ph.woundCentre(), n = ph.woundNormal();
    const Vector3d tx = ph.chartAxisX(), ty = ph.chartAxisY();
    const double beta = uni(0, 2 * kPi);
    const Vector3d axis = n.cross(std::cos(beta) * tx + std::sin(beta) * ty).normalized();
    const Vector3d across = n.cross(axis).normalized();  // photos 3+: tilted about this instead
    const double common = uni(-2, 2), roll = uni(-4, 4);
    const double deg = kPi / 180;
    std::vector<geometry::Camera> cams(std::size_t(std::max(2, count)));
    for (int i = 0; i < int(cams.size()); ++i) {
        // Photos 1-2 draw from `rng` exactly as before (the two-photo captures are unchanged);
        // further photos draw from their own stream.
        std::mt19937_64 extra(noise::subSeed(seed, 110 + i));
        if (i >= 2) std::swap(rng, extra);
        Vector3d view;
        if (i < 2) {
            view = Eigen::AngleAxisd((common + (i == 0 ? -0.5 : 0.5) * o.photoAngleDeg) * deg, axis) * n;
        } else {  // 3rd +1/2, 4th -1/2, 5th +1, 6th -1 times photo_angle_deg across the pair's axis
            const double k = 0.5 * double((i - 2) / 2 + 1) * ((i % 2) ? -1 : 1);
            view = Eigen::AngleAxisd(common * deg, axis) * (Eigen::AngleAxisd(k * o.photoAngleDeg * deg, across) * n);
        }
        const double dist = std::clamp(o.photoDistanceMm * (1 + uni(-0.06, 0.06)), 150.0, 300.0);
        const Vector3d aim = c + uni(-4, 4) * tx + uni(-4, 4) * ty;
        const Vector3d eye = aim + dist * view;
        const Vector3d right = Eigen::AngleAxisd((roll + uni(-1, 1)) * deg, -view) * ty;
        if (i >= 2) std::swap(rng, extra);
        geometry::Camera& cam = cams[std::size_t(i)];
        cam = phoneCamera(o);
        cam.name = QStringLiteral("photo_%1").arg(i + 1);
        cam.T_world_camera = poseFrom(eye, -view, right);
        for (const auto& p : ph.outlineWorld())
            if (!inFrame(cam, p, 0.03))
                throw Error(QStringLiteral("simulated wound photo %1: the wound leaves the frame; "
                                           "increase photo_distance_mm or focal_px")
                                .arg(i + 1));
        for (const auto& p : ph.marker().corners_mm)
            if (!inFrame(cam, p, 0.03))
                throw Error(QStringLiteral("simulated wound photo %1: the marker leaves the frame; "
                                           "increase photo_distance_mm or reduce marker_gap_mm")
                                .arg(i + 1));
    }
    return cams;
}

std::array<geometry::Camera, 2> woundPhotoCameras(const WoundPhantom& ph, std::uint64_t seed) {
    const auto cams = woundPhotoCameras(ph, seed, 2);
    return {cams[0], cams[1]};
}

WoundPhoto renderWoundPhoto(const WoundPhantom& ph, const geometry::Camera& camera, std::uint64_t noiseSeed) {
    const auto start = Clock::now();
    const WoundSimOptions& o = ph.options();
    const auto lens = lensFor(camera.intrinsics);
    const Scene scene = woundScene(ph);
    const View view = makeView(camera, ph.woundCentre());
    cv::Mat canvas, labels;
    renderCanvas(scene, view, *lens, canvas, labels);
    cv::Mat labelsDistorted;
    cv::remap(labels, labelsDistorted, lens->mapX, lens->mapY, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    labels.release();
    WoundPhoto photo;
    photo.camera = camera;
    photo.rgb = develop(canvas, *lens, o.blurSigmaPx, o.noiseSigmaDn, noiseSeed);
    photo.tissueLabels.width = photo.outlineMask.width = camera.intrinsics.width;
    photo.tissueLabels.height = photo.outlineMask.height = camera.intrinsics.height;
    photo.tissueLabels.channels = photo.outlineMask.channels = 1;
    const std::size_t n = std::size_t(camera.intrinsics.width) * std::size_t(camera.intrinsics.height);
    photo.tissueLabels.pixels.assign(labelsDistorted.datastart, labelsDistorted.datastart + n);
    photo.outlineMask.pixels.resize(n);
    for (std::size_t i = 0; i < n; ++i) photo.outlineMask.pixels[i] = photo.tissueLabels.pixels[i] ? 255 : 0;
    photo.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return photo;
}

Eigen::Vector3d ChessboardTarget::corner(int c, int r) const {
    const double w = (innerColumns + 1) * square_mm, h = (innerRows + 1) * square_mm;
    return {-0.5 * w + square_mm * (c + 1), 0, -0.5 * h + square_mm * (r + 1)};
}

std::array<Eigen::Vector3d, 4> ChessboardTarget::paperCorners() const {
    const double w = 0.5 * (innerColumns + 1) * square_mm + margin_mm;
    const double h = 0.5 * (innerRows + 1) * square_mm + margin_mm;
    return {Vector3d(-w, 0, -h), Vector3d(w, 0, -h), Vector3d(w, 0, h), Vector3d(-w, 0, h)};
}

bool ChessboardTarget::isBlackAt(double x, double z) const {
    const double w = 0.5 * (innerColumns + 1) * square_mm, h = 0.5 * (innerRows + 1) * square_mm;
    if (x < -w || x > w || z < -h || z > h) return false;
    const int col = std::clamp(int(std::floor((x + w) / square_mm)), 0, innerColumns);
    const int row = std::clamp(int(std::floor((z + h) / square_mm)), 0, innerRows);
    return (col + row) % 2 == 0;
}

std::vector<geometry::Camera> chessboardCameras(const WoundSimOptions& o, std::uint64_t seed) {
    std::mt19937_64 rng(noise::subSeed(seed, 200));
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const ChessboardTarget target;
    const geometry::Camera phone = phoneCamera(o);
    const auto& k = phone.intrinsics;
    const double deg = kPi / 180;
    std::vector<geometry::Camera> cams;
    for (int attempt = 0; int(cams.size()) < o.chessboardPhotos; ++attempt) {
        if (attempt > 1000 * o.chessboardPhotos)
            throw Error(QStringLiteral("simulated calibration: could not place the chessboard in "
                                       "the frame; check focal_px and the image size"));
        const double tilt = uni(0, 40) * deg, azimuth = uni(0, 2 * kPi), dist = uni(200, 320);
        const Vector3d view(std::sin(tilt) * std::cos(azimuth), std::cos(tilt), std::sin(tilt) * std::sin(azimuth));
        const Vector3d eye = dist * view;
        const Vector3d forward = -view;
        const Vector3d right0 = (Vector3d::UnitX() - Vector3d::UnitX().dot(forward) * forward).normalized();
        const Vector3d right = Eigen::AngleAxisd(uni(-kPi, kPi), forward) * right0;
        Eigen::Isometry3d T = poseFrom(eye, forward, right);
        // Turn the camera about its centre so that the board's centre appears at (u*, v*).
        const double us = k.cx + uni(-0.3, 0.3) * k.width, vs = k.cy + uni(-0.3, 0.3) * k.height;
        const Vector3d wanted = Vector3d((us - k.cx) / k.fx, (vs - k.cy) / k.fy, 1).normalized();
        const Eigen::Matrix3d align = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), wanted).toRotationMatrix();
        T.linear() = T.linear() * align.transpose();
        geometry::Camera cam = phone;
        cam.name = QStringLiteral("chessboard_%1").arg(cams.size() + 1, 2, 10, QLatin1Char('0'));
        cam.T_world_camera = T;
        bool ok = true;
        for (const auto& p : target.paperCorners()) ok = ok && inFrame(cam, p, 0.02);
        if (ok) cams.push_back(cam);
    }
    return cams;
}

io::RgbImage renderChessboardPhoto(const WoundSimOptions& o, const geometry::Camera& camera, std::uint64_t noiseSeed,
                                   double* seconds) {
    const auto start = Clock::now();
    const auto lens = lensFor(camera.intrinsics);
    const ChessboardTarget target;
    const Scene scene = chessboardScene(target, std::uint32_t(noise::subSeed(noiseSeed, 1)));
    const View view = makeView(camera, Vector3d::Zero());
    cv::Mat canvas, labels;
    renderCanvas(scene, view, *lens, canvas, labels);
    io::RgbImage img = develop(canvas, *lens, o.blurSigmaPx, o.noiseSigmaDn, noiseSeed);
    if (seconds) *seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return img;
}

}  // namespace pedis::simulation::wound
