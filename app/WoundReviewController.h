#pragma once
// Wiring of the wound review (issue #6, wound workflow parts 2-4): photo 1 with the outline and
// tissue overlays and the editing tools (WoundReviewPanel), the 3D wound mesh with its boundary
// and depth colour map, the measurements panel, undo/redo of every outline edit and of the
// exudate score, and the session files (masks/photo_1_outline_edited.png, wound.json). Every
// computation is pipeline/wound's (wound::WoundRemeasurer, wound::woundDepthMap), run on the
// controller's QThreadPool worker; results come back queued, and a newer request supersedes an
// older one still on its way.
#include <QImage>
#include <QJsonObject>
#include <QObject>
#include <QThreadPool>
#include <memory>
#include <optional>

#include "geometry/Mesh.h"
#include "workflows/Results.h"
#include "wound/WoundReview.h"

class QUndoStack;

namespace pedis::core {
class Pipeline;
}
namespace pedis::widgets {
class ScalarBar;
class VtkView;
class WoundMeasurementsPanel;
class WoundReviewPanel;
}  // namespace pedis::widgets

namespace pedis::app {

class WoundReviewController : public QObject {
    Q_OBJECT
  public:
    WoundReviewController(widgets::WoundReviewPanel* panel,
                          widgets::WoundMeasurementsPanel* measurements, widgets::VtkView* view,
                          QUndoStack* undo, QObject* parent = nullptr);
    ~WoundReviewController() override;

    /// Called for every finished stage of the wound pipeline: "measure" starts the review (photo,
    /// automatic outline, remeasurer), applying the saved edited outline when there is one.
    void onStageFinished(const core::Pipeline& pipeline, const QString& id);
    /// Forgets the wound and the saved review (new pipeline).
    void clear();
    /// Reads the review saved in `folder` (wound.json "review", "exudate_score"); applied when
    /// the pipeline delivers the measurements.
    void loadSaved(const QString& folder);
    /// The review state kept in session.json ("wound_review": {"exudate_score"}), so that it
    /// reopens and autosaves with the session; empty before a wound is measured.
    QJsonObject sessionState() const;
    /// Applies the state of session.json (it wins over wound.json's); call after loadSaved().
    void setSessionState(const QJsonObject& state);
    /// The review to save into the results folder `folder` (workflows::writeWoundResults writes
    /// wound.json from it): writes masks/photo_1_outline_edited.png there when the outline is
    /// edited (the automatic outline is never overwritten). Nothing, with a message, while the
    /// current outline is not measured. Throws pedis::Error.
    std::optional<workflows::WoundReviewState> reviewToSave(const QString& folder);
    /// The user's edits for the autosave: {"exudate_score" (0: not chosen), "outline_edited",
    /// "outline_png" (base64 PNG of the edited outline, photo 1 px)}; {} when nothing is edited.
    QJsonObject edits() const;
    /// Recovered edits (edits()), applied like a saved review when the pipeline delivers.
    void restoreEdits(const QJsonObject& edits);

    bool hasWound() const { return remeasurer_ != nullptr; }
    /// The wound mesh reviewed (camera_1 frame, mm); null before the pipeline delivered it.
    std::shared_ptr<const geometry::MeshData> mesh() const { return mesh_; }
    bool isEdited() const;
    QImage mask() const { return mask_; }
    QImage automaticMask() const { return automatic_; }
    int exudateScore() const { return exudate_; }
    /// The measurements of the current outline (null before the first or after a failure).
    const std::shared_ptr<const wound::WoundReviewResult>& result() const { return result_; }
    /// The review's inputs are being read (after the pipeline delivered) or an outline is being
    /// measured, on the worker.
    bool isMeasuring() const { return running_ || loading_; }
    /// Colours the 3D view's depth map of the current result on the worker (the measurement
    /// does it by itself); returns the request's number, 0 when there is nothing to colour. The
    /// map is shown when it arrives unless a newer request was made (or the wound cleared)
    /// meanwhile: then it is dropped.
    quint64 requestDepthMap();
    /// A depth map request is on the worker.
    bool isDrawingDepth() const { return depthPending_; }
    /// The depth map on screen (its range and coloured mesh; no mesh before the first).
    const wound::WoundDepthMap& depthMap() const { return depthMap_; }

    /// Undoable edits (QUndoStack).
    void editMask(const QImage& before, const QImage& after, const QString& what);
    void setExudateScore(int score);
    /// Applied by the undo commands (no undo entry).
    void applyMask(const QImage& mask);
    void applyExudateScore(int score);

  signals:
    /// A new measurement of the current outline is shown (or its failure, in the panel).
    void measured();
    void message(const QString& text);
    /// The exudate score changed (by the user, undo or redo): sessionState() changed.
    void sessionStateChanged();
    /// The depth map of request `request` (requestDepthMap) is on screen.
    void depthMapShown(quint64 request);

  private:
    struct Loaded;
    /// On the GUI thread with what the worker read for load request `request`.
    void onLoaded(quint64 request, const std::shared_ptr<const Loaded>& loaded,
                  const QString& error);
    void remeasure();
    void startWorker();
    void onResult(quint64 generation, std::shared_ptr<wound::WoundReviewResult> result,
                  const QString& error);
    void refreshPanel();
    void draw3d();
    void onDepthMap(quint64 request, const std::shared_ptr<const geometry::MeshData>& mesh,
                    const std::shared_ptr<const wound::WoundReviewResult>& result,
                    const wound::WoundDepthMap& map, const QString& error);
    void toggle3d(const QString& what, bool shown);

    widgets::WoundReviewPanel* panel_;
    widgets::WoundMeasurementsPanel* measurements_;
    widgets::VtkView* view_;
    QUndoStack* undo_;
    std::unique_ptr<widgets::ScalarBar> bar_;
    std::shared_ptr<const wound::WoundRemeasurer> remeasurer_;
    std::shared_ptr<const geometry::MeshData> mesh_;
    QImage photo_, automatic_, mask_;
    QString automaticPath_;
    std::shared_ptr<const wound::WoundReviewResult> result_;
    wound::WoundDepthMap depthMap_;
    quint64 depthRequest_ = 0;  ///< the newest depth map request; older results are dropped
    bool depthPending_ = false;
    QString error_;
    int exudate_ = 0;
    quint64 generation_ = 0;
    quint64 loadRequest_ = 0;  ///< the newest load (onStageFinished); older ones are dropped
    bool running_ = false, pending_ = false, loading_ = false;
    /// The outline's re-measure and depth colours; not QThreadPool::globalInstance(): Qt's raster
    /// painting waits on that pool's threads, so a re-measure there stalled every repaint (issue #6
    /// latency).
    QThreadPool pool_;
    // Saved review of the session (loadSaved).
    QString savedMaskPath_;  ///< where savedMask_ came from ("" when recovered)
    QImage savedMask_;
    int savedExudate_ = 0;
    bool exudateChosen_ = false;  ///< the score was set by the user (or a saved review)
    bool savedExudateSet_ = false;
};

}  // namespace pedis::app
