#pragma once
// A new wound session from photos taken elsewhere (issue #6, wound workflow part 1; File >
// Import wound photos): the photos are copied into the session folder, photo 1 is segmented
// (segmentation, the U-Net by default) into masks/photo_1_outline.png (the automatic outline the
// review starts from), and session.json names the photos, the calibration (a camera file, or a
// folder of chessboard photos calibrated by the pipeline's first stage) and the marker.
//
//   WoundImportOptions o;  o.photos = {"a.jpg", "b.jpg"};  o.chessboardFolder = "calib/";
//   o.markerSide_mm = 20;
//   createWoundSession("/scans/wound-3", o);   // then open it: the wound pipeline runs on it
#include <QString>
#include <QStringList>
#include <QVariantMap>

#include "segmentation/wound/WoundSegmentation.h"

namespace pedis::wound {

struct WoundImportOptions {
    QStringList photos;        ///< two or more photos of the wound, 10-20 degrees apart (§2.3)
    QString cameraFile;        ///< camera file (pedis-cli calibrate chessboard --out); or
    QString chessboardFolder;  ///< folder of chessboard photos (calibrated when the pipeline runs)
    int cols = 9, rows = 6;    ///< inner corners of the chessboard
    double square_mm = 10;     ///< side of a chessboard square, mm
    double markerSide_mm = 0;  ///< printed ArUco marker's side, mm; 0 = no marker (relative only)
    QString markerDictionary = QStringLiteral("DICT_4X4_50");
    int markerId = 0;
    segmentation::SegmentOptions segmentation;  ///< outline of photo 1 (net by default)
    QVariantMap twoViewOptions;  ///< stage two_view's options for the session (e.g. min_sharpness)
};

/// Writes the session into `folder` (created; refused when it already holds a session.json) and
/// returns its absolute path. Throws pedis::Error naming what is wrong (fewer than two photos, a
/// photo unreadable or of another size, no calibration given, no wound found in photo 1).
QString createWoundSession(const QString& folder, const WoundImportOptions& options);

}  // namespace pedis::wound
