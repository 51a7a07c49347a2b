#include "workflows/Results.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <future>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/linegrid/LineGridCalibration.h"
#include "calibration/tower/TowerCalibration.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "core/SessionFiles.h"
#include "io/CloudIO.h"
#include "io/Images.h"
#include "io/MeshIO.h"
#include "measurement/FootMeasurement.h"
#include "measurement/MeasureFootStage.h"
#include "reconstruction/colour/Fusion.h"
#include "reconstruction/colour/SurfaceIoU.h"
#include "reconstruction/colour/VisualHull.h"
#include "segmentation/HsiSegmentation.h"
#include "segmentation/wound/WoundTissue.h"
#include "workflows/FootQualityChecks.h"
#include "workflows/StageIds.h"
#include "workflows/Workflows.h"
#include "wound/WoundCv.h"
#include "wound/WoundData.h"
#include "wound/WoundReview.h"

namespace pedis::workflows {
namespace {

using namespace core::files;

core::DataPtr resultOf(const core::Pipeline& pipeline, const QString& id) {
    return pipeline.hasStage(id) ? pipeline.result(id) : nullptr;
}

template <class T>
std::shared_ptr<const T> resultAs(const core::Pipeline& pipeline, const QString& id) {
    return std::dynamic_pointer_cast<const T>(resultOf(pipeline, id));
}

void makeFolder(const QString& dir) {
    if (!QDir().mkpath(dir))
        throw Error(
            QStringLiteral(
                "cannot create the output folder '%1'; check the path and that you may write there")
                .arg(dir));
}

void makeSubfolder(const QString& dir, const QString& sub) {
    if (!QDir(dir).mkpath(sub))
        throw Error(QStringLiteral("cannot create '%1/%2'; check that you may write there").arg(dir, sub));
}

/// The foot measurement stages with a result: {side, measure stage, measured mesh stage}.
struct MeasuredFoot {
    QString side, measureStage, meshStage;
    std::shared_ptr<const measurement::FootMeasurementData> data;
};
std::vector<MeasuredFoot> measuredFeet(const core::Pipeline& pipeline) {
    std::vector<MeasuredFoot> feet;
    for (const QString& side : ids::feet())
        if (auto m = resultAs<measurement::FootMeasurementData>(pipeline, ids::footMeasure(side)))
            feet.push_back({side, ids::footMeasure(side), ids::footMesh(side), m});
    const QString single = QString::fromLatin1(ids::kMeasure);  // foot-mesh: one foot, by anatomy
    if (auto m = resultAs<measurement::FootMeasurementData>(pipeline, single))
        feet.push_back({measurement::footSideName(m->measurements.landmarks.side), single,
                        ids::meshOfMeasure(single), m});
    return feet;
}

QByteArray resultBytes(const QJsonObject& o) { return QJsonDocument(o).toJson(QJsonDocument::Indented); }

/// The stage times (ms) and each stage's [started, finished] from the first stage's start.
void addTimings(const core::Pipeline& pipeline, QJsonObject& out) {
    QJsonObject timings, timeline;
    qint64 firstStart = std::numeric_limits<qint64>::max();
    for (const QString& id : pipeline.stageIds())
        if (pipeline.state(id).startedAtMs >= 0)
            firstStart = std::min(firstStart, pipeline.state(id).startedAtMs);
    for (const QString& id : pipeline.stageIds()) {
        const core::StageState st = pipeline.state(id);
        timings[id] = st.durationMs;
        if (st.startedAtMs >= 0)
            timeline[id] = QJsonArray{st.startedAtMs - firstStart, st.finishedAtMs - firstStart};
    }
    out["timings_ms"] = timings;
    out["timeline_ms"] = timeline;
}

QJsonObject tissueJson(const segmentation::TissueResult& t) {
    // Shares of the outline's pixels in photo 1 (sum 1).
    return QJsonObject{{"granulation", t.granulation},
                       {"slough", t.slough},
                       {"necrosis", t.necrosis},
                       {"other", t.other}};
}

/// Photo 1 with the reconstructed points (green) and the outline used (yellow).
QString writePointsOverlay(const wound::TwoViewReconstruction& r, const QString& dir) {
    cv::Mat photo = QFileInfo::exists(r.photo1) ? wound::readPhoto(r.photo1) : cv::Mat();
    if (photo.empty() || r.points_camera1.empty()) return {};
    std::vector<cv::Point3d> pts;
    for (const auto& p : r.points_camera1) pts.emplace_back(p.x(), p.y(), p.z());
    std::vector<cv::Point2d> px;
    cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), wound::cameraMatrix(r.intrinsics),
                      wound::distortion(r.intrinsics), px);
    for (const auto& q : px) cv::circle(photo, q, 1, cv::Scalar(0, 255, 0), cv::FILLED);
    if (!r.outlineMask.isEmpty()) {
        const cv::Mat m = cv::imread(r.outlineMask.toStdString(), cv::IMREAD_GRAYSCALE);
        if (m.size() == photo.size()) {
            std::vector<std::vector<cv::Point>> contours;
            cv::findContours(m > 127, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
            cv::drawContours(photo, contours, -1, cv::Scalar(0, 255, 255), 1);
        }
    }
    io::RgbImage rgb;  // io's codec takes R G B; the photo is B G R
    rgb.width = photo.cols;
    rgb.height = photo.rows;
    rgb.channels = 3;
    rgb.pixels.resize(std::size_t(photo.total()) * 3);
    cv::Mat wrapped(photo.rows, photo.cols, CV_8UC3, rgb.pixels.data());
    cv::cvtColor(photo, wrapped, cv::COLOR_BGR2RGB);
    const QString path = QDir(dir).filePath(QString::fromLatin1(kWoundPointsOverlay));
    io::writePng(path, rgb);
    return path;
}

}  // namespace

