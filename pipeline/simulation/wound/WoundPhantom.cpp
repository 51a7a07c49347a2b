#include "simulation/wound/WoundPhantom.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numeric>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <random>

#include "core/Error.h"
#include "simulation/wound/Noise.h"

namespace pedis::simulation::wound {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kInf = FLT_MAX;

// Five skin tones (sRGB), light to dark (roughly Fitzpatrick II-VI).
struct SkinTone {
    const char* name;
    geometry::Rgb8 rgb;
};
constexpr SkinTone kSkinTones[] = {{"light", {232, 194, 168}},
                                   {"medium", {210, 158, 122}},
                                   {"olive", {186, 140, 98}},
                                   {"brown", {146, 98, 68}},
                                   {"dark", {92, 60, 44}}};

double triangleArea(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
    return 0.5 * (b - a).cast<double>().cross((c - a).cast<double>()).norm();
}

// Appends the triangle (a, b, c), given counter-clockwise in the chart, with the winding that is
// counter-clockwise seen from outside the leg (the chart is left-handed about the outward normal).
void addOutward(geometry::TriangleMesh& m, int a, int b, int c) { m.triangles.emplace_back(a, c, b); }

void addQuadOutward(geometry::TriangleMesh& m, int a, int b, int c, int d) {
    // Quad a-b-c-d counter-clockwise in the chart; split along the shorter diagonal.
    const auto& v = m.vertices_mm;
    if ((v[a] - v[c]).squaredNorm() <= (v[b] - v[d]).squaredNorm()) {
        addOutward(m, a, b, c);
        addOutward(m, a, c, d);
    } else {
        addOutward(m, a, b, d);
        addOutward(m, b, c, d);
    }
}

// Area-weighted vertex normals from the triangles' winding.
void computeVertexNormals(geometry::TriangleMesh& m) {
    std::vector<Eigen::Vector3d> n(m.vertices_mm.size(), Eigen::Vector3d::Zero());
    for (const auto& t : m.triangles) {
        const Eigen::Vector3d a = m.vertices_mm[t[0]].cast<double>();
        const Eigen::Vector3d fn = (m.vertices_mm[t[1]].cast<double>() - a)
                                       .cross(m.vertices_mm[t[2]].cast<double>() - a);
        for (int k = 0; k < 3; ++k) n[t[k]] += fn;
    }
    m.normals.resize(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
        const double len = n[i].norm();
        m.normals[i] = len > 0 ? Eigen::Vector3f((n[i] / len).cast<float>()) : Eigen::Vector3f::UnitY();
    }
}

// Weighted threshold T such that the samples with value > T carry `target` of the weight.
float thresholdFor(std::vector<std::pair<float, double>> samples, double target) {
    if (target <= 0 || samples.empty()) return kInf;
    std::sort(samples.begin(), samples.end(),
              [](const auto& p, const auto& q) { return p.first > q.first; });
    double total = 0;
    for (const auto& s : samples) total += s.second;
    if (target >= total) return -kInf;
    double cum = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double before = cum;
        cum += samples[i].second;
        if (cum >= target) {
            // Include sample i when that brings the share closer to the target.
            const bool include = (cum - target) <= (target - before);
            if (include)
                return i + 1 < samples.size() ? 0.5f * (samples[i].first + samples[i + 1].first)
                                              : samples[i].first - 1.0f;
            return i > 0 ? 0.5f * (samples[i - 1].first + samples[i].first) : samples[0].first;
        }
    }
    return -kInf;
}

// Four sample points per triangle (barycentric weights), used for tissue shares.
constexpr double kSample[4][3] = {{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                  {0.6, 0.2, 0.2},
                                  {0.2, 0.6, 0.2},
                                  {0.2, 0.2, 0.6}};

}  // namespace

QString tissueName(Tissue tissue) {
    switch (tissue) {
        case Tissue::Granulation: return QStringLiteral("granulation");
        case Tissue::Slough: return QStringLiteral("slough");
        case Tissue::Necrosis: return QStringLiteral("necrosis");
        case Tissue::Maceration: return QStringLiteral("maceration");
        case Tissue::None: break;
    }
    return QStringLiteral("none");
}

