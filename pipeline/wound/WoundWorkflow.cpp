#include "wound/WoundWorkflow.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <future>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/CloudIO.h"
#include "io/Images.h"
#include "io/MeshIO.h"
#include "wound/WoundCv.h"
#include "wound/WoundData.h"
#include "segmentation/wound/WoundTissue.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace pedis::wound {

QStringList writeWoundResults(const core::Pipeline& pipeline, const QString& dir) {
    if (!QDir().mkpath(dir))
        throw Error(
            QStringLiteral(
                "cannot create the output folder '%1'; check the path and that you may write there")
                .arg(dir));
    QStringList written;
    const auto result = [&](const QString& id) {
        return pipeline.hasStage(id) ? pipeline.result(id) : nullptr;
    };
    std::future<QString> overlay;
    if (auto r = std::dynamic_pointer_cast<const TwoViewReconstruction>(result("dense"))) {
        // Overlay: photo 1 with the reconstructed points (green) and the outline used (yellow),
        // drawn and encoded (a 12 MP PNG) on a second thread while the other files are written.
        overlay = std::async(std::launch::async, [r, dir]() -> QString {
            cv::Mat photo = QFileInfo::exists(r->photo1) ? readPhoto(r->photo1) : cv::Mat();
            if (!photo.empty() && !r->points_camera1.empty()) {
                std::vector<cv::Point3d> pts;
                for (const auto& p : r->points_camera1) pts.emplace_back(p.x(), p.y(), p.z());
                std::vector<cv::Point2d> px;
                cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                                  cameraMatrix(r->intrinsics), distortion(r->intrinsics), px);
                for (const auto& q : px) cv::circle(photo, q, 1, cv::Scalar(0, 255, 0), cv::FILLED);
                if (!r->outlineMask.isEmpty()) {
                    const cv::Mat m =
                        cv::imread(r->outlineMask.toStdString(), cv::IMREAD_GRAYSCALE);
                    if (m.size() == photo.size()) {
                        std::vector<std::vector<cv::Point>> contours;
                        cv::findContours(m > 127, contours, cv::RETR_EXTERNAL,
                                         cv::CHAIN_APPROX_NONE);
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
                const QString path = QDir(dir).filePath("wound_points_overlay.png");
                io::writePng(path, rgb);
                return path;
            }
            return {};
        });
    }
    if (auto m = std::dynamic_pointer_cast<const WoundMeasurements>(result("measure"))) {
        QJsonObject j = m->toJson();
        if (auto cal = std::dynamic_pointer_cast<const CameraCalibration>(result("calibration")))
            j["camera"] = toJson(*cal);
        j["frame"] = QStringLiteral("camera_1: OpenCV frame of the first photo's camera, mm");
        if (auto t =
                std::dynamic_pointer_cast<const segmentation::WoundTissueData>(result("tissue"))) {
            // Shares of the outline's pixels in photo 1 (sum 1); the WBP score (domain.md).
            j["tissue"] = QJsonObject{{"granulation", t->result.granulation},
                                      {"slough", t->result.slough},
                                      {"necrosis", t->result.necrosis},
                                      {"other", t->result.other}};
            j["wbp_tissue"] = t->result.wbp;
            j["exudate_score"] = t->exudateScore;  // entered by the clinician, 0 = not assessed
        }
        writeFileAtomically(QDir(dir).filePath("wound.json"),
                            QJsonDocument(j).toJson(QJsonDocument::Indented));
        written << QDir(dir).filePath("wound.json");
    }
    if (auto t = std::dynamic_pointer_cast<const segmentation::WoundTissueData>(result("tissue"));
        t && !t->result.labels.empty()) {
        // The tissue map in the classes' colours (segmentation::tissueClasses(): granulation
        // red, slough yellow, necrosis black, other white); transparent outside the wound
        // (RGBA PNG).
        const QString path = QDir(dir).filePath("wound_tissue.png");
        io::writePng(path, segmentation::tissueColourMap(t->result.labels));
        written << path;
    }
    if (auto mesh = std::dynamic_pointer_cast<const geometry::MeshData>(result("mesh"))) {
        io::writeMesh(mesh->mesh, QDir(dir).filePath("wound_mesh.ply"));
        written << QDir(dir).filePath("wound_mesh.ply");
    }
    if (auto r = std::dynamic_pointer_cast<const TwoViewReconstruction>(result("dense"))) {
        geometry::PointCloud c;
        c.frame = QStringLiteral("camera_1");
        for (const auto& p : r->points_camera1) c.points_mm.push_back(p.cast<float>());
        c.colors = r->colours;
        io::writeCloud(c, QDir(dir).filePath("wound_cloud.ply"));
        written << QDir(dir).filePath("wound_cloud.ply");
        if (const QString path = overlay.valid() ? overlay.get() : QString(); !path.isEmpty())
            written << path;
    }
    return written;
}

}  // namespace pedis::wound