namespace {

/// footMeasurementsJson with the IR masks already computed (writeFootResults writes them too).
QJsonObject footJson(const core::Pipeline& pipeline, const FootReviews* review,
                     const std::vector<reconstruction::IrMaskOverlay>& masks) {
    QJsonObject m{{"units", "mm"}};
    // Plausibility (issue 19 part 6) on the values written here: the pair's and every foot's
    // flags in "quality", each foot's own also in its object.
    const measurement::QualityReport quality = footQuality(pipeline, review);
    for (const MeasuredFoot& f : measuredFeet(pipeline)) {
        QJsonObject foot =
            review && review->contains(f.side) && measurement::isEdited(review->value(f.side))
                ? measurement::reviewFootJson(review->value(f.side))
                : measurement::toJson(f.data->measurements);
        foot["quality"] = measurement::toJson(quality.flagsOf(f.side));
        m[f.side] = foot;
    }
    if (!quality.feet.isEmpty()) m["quality"] = measurement::toJson(quality);
    if (auto cal = resultAs<calibration::TowerCalibration>(pipeline, ids::kCalibration))
        m["calibration"] = calibration::toJson(*cal);
    if (auto cal = resultAs<calibration::ColourCalibration>(pipeline, ids::kCalibration))
        m["calibration"] = cal->toJson();
    if (auto hull = resultAs<reconstruction::HullData>(pipeline, ids::kHull)) m["hull"] = hull->toJson();
    QJsonObject fusion;  // colour rig with RGB-D clouds: points per source, registration residual
    for (const QString& side : ids::feet())
        if (auto f = resultAs<reconstruction::FusionData>(pipeline, ids::footFused(side)))
            fusion[side] = f->toJson();
    if (!fusion.isEmpty()) m["fusion"] = fusion;
    if (auto s = resultAs<reconstruction::SurfaceIoUData>(pipeline, ids::kSurfaceIoU))
        m["surface"] = s->toJson();  // the final meshes reprojected (hull: the voxel cubes)
    if (auto sil = resultAs<segmentation::SilhouetteSet>(pipeline, ids::kSilhouettes)) {
        QJsonArray files;
        for (const segmentation::ViewSilhouette& v : sil->views)
            files.append(QJsonObject{{"camera", v.camera},
                                     {"silhouette", "silhouettes/" + v.camera + ".png"},
                                     {"background_hue_deg", v.backgroundHue_deg}});
        m["silhouettes"] = files;
    }
    if (!masks.empty()) {
        // RGB-D rig: each camera's IR mask (document 001 §4.2) with the fractions of its depth
        // pixels (overlays/<camera>.png).
        QJsonArray files;
        for (const auto& o : masks)
            files.append(QJsonObject{{"camera", o.camera},
                                     {"overlay", "overlays/" + o.camera + ".png"},
                                     {"depth_px", qint64(o.depthPixels)},
                                     {"removed_px", qint64(o.removedPixels)},
                                     {"band_rejected_px", qint64(o.bandRejectedPixels)},
                                     {"removed_fraction", o.removedFraction},
                                     {"band_rejected_fraction", o.bandRejectedFraction}});
        m["ir_masks"] = files;
    }
    // Issue 19 part 1: the input files' units, given or inferred (--units auto).
    if (auto c = resultAs<geometry::CameraClouds>(pipeline, ids::kClouds); c && !c->inputUnits.isEmpty())
        m["input_units"] = QJsonObject{{"units", c->inputUnits}, {"inferred", c->unitsInferred}};
    if (auto l = resultAs<geometry::MeshData>(pipeline, ids::kLoad); l && !l->inputUnits.isEmpty())
        m["input_units"] = QJsonObject{{"units", l->inputUnits}, {"inferred", l->unitsInferred}};
    addTimings(pipeline, m);
    return m;
}

}  // namespace

