#pragma once
// Wiring of the foot review (issue #6, foot workflow parts 7-9): the landmarks P1-P8 (and the
// longest toe tip) as handles in the 3D view, girth planes and section curves, live
// recomputation while a handle is dragged, overrides, the measurement table, undo/redo of every
// edit, and the session files landmarks.json / measurements.json. Every computation is
// measurement::remeasureWithLandmark & co. (pipeline/measurement); this class only connects.
#include <QJsonObject>
#include <QMap>
#include <QObject>
#include <QThreadPool>
#include <memory>
#include <optional>

#include "QualityBanner.h"
#include "geometry/Mesh.h"
#include "measurement/FootQuality.h"
#include "measurement/FootReview.h"

class QUndoStack;

namespace pedis::widgets {
class MeasurementTable;
class VtkView;
}  // namespace pedis::widgets

namespace pedis::app {

/// The banner's rows for the plausibility flags of `quality` (issue 19 part 6): one per foot in
/// `shownFeet` with flags, and one for the pair's when both are shown; the figures of every
/// flag in its row's tooltip.
QList<widgets::QualityBanner::Row> qualityBannerRows(const measurement::QualityReport& quality,
                                                     const QStringList& shownFeet);

class FootReviewController : public QObject {
    Q_OBJECT
  public:
    FootReviewController(widgets::VtkView* view, widgets::MeasurementTable* table, QUndoStack* undo,
                         QObject* parent = nullptr);
    ~FootReviewController() override;  ///< waits for a re-measure still running

    /// A foot measured by the pipeline; `meshItem` names its mesh in the 3D view. Landmarks
    /// moved and values typed before (same session, or a saved review, see setSavedReview) are
    /// applied again: the overrides at once, moved landmarks by the worker's exact re-measure
    /// (isRemeasuring() until remeasured(side)).
    void setFoot(const QString& side, std::shared_ptr<const geometry::MeshData> mesh,
                 const QString& meshItem, const measurement::FootMeasurements& automatic,
                 const measurement::MeasureOptions& options);
    /// Forgets every foot and the saved review (new pipeline).
    void clear();
    /// The landmarks.json and measurements.json objects of a session, applied to each foot when
    /// the pipeline delivers it.
    void setSavedReview(const QJsonObject& landmarks, const QJsonObject& measurements);

    const QMap<QString, measurement::FootReview>& feet() const { return feet_; }
    /// feet() with the landmarks of an edit whose exact re-measure is still running (its
    /// measurements are still the previous ones): what the autosave keeps, so that a crash
    /// during the re-measure loses no landmark (issue 20, item 2).
    QMap<QString, measurement::FootReview> feetWithPendingLandmarks() const;
    std::shared_ptr<const geometry::MeshData> mesh(const QString& side) const;

    /// Undoable edits (QUndoStack). Positions are world mm; values mm. A move after a drag
    /// undoes to the landmarks from before the drag.
    void moveLandmark(const QString& side, const QString& key, const Eigen::Vector3d& to_mm);
    void overrideMeasurement(const QString& side, const QString& key, double value_mm);
    void resetMeasurement(const QString& side, const QString& key);

    /// Applied by the undo commands (no undo entry). The handles move at once; the exact
    /// re-measure (0.6-2 s) runs on a worker and its result replaces the foot's measurements on
    /// the GUI thread (remeasured() then); a newer edit of the same foot supersedes it.
    void applyLandmarks(const QString& side, const measurement::FootLandmarks& landmarks);
    /// True while an exact re-measure is running: feet() still holds the previous values.
    bool isRemeasuring() const { return pending_ > 0; }
    /// Runs the event loop until no re-measure is running (or `timeoutMs`); returns !isRemeasuring().
    bool waitForRemeasure(int timeoutMs = 30000);
    void applyOverride(const QString& side, const QString& key, std::optional<double> value_mm);

    /// Milliseconds of the last recomputation while dragging (-1 before any).
    double lastDragRemeasureMs() const { return lastDragMs_; }

  signals:
    void changed();
    /// Something the user should read (also logged).
    void message(const QString& text);
    /// Transient status (the timing of each drag step): status bar only.
    void status(const QString& text);
    /// The exact measurements of `side` are in feet() (after applyLandmarks).
    void remeasured(const QString& side);

  private:
    struct Foot {
        std::shared_ptr<const geometry::MeshData> mesh;
        QString meshItem;
        measurement::MeasureOptions options;
    };
    void drawFoot(const QString& side, const QStringList& girthKeys);
    void drawHandles(const QString& side);
    void refreshTable();
    void onDragged(const QString& side, const QString& key, const Eigen::Vector3d& pos_mm);
    void finishRemeasure(const QString& side, quint64 generation,
                         std::shared_ptr<const measurement::FootMeasurements> result,
                         const QString& error);
    /// The landmarks the foot has, or will have when its pending re-measure lands.
    measurement::FootLandmarks currentLandmarks(const QString& side) const;

    widgets::VtkView* view_;
    widgets::MeasurementTable* table_;
    QUndoStack* undo_;
    QMap<QString, Foot> data_;
    QMap<QString, measurement::FootReview> feet_;
    QJsonObject savedLandmarks_, savedMeasurements_;
    double lastDragMs_ = -1;
    /// Landmarks of the foot being dragged, as they were when the drag began.
    std::optional<measurement::FootLandmarks> dragStart_;
    QString dragStartSide_;
    /// Exact re-measures; per foot, only the latest edit's result is applied.
    QThreadPool pool_;
    QMap<QString, quint64> generation_;
    QMap<QString, measurement::FootLandmarks> pendingLandmarks_;
    int pending_ = 0;
};

}  // namespace pedis::app
