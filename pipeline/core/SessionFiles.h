#pragma once
// The files of a session folder and of its results, named in one place, and the one rule for
// where a session's results are. workflows/Results writes and reads the result files; the
// reports, the exports and the records import read them through the functions below.
//
//   SESSION/session.json              the capture (core::Session)
//   SESSION/[results/]measurements.json, landmarks.json, left.ply|stl, right.ply|stl
//   SESSION/[results/]wound.json, wound_mesh.ply, wound_cloud.ply, wound_tissue.png
#include <QJsonObject>
#include <QString>

namespace pedis::core::files {

inline constexpr char kSession[] = "session.json";
inline constexpr char kResultsFolder[] = "results";  ///< SESSION/results, as `run --out` writes it
inline constexpr char kMeasurements[] = "measurements.json";
inline constexpr char kLandmarks[] = "landmarks.json";
inline constexpr char kWound[] = "wound.json";
inline constexpr char kWoundMesh[] = "wound_mesh.ply";
inline constexpr char kWoundCloud[] = "wound_cloud.ply";
inline constexpr char kWoundTissue[] = "wound_tissue.png";
inline constexpr char kWoundPointsOverlay[] = "wound_points_overlay.png";
// The capture: what the rigs, the imports and the simulators write, and the stages read.
inline constexpr char kFramesFolder[] = "frames";  ///< RGB-D: frames/<camera>/depth_<k>.png, ir_<k>.png
inline constexpr char kCalibrationFolder[] = "calibration";
inline constexpr char kTowerFramesFolder[] = "calibration/tower";  ///< the tower block's frames
inline constexpr char kLineGridPoints[] = "calibration/linegrid_points.json";
inline constexpr char kPhotosFolder[] = "photos";
inline constexpr char kMasksFolder[] = "masks";
inline constexpr char kAutomaticOutline[] = "masks/photo_1_outline.png";
inline constexpr char kEditedOutline[] = "masks/photo_1_outline_edited.png";

/// "calibration/<method>_calibration.json" (method "tower" or "linegrid").
QString calibrationFile(const QString& method);
/// "calibration/linegrid_<camera>.png": a colour camera's image of the line grid.
QString lineGridImage(const QString& camera);
/// "frames/<camera>.png": a colour camera's frame of the feet.
QString colourFrame(const QString& camera);
/// "photos/photo_<number>.<ext>" (number from 1).
QString woundPhoto(int number, const QString& extension);
/// "masks/photo_<number>_outline.png" and "_tissue.png": a photo's wound outline and tissue masks.
QString outlineMask(int number);
QString tissueMask(int number);
/// "calibration/chessboard_<nn>.jpg" (number from 1, two digits).
QString chessboardPhoto(int number);

/// "<side>.<ext>": a foot's mesh in a results folder (side "left" or "right").
QString footMeshFile(const QString& side, const QString& extension);

/// True when `folder` holds measurements.json or wound.json.
bool holdsResults(const QString& folder);
/// Where a session's results are: SESSION/results when it holds results, else SESSION itself
/// (the GUI saves its review in the session folder).
QString resultsFolderOf(const QString& sessionFolder);

/// One foot object of measurements.json as a clinician saw it: the computed values, with the
/// "reported" ones (typed overrides, re-measured landmarks) taking their place where the foot
/// was reviewed.
QJsonObject reportedFootValues(const QJsonObject& foot);

}  // namespace pedis::core::files