QJsonObject footMeasurementsJson(const core::Pipeline& pipeline, const FootReviews* review) {
    return footJson(pipeline, review, irMaskOverlays(pipeline));
}

QStringList writeFootResults(const core::Pipeline& pipeline, const QString& dir, const FootReviews* review) {
    makeFolder(dir);
    const QDir d(dir);
    QStringList written;
    const auto write = [&](const QString& name, const QByteArray& bytes) {
        writeFileAtomically(d.filePath(name), bytes);
        written << d.filePath(name);
    };
    for (const MeasuredFoot& f : measuredFeet(pipeline))
        if (auto mesh = resultAs<geometry::MeshData>(pipeline, f.meshStage))
            for (const QString ext : {QStringLiteral("ply"), QStringLiteral("stl")}) {
                io::writeMesh(mesh->mesh, d.filePath(footMeshFile(f.side, ext)));
                written << d.filePath(footMeshFile(f.side, ext));
            }
    // Colour rig: every view's silhouette (255 = foot) with its overlay on the foot image.
    if (auto sil = resultAs<segmentation::SilhouetteSet>(pipeline, ids::kSilhouettes)) {
        makeSubfolder(dir, QStringLiteral("silhouettes"));
        makeSubfolder(dir, QStringLiteral("overlays"));
        for (const segmentation::ViewSilhouette& v : sil->views) {
            io::writePng(d.filePath("silhouettes/" + v.camera + ".png"), v.mask);
            written << d.filePath("silhouettes/" + v.camera + ".png");
            if (!v.overlay.empty()) {
                io::writePng(d.filePath("overlays/" + v.camera + ".png"), v.overlay);
                written << d.filePath("overlays/" + v.camera + ".png");
            }
        }
    }
    // RGB-D rig: IR grey, removed reflections red, band-pass-rejected blue.
    const auto masks = irMaskOverlays(pipeline);
    if (!masks.empty()) {
        makeSubfolder(dir, QStringLiteral("overlays"));
        for (const auto& o : masks) {
            io::writePng(d.filePath("overlays/" + o.camera + ".png"), o.overlay);
            written << d.filePath("overlays/" + o.camera + ".png");
        }
    }
    // The review first: measurements.json, which names it, last.
    if (review && !review->isEmpty())
        write(QString::fromLatin1(kLandmarks), measurement::landmarksJson(*review));
    write(QString::fromLatin1(kMeasurements), resultBytes(footJson(pipeline, review, masks)));
    return written;
}

QJsonObject woundJson(const core::Pipeline& pipeline, const WoundReviewState* review) {
    const auto measured = resultAs<wound::WoundMeasurements>(pipeline, ids::kMeasure);
    if (!measured) return {};
    const bool edited = review && review->edited && review->remeasured;
    QJsonObject j = edited ? review->remeasured->measurements.toJson() : measured->toJson();
    if (auto cal = resultAs<wound::CameraCalibration>(pipeline, ids::kCalibration))
        j["camera"] = wound::toJson(*cal);
    j["frame"] = QStringLiteral("camera_1: OpenCV frame of the first photo's camera, mm");
    const auto tissue = resultAs<segmentation::WoundTissueData>(pipeline, ids::kTissue);
    if (edited || tissue) {
        // Shares of the outline's pixels in photo 1 (sum 1); the WBP score (domain.md).
        const segmentation::TissueResult& t = edited ? review->remeasured->tissue : tissue->result;
        j["tissue"] = tissueJson(t);
        j["wbp_tissue"] = t.wbp;
        // Entered by the clinician, 0 = not assessed.
        j["exudate_score"] = review ? review->exudateScore : tissue->exudateScore;
    }
    if (edited)
        j["review"] = QJsonObject{{"outline_mask", review->outlineMask}, {"edited", true}};
    return j;
}