QString wbpTissueScore(double granulation, double /*slough*/, double necrosis) {
    if (necrosis > 0.001) return QStringLiteral("D");
    if (granulation >= 0.995) return QStringLiteral("A");
    if (granulation >= 0.5) return QStringLiteral("B");
    return QStringLiteral("C");
}

bool MarkerGeometry::isBlackAt(double s, double t) const {
    const double h = 0.5 * side_mm;
    if (s < -h || s > h || t < -h || t > h) return false;
    const int col = std::clamp(int(std::floor((s + h) / side_mm * 6)), 0, 5);
    const int row = std::clamp(int(std::floor((t + h) / side_mm * 6)), 0, 5);
    return black[std::size_t(row)][std::size_t(col)];
}

WoundPhantom::WoundPhantom(const WoundSimOptions& options, std::uint64_t seed)
    : options_(options), seed_(seed) {
    if (const QString why = options.validate(); !why.isEmpty())
        throw Error(QStringLiteral("wound phantom: %1").arg(why));
    a_ = 0.5 * options.legWidthMm;
    b_ = 0.5 * options.legDepthMm;
    length_ = options.legLengthMm;
    taper_ = options.legTaperPercent / 100.0;
    z0_ = options.woundCentreZMm();
    rho0_ = (1 - taper_ * z0_ / length_) * a_;  // |d legPoint / d theta| at theta = 0
    drapeY_ = -b_ * (1 + 0.5 * taper_) - 0.3;

    const int tone = options.skinTone == QLatin1String("seeded")
                         ? int(noise::subSeed(seed, 7) % 5)
                         : [&] {
                               for (int i = 0; i < 5; ++i)
                                   if (options.skinTone == QLatin1String(kSkinTones[i].name)) return i;
                               return 1;
                           }();
    skinToneName_ = QString::fromLatin1(kSkinTones[tone].name);
    skinToneRgb_ = kSkinTones[tone].rgb;
    fields_.macerationSeed = std::uint32_t(noise::subSeed(seed, 2));
    fields_.necrosisSeed = std::uint32_t(noise::subSeed(seed, 3));
    fields_.sloughSeed = std::uint32_t(noise::subSeed(seed, 4));
    fields_.textureSeed = std::uint32_t(noise::subSeed(seed, 5));

    buildOutline();
    buildMeshes();
    calibrateTissue();
    buildMarker();
    computeGroundTruth();
}

// ---------------------------------------------------------------- analytic description

Eigen::Vector3d WoundPhantom::legPoint(double theta, double z) const {
    const double s = 1 - taper_ * z / length_;
    return {s * a_ * std::sin(theta), s * b_ * std::cos(theta), z};
}

Eigen::Vector3d WoundPhantom::legNormal(double theta, double z) const {
    const double s = 1 - taper_ * z / length_, ds = -taper_ / length_;
    const Eigen::Vector3d dTheta(s * a_ * std::cos(theta), -s * b_ * std::sin(theta), 0);
    const Eigen::Vector3d dZ(ds * a_ * std::sin(theta), ds * b_ * std::cos(theta), 1);
    return dZ.cross(dTheta).normalized();
}

Eigen::Vector2d WoundPhantom::chartToLeg(double x, double y) const { return {x / rho0_, z0_ + y}; }

Eigen::Vector3d WoundPhantom::referencePoint(double x, double y) const {
    const Eigen::Vector2d l = chartToLeg(x, y);
    return legPoint(l.x(), l.y());
}

Eigen::Vector3d WoundPhantom::referenceNormal(double x, double y) const {
    const Eigen::Vector2d l = chartToLeg(x, y);
    return legNormal(l.x(), l.y());
}

Eigen::Vector3d WoundPhantom::chartAxisX() const {
    return (referencePoint(1e-3, 0) - referencePoint(-1e-3, 0)).normalized();
}
Eigen::Vector3d WoundPhantom::chartAxisY() const {
    return (referencePoint(0, 1e-3) - referencePoint(0, -1e-3)).normalized();
}

