#include "reconstruction/rgbd/SubjectSegmentation.h"

#include <Eigen/Eigenvalues>
#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "core/Error.h"
#include "geometry/PclPointSearch.h"
#include "geometry/PointIndex.h"

namespace pedis::reconstruction {

namespace {

QString tr(const char* s) { return QCoreApplication::translate("Stages", s); }

constexpr double kDeg = 3.14159265358979323846 / 180.0;
using Xyz = pcl::PointCloud<pcl::PointXYZ>;

double clamp1(double v) { return std::clamp(v, -1.0, 1.0); }
double sign(double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; }

/// The q-quantile (0..1) of `v` (reordered); NaN when empty.
double quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    const auto k = std::size_t(std::clamp(q, 0.0, 1.0) * double(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

/// One cluster's shape in the floor plane (level frame mm): the sole outline's axis, which end
/// is the heel, and the anatomical side evidence (header comment, step 4).
struct Shape {
    double lowest_mm = 0;
    double length_mm = 0, breadth_mm = 0;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< outline mean (x, z)
    Eigen::Vector2d u = Eigen::Vector2d(0, 1);         ///< heel to toe (x, z), unit
    double leftEvidence = 0;                           ///< -1 (right) .. +1 (left)
    QString cues;
    bool hasOutline = false;
};

Shape shapeOf(const std::vector<Eigen::Vector3f>& pts, const SubjectOptions& o) {
    Shape s;
    s.lowest_mm = std::numeric_limits<double>::infinity();
    std::vector<Eigen::Vector2d> outline;
    for (const auto& p : pts) {
        s.lowest_mm = std::min(s.lowest_mm, double(p.y()));
        if (p.y() < o.outlineHeight_mm) outline.emplace_back(p.x(), p.z());
    }
    if (outline.size() < 10) return s;
    s.hasOutline = true;
    // PCA of the outline in the floor plane: its long axis, whatever the foot's yaw.
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const auto& q : outline) m += q;
    m /= double(outline.size());
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
    for (const auto& q : outline) C += (q - m) * (q - m).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    Eigen::Vector2d u = es.eigenvectors().col(1).normalized();  // largest eigenvalue
    if (u.y() < 0 || (u.y() == 0 && u.x() < 0)) u = -u;          // deterministic start
    const auto along = [&](const Eigen::Vector2d& q) { return (q - m).dot(u); };
    double smin = std::numeric_limits<double>::infinity(), smax = -smin;
    for (const auto& q : outline) smin = std::min(smin, along(q)), smax = std::max(smax, along(q));
    double L = smax - smin;
    // Heel end: the ankle and leg stand over the heel (points above a quarter of the length);
    // without them (a foot cut low) the forefoot is the wider end of the outline.
    double sumHigh = 0;
    std::size_t nHigh = 0;
    for (const auto& p : pts)
        if (p.y() > 0.25 * L) sumHigh += along({p.x(), p.z()}), ++nHigh;
    bool flip = false;
    if (nHigh >= 10) {
        flip = sumHigh / double(nHigh) > 0.5 * (smin + smax);
    } else {
        const Eigen::Vector2d w(u.y(), -u.x());
        const auto breadthIn = [&](double a, double b) {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto& q : outline) {
                const double t = along(q);
                if (t >= a && t <= b) lo = std::min(lo, (q - m).dot(w)), hi = std::max(hi, (q - m).dot(w));
            }
            return hi > lo ? hi - lo : 0.0;
        };
        flip = breadthIn(smin, smin + 0.25 * L) > breadthIn(smax - 0.25 * L, smax);
    }
    if (flip) {
        u = -u;
        std::swap(smin, smax);
        smin = -smin, smax = -smax;
    }
    // Foot frame: s from the heel (0) to the toe (L), w = Y x u (a right foot's medial side).
    const Eigen::Vector2d w(u.y(), -u.x());
    const auto sOf = [&](const Eigen::Vector2d& q) { return (q - m).dot(u) - smin; };
    const auto wOf = [&](const Eigen::Vector2d& q) { return (q - m).dot(w); };
    double wmin = std::numeric_limits<double>::infinity(), wmax = -wmin;
    for (const auto& q : outline) wmin = std::min(wmin, wOf(q)), wmax = std::max(wmax, wOf(q));
    s.length_mm = L;
    s.breadth_mm = wmax - wmin;
    s.centre = m;
    s.u = u;

    // Hallux: the most distal toe points lie medial of the ball's mid-line.
    double vote = 0, weights = 0;
    {
        double toeW = 0, ballLo = std::numeric_limits<double>::infinity(), ballHi = -ballLo;
        std::size_t nToe = 0;
        for (const auto& q : outline) {
            const double sq = sOf(q);
            if (sq > 0.93 * L) toeW += wOf(q), ++nToe;
            if (sq > 0.62 * L && sq < 0.78 * L) ballLo = std::min(ballLo, wOf(q)), ballHi = std::max(ballHi, wOf(q));
        }
        if (nToe >= 3 && ballHi > ballLo) {
            const double off = toeW / double(nToe) - 0.5 * (ballLo + ballHi);
            const double c = std::min(1.0, std::abs(off) / (0.1 * (ballHi - ballLo)));
            vote += sign(off) * c, weights += 1;
            s.cues += QStringLiteral("hallux %1 mm %2").arg(std::abs(off), 0, 'f', 1).arg(off > 0 ? "+w" : "-w");
        }
    }
    // Arch: along the midfoot the lateral border rests on the floor, the medial one is lifted.
    {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& q : outline) {
            const double sq = sOf(q);
            if (sq > 0.35 * L && sq < 0.6 * L) lo = std::min(lo, wOf(q)), hi = std::max(hi, wOf(q));
        }
        std::vector<double> plus, minus;
        if (hi > lo) {
            const double mid = 0.5 * (lo + hi), band = 0.25 * (hi - lo);
            for (const auto& p : pts) {
                if (p.y() >= o.outlineHeight_mm) continue;
                const Eigen::Vector2d q(p.x(), p.z());
                const double sq = sOf(q), wq = wOf(q);
                if (sq <= 0.35 * L || sq >= 0.6 * L) continue;
                if (wq > mid + band) plus.push_back(p.y());
                if (wq < mid - band) minus.push_back(p.y());
            }
        }
        if (plus.size() >= 5 && minus.size() >= 5) {
            const double diff = quantile(plus, 0.1) - quantile(minus, 0.1);  // + : +w side higher
            const double c = std::min(1.0, std::abs(diff) / 4.0);
            vote += sign(diff) * c, weights += 1;
            if (!s.cues.isEmpty()) s.cues += QStringLiteral(", ");
            s.cues += QStringLiteral("arch %1 mm %2").arg(std::abs(diff), 0, 'f', 1).arg(diff > 0 ? "+w" : "-w");
        }
    }
    // +w medial is a right foot: the left evidence is the opposite of the mean vote.
    s.leftEvidence = weights > 0 ? -vote / weights : 0.0;
    return s;
}

}  // namespace