QStringList writeWoundResults(const core::Pipeline& pipeline, const QString& dir,
                              const WoundReviewState* review, const ResultFileOptions& options) {
    makeFolder(dir);
    const QDir d(dir);
    QStringList written;
    const auto dense = resultAs<wound::TwoViewReconstruction>(pipeline, ids::kDense);
    std::future<QString> overlay;
    if (dense && options.woundPointsOverlay)
        // Drawn and encoded (a 12 MP PNG) on a second thread while the other files are written.
        overlay = std::async(std::launch::async, [dense, dir] { return writePointsOverlay(*dense, dir); });
    if (const QJsonObject j = woundJson(pipeline, review); !j.isEmpty()) {
        writeFileAtomically(d.filePath(QString::fromLatin1(kWound)), resultBytes(j));
        written << d.filePath(QString::fromLatin1(kWound));
    }
    const bool edited = review && review->edited && review->remeasured;
    const auto tissue = resultAs<segmentation::WoundTissueData>(pipeline, ids::kTissue);
    const io::GrayImage* labels = edited ? &review->remeasured->tissue.labels
                                  : tissue ? &tissue->result.labels
                                           : nullptr;
    if (labels && !labels->empty()) {
        // The tissue map in the classes' colours (segmentation::tissueClasses()); transparent
        // outside the wound (RGBA PNG).
        io::writePng(d.filePath(QString::fromLatin1(kWoundTissue)), segmentation::tissueColourMap(*labels));
        written << d.filePath(QString::fromLatin1(kWoundTissue));
    }
    if (auto mesh = resultAs<geometry::MeshData>(pipeline, ids::kMesh)) {
        io::writeMesh(mesh->mesh, d.filePath(QString::fromLatin1(kWoundMesh)));
        written << d.filePath(QString::fromLatin1(kWoundMesh));
    }
    if (dense) {
        geometry::PointCloud c;
        c.frame = QStringLiteral("camera_1");
        for (const auto& p : dense->points_camera1) c.points_mm.push_back(p.cast<float>());
        c.colors = dense->colours;
        io::writeCloud(c, d.filePath(QString::fromLatin1(kWoundCloud)));
        written << d.filePath(QString::fromLatin1(kWoundCloud));
        if (const QString path = overlay.valid() ? overlay.get() : QString(); !path.isEmpty())
            written << path;
    }
    return written;
}

QStringList writeResults(const QString& pipelineId, const core::Pipeline& pipeline, const QString& dir,
                         const FootReviews* footReview, const WoundReviewState* woundReview,
                         const ResultFileOptions& options) {
    if (pipelineId == QLatin1String(ids::kWoundPipeline))
        return writeWoundResults(pipeline, dir, woundReview, options);
    return writeFootResults(pipeline, dir, footReview);
}

FootReviewFiles readFootReviewFiles(const QString& dir) {
    const QString whatToDo = QStringLiteral("fix or remove it");
    FootReviewFiles f;
    f.landmarks = core::readJsonObjectFile(QDir(dir).filePath(QString::fromLatin1(kLandmarks)), whatToDo)
                      .value_or(QJsonObject());
    f.measurements = core::readJsonObjectFile(QDir(dir).filePath(QString::fromLatin1(kMeasurements)), whatToDo)
                         .value_or(QJsonObject());
    return f;
}

std::optional<SavedWoundReview> readWoundReview(const QString& dir) {
    const std::optional<QJsonObject> j = core::readJsonObjectFile(
        QDir(dir).filePath(QString::fromLatin1(kWound)),
        QStringLiteral("run the wound pipeline again to rewrite it"));
    if (!j) return std::nullopt;
    SavedWoundReview r;
    r.exudateSet = j->contains("exudate_score");
    r.exudateScore = std::clamp(j->value("exudate_score").toInt(), 0, 3);
    const QJsonObject review = j->value("review").toObject();
    r.edited = review.value("edited").toBool();
    if (r.edited) r.outlineMask = QDir(dir).absoluteFilePath(review.value("outline_mask").toString());
    return r;
}

}  // namespace pedis::workflows
