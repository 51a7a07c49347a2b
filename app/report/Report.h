#pragma once
// The PDF report of one visit (issue #7 part 4), written with QPdfWriter (QtGui, hence in app/):
// patient header (or "anonymous"), 3D snapshots, the measurement table with each measurement's
// definition (measurement/MeasurementDefinitions.h), for a wound the photo with its outline and
// the tissue map, and the follow-up plot when a series is given. Both executables link it; the
// caller supplies the snapshots (pedis-cli renders them headless through OffscreenRenderer).
// Needs a QGuiApplication (pedis-cli creates one on the offscreen platform for `report`).
//
//   ReportOptions o;  o.anonymise = true;
//   ReportSummary s = writeVisitReport(loadSessionRecord("visit-1"), o, renderHeadless, "v1.pdf");
#include <Eigen/Core>
#include <QList>
#include <QRectF>
#include <QSet>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

#include "geometry/Mesh.h"
#include "io/export/SessionRecord.h"
#include "io/Images.h"

class QPagedPaintDevice;

namespace pedis::report {

/// How a snapshot looks at the meshes: the camera sits along `direction` (from the meshes'
/// centre towards the camera, in the meshes' frame) with `up` up; the view is framed to fit.
struct SnapshotView {
    QString name;  ///< caption, e.g. "front, from above"
    Eigen::Vector3d direction{0, 0, 1};
    Eigen::Vector3d up{0, 1, 0};
};
/// Renders `meshes` (mm) to a `widthPx` x `heightPx` RGBA image (channels = 4).
using SnapshotFunction = std::function<io::RgbaImage(
    const std::vector<geometry::TriangleMesh>& meshes, const SnapshotView& view, int widthPx, int heightPx)>;

/// The views of a report: foot (world frame: Y up, Z heel to toe) or wound (camera_1 frame).
QList<SnapshotView> snapshotViews(const exports::SessionRecord& record);

struct ReportOptions {
    bool anonymise = false;   ///< no name or identifier on any page
    bool overwrite = false;   ///< replace an existing PDF (the user confirmed)
    /// Series over visits: each plotted (one plot after another), or with followUpAsTable one
    /// table (a row per series: its value at each visit date and the change from the first).
    QList<exports::FollowUpSeries> followUps;
    bool followUpAsTable = false;
    /// The rows ("group/key", e.g. "right/instep_girth") whose value differs from the pipeline's
    /// result (a moved landmark, a typed value, an edited outline): marked "(edited)" in the
    /// table, with a note saying so (issue 20, item 1).
    QSet<QString> editedRows;
    /// The meshes to draw (mm, the record's frame) instead of reading record.meshFiles: the GUI's
    /// review in memory (issue 20, item 1).
    std::vector<geometry::TriangleMesh> meshes;
    /// The outline (photo 1 px, 255 inside) instead of reading record.outlineMask (the GUI's
    /// edited outline in memory).
    io::GrayImage outlineMask;
};

/// Where a figure landed: page (1-based) and its rectangle as fractions of the page (0-1, from
/// the top-left corner), so that tests can find it in a rendered page.
struct PlacedFigure {
    QString what;  ///< "snapshot", "photo", "tissue", "follow-up", "follow-up table"
    int page = 1;
    QRectF pageFraction;
};
struct ReportSummary {
    int pages = 0;
    QList<PlacedFigure> figures;
    QStringList measurementNames;
};

/// Paints the report on `device` (a QPdfWriter, or a QPrinter for printing from the GUI), A4 or
/// the printer's page, starting new pages as needed.
ReportSummary paintVisitReport(QPagedPaintDevice& device, const exports::SessionRecord& record,
                               const ReportOptions& options, const SnapshotFunction& snapshot);

/// Writes the PDF atomically to `pdfPath`. Throws pedis::Error when the file exists (and not
/// options.overwrite), a mesh or the photo cannot be read, or the PDF cannot be written.
ReportSummary writeVisitReport(const exports::SessionRecord& record, const ReportOptions& options,
                               const SnapshotFunction& snapshot, const QString& pdfPath);

}  // namespace pedis::report