FloorPlane fitFloor(const std::vector<Eigen::Vector3f>& points_world_mm, const SubjectOptions& o) {
    FloorPlane f;
    Xyz::Ptr band(new Xyz);
    for (const auto& p : points_world_mm)
        if (p.allFinite() && std::abs(p.y()) <= o.floorSearch_mm) band->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    const std::size_t needed = std::size_t(std::max(3, o.floorMinPoints));
    if (band->size() < needed) {
        f.note = tr("%1 points within %2 mm of y = 0, at least %3 needed").arg(band->size()).arg(o.floorSearch_mm).arg(needed);
        return f;
    }
    // Fixed seed (12345, PCL's default when not random) and no threads: deterministic.
    pcl::SACSegmentation<pcl::PointXYZ> seg(false);
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);  // normal within eps of the axis
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setAxis(Eigen::Vector3f::UnitY());
    seg.setEpsAngle(o.floorMaxTilt_deg * kDeg);
    seg.setDistanceThreshold(o.floorDistance_mm);
    seg.setMaxIterations(1000);
    seg.setNumberOfThreads(-1);
    seg.setInputCloud(band);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients c;
    seg.segment(inliers, c);
    if (c.values.size() != 4 || inliers.indices.size() < needed) {
        f.note = tr("no plane with %1 points within %2 mm (best: %3)")
                     .arg(needed).arg(o.floorDistance_mm).arg(inliers.indices.size());
        return f;
    }
    Eigen::Vector3d n(c.values[0], c.values[1], c.values[2]);
    double d = c.values[3];
    const double norm = n.norm();
    if (!(norm > 0) || !std::isfinite(d)) {
        f.note = tr("degenerate plane");
        return f;
    }
    n /= norm, d /= norm;
    if (n.y() < 0) n = -n, d = -d;
    f.normal = n, f.d_mm = d;
    f.inliers = inliers.indices.size();
    f.tilt_deg = std::acos(std::clamp(n.y(), -1.0, 1.0)) / kDeg;
    f.height_mm = -d / n.y();
    if (f.tilt_deg > o.floorMaxTilt_deg + 1e-6 || std::abs(f.height_mm) > o.floorSearch_mm) {
        f.note = tr("the best plane (tilt %1 deg, height %2 mm) is outside the tolerance")
                     .arg(f.tilt_deg, 0, 'f', 2).arg(f.height_mm, 0, 'f', 1);
        return f;
    }
    // A floor is an area, not a line: the rim of the soles is a plane of many points too.
    std::vector<std::pair<long, long>> cells;
    cells.reserve(inliers.indices.size());
    for (const auto i : inliers.indices) {
        const auto& q = (*band)[std::size_t(i)];
        cells.emplace_back(long(std::floor(q.x / 10.0)), long(std::floor(q.z / 10.0)));
    }
    std::sort(cells.begin(), cells.end());
    const double area_cm2 = double(std::unique(cells.begin(), cells.end()) - cells.begin());
    if (area_cm2 < o.floorMinArea_cm2) {
        f.note = tr("the best plane covers %1 cm2, at least %2 cm2 needed (no floor in view?)")
                     .arg(area_cm2).arg(o.floorMinArea_cm2);
        return f;
    }
    // The depth noise on the floor (a D435 at 0.6 m: about 4 mm): the floor points are cut at
    // three times it, so that the noisy floor does not join the feet and the background.
    std::vector<double> r;
    r.reserve(band->size());
    for (const auto& q : *band) {
        const double e = n.dot(Eigen::Vector3d(q.x, q.y, q.z)) + d;
        if (std::abs(e) < 4 * o.floorDistance_mm + 10) r.push_back(e);
    }
    if (!r.empty()) {
        auto mid = r.begin() + std::ptrdiff_t(r.size() / 2);
        std::nth_element(r.begin(), mid, r.end());
        const double median = *mid;
        for (auto& e : r) e = std::abs(e - median);
        std::nth_element(r.begin(), mid, r.end());
        f.noise_mm = 1.4826 * *mid;
    }
    f.found = true;
    return f;
}