double WoundPhantom::outlineRadius(double phi) const {
    const double psi = phi - phiLong_;
    const double c = std::cos(psi), s = std::sin(psi);
    const double ellipse = semiA_ * semiB_ / std::sqrt(semiB_ * semiB_ * c * c + semiA_ * semiA_ * s * s);
    double harm = 0;
    for (int k = 0; k < 4; ++k) harm += harmAmp_[std::size_t(k)] * std::cos((k + 2) * psi + harmPhase_[std::size_t(k)]);
    return ellipse * (1 + options_.woundIrregularity * harm);
}

double WoundPhantom::relativeRadius(double x, double y) const {
    const double rho = std::hypot(x, y);
    if (rho == 0) return 0;
    return rho / outlineRadius(std::atan2(y, x));
}

double WoundPhantom::depthAt(double x, double y) const {
    const double q = relativeRadius(x, y);
    if (q >= 1) return 0;
    return options_.woundDepthMm * std::pow(1 - q * q, options_.bowlExponent);
}

Eigen::Vector3d WoundPhantom::bedPoint(double x, double y) const {
    return referencePoint(x, y) - depthAt(x, y) * referenceNormal(x, y);
}

// The tissue map: maceration where the rim field is highest (a band along the edge), necrosis
// where a noise field biased to the centre is highest, slough in noisy patches, granulation the
// rest. The thresholds are set (calibrateTissue) so that the shares of the bed's surface area
// match the options.
float WoundPhantom::macerationField(double x, double y, double q) const {
    return float(q) + 0.08f * noise::fbm(float(x), float(y), 5.0f, 3, fields_.macerationSeed);
}
float WoundPhantom::necrosisField(double x, double y, double q) const {
    const float c = float(1 - q);
    return 0.6f * noise::fbm(float(x), float(y), 9.0f, 3, fields_.necrosisSeed) + 0.9f * c * c;
}
float WoundPhantom::sloughField(double x, double y, double q) const {
    return noise::fbm(float(x), float(y), 9.0f, 4, fields_.sloughSeed) + 0.15f * float(1 - q);
}

Tissue WoundPhantom::tissueAt(double x, double y) const {
    const double q = relativeRadius(x, y);
    if (q >= 1) return Tissue::None;
    if (macerationField(x, y, q) > fields_.macerationThreshold) return Tissue::Maceration;
    if (necrosisField(x, y, q) > fields_.necrosisThreshold) return Tissue::Necrosis;
    if (sloughField(x, y, q) > fields_.sloughThreshold) return Tissue::Slough;
    return Tissue::Granulation;
}

// ---------------------------------------------------------------- construction

void WoundPhantom::buildOutline() {
    std::mt19937_64 rng(noise::subSeed(seed_, 1));
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    semiA_ = 0.5 * options_.woundLengthMm;
    semiB_ = 0.5 * options_.woundWidthMm;
    const double alpha = options_.woundAngleDeg * kPi / 180;
    phiLong_ = std::atan2(std::cos(alpha), std::sin(alpha));  // long axis (sin a, cos a)
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
        harmAmp_[std::size_t(k)] = (0.5 + 0.5 * uni(rng)) / std::pow(k + 2.0, 0.7);
        harmPhase_[std::size_t(k)] = 2 * kPi * uni(rng);
        sum += harmAmp_[std::size_t(k)];
    }
    for (auto& amp : harmAmp_) amp /= sum;  // |harmonics| <= 1
}

