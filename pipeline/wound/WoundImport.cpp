#include "wound/WoundImport.h"
#include "core/SessionFiles.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <algorithm>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"

namespace pedis::wound {

QString createWoundSession(const QString& folder, const WoundImportOptions& o) {
    if (o.photos.size() < 2)
        throw Error(
            QStringLiteral(
                "import wound photos: %1 photo(s) chosen; choose two or more photos of the wound "
                "taken 10-20 degrees apart")
                .arg(o.photos.size()));
    if (o.cameraFile.isEmpty() && o.chessboardFolder.isEmpty())
        throw Error(QStringLiteral(
            "import wound photos: no camera calibration; choose the camera file or a folder of "
            "chessboard photos taken with the same camera"));
    if (!o.cameraFile.isEmpty() && !QFileInfo(o.cameraFile).isFile())
        throw Error(QStringLiteral("import wound photos: the camera file '%1' does not exist")
                        .arg(o.cameraFile));
    if (o.cameraFile.isEmpty() && !QFileInfo(o.chessboardFolder).isDir())
        throw Error(QStringLiteral("import wound photos: the chessboard folder '%1' does not exist")
                        .arg(o.chessboardFolder));
    const QDir dir(folder);
    if (dir.exists(core::Session::kFileName))
        throw Error(QStringLiteral(
                        "import wound photos: '%1' already holds a session; choose an empty folder")
                        .arg(QDir::toNativeSeparators(folder)));
    // Every photo readable and of photo 1's size (one camera, one resolution).
    io::RgbImage first;
    for (int i = 0; i < o.photos.size(); ++i) {
        io::RgbImage img = io::readRgbImage(o.photos[i]);
        if (i == 0)
            first = std::move(img);
        else if (img.width != first.width || img.height != first.height)
            throw Error(QStringLiteral("import wound photos: '%1' is %2 x %3 px but '%4' is %5 x "
                                       "%6 px; take both photos "
                                       "with the same camera and resolution")
                            .arg(o.photos[i])
                            .arg(img.width)
                            .arg(img.height)
                            .arg(o.photos[0])
                            .arg(first.width)
                            .arg(first.height));
    }
    const segmentation::SegmentOptions& so = o.segmentation;
    const auto knowledge = segmentation::methodUsesKnowledge(so.method)
                               ? segmentation::loadWoundKnowledgeCached(
                                     segmentation::resolveKnowledgePath(so.knowledgeFile))
                               : std::make_shared<const segmentation::WoundKnowledge>();
    const io::GrayImage mask = segmentation::segmentWound(first, *knowledge, so);
    if (std::none_of(mask.pixels.begin(), mask.pixels.end(), [](std::uint8_t v) { return v != 0; }))
        throw Error(QStringLiteral("import wound photos: no wound found in '%1' by the %2 "
                                   "segmentation; check that the "
                                   "wound is in view and in focus, or choose another method")
                        .arg(o.photos[0], so.method));

    if (!dir.mkpath(core::files::kPhotosFolder) || !dir.mkpath(core::files::kMasksFolder))
        throw Error(QStringLiteral("import wound photos: cannot create folders in '%1'; check that "
                                   "you may write there")
                        .arg(QDir::toNativeSeparators(folder)));
    QJsonArray photos;
    for (int i = 0; i < o.photos.size(); ++i) {
        const QString name = QStringLiteral("photos/photo_%1.%2")
                                 .arg(i + 1)
                                 .arg(QFileInfo(o.photos[i]).suffix().toLower());
        writeFileAtomically(dir.filePath(name), readWholeFile(o.photos[i]));
        photos.append(
            QJsonObject{{"file", name}, {"source", QFileInfo(o.photos[i]).absoluteFilePath()}});
    }
    io::writePng(dir.filePath(core::files::kAutomaticOutline), mask);

    core::Session s = core::Session::create(QStringLiteral("wound"));
    QJsonObject capture{{"photos", photos}, {"source", "import"}, {"outline_method", so.method}};
    if (o.cameraFile.isEmpty()) {
        QJsonArray files;
        const QDir cal(o.chessboardFolder);
        for (const QString& f : cal.entryList(
                 {"*.png", "*.jpg", "*.jpeg", "*.PNG", "*.JPG", "*.JPEG"}, QDir::Files, QDir::Name))
            files.append(cal.absoluteFilePath(f));
        if (files.isEmpty())
            throw Error(
                QStringLiteral(
                    "import wound photos: the chessboard folder '%1' holds no PNG or JPEG photo")
                    .arg(o.chessboardFolder));
        capture["calibration"] = QJsonObject{{"pattern", "chessboard"},
                                             {"files", files},
                                             {"inner_corners", QJsonArray{o.cols, o.rows}},
                                             {"square_mm", o.square_mm}};
    } else {
        s.setStageOptions("calibration",
                          {{"camera_file", QFileInfo(o.cameraFile).absoluteFilePath()}});
    }
    if (!o.twoViewOptions.isEmpty()) s.setStageOptions("two_view", o.twoViewOptions);
    if (o.markerSide_mm > 0)
        capture["marker"] = QJsonObject{
            {"dictionary", o.markerDictionary}, {"id", o.markerId}, {"side_mm", o.markerSide_mm}};
    s.json()["capture"] = capture;
    s.save(folder);
    return s.folder();
}

}  // namespace pedis::wound