FloorPlane commonFloor(const std::vector<FloorPlane>& floors) {
    FloorPlane c;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    double height = 0;
    int found = 0;
    for (const FloorPlane& f : floors)
        if (f.found) n += f.normal, height += f.height_mm, c.inliers += f.inliers, ++found;
    if (found == 0 || n.norm() <= 0) {
        c.note = tr("no view has a floor");
        return c;
    }
    c.found = true;
    c.normal = n.normalized();
    c.height_mm = height / found;
    c.d_mm = -c.height_mm * c.normal.y();
    c.tilt_deg = std::acos(std::clamp(c.normal.y(), -1.0, 1.0)) / kDeg;
    return c;
}

Eigen::Isometry3f levelling(const FloorPlane& floor) {
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    if (!floor.found) return T;
    const Eigen::Matrix3f R =
        Eigen::Quaternionf::FromTwoVectors(floor.normal.cast<float>(), Eigen::Vector3f::UnitY()).toRotationMatrix();
    T.linear() = R;
    // A floor point p0 = -d n goes to y = -d after R; shift it to 0 along Y only.
    const Eigen::Vector3f p0 = (-floor.d_mm * floor.normal).cast<float>();
    T.translation() = Eigen::Vector3f(0, -(R * p0).y(), 0);
    return T;
}