void WoundPhantom::buildMeshes() {
    const double h = options_.meshStepMm;
    // Skin: a periodic grid in (theta, z), theta = 0 on a node, with a rectangular hole (in
    // grid nodes) around the wound; the hole is filled by an annulus from the rectangle's
    // boundary nodes to the wound edge along rays from the wound centre.
    const double perimeter = kPi * (3 * (a_ + b_) - std::sqrt((3 * a_ + b_) * (a_ + 3 * b_)));
    const int nTheta = std::max(64, 2 * int(std::lround(perimeter / (2 * h))));
    const int nZ = std::max(16, int(std::lround(length_ / h)));
    const double dTheta = 2 * kPi / nTheta, dZ = length_ / nZ;
    auto thetaOf = [&](int i) { return -kPi + dTheta * i; };
    auto zOf = [&](int k) { return -0.5 * length_ + dZ * k; };

    double xMax = 0, yMax = 0, rMax = 0;
    for (int i = 0; i < 4096; ++i) {
        const double phi = 2 * kPi * i / 4096, r = outlineRadius(phi);
        xMax = std::max(xMax, std::abs(r * std::cos(phi)));
        yMax = std::max(yMax, std::abs(r * std::sin(phi)));
        rMax = std::max(rMax, r);
    }
    const double margin = 3 + 2 * h;
    const int iC = nTheta / 2;
    const int nI = int(std::ceil((xMax + margin) / (rho0_ * dTheta)));
    const int i0 = iC - nI, i1 = iC + nI;
    const int k0 = int(std::floor((z0_ - yMax - margin + 0.5 * length_) / dZ));
    const int k1 = int(std::ceil((z0_ + yMax + margin + 0.5 * length_) / dZ));
    if (k0 < 1 || k1 > nZ - 1 || i0 < 1 || i1 > nTheta - 1)
        throw Error(QStringLiteral("wound phantom: the wound does not fit on the leg segment; "
                                   "increase leg_length_mm or reduce wound_length_mm"));

    skin_ = {};
    skin_.frame = QStringLiteral("world");
    auto addSkinVertex = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n, double cx, double cy) {
        skin_.vertices_mm.push_back(p.cast<float>());
        skin_.normals.push_back(n.cast<float>());
        skinChart_.emplace_back(float(cx), float(cy));
        return int(skin_.vertices_mm.size()) - 1;
    };
    for (int k = 0; k <= nZ; ++k)
        for (int i = 0; i < nTheta; ++i)
            addSkinVertex(legPoint(thetaOf(i), zOf(k)), legNormal(thetaOf(i), zOf(k)),
                          rho0_ * thetaOf(i), zOf(k) - z0_);
    // (The skin's texture coordinates jump at the seam theta = +-pi, underneath the leg on the
    // drape, which no photo sees.)
    auto grid = [&](int i, int k) { return ((i % nTheta + nTheta) % nTheta) + k * nTheta; };
    for (int k = 0; k < nZ; ++k)
        for (int i = 0; i < nTheta; ++i) {
            if (i >= i0 && i < i1 && k >= k0 && k < k1) continue;
            addQuadOutward(skin_, grid(i, k), grid(i + 1, k), grid(i + 1, k + 1), grid(i, k + 1));
        }

    // Boundary nodes of the hole, counter-clockwise in the chart (x right, y up).
    std::vector<int> boundary;
    for (int i = i0; i < i1; ++i) boundary.push_back(grid(i, k0));
    for (int k = k0; k < k1; ++k) boundary.push_back(grid(i1, k));
    for (int i = i1; i > i0; --i) boundary.push_back(grid(i, k1));
    for (int k = k1; k > k0; --k) boundary.push_back(grid(i0, k));
    const int nRays = int(boundary.size());

    outlineChart_.resize(std::size_t(nRays));
    outlineWorld_.resize(std::size_t(nRays));
    double maxGap = 0;
    for (int j = 0; j < nRays; ++j) {
        const Eigen::Vector2d b = skinChart_[std::size_t(boundary[std::size_t(j)])].cast<double>();
        const double phi = std::atan2(b.y(), b.x());
        const Eigen::Vector2d o = outlineRadius(phi) * Eigen::Vector2d(std::cos(phi), std::sin(phi));
        outlineChart_[std::size_t(j)] = o;
        outlineWorld_[std::size_t(j)] = referencePoint(o.x(), o.y());
        maxGap = std::max(maxGap, (b - o).norm());
    }
    // The boundary nodes' chart x is rho0 * theta exactly (not rounded through float).
    auto boundaryChart = [&](int j) {
        const int node = boundary[std::size_t(j)];
        const int i = node % nTheta, k = node / nTheta;
        return Eigen::Vector2d(rho0_ * thetaOf(i), zOf(k) - z0_);
    };
    const int nRings = std::max(2, int(std::ceil(maxGap / h)));
    std::vector<int> annulus(std::size_t(nRays) * nRings);  // rings 0 (edge) .. nRings-1
    for (int j = 0; j < nRays; ++j) {
        const Eigen::Vector2d o = outlineChart_[std::size_t(j)], b = boundaryChart(j);
        for (int l = 0; l < nRings; ++l) {
            const Eigen::Vector2d c = o + (double(l) / nRings) * (b - o);
            annulus[std::size_t(j * nRings + l)] = addSkinVertex(
                l == 0 ? outlineWorld_[std::size_t(j)] : referencePoint(c.x(), c.y()),
                referenceNormal(c.x(), c.y()), c.x(), c.y());
        }
    }
    auto ann = [&](int j, int l) {
        j = (j + nRays) % nRays;
        return l == nRings ? boundary[std::size_t(j)] : annulus[std::size_t(j * nRings + l)];
    };
    for (int j = 0; j < nRays; ++j)
        for (int l = 0; l < nRings; ++l)
            addQuadOutward(skin_, ann(j, l), ann(j, l + 1), ann(j + 1, l + 1), ann(j + 1, l));

    // Wound bed and lid: the same polar triangulation (rays through the outline points, rings of
    // relative radius q graded so that each ring moves at most h sideways and h/2 in depth).
    const double D = options_.woundDepthMm, gamma = options_.bowlExponent;
    auto profile = [&](double q) { return q >= 1 ? 0.0 : D * std::pow(1 - q * q, gamma); };
    std::vector<double> qs{1.0};
    for (double q = 1.0;;) {
        double dq = h / rMax;
        while (dq > 1e-7 && std::abs(profile(q - dq) - profile(q)) > 0.5 * h) dq *= 0.5;
        q -= dq;
        if (q <= 0.5 * h / rMax) break;
        qs.push_back(q);
    }
    const int nQ = int(qs.size());
    bed_ = {};
    lid_ = {};
    bedChart_.clear();
    bedDepth_.clear();
    for (int l = 0; l < nQ; ++l)
        for (int j = 0; j < nRays; ++j) {
            const Eigen::Vector2d c = qs[std::size_t(l)] * outlineChart_[std::size_t(j)];
            const Eigen::Vector3d p = l == 0 ? outlineWorld_[std::size_t(j)] : referencePoint(c.x(), c.y());
            const Eigen::Vector3d n = referenceNormal(c.x(), c.y());
            const double d = profile(qs[std::size_t(l)]);
            lid_.vertices_mm.push_back(p.cast<float>());
            lid_.normals.push_back(n.cast<float>());
            bed_.vertices_mm.push_back((p - d * n).cast<float>());
            bedChart_.emplace_back(float(c.x()), float(c.y()));
            bedDepth_.push_back(d);
        }
    const int centre = int(bed_.vertices_mm.size());
    lid_.vertices_mm.push_back(referencePoint(0, 0).cast<float>());
    lid_.normals.push_back(referenceNormal(0, 0).cast<float>());
    bed_.vertices_mm.push_back(bedPoint(0, 0).cast<float>());
    bedChart_.emplace_back(0.f, 0.f);
    bedDepth_.push_back(D);
    auto pol = [&](int j, int l) { return l * nRays + (j + nRays) % nRays; };
    for (int l = 0; l + 1 < nQ; ++l)
        for (int j = 0; j < nRays; ++j)
            addQuadOutward(bed_, pol(j, l + 1), pol(j, l), pol(j + 1, l), pol(j + 1, l + 1));
    for (int j = 0; j < nRays; ++j) addOutward(bed_, centre, pol(j, nQ - 1), pol(j + 1, nQ - 1));
    lid_.triangles = bed_.triangles;
    computeVertexNormals(bed_);

    // Caps: the segment's flat ends, fans from the axis.
    caps_ = {};
    for (int end = 0; end < 2; ++end) {
        const int k = end == 0 ? 0 : nZ;
        const Eigen::Vector3f n(0, 0, end == 0 ? -1.f : 1.f);
        const int base = int(caps_.vertices_mm.size());
        for (int i = 0; i < nTheta; ++i) {
            caps_.vertices_mm.push_back(skin_.vertices_mm[std::size_t(grid(i, k))]);
            caps_.normals.push_back(n);
        }
        caps_.vertices_mm.emplace_back(0.f, 0.f, float(zOf(k)));
        caps_.normals.push_back(n);
        const int c = base + nTheta;
        for (int i = 0; i < nTheta; ++i) {
            Eigen::Vector3i t(c, base + i, base + (i + 1) % nTheta);
            const auto& v = caps_.vertices_mm;
            if ((v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).dot(n) < 0) std::swap(t[1], t[2]);
            caps_.triangles.push_back(t);
        }
    }
}

