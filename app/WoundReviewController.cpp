#include "WoundReviewController.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPointer>
#include <QThreadPool>
#include <QUndoCommand>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "ImageConvert.h"
#include "ScalarBar.h"
#include "VtkView.h"
#include "WoundMeasurementsPanel.h"
#include "WoundReviewPanel.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "core/SessionFiles.h"
#include "workflows/StageIds.h"
#include "io/Images.h"
#include "measurement/MeasurementDefinitions.h"
#include "wound/WoundData.h"
#include "segmentation/wound/WoundTissue.h"

namespace pedis::app {

namespace {

constexpr const char* kEditedMask = core::files::kEditedOutline;

class MaskCommand : public QUndoCommand {
  public:
    MaskCommand(WoundReviewController* c, QImage before, QImage after, const QString& what)
        : c_(c), before_(std::move(before)), after_(std::move(after)) {
        setText(WoundReviewController::tr("Wound outline: %1").arg(what));
    }
    void redo() override { c_->applyMask(after_); }
    void undo() override { c_->applyMask(before_); }

  private:
    WoundReviewController* c_;
    QImage before_, after_;
};

class ExudateCommand : public QUndoCommand {
  public:
    ExudateCommand(WoundReviewController* c, int before, int after)
        : c_(c), before_(before), after_(after) {
        setText(WoundReviewController::tr("Exudate score %1").arg(after));
    }
    void redo() override { c_->applyExudateScore(after_); }
    void undo() override { c_->applyExudateScore(before_); }

