#include "wound/WoundReview.h"

#include <QElapsedTimer>
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"
#include "render/ColourMap.h"
#include "wound/WoundCv.h"
#include "wound/WoundMeasureCore.h"

namespace pedis::wound {

struct WoundRemeasurer::Impl {
    std::shared_ptr<const TwoViewReconstruction> r;
    std::shared_ptr<const geometry::TriangleMesh> mesh;
    io::RgbImage photo;
    WoundMeasureOptions measureOptions;
    segmentation::TissueOptions tissueOptions;
    cv::Mat zu;  // mesh depth per undistorted pixel
};

WoundRemeasurer::WoundRemeasurer(std::shared_ptr<const TwoViewReconstruction> reconstruction,
                                 std::shared_ptr<const geometry::TriangleMesh> mesh,
                                 io::RgbImage photo1, WoundMeasureOptions measureOptions,
                                 segmentation::TissueOptions tissueOptions) {
    if (!reconstruction || !mesh || mesh->triangles.empty())
        throw Error(QStringLiteral(
            "wound review: no reconstructed wound mesh; run the wound pipeline first"));
    const geometry::Intrinsics& cam = reconstruction->intrinsics;
    if (photo1.width != cam.width || photo1.height != cam.height || photo1.channels != 3)
        throw Error(
            QStringLiteral(
                "wound review: photo 1 is %1 x %2 px but the camera is %3 x %4 px; use the photo "
                "the reconstruction was made from")
                .arg(photo1.width)
                .arg(photo1.height)
                .arg(cam.width)
                .arg(cam.height));
    auto d = std::make_shared<Impl>();
    d->r = std::move(reconstruction);
    d->mesh = std::move(mesh);
    d->photo = std::move(photo1);
    d->measureOptions = std::move(measureOptions);
    d->tissueOptions = std::move(tissueOptions);
    d->zu = rasteriseDepth(*d->mesh, measuringCamera(cam, d->measureOptions));
    d_ = std::move(d);
}

WoundRemeasurer::~WoundRemeasurer() = default;

int WoundRemeasurer::width() const {
    return d_->r->intrinsics.width;
}
int WoundRemeasurer::height() const {
    return d_->r->intrinsics.height;
}

WoundReviewResult WoundRemeasurer::measure(const io::GrayImage& mask) const {
    QElapsedTimer timer;
    timer.start();
    if (mask.width != width() || mask.height != height() || mask.channels != 1)
        throw Error(
            QStringLiteral("wound review: the outline mask is %1 x %2 px, photo 1 is %3 x %4 px")
                .arg(mask.width)
                .arg(mask.height)
                .arg(width())
                .arg(height()));
    cv::Mat m(mask.height, mask.width, CV_8U, const_cast<std::uint8_t*>(mask.pixels.data()));
    cv::Mat binary = m > 0;  // 0 / 255
    checkNotTouchingBorder(binary, QStringLiteral("the edited outline"));
    WoundReviewResult out;
    WoundMeasureExtras extras;
    out.measurements =
        measureWoundMask(*d_->r, *d_->mesh, d_->zu, binary, d_->measureOptions, &extras);
    out.vertexDepth = std::move(extras.vertexDepth);
    out.vertexInWound = std::move(extras.vertexInWound);
    out.edge_camera1 = std::move(extras.edge_camera1);
    out.tissue = segmentation::classifyTissue(d_->photo, mask, d_->tissueOptions);
    out.seconds = double(timer.nsecsElapsed()) * 1e-9;
    return out;
}

QJsonObject reviewedWoundJson(const WoundReviewResult& r, int exudateScore,
                              const QString& outlineMask, bool edited) {
    QJsonObject j = r.measurements.toJson();
    const auto& t = r.tissue;
    j["tissue"] = QJsonObject{{"granulation", t.granulation},
                              {"slough", t.slough},
                              {"necrosis", t.necrosis},
                              {"other", t.other}};
    j["wbp_tissue"] = t.wbp;
    j["exudate_score"] = exudateScore;  // entered by the clinician, 0 = not assessed
    j["frame"] = QStringLiteral("camera_1: OpenCV frame of the first photo's camera, mm");
    j["review"] = QJsonObject{{"outline_mask", outlineMask}, {"edited", edited}};
    return j;
}

WoundDepthMap woundDepthMap(const WoundReviewResult& r, const geometry::TriangleMesh& mesh) {
    if (r.vertexDepth.size() != mesh.vertices_mm.size())
        throw Error(QStringLiteral("wound depth map: %1 depths for a mesh of %2 vertices; measure "
                                   "the outline on this mesh again")
                        .arg(r.vertexDepth.size())
                        .arg(mesh.vertices_mm.size()));
    float deepest = 0;
    for (std::size_t i = 0; i < r.vertexDepth.size() && i < r.vertexInWound.size(); ++i)
        if (r.vertexInWound[i]) deepest = std::max(deepest, r.vertexDepth[i]);
    WoundDepthMap map;
    map.hi = std::max(1e-3f, deepest);
    auto coloured = std::make_shared<geometry::TriangleMesh>(mesh);
    coloured->colors = render::ColourMap{map.lo, map.hi}.colours(r.vertexDepth);
    map.mesh = std::move(coloured);
    return map;
}

}  // namespace pedis::wound