void WoundPhantom::calibrateTissue() {
    // Samples of the bed (4 per triangle, weighted by the bed's surface area).
    struct Sample {
        double x, y, q, w;
    };
    std::vector<Sample> samples;
    samples.reserve(bed_.triangles.size() * 4);
    for (const auto& t : bed_.triangles) {
        const double area = triangleArea(bed_.vertices_mm[t[0]], bed_.vertices_mm[t[1]], bed_.vertices_mm[t[2]]);
        for (const auto& w : kSample) {
            const Eigen::Vector2d c = w[0] * bedChart_[t[0]].cast<double>() + w[1] * bedChart_[t[1]].cast<double>() +
                                      w[2] * bedChart_[t[2]].cast<double>();
            samples.push_back({c.x(), c.y(), std::min(relativeRadius(c.x(), c.y()), 1.0), area / 4});
        }
    }
    double total = 0;
    for (const auto& s : samples) total += s.w;
    std::vector<char> taken(samples.size(), 0);
    auto stage = [&](double share, auto field) {
        std::vector<std::pair<float, double>> values;
        std::vector<std::size_t> index;
        for (std::size_t i = 0; i < samples.size(); ++i)
            if (!taken[i]) {
                values.emplace_back(field(samples[i]), samples[i].w);
                index.push_back(i);
            }
        const float threshold = thresholdFor(values, share * total);
        for (std::size_t k = 0; k < index.size(); ++k)
            if (values[k].first > threshold) taken[index[k]] = 1;
        return threshold;
    };
    fields_.macerationThreshold = stage(options_.macerationFraction, [&](const Sample& s) {
        return macerationField(s.x, s.y, s.q);
    });
    fields_.necrosisThreshold = stage(options_.necrosisFraction, [&](const Sample& s) {
        return necrosisField(s.x, s.y, s.q);
    });
    fields_.sloughThreshold = stage(options_.sloughFraction, [&](const Sample& s) {
        return sloughField(s.x, s.y, s.q);
    });
}