  private:
    WoundReviewController* c_;
    int before_, after_;
};

/// The class's translated display name.
QString tissueName(const segmentation::TissueClassInfo& c) {
    return QCoreApplication::translate(segmentation::kTissueTranslationContext, c.name);
}

/// Runs `work` (on a worker) and returns what it threw as a message; empty when it did not.
template <class Work>
QString errorOf(Work&& work) {
    try {
        work();
    } catch (const Error& e) {
        return e.message();
    } catch (const std::exception& e) {
        return QString::fromLocal8Bit(e.what());
    }
    return {};
}

/// Runs `f` with the controller on the GUI thread (from a worker), unless it is gone by then.
template <class F>
void onGuiThread(const QPointer<WoundReviewController>& self, F f) {
    QMetaObject::invokeMethod(
        QCoreApplication::instance(),
        [self, f = std::move(f)] {
            if (self) f(*self);
        },
        Qt::QueuedConnection);
}

}  // namespace

WoundReviewController::WoundReviewController(widgets::WoundReviewPanel* panel,
                                             widgets::WoundMeasurementsPanel* measurements,
                                             widgets::VtkView* view, QUndoStack* undo,
                                             QObject* parent)
    : QObject(parent),
      panel_(panel),
      measurements_(measurements),
      view_(view),
      undo_(undo),
      bar_(std::make_unique<widgets::ScalarBar>(view)) {
    connect(panel_->imageView(), &widgets::WoundImageView::maskEdited, this,
            &WoundReviewController::editMask);
    connect(measurements_, &widgets::WoundMeasurementsPanel::exudateScoreChanged, this,
            &WoundReviewController::setExudateScore);
    connect(panel_, &widgets::WoundReviewPanel::toggled3d, this, &WoundReviewController::toggle3d);
    pool_.setMaxThreadCount(1);
    pool_.setObjectName(QStringLiteral("wound re-measure"));
    refreshPanel();
}

WoundReviewController::~WoundReviewController() {
    pool_.waitForDone();
}

void WoundReviewController::clear() {
    ++generation_;  // results still on their way are dropped
    ++loadRequest_;
    loading_ = false;
    ++depthRequest_;
    depthPending_ = false;
    depthMap_ = {};
    remeasurer_.reset();
    mesh_.reset();
    result_.reset();
    error_.clear();
    photo_ = automatic_ = mask_ = QImage();
    automaticPath_.clear();
    savedMaskPath_.clear();
    savedMask_ = QImage();
    savedExudate_ = 0;
    savedExudateSet_ = false;
    exudate_ = 0;
    exudateChosen_ = false;
    pending_ = false;
    panel_->imageView()->setPhoto({});
    panel_->imageView()->setMask({});
    panel_->imageView()->setTissueMap({});
    bar_->setVisible(false);
    measurements_->setExudateScore(0);
    refreshPanel();
}

void WoundReviewController::loadSaved(const QString& folder) {
    savedMaskPath_.clear();
    savedMask_ = QImage();
    savedExudate_ = 0;
    savedExudateSet_ = false;
    std::optional<workflows::SavedWoundReview> saved;
    try {
        saved = workflows::readWoundReview(folder);
    } catch (const Error& e) {
        emit message(tr("The saved wound review was not read: %1").arg(e.message()));
        return;
    }
    if (!saved) return;
    savedExudate_ = saved->exudateScore;
    savedExudateSet_ = saved->exudateSet;
    if (saved->edited) {
        if (QFileInfo::exists(saved->outlineMask)) {
            savedMaskPath_ = saved->outlineMask;
            savedMask_ = QImage(saved->outlineMask);
        } else
            emit message(tr("The edited wound outline %1 named in wound.json is missing; the "
                            "automatic outline is shown.")
                             .arg(QDir::toNativeSeparators(saved->outlineMask)));
    }
}

QJsonObject WoundReviewController::edits() const {
    // Only what the user chose: automatic values come again from the (possibly changed) options.
    if (!remeasurer_ || mask_.isNull() || (!isEdited() && !exudateChosen_)) return {};
    QJsonObject e{{"exudate_score", exudateChosen_ ? exudate_ : 0}, {"outline_edited", isEdited()}};
    if (isEdited()) {
        QByteArray png;
        QBuffer buffer(&png);
        buffer.open(QIODevice::WriteOnly);
        mask_.save(&buffer, "PNG");
        e["outline_png"] = QString::fromLatin1(png.toBase64());
    }
    return e;
}

void WoundReviewController::restoreEdits(const QJsonObject& edits) {
    savedExudate_ = std::clamp(edits.value("exudate_score").toInt(), 0, 3);
    savedExudateSet_ = savedExudateSet_ || savedExudate_ != 0;
    savedMaskPath_.clear();
    savedMask_ = QImage();
    if (edits.value("outline_edited").toBool()) {
        const QImage mask = QImage::fromData(
            QByteArray::fromBase64(edits.value("outline_png").toString().toLatin1()), "PNG");
        if (mask.isNull())
            emit message(
                tr("The autosaved wound outline could not be read; the saved outline "
                   "is shown."));
        else
            savedMask_ = mask;
    }
}

/// What the review reads from the session's files when the pipeline delivers (on the worker:
/// decoding the photos and the outline took some 55 ms of the GUI thread, issue #6).
struct WoundReviewController::Loaded {
    std::shared_ptr<const wound::WoundRemeasurer> remeasurer;
    std::shared_ptr<const geometry::MeshData> mesh;
    std::shared_ptr<const wound::WoundMeasurements> measurements;  ///< the measure stage's
    QImage automatic, photo;
    QString outlinePath;
    int exudateScore = 0;  ///< the tissue stage's option
};

void WoundReviewController::onStageFinished(const core::Pipeline& pipeline, const QString& id) {
    namespace ids = workflows::ids;
    if (id != QLatin1String(ids::kMeasure) || !pipeline.hasStage(ids::kDense) || !pipeline.hasStage(ids::kMesh))
        return;
    auto r =
        std::dynamic_pointer_cast<const wound::TwoViewReconstruction>(pipeline.result(ids::kDense));
    auto mesh = std::dynamic_pointer_cast<const geometry::MeshData>(pipeline.result(ids::kMesh));
    if (!r || !mesh) return;
    wound::WoundMeasureOptions mo;
    core::applyVariantMap(mo, pipeline.stage(ids::kMeasure).options());
    segmentation::TissueOptions to;
    if (pipeline.hasStage(ids::kTissue)) core::applyVariantMap(to, pipeline.stage(ids::kTissue).options());
    const quint64 request = ++loadRequest_;
    loading_ = true;
    // Results of the previous run still on the worker (it runs jobs in order: they come before
    // this load) are dropped.
    ++generation_;
    ++depthRequest_;
    depthPending_ = false;
    QPointer<WoundReviewController> self(this);
    auto job = [self, request, r, mesh, mo, to,
                measurements = std::dynamic_pointer_cast<const wound::WoundMeasurements>(
                    pipeline.result(ids::kMeasure))] {
        auto loaded = std::make_shared<Loaded>();
        const QString error = errorOf([&] {
            // The outline the measure stage used (its option, the session's, the reconstruction's).
            QString outline = mo.outline;
            if (outline.isEmpty() && !mo.session.isEmpty())
                outline = wound::readWoundSession(mo.session).outline1;
            if (outline.isEmpty()) outline = r->outlineMask;
            loaded->remeasurer = std::make_shared<const wound::WoundRemeasurer>(
                r, std::shared_ptr<const geometry::TriangleMesh>(mesh, &mesh->mesh),
                io::readRgbImage(r->photo1), mo, to);
            loaded->automatic = widgets::toQImage(io::readGrayImage(outline));
            loaded->outlinePath = outline;
            loaded->photo = QImage(r->photo1);
        });
        loaded->mesh = mesh;
        loaded->measurements = measurements;
        loaded->exudateScore = to.exudateScore;
        onGuiThread(self, [request, loaded, error](WoundReviewController& c) {
            c.onLoaded(request, loaded, error);
        });
    };
    pool_.start(job);
}

void WoundReviewController::onLoaded(quint64 request, const std::shared_ptr<const Loaded>& loaded,
                                     const QString& error) {
    if (request != loadRequest_) return;  // a newer delivery, or cleared
    loading_ = false;
    if (!error.isEmpty()) {
        remeasurer_.reset();
        emit message(tr("Wound review unavailable: %1").arg(error));
        return;
    }
    const QImage previous = mask_;  // edits made before this run (options changed) are kept
    remeasurer_ = loaded->remeasurer;
    automatic_ = loaded->automatic;
    automaticPath_ = loaded->outlinePath;
    mesh_ = loaded->mesh;
    photo_ = loaded->photo;
    QImage current = automatic_;
    if (!previous.isNull() && previous.size() == automatic_.size()) {
        current = previous;
    } else if (!savedMask_.isNull()) {
        if (savedMask_.size() == automatic_.size())
            current = savedMask_;
        else
            emit message(tr("The edited wound outline %1 is not of photo 1's size; the automatic "
                            "outline is shown.")
                             .arg(savedMaskPath_.isEmpty()
                                      ? tr("(autosaved)")
                                      : QDir::toNativeSeparators(savedMaskPath_)));
    }
    if (previous.isNull()) {
        exudate_ = savedExudateSet_ ? savedExudate_ : std::clamp(loaded->exudateScore, 0, 3);
        exudateChosen_ = savedExudate_ != 0;  // 0: not chosen (the autosave keeps only choices)
    }
    measurements_->setExudateScore(exudate_);
    panel_->imageView()->setPhoto(photo_);
    // The automatic measurements at once; the worker adds the tissue map, depth and boundary.
    if (loaded->measurements) {
        auto first = std::make_shared<wound::WoundReviewResult>();
        first->measurements = *loaded->measurements;
        result_ = std::move(first);
    }
    applyMask(current);
}

bool WoundReviewController::isEdited() const {
    return !mask_.isNull() && mask_ != automatic_;
}

void WoundReviewController::editMask(const QImage& before, const QImage& after,
                                     const QString& what) {
    if (!remeasurer_) return;
    undo_->push(new MaskCommand(this, before, after, what));
}

void WoundReviewController::applyMask(const QImage& mask) {
    mask_ = mask.convertToFormat(QImage::Format_Grayscale8);
    panel_->imageView()->setMask(mask_);
    remeasure();
}

void WoundReviewController::setExudateScore(int score) {
    if (score == exudate_) return;
    undo_->push(new ExudateCommand(this, exudate_, score));
}

void WoundReviewController::applyExudateScore(int score) {
    exudate_ = std::clamp(score, 0, 3);
    exudateChosen_ = true;
    measurements_->setExudateScore(exudate_);
    refreshPanel();
    emit sessionStateChanged();
}

QJsonObject WoundReviewController::sessionState() const {
    if (!remeasurer_) return {};
    return QJsonObject{{"exudate_score", exudate_}};
}

void WoundReviewController::setSessionState(const QJsonObject& state) {
    if (!state.contains("exudate_score")) return;
    savedExudate_ = std::clamp(state.value("exudate_score").toInt(), 0, 3);
    savedExudateSet_ = true;
}

void WoundReviewController::remeasure() {
    if (!remeasurer_) return;
    ++generation_;
    if (running_) {
        pending_ = true;  // the newest mask is measured when the running job ends
        return;
    }
    startWorker();
}

void WoundReviewController::startWorker() {
    running_ = true;
    pending_ = false;
    measurements_->setStatus(tr("Measuring the outline..."));
    const quint64 generation = generation_;
    QPointer<WoundReviewController> self(this);
    auto job = [self, generation, m = remeasurer_, mask = widgets::fromQImage(mask_, 1)] {
        std::shared_ptr<wound::WoundReviewResult> result;
        const QString error =
            errorOf([&] { result = std::make_shared<wound::WoundReviewResult>(m->measure(mask)); });
        onGuiThread(self, [generation, result, error](WoundReviewController& c) {
            c.onResult(generation, result, error);
        });
    };
    pool_.start(job);
}

void WoundReviewController::onResult(quint64 generation,
                                     std::shared_ptr<wound::WoundReviewResult> result,
                                     const QString& error) {
    running_ = false;
    if (!remeasurer_) return;  // cleared meanwhile
    if (pending_) {
        startWorker();
        return;
    }
    if (generation != generation_) return;
    if (result) {
        result_ = std::move(result);
        error_.clear();
    } else {
        result_.reset();
        error_ = error;
        emit message(tr("The wound outline could not be measured: %1").arg(error));
    }
    refreshPanel();
    draw3d();
    emit measured();
}

void WoundReviewController::refreshPanel() {
    QList<widgets::WoundPanelRow> rows;
    if (!result_) {
        measurements_->setRows({});
        measurements_->setRelativeOnly(false);
        measurements_->setStatus(remeasurer_ ? tr("Cannot measure this outline: %1").arg(error_)
                                             : tr("Run the wound pipeline to review a wound."));
        panel_->imageView()->setTissueMap({});
        panel_->imageView()->setLegend({});
        return;
    }
    const wound::WoundMeasurements& m = result_->measurements;
    if (m.metric) {
        const QMap<QString, double> values{{"area_cm2", m.area_cm2},
                                           {"perimeter_mm", m.perimeter_mm},
                                           {"length_mm", m.length_mm},
                                           {"width_mm", m.width_mm},
                                           {"max_depth_mm", m.maxDepth_mm},
                                           {"volume_cm3", m.volume_cm3},
                                           {"lw_cm2", m.lw_cm2},
                                           {"kundin_area_cm2", m.kundin_cm2}};
        for (const auto& d : measurement::woundMeasurementDefinitions()) {
            const QString unit = d.unit == "cm2"   ? QStringLiteral("cm²")
                                 : d.unit == "cm3" ? QStringLiteral("cm³")
                                                   : d.unit;
            rows << widgets::WoundPanelRow{
                d.key, d.name, measurement::formatMeasurementValue(values.value(d.key), d), unit,
                d.definition};
            if (d.key == "width_mm")  // length x width as the clinician writes it
                rows << widgets::WoundPanelRow{
                    "length_x_width", tr("Length × width"),
                    QStringLiteral("%1 × %2")
                        .arg(m.length_mm, 0, 'f', 1)
                        .arg(m.width_mm, 0, 'f', 1),
                    "mm", tr("Wound length by wound width (see each one's definition).")};
        }
    } else {
        rows << widgets::WoundPanelRow{
            "length_to_width", tr("Length / width"), QString::number(m.lengthToWidth, 'f', 2), "",
            tr("Ratio of the wound length to its width (no unit: relative shape).")};
        rows << widgets::WoundPanelRow{
            "depth_to_length", tr("Depth / length"), QString::number(m.depthToLength, 'f', 3), "",
            tr("Ratio of the deepest point's depth to the wound length (no unit).")};
    }
    const auto& t = result_->tissue;
    QList<widgets::LegendEntry> legend;
    if (t.woundPixels > 0) {
        for (const segmentation::TissueClassInfo& c : segmentation::tissueClasses()) {
            const QString pct = QString::number(100 * t.share(c.cls), 'f', 1);
            rows << widgets::WoundPanelRow{QStringLiteral("tissue_") + QLatin1String(c.key), tissueName(c),
                                           pct, "%",
                                           tr("Share of the wound's pixels in photo 1 classified "
                                              "by colour (red granulation, yellow slough, "
                                              "black necrosis, white infection or maceration).")};
            legend << widgets::LegendEntry{QColor(c.r, c.g, c.b),
                                           QStringLiteral("%1 %2 %").arg(tissueName(c), pct)};
        }
        rows << widgets::WoundPanelRow{
            "wbp_tissue", tr("WBP tissue score"), t.wbp, "",
            tr("Wound Bed Preparation tissue score: A 100 % granulation; B 50-100 % granulation "
               "with fibrin; C below "
               "50 % granulation with fibrin; D necrosis present.")};
        panel_->imageView()->setTissueMap(widgets::toQImage(segmentation::tissueColourMap(t.labels)));
    }
    rows << widgets::WoundPanelRow{
        "exudate_score", tr("Exudate score"),
        exudate_ ? QString::number(exudate_) : tr("not assessed"), "",
        tr("Entered by the clinician: 1 under control, 2 partially controlled, 3 out of control.")};
    panel_->imageView()->setLegend(legend);
    measurements_->setRows(rows);
    measurements_->setRelativeOnly(!m.metric, m.message);
    measurements_->setStatus(result_->seconds > 0
                                 ? tr("Outline %1; measured in %2 s.")
                                       .arg(isEdited() ? tr("edited") : tr("automatic"))
                                       .arg(result_->seconds, 0, 'f', 2)
                                 : tr("Automatic measurements; measuring the outline..."));
}

void WoundReviewController::draw3d() {
    if (!mesh_ || !result_ || result_->vertexDepth.size() != mesh_->mesh.vertices_mm.size()) return;
    requestDepthMap();  // shown when the worker has coloured it (onDepthMap)
    // The edge on the reference surface, lifted 0.3 % towards the camera so that it is not hidden.
    std::vector<Eigen::Vector3d> edge = result_->edge_camera1;
    for (auto& p : edge) p *= 0.997;
    view_->showPolyline("wound_edge", edge, true, QColor(255, 230, 0), 3.0);
    toggle3d("texture", panel_->isShown3d("texture"));
    toggle3d("depth", panel_->isShown3d("depth"));
    toggle3d("boundary", panel_->isShown3d("boundary"));
}

quint64 WoundReviewController::requestDepthMap() {
    if (!mesh_ || !result_ || result_->vertexDepth.size() != mesh_->mesh.vertices_mm.size())
        return 0;
    const quint64 request = ++depthRequest_;
    depthPending_ = true;
    QPointer<WoundReviewController> self(this);
    auto job = [self, request, mesh = mesh_, result = result_] {
        wound::WoundDepthMap map;
        const QString error = errorOf([&] { map = wound::woundDepthMap(*result, mesh->mesh); });
        onGuiThread(self, [request, mesh, result, map, error](WoundReviewController& c) {
            c.onDepthMap(request, mesh, result, map, error);
        });
    };
    pool_.start(job);
    return request;
}

void WoundReviewController::onDepthMap(
    quint64 request, const std::shared_ptr<const geometry::MeshData>& mesh,
    const std::shared_ptr<const wound::WoundReviewResult>& result, const wound::WoundDepthMap& map,
    const QString& error) {
    if (request != depthRequest_) return;  // superseded: the newer one is on its way
    depthPending_ = false;
    if (mesh != mesh_ || result != result_) return;  // another mesh or outline meanwhile
    if (!error.isEmpty()) {
        emit message(tr("The depth colours could not be drawn: %1").arg(error));
        return;
    }
    depthMap_ = map;
    bar_->setRange(
        map.lo, map.hi,
        result_->measurements.metric ? tr("Depth below skin (mm)") : tr("Depth (relative)"));
    view_->showMesh("wound_depth", map.mesh);  // converted on the view's scene thread
    toggle3d("texture", panel_->isShown3d("texture"));
    toggle3d("depth", panel_->isShown3d("depth"));
    emit depthMapShown(request);
}

void WoundReviewController::toggle3d(const QString& what, bool shown) {
    const QStringList items = view_->items();
    if (what == "texture" && items.contains("mesh"))
        view_->setItemVisible("mesh", shown && !panel_->isShown3d("depth"));
    if (what == "depth") {
        if (items.contains("wound_depth")) view_->setItemVisible("wound_depth", shown);
        if (items.contains("mesh"))
            view_->setItemVisible("mesh", !shown && panel_->isShown3d("texture"));
        bar_->setVisible(shown && items.contains("wound_depth"));
    }
    if (what == "boundary" && items.contains("wound_edge"))
        view_->setItemVisible("wound_edge", shown);
    view_->update();
}

std::optional<workflows::WoundReviewState> WoundReviewController::reviewToSave(const QString& folder) {
    const QString notMeasured =
        tr("wound.json was not written: the current outline is not measured (%1).");
    if (loading_ && mask_.isNull()) {  // the pipeline delivered; its outline is being read
        emit message(notMeasured.arg(tr("still measuring")));
        return std::nullopt;
    }
    if (!remeasurer_ || mask_.isNull()) return std::nullopt;
    workflows::WoundReviewState state;
    state.edited = isEdited();
    state.exudateScore = exudate_;
    if (state.edited) {
        const QDir dir(folder);
        if (!dir.mkpath("masks"))
            throw Error(tr("cannot create %1; check that you may write there")
                            .arg(QDir::toNativeSeparators(dir.filePath("masks"))));
        io::writePng(dir.filePath(kEditedMask), widgets::fromQImage(mask_, 1));
        state.outlineMask = QString::fromLatin1(kEditedMask);
    }
    if (!result_ || running_ || pending_ || loading_) {
        emit message(
            notMeasured.arg(error_.isEmpty() || loading_ ? tr("still measuring") : error_));
        return std::nullopt;
    }
    state.remeasured = result_;
    return state;
}

}  // namespace pedis::app