void segmentFeet(const std::vector<geometry::PointCloud>& views, const QString& feet, const SubjectOptions& o,
                 int minFootPoints, std::vector<geometry::PointCloud>& left,
                 std::vector<geometry::PointCloud>& right, SubjectDiagnostics& diag) {
    left.assign(views.size(), {});
    right.assign(views.size(), {});
    // Legs joined higher up (knees) must not join the feet: cluster below the highest cut a
    // foot can have; what lies above is leg.
    const double clip_mm = o.ankleCutFraction * o.maxFootLength_mm;
    Xyz::Ptr all(new Xyz);
    std::size_t total = 0;
    for (const auto& v : views)
        for (const auto& p : v.points_mm) {
            ++total;
            if (p.y() <= clip_mm) all->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
        }
    const auto noFoot = [&](const QString& why) {
        return Error(tr("Split into feet: no foot found on the platform (%1 points above it; %2); ask the "
                        "subject to stand on the floor in view of the cameras, and check the clouds' units.")
                         .arg(total).arg(why));
    };
    if (all->empty()) throw noFoot(tr("none below the ankle cut"));

    // Clutter: voxel grid, statistical outliers, Euclidean clusters of all views together.
    Xyz::Ptr vox(new Xyz);
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(all);
    vg.setLeafSize(float(o.clusterVoxel_mm), float(o.clusterVoxel_mm), float(o.clusterVoxel_mm));
    vg.filter(*vox);
    Xyz::Ptr seeds = vox;
    if (o.outlierNeighbours > 0 && int(vox->size()) > o.outlierNeighbours) {
        seeds.reset(new Xyz);
        pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
        sor.setInputCloud(vox);
        sor.setMeanK(o.outlierNeighbours);
        sor.setStddevMulThresh(o.outlierStddev);
        sor.filter(*seeds);
    }
    std::vector<pcl::PointIndices> clusters;
    if (!seeds->empty()) {
        pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
        ec.setClusterTolerance(o.clusterTolerance_mm);
        ec.setMinClusterSize(1);
        ec.setMaxClusterSize(std::numeric_limits<int>::max());
        ec.setSearchMethod(std::make_shared<geometry::PclPointSearch<pcl::PointXYZ>>());
        ec.setInputCloud(seeds);
        ec.extract(clusters);  // largest first
    }
    std::vector<int> labelOf(seeds->size(), -1);
    for (std::size_t k = 0; k < clusters.size(); ++k)
        for (const auto i : clusters[k].indices) labelOf[std::size_t(i)] = int(k);

    // Each view point's nearest seed within the tolerance (-1: none, clutter); its cluster is
    // labelOf[seed] (clusters may be split below).
    const geometry::PointIndex index = geometry::PointIndex::of(*seeds);
    std::vector<std::vector<int>> pointSeed(views.size());
    for (std::size_t v = 0; v < views.size(); ++v) {
        pointSeed[v].assign(views[v].size(), -1);
        for (std::size_t i = 0; i < views[v].size(); ++i) {
            const Eigen::Vector3f& p = views[v].points_mm[i];
            if (p.y() <= clip_mm) pointSeed[v][i] = index.nearest(p, float(o.clusterTolerance_mm));
        }
    }
    const auto labelOfPoint = [&](std::size_t v, std::size_t i) {
        const int j = pointSeed[v][i];
        return j >= 0 ? labelOf[std::size_t(j)] : -1;
    };
    std::vector<std::size_t> count;
    const auto recount = [&] {
        count.assign(clusters.size(), 0);
        for (std::size_t v = 0; v < views.size(); ++v)
            for (std::size_t i = 0; i < views[v].size(); ++i)
                if (const int k = labelOfPoint(v, i); k >= 0) ++count[std::size_t(k)];
    };
    recount();

    // Two feet touching at a point (heels together, toes out) are one cluster: its two legs
    // (separate clusters above leg_split_height_mm) grow back down through it, each seed going to
    // the leg that reaches it by the shorter path within the cluster (multi-source Dijkstra over
    // the tolerance graph). Refused (false) without two legs, or when the feet touch along more
    // than max_contact_mm at the sole (side by side): *contact_mm says how far.
    const auto splitByLegs = [&](std::size_t k, double* contact_mm) {
        *contact_mm = -1;
        const pcl::Indices members = clusters[k].indices;
        // The lowest level above which the cluster falls into two large parts (the feet apart
        // above their contact, at least their legs), from leg_split_height_mm down in 5 mm
        // steps: the parts above it are exact, only the contact below is grown into.
        std::vector<pcl::PointIndices> legs;
        for (double h = o.legSplitHeight_mm; h >= 0; h -= 5) {
            pcl::IndicesPtr high(new pcl::Indices);
            for (const auto i : members)
                if ((*seeds)[std::size_t(i)].y >= h) high->push_back(i);
            if (high->size() < 20) continue;
            std::vector<pcl::PointIndices> parts;
            pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
            ec.setClusterTolerance(o.clusterTolerance_mm);
            ec.setMinClusterSize(1);
            ec.setMaxClusterSize(std::numeric_limits<int>::max());
            ec.setSearchMethod(std::make_shared<geometry::PclPointSearch<pcl::PointXYZ>>());
            ec.setInputCloud(seeds);
            ec.setIndices(high);
            ec.extract(parts);
            if (parts.size() >= 2 && parts[1].indices.size() * 5 >= parts[0].indices.size())
                legs = {parts[0], parts[1]};
            else if (!legs.empty())
                break;  // joined at this level: the level above was the lowest apart
        }
        if (legs.size() != 2) return false;
        std::vector<Eigen::Vector3f> pos;
        std::vector<int> localOf(seeds->size(), -1);
        for (std::size_t u = 0; u < members.size(); ++u) {
            const auto& q = (*seeds)[std::size_t(members[u])];
            pos.emplace_back(q.x, q.y, q.z);
            localOf[std::size_t(members[u])] = int(u);
        }
        const geometry::PointIndex graph(pos);
        std::vector<float> dist(members.size(), std::numeric_limits<float>::infinity());
        std::vector<int> part(members.size(), -1);
        using Item = std::pair<float, int>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        Eigen::Vector2f legCentre[2] = {Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero()};
        for (int a = 0; a < 2; ++a) {
            for (const auto i : legs[std::size_t(a)].indices) {
                const int u = localOf[std::size_t(i)];
                dist[std::size_t(u)] = 0, part[std::size_t(u)] = a;
                queue.emplace(0.f, u);
                legCentre[a] += Eigen::Vector2f(pos[std::size_t(u)].x(), pos[std::size_t(u)].z());
            }
            legCentre[a] /= float(legs[std::size_t(a)].indices.size());
        }
        std::vector<std::pair<int, float>> near;
        while (!queue.empty()) {
            const auto [d, u] = queue.top();
            queue.pop();
            if (d > dist[std::size_t(u)]) continue;
            graph.withinRadius(pos[std::size_t(u)], float(o.clusterTolerance_mm), near, false);
            for (const auto& [w, d2] : near) {
                const float nd = d + std::sqrt(d2);
                if (nd < dist[std::size_t(w)]) {
                    dist[std::size_t(w)] = nd, part[std::size_t(w)] = part[std::size_t(u)];
                    queue.emplace(nd, w);
                }
            }
        }
        // Contact: sole-level seeds of one part next to the other, their extent across the legs.
        const Eigen::Vector2f across = Eigen::Vector2f(legCentre[1] - legCentre[0]).unitOrthogonal();
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t u = 0; u < members.size(); ++u) {
            if (part[u] != 0 || pos[u].y() >= o.outlineHeight_mm) continue;
            graph.withinRadius(pos[u], float(o.clusterTolerance_mm), near, false);
            for (const auto& nb : near)
                if (part[std::size_t(nb.first)] == 1) {
                    const double t = across.dot(Eigen::Vector2f(pos[u].x(), pos[u].z()));
                    lo = std::min(lo, t), hi = std::max(hi, t);
                    break;
                }
        }
        *contact_mm = hi >= lo ? hi - lo : 0.0;
        if (*contact_mm > o.maxContact_mm) return false;
        clusters[k].indices.clear();
        for (int a = 0; a < 2; ++a) {
            pcl::PointIndices piece;
            for (std::size_t u = 0; u < members.size(); ++u)
                if (part[u] == a) piece.indices.push_back(members[u]);
            for (const auto i : piece.indices) labelOf[std::size_t(i)] = int(clusters.size());
            clusters.push_back(std::move(piece));
        }
        for (const auto i : members)
            if (part[std::size_t(localOf[std::size_t(i)])] < 0) labelOf[std::size_t(i)] = -1;
        recount();
        return true;
    };

    // Feet: clusters standing on the floor with a foot-long sole outline.
    struct Candidate {
        int cluster;
        Shape shape;
    };
    std::vector<Candidate> foot;
    int standing = 0;
    bool split = false;
    for (std::size_t k = 0; k < clusters.size(); ++k) {  // clusters split here are appended
        if (count[k] < std::size_t(std::max(1, minFootPoints))) continue;
        std::vector<Eigen::Vector3f> pts;
        pts.reserve(clusters[k].indices.size());
        for (const auto i : clusters[k].indices) {
            const auto& q = (*seeds)[std::size_t(i)];
            pts.emplace_back(q.x, q.y, q.z);
        }
        Shape sh = shapeOf(pts, o);
        if (!sh.hasOutline || sh.lowest_mm > o.standing_mm) continue;  // not on the floor
        ++standing;
        if (sh.length_mm < o.minFootLength_mm) continue;               // a small object
        // Longer than two feet end to end: background (a wall, furniture), not touching feet.
        if (sh.length_mm > 2 * o.maxFootLength_mm) continue;
        // Too wide for one foot: two feet touching. Not with feet=left|right (one foot): the
        // views of one foot on rough poses, before registration, make it look wider.
        const bool wide = feet == QLatin1String("both") && sh.breadth_mm > o.maxBreadthRatio * sh.length_mm;
        if (wide || sh.length_mm > o.maxFootLength_mm) {
            // Two feet in one cluster when it is bigger than any foot found so far.
            if (!foot.empty() || split) continue;  // a large object next to the feet
            double contact = -1;
            if (feet == QLatin1String("both") && splitByLegs(k, &contact)) {
                split = true;
                diag.notes << tr("the feet touch at one place (%1 mm at the sole); split by their legs")
                                  .arg(contact, 0, 'f', 0);
                continue;
            }
            throw Error(tr("Split into feet: the feet touch - one cluster on the floor is %1 x %2 mm, "
                           "too wide for one foot (breadth over length above %3)%4; ask the subject "
                           "to stand with the feet apart (at least %5 mm between them).")
                            .arg(sh.length_mm, 0, 'f', 0)
                            .arg(sh.breadth_mm, 0, 'f', 0)
                            .arg(o.maxBreadthRatio)
                            .arg(contact >= 0 ? tr(", in contact along %1 mm").arg(contact, 0, 'f', 0) : QString())
                            .arg(std::ceil(o.clusterTolerance_mm)));
        }
        foot.push_back({int(k), sh});
    }
    std::stable_sort(foot.begin(), foot.end(), [&](const Candidate& a, const Candidate& b) {
        return count[std::size_t(a.cluster)] > count[std::size_t(b.cluster)];
    });
    const bool both = feet == QLatin1String("both");
    if (foot.empty())
        throw noFoot(tr("%1 clusters, %2 standing on the floor, none with a sole outline %3-%4 mm long")
                         .arg(clusters.size()).arg(standing).arg(o.minFootLength_mm).arg(o.maxFootLength_mm));
    if (foot.size() > (both ? 2u : 1u)) foot.resize(both ? 2 : 1);
    const bool rig = o.sideBy == QLatin1String("rig");

    // Sides (header comment, step 4).
    std::vector<FootSegment> seg(foot.size());
    std::vector<bool> isLeft(foot.size(), false);
    for (std::size_t f = 0; f < foot.size(); ++f) {
        const Shape& sh = foot[f].shape;
        seg[f].length_mm = sh.length_mm, seg[f].breadth_mm = sh.breadth_mm;
        seg[f].yaw_deg = std::atan2(sh.u.x(), sh.u.y()) / kDeg;
        seg[f].ankleCut_mm = o.ankleCutFraction * sh.length_mm;
    }
    if (foot.size() == 1) {
        const Shape& sh = foot[0].shape;
        if (both) {
            const bool anatomicallyLeft = sh.leftEvidence >= 0;
            const bool thisLeft = rig ? sh.centre.x() >= 0 : anatomicallyLeft;
            throw Error(tr("Split into feet: only one foot found - the %1 foot is missing (one cluster "
                           "standing on the floor, %2 mm long, taken for the %3 foot); ask the subject "
                           "to stand with both feet on the platform, the left foot on the +X half, or "
                           "set register.feet=left or right for clouds of one foot.")
                            .arg(thisLeft ? tr("right") : tr("left"))
                            .arg(sh.length_mm, 0, 'f', 0)
                            .arg(thisLeft ? tr("left") : tr("right")));
        }
        isLeft[0] = feet == QLatin1String("left");
        const double own = isLeft[0] ? sh.leftEvidence : -sh.leftEvidence;
        seg[0].sideConfidence = rig ? 1.0 : std::clamp(0.5 + 0.5 * own, 0.0, 1.0);
        seg[0].sideReason = tr("given (feet=%1); anatomy: %2").arg(feet, sh.cues);
        if (!rig && own < 0)
            diag.notes << tr("the %1 foot's anatomy (%2) suggests the other side; kept as given (feet=%1)")
                              .arg(feet, sh.cues);
    } else {
        const Shape &A = foot[0].shape, &B = foot[1].shape;
        if (rig) {
            isLeft[0] = A.centre.x() > B.centre.x();
            isLeft[1] = !isLeft[0];
            for (std::size_t f = 0; f < 2; ++f) {
                seg[f].sideConfidence = 1.0;
                seg[f].sideReason = tr("rig convention: the left foot is the one on +X");
            }
        } else {
            // Pair vote: the left foot lies to the left (Y x d) of the other, d their mean
            // heel-to-toe direction (none when they point opposite ways).
            double p = 0;
            if (A.u.dot(B.u) > -0.2) {
                const Eigen::Vector2d d = (A.u + B.u).normalized();
                const Eigen::Vector2d leftDir(d.y(), -d.x());
                p = clamp1((A.centre - B.centre).dot(leftDir) / (0.5 * (A.breadth_mm + B.breadth_mm)));
            }
            const double T = A.leftEvidence - B.leftEvidence + 2 * p;
            isLeft[0] = T >= 0;
            isLeft[1] = !isLeft[0];
            const double sA = isLeft[0] ? 1 : -1;
            for (std::size_t f = 0; f < 2; ++f) {
                const double own = (isLeft[f] ? 1 : -1) * foot[f].shape.leftEvidence;
                seg[f].sideConfidence = std::clamp(0.5 + (own + sA * p) / 4.0, 0.0, 1.0);
                seg[f].sideReason = tr("anatomy (%1), pair %2").arg(foot[f].shape.cues).arg(sA * p, 0, 'f', 2);
            }
            if ((A.leftEvidence > 0) == (B.leftEvidence > 0) && A.leftEvidence != 0 && B.leftEvidence != 0)
                diag.notes << tr("both feet's anatomy points to the same side; the pair decided");
        }
    }
    for (std::size_t f = 0; f < foot.size(); ++f) seg[f].side = isLeft[f] ? QStringLiteral("left") : QStringLiteral("right");

    // Every view point to its foot, below the foot's cut.
    std::vector<int> footOf(clusters.size(), -1);
    for (std::size_t f = 0; f < foot.size(); ++f) footOf[std::size_t(foot[f].cluster)] = int(f);
    for (std::size_t v = 0; v < views.size(); ++v) {
        const auto& cloud = views[v];
        const bool colours = cloud.colors.size() == cloud.size();
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            const Eigen::Vector3f& p = cloud.points_mm[i];
            const int label = labelOfPoint(v, i);
            const int f = label >= 0 ? footOf[std::size_t(label)] : -1;
            if (p.y() > clip_mm || (f >= 0 && p.y() > seg[std::size_t(f)].ankleCut_mm)) {
                ++diag.droppedLeg;  // above its foot's cut, or above the highest possible cut
                continue;
            }
            if (f < 0) {
                ++diag.droppedClutter;
                continue;
            }
            auto& dst = isLeft[std::size_t(f)] ? left[v] : right[v];
            dst.points_mm.push_back(p);
            if (colours) dst.colors.push_back(cloud.colors[i]);
            ++seg[std::size_t(f)].points;
        }
    }
    diag.clustersDropped = int(clusters.size() - foot.size());
    diag.feet.clear();
    for (std::size_t f = 0; f < foot.size(); ++f)
        if (isLeft[f]) diag.feet.push_back(seg[f]);
    for (std::size_t f = 0; f < foot.size(); ++f)
        if (!isLeft[f]) diag.feet.push_back(seg[f]);
}

}  // namespace pedis::reconstruction