void WoundPhantom::buildMarker() {
    MarkerGeometry& m = marker_;
    m.id = options_.markerId;
    m.side_mm = options_.markerSideMm;
    m.border_mm = options_.markerBorderMm;
    cv::Mat image;
    cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), m.id, 6, image, 1);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) m.black[std::size_t(r)][std::size_t(c)] = image.at<std::uint8_t>(r, c) < 128;

    // The card lies distal of the wound (along +y of the chart), turned by a seeded angle.
    std::mt19937_64 rng(noise::subSeed(seed_, 6));
    const double beta = std::uniform_real_distribution<double>(-15, 15)(rng) * kPi / 180;
    double yEdge = 0;
    for (const auto& o : outlineChart_) yEdge = std::max(yEdge, o.y());
    const double card = m.side_mm + 2 * m.border_mm;
    const double halfExtent = 0.5 * card * (std::abs(std::cos(beta)) + std::abs(std::sin(beta)));
    const double yCard = yEdge + options_.markerGapMm + halfExtent;
    const Eigen::Vector3d n = referenceNormal(0, yCard);
    const Eigen::Vector3d tx =
        (referencePoint(1e-3, yCard) - referencePoint(-1e-3, yCard)).normalized();
    const Eigen::Vector3d s0 = (tx - tx.dot(n) * n).normalized();
    m.normal = n;
    m.axisS = std::cos(beta) * s0 + std::sin(beta) * n.cross(s0);
    m.axisT = m.axisS.cross(n);  // so that axisS x axisT = -normal: seen from the front, s is
                                 // right and t down, as in the printed image
    m.centre_mm = referencePoint(0, yCard) + 0.3 * n;  // a 0.3 mm card tangent to the skin
    const double hs = 0.5 * m.side_mm;
    m.corners_mm = {m.pointAt(-hs, -hs), m.pointAt(hs, -hs), m.pointAt(hs, hs), m.pointAt(-hs, hs)};

    card_ = {};
    const double hc = 0.5 * card;
    for (const auto& st : {Eigen::Vector2d(-hc, -hc), Eigen::Vector2d(hc, -hc), Eigen::Vector2d(hc, hc),
                           Eigen::Vector2d(-hc, hc)}) {
        card_.vertices_mm.push_back(m.pointAt(st.x(), st.y()).cast<float>());
        card_.normals.push_back(n.cast<float>());
    }
    // (s, t) is left-handed about the normal: (0, 2, 1) and (0, 3, 2) face along +normal.
    card_.triangles = {Eigen::Vector3i(0, 2, 1), Eigen::Vector3i(0, 3, 2)};
}

