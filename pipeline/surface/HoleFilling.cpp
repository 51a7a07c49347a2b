#include "surface/HoleFilling.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"

namespace pedis::surface {

geometry::PointCloud fillHoles(const geometry::PointCloud& in, const HoleFillOptions& o,
                               HoleFillReport* report) {
    if (in.points_mm.empty())
        throw Error(QStringLiteral("hole filling: the foot cloud is empty; check the capture and "
                                   "the filters before it"));
    float yMin = 1e30f, yMax = -1e30f;
    for (const auto& p : in.points_mm) {
        if (!p.allFinite())
            throw Error(QStringLiteral("hole filling: the foot cloud has non-finite points"));
        yMin = std::min(yMin, p.y());
        yMax = std::max(yMax, p.y());
    }
    geometry::PointCloud out = in;
    const bool withNormals = in.normals.size() == in.points_mm.size();
    const bool withColors = in.colors.size() == in.points_mm.size();
    const auto add = [&](const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
        out.points_mm.push_back(p);
        if (withNormals) out.normals.push_back(n);
        if (withColors) out.colors.push_back({180, 180, 180});
    };
    HoleFillReport r;
    if (o.fillTop) {
        // Top: the ring of points within top_band of y_max, projected on y = y_max; fill its
        // convex hull with a grid (§4.4, Fig. 13).
        std::vector<cv::Point2f> ring;
        for (const auto& p : in.points_mm)
            if (p.y() >= yMax - o.topBand_mm) ring.emplace_back(p.x(), p.z());
        if (ring.size() >= 3) {
            std::vector<cv::Point2f> hull;
            cv::convexHull(ring, hull);
            const cv::Rect2f box = cv::boundingRect(hull);
            for (float x = box.x; x <= box.x + box.width; x += float(o.gridStep_mm))
                for (float z = box.y; z <= box.y + box.height; z += float(o.gridStep_mm))
                    if (cv::pointPolygonTest(hull, {x, z}, false) >= 0) {
                        add({x, yMax, z}, {0, 1, 0});
                        ++r.topPoints;
                    }
        }
    }
    if (o.fillBottom) {
        // Bottom: sections every section_step along Z of the points within bottom_band of the
        // lowest point (§4.4, Fig. 14), closed between the section's two side end points.
        std::map<long, std::vector<std::size_t>> sections, reach;
        const bool platformModel = o.soleModel == QLatin1String("platform");
        for (std::size_t i = 0; i < in.points_mm.size(); ++i) {
            const long index = long(std::floor(in.points_mm[i].z() / o.sectionStep_mm));
            if (in.points_mm[i].y() <= yMin + o.bottomBand_mm) sections[index].push_back(i);
            if (platformModel && in.points_mm[i].y() <= yMin + o.sideReach_mm) reach[index].push_back(i);
        }
        const float y0 = float(o.platformY_mm), step = float(o.gridStep_mm);
        const auto byX = [&](std::size_t a, std::size_t b) { return in.points_mm[a].x() < in.points_mm[b].x(); };
        // The platform model also closes the sections between the first and the last one of
        // the band where the cameras saw nothing that low (under the arch).
        const bool onPlatform = platformModel && yMin >= y0 - o.bottomBand_mm && yMin <= y0 + o.bottomBand_mm;
        std::vector<long> indices;
        for (const auto& [index, ids] : onPlatform ? reach : sections)
            if (!sections.empty() && index >= sections.begin()->first && index <= sections.rbegin()->first)
                indices.push_back(index);
        for (const long index : indices) {
            const std::vector<std::size_t>& ids = sections[index];
            const float z = float((index + 0.5) * o.sectionStep_mm);
            if (onPlatform && reach[index].size() >= 2) {
                // The sole rests on the platform. Each side's lowest seen point P (up to
                // side_reach: under the arch the medial side is seen only higher up) continues
                // down along the circle tangent to the surface at P (centre P - R n for the
                // outward normal n in the section plane) that touches the platform: centre
                // height y0 + R, so R = (P.y - y0) / (1 + n.y). A vertical side (n horizontal)
                // gives a quarter circle of radius P.y - y0. Flat on the platform in between.
                const std::vector<std::size_t>& near = reach[index];
                const auto [lo, hi] = std::minmax_element(near.begin(), near.end(), byX);
                const float mid = 0.5f * (in.points_mm[*lo].x() + in.points_mm[*hi].x());
                std::size_t l = *lo, rgt = *hi;
                for (std::size_t i : near) {
                    const Eigen::Vector3f& p = in.points_mm[i];
                    if (p.x() < mid && p.y() < in.points_mm[l].y()) l = i;
                    if (p.x() >= mid && p.y() < in.points_mm[rgt].y()) rgt = i;
                }
                // A side whose lowest seen point is above arch_height is the arch's hollow: no
                // circle reaches the platform sensibly from there; a straight line goes from it
                // down to the platform at the middle of the section (where a tape would bridge).
                struct Side {
                    Eigen::Vector2f from, centre;  // arc from `from` round `centre`; or a line
                    float radius = 0;
                    bool line = false;
                    float contactX = 0;
                };
                const auto sideFrom = [&](std::size_t id, float outward) {
                    const Eigen::Vector3f& p = in.points_mm[id];
                    const float h = std::max(0.f, p.y() - y0);
                    if (h > o.archHeight_mm) return Side{p.head<2>(), {}, 0, true, mid};
                    Eigen::Vector2f n(outward, 0);  // vertical side when the normal is unusable
                    if (withNormals) {
                        const Eigen::Vector2f m = in.normals[id].head<2>();
                        if (m.norm() > 0.3f && m.x() * outward > 0.2f * m.norm()) n = m.normalized();
                    }
                    const float radius = h / std::max(0.05f, 1 + n.y());
                    const Eigen::Vector2f centre = p.head<2>() - radius * n;
                    return Side{p.head<2>(), centre, radius, false, centre.x()};
                };
                Side ls = sideFrom(l, -1.f), rs = sideFrom(rgt, 1.f);
                // Circles that would touch down past each other (nearly horizontal undersides):
                // the side whose circle passes the middle goes straight to the middle instead.
                if (ls.contactX > rs.contactX) {
                    if (ls.contactX > mid) ls = Side{ls.from, {}, 0, true, mid};
                    if (rs.contactX < mid) rs = Side{rs.from, {}, 0, true, mid};
                }
                if (ls.contactX <= rs.contactX) {
                    ++r.sections;
                    for (float x = ls.contactX; x <= rs.contactX; x += step) {  // flat part
                        add({x, y0, z}, {0, -1, 0});
                        ++r.bottomPoints;
                    }
                    for (const auto& [side, outward] : {std::pair{ls, -1.f}, std::pair{rs, 1.f}}) {
                        if (side.line) {
                            const Eigen::Vector2f to(side.contactX, y0), d = to - side.from;
                            Eigen::Vector2f n(d.y(), -d.x());  // perpendicular, outwards and down
                            n.normalize();
                            if (n.y() > 0) n = -n;
                            const int count = int(std::ceil(d.norm() / step));
                            for (int k = 1; k < count; ++k) {
                                const Eigen::Vector2f q = side.from + d * (float(k) / float(count));
                                add({q.x(), q.y(), z}, {n.x(), n.y(), 0.f});
                                ++r.bottomPoints;
                            }
                            continue;
                        }
                        // The arc, sampled by angle at about grid_step spacing.
                        const Eigen::Vector2f d = (side.from - side.centre) / std::max(side.radius, 1e-6f);
                        const float start = std::atan2(d.y(), d.x());
                        const float end = -float(M_PI) / 2;  // straight down: the contact point
                        const int count = int(std::ceil(std::abs(end - start) * side.radius / step));
                        for (int k = 1; k < count; ++k) {
                            const float t = start + (end - start) * float(k) / float(count);
                            const Eigen::Vector2f dir(std::cos(t), std::sin(t));
                            const Eigen::Vector2f q = side.centre + side.radius * dir;
                            add({q.x(), q.y(), z}, {dir.x(), dir.y(), 0.f});
                            ++r.bottomPoints;
                        }
                    }
                    continue;
                }
                // The arcs overlap (a narrow section: toe or heel tip): the parabola below.
            }
            if (ids.size() < 2) continue;
            const auto [li, ri] = std::minmax_element(ids.begin(), ids.end(), byX);
            float lowest = 1e30f;
            for (std::size_t i : ids) lowest = std::min(lowest, in.points_mm[i].y());
            const Eigen::Vector3f left = in.points_mm[*li], right = in.points_mm[*ri];
            if (right.x() - left.x() < 2 * step) continue;
            ++r.sections;
            // The document's parabola y = lowest + a (x - c)^2 through both end points: c from
            // the ratio of the heights above the vertex, then a.
            const double h1 = std::max(1e-3f, left.y() - lowest), h2 = std::max(1e-3f, right.y() - lowest);
            const double s1 = std::sqrt(h1), s2 = std::sqrt(h2);
            const double c = (s2 * left.x() + s1 * right.x()) / (s1 + s2);
            const double a = h1 / std::pow(left.x() - c, 2);
            for (float x = left.x() + step; x < right.x(); x += step) {
                const double y = lowest + a * (x - c) * (x - c);
                const Eigen::Vector3f n = Eigen::Vector3f(float(2 * a * (x - c)), -1.f, 0.f).normalized();
                add({x, float(y), z}, n);
                ++r.bottomPoints;
            }
        }
    }
    if (report) *report = r;
    return out;
}

QString FillHolesStage::title() const {
    return QCoreApplication::translate("Stages", "Fill the top and the sole");
}

std::shared_ptr<const geometry::CloudData> FillHolesStage::compute(core::StageContext& ctx) const {
    auto in = ctx.input<geometry::CloudData>("cloud");
    auto out = std::make_shared<geometry::CloudData>();
    HoleFillReport r;
    out->cloud = fillHoles(in->cloud, options_, &r);
    out->source = in->source;
    out->seenPoints = std::min(in->seenPoints, in->cloud.size());  // fillHoles appends
    ctx.report(1.0, QCoreApplication::translate("Stages", "%1 points on top, %2 under the sole")
                        .arg(r.topPoints)
                        .arg(r.bottomPoints));
    return out;
}

}  // namespace pedis::surface