void WoundPhantom::computeGroundTruth() {
    WoundGroundTruth& g = truth_;
    double lid = 0, bed = 0, volume6 = 0;
    const Eigen::Vector3d o = woundCentre();
    auto signedVolume6 = [&](const geometry::TriangleMesh& m, const Eigen::Vector3i& t) {
        const Eigen::Vector3d a = m.vertices_mm[t[0]].cast<double>() - o;
        const Eigen::Vector3d b = m.vertices_mm[t[1]].cast<double>() - o;
        const Eigen::Vector3d c = m.vertices_mm[t[2]].cast<double>() - o;
        return a.dot(b.cross(c));
    };
    double shares[5] = {0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < bed_.triangles.size(); ++i) {
        const auto& t = bed_.triangles[i];
        lid += triangleArea(lid_.vertices_mm[t[0]], lid_.vertices_mm[t[1]], lid_.vertices_mm[t[2]]);
        const double area = triangleArea(bed_.vertices_mm[t[0]], bed_.vertices_mm[t[1]], bed_.vertices_mm[t[2]]);
        bed += area;
        // Closed surface: the lid facing out of the leg, the bed facing into it.
        volume6 += signedVolume6(lid_, t) - signedVolume6(bed_, t);
        for (const auto& w : kSample) {
            const Eigen::Vector2d c = w[0] * bedChart_[t[0]].cast<double>() + w[1] * bedChart_[t[1]].cast<double>() +
                                      w[2] * bedChart_[t[2]].cast<double>();
            shares[int(tissueAt(c.x(), c.y()))] += area / 4;
        }
    }
    g.area_cm2 = lid / 100;
    g.bed_area_cm2 = bed / 100;
    g.volume_cm3 = volume6 / 6 / 1000;

    const std::size_t n = outlineWorld_.size();
    g.perimeter_mm = 0;
    for (std::size_t i = 0; i < n; ++i) g.perimeter_mm += (outlineWorld_[(i + 1) % n] - outlineWorld_[i]).norm();
    double best = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const double d = (outlineWorld_[i] - outlineWorld_[j]).squaredNorm();
            if (d > best) {
                best = d;
                g.lengthFrom_mm = outlineWorld_[i];
                g.lengthTo_mm = outlineWorld_[j];
            }
        }
    g.length_mm = std::sqrt(best);
    const Eigen::Vector3d u = (g.lengthTo_mm - g.lengthFrom_mm).normalized();
    g.widthAxis = woundNormal().cross(u).normalized();
    double lo = 1e300, hi = -1e300;
    for (const auto& p : outlineWorld_) {
        lo = std::min(lo, p.dot(g.widthAxis));
        hi = std::max(hi, p.dot(g.widthAxis));
    }
    g.width_mm = hi - lo;
    const auto deepest = std::max_element(bedDepth_.begin(), bedDepth_.end()) - bedDepth_.begin();
    g.max_depth_mm = bedDepth_[std::size_t(deepest)];
    g.deepest_mm = bed_.vertices_mm[std::size_t(deepest)].cast<double>();
    g.kundin_area_cm2 = g.length_mm * g.width_mm * kPi / 4 / 100;
    g.granulation = shares[int(Tissue::Granulation)] / bed;
    g.slough = shares[int(Tissue::Slough)] / bed;
    g.necrosis = shares[int(Tissue::Necrosis)] / bed;
    g.other = shares[int(Tissue::Maceration)] / bed;
    g.wbp_tissue = wbpTissueScore(g.granulation, g.slough, g.necrosis);
}

}  // namespace pedis::simulation::wound
