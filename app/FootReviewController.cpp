#include "FootReviewController.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QJsonDocument>
#include <QUndoCommand>
#include <QUndoStack>

#include "MeasurementTable.h"
#include "VtkView.h"
#include "core/Error.h"

namespace pedis::app {

using measurement::FootReview;
using measurement::RemeasureMode;

namespace {

QColor girthColor(const QString& key) {
    if (key == QLatin1String("ball_girth")) return {255, 140, 0};
    if (key == QLatin1String("instep_girth")) return {0, 200, 230};
    return {230, 60, 200};
}

QString sideName(const QString& side) {
    return side == QLatin1String("left") ? FootReviewController::tr("left")
                                         : FootReviewController::tr("right");
}

class LandmarkCommand : public QUndoCommand {
  public:
    LandmarkCommand(FootReviewController* c, QString side, const QString& key,
                    measurement::FootLandmarks before, measurement::FootLandmarks after)
        : c_(c), side_(std::move(side)), before_(std::move(before)), after_(std::move(after)) {
        setText(FootReviewController::tr("Move %1 (%2 foot)").arg(key, sideName(side_)));
    }
    void redo() override { c_->applyLandmarks(side_, after_); }
    void undo() override { c_->applyLandmarks(side_, before_); }

  private:
    FootReviewController* c_;
    QString side_;
    measurement::FootLandmarks before_, after_;
};

class OverrideCommand : public QUndoCommand {
  public:
    OverrideCommand(FootReviewController* c, QString side, QString key,
                    std::optional<double> before, std::optional<double> after)
        : c_(c), side_(std::move(side)), key_(std::move(key)), before_(before), after_(after) {
        const QString name = measurement::footMeasurementDefinition(key_).name;
        setText(after ? FootReviewController::tr("Set %1 (%2 foot)").arg(name, sideName(side_))
                      : FootReviewController::tr("Reset %1 to automatic (%2 foot)")
                            .arg(name, sideName(side_)));
    }
    void redo() override { c_->applyOverride(side_, key_, after_); }
    void undo() override { c_->applyOverride(side_, key_, before_); }

  private:
    FootReviewController* c_;
    QString side_, key_;
    std::optional<double> before_, after_;
};

}  // namespace

QList<widgets::QualityBanner::Row> qualityBannerRows(const measurement::QualityReport& quality,
                                                     const QStringList& shownFeet) {
    QList<widgets::QualityBanner::Row> rows;
    const bool both = shownFeet.contains("left") && shownFeet.contains("right");
    for (const QString foot : {QStringLiteral("both"), QStringLiteral("left"), QStringLiteral("right")}) {
        if (foot == QLatin1String("both") ? !both : !shownFeet.contains(foot)) continue;
        const QList<measurement::QualityFlag> flags = quality.flagsOf(foot);
        if (flags.isEmpty()) continue;
        widgets::QualityBanner::Row row;
        row.heading = foot == QLatin1String("both")   ? FootReviewController::tr("Both feet")
                      : foot == QLatin1String("left") ? FootReviewController::tr("Left foot")
                                                      : FootReviewController::tr("Right foot");
        QStringList tips;
        for (const measurement::QualityFlag& f : flags) {
            row.messages << f.message;
            tips << QStringLiteral("%1 (%2): %3").arg(f.code, f.severity, f.figures());
        }
        row.toolTip = tips.join(QLatin1Char('\n'));
        rows << row;
    }
    return rows;
}

FootReviewController::FootReviewController(widgets::VtkView* view, widgets::MeasurementTable* table,
                                           QUndoStack* undo, QObject* parent)
    : QObject(parent), view_(view), table_(table), undo_(undo) {
    connect(view_, &widgets::VtkView::handleDragged, this, &FootReviewController::onDragged);
    connect(view_, &widgets::VtkView::handleReleased, this,
            [this](const QString& side, const QString& key, const Eigen::Vector3d&,
                   const Eigen::Vector3d& to) { moveLandmark(side, key, to); });
    connect(table_, &widgets::MeasurementTable::overrideRequested, this,
            &FootReviewController::overrideMeasurement);
    connect(table_, &widgets::MeasurementTable::resetRequested, this,
            &FootReviewController::resetMeasurement);
    pool_.setMaxThreadCount(1);
    pool_.setObjectName(QStringLiteral("foot re-measure"));
    refreshTable();
}

FootReviewController::~FootReviewController() { pool_.waitForDone(); }

bool FootReviewController::waitForRemeasure(int timeoutMs) {
    if (pending_ == 0) return true;
    QEventLoop loop;
    auto c = connect(this, &FootReviewController::remeasured, &loop, [&] {
        if (pending_ == 0) loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    disconnect(c);
    return pending_ == 0;
}

QMap<QString, measurement::FootReview> FootReviewController::feetWithPendingLandmarks() const {
    QMap<QString, measurement::FootReview> feet = feet_;
    for (auto it = pendingLandmarks_.begin(); it != pendingLandmarks_.end(); ++it)
        if (feet.contains(it.key())) feet[it.key()].measurements.landmarks = it.value();
    return feet;
}

measurement::FootLandmarks FootReviewController::currentLandmarks(const QString& side) const {
    if (pendingLandmarks_.contains(side)) return pendingLandmarks_.value(side);
    return feet_.value(side).measurements.landmarks;
}

void FootReviewController::setFoot(const QString& side,
                                   std::shared_ptr<const geometry::MeshData> mesh,
                                   const QString& meshItem,
                                   const measurement::FootMeasurements& automatic,
                                   const measurement::MeasureOptions& options) {
    // Edits of this foot made before the pipeline measured it again are kept, like a session's.
    QJsonObject landmarks, measurements;
    if (feet_.contains(side)) {
        const QMap<QString, FootReview> one{{side, feet_.value(side)}};
        landmarks =
            QJsonDocument::fromJson(measurement::landmarksJson(one)).object()[side].toObject();
        measurements = QJsonDocument::fromJson(measurement::reviewMeasurementsJson(one))
                           .object()[side]
                           .toObject();
    } else {
        landmarks = savedLandmarks_.value(side).toObject();
        measurements = savedMeasurements_.value(side).toObject();
    }
    ++generation_[side];  // a re-measure of the previous mesh is not applied to this one
    pendingLandmarks_.remove(side);
    data_[side] = Foot{std::move(mesh), meshItem, options};
    // The saved landmarks and overrides are parsed here; the exact re-measure with moved
    // landmarks (0.6-2 s) runs on the worker as a live edit's does (applyLandmarks).
    FootReview review = FootReview::fromAutomatic(automatic);
    std::optional<measurement::FootLandmarks> moved;
    try {
        moved = measurement::savedLandmarks(review, landmarks);
        measurement::applySavedOverrides(review, measurements);
    } catch (const Error& e) {
        review = FootReview::fromAutomatic(automatic);
        moved.reset();
        emit message(tr("%1 foot: the saved landmarks and values were not applied: %2")
                         .arg(sideName(side), e.message()));
    }
    feet_[side] = std::move(review);
    drawFoot(side, {"ball_girth", "instep_girth", "short_heel_girth"});
    drawHandles(side);
    refreshTable();
    if (moved) applyLandmarks(side, *moved);  // no undo entry: the session's state, not an edit
    emit changed();
}

void FootReviewController::clear() {
    for (const QString& side : feet_.keys()) view_->setHandles(side, {}, {});
    for (const QString& side : feet_.keys()) ++generation_[side];
    pendingLandmarks_.clear();
    feet_.clear();
    data_.clear();
    savedLandmarks_ = {};
    savedMeasurements_ = {};
    refreshTable();
    emit changed();
}

void FootReviewController::setSavedReview(const QJsonObject& landmarks,
                                          const QJsonObject& measurements) {
    savedLandmarks_ = landmarks;
    savedMeasurements_ = measurements;
}

std::shared_ptr<const geometry::MeshData> FootReviewController::mesh(const QString& side) const {
    return data_.contains(side) ? data_[side].mesh : nullptr;
}

void FootReviewController::moveLandmark(const QString& side, const QString& key,
                                        const Eigen::Vector3d& to_mm) {
    if (!feet_.contains(side)) return;
    // The drag moved the landmark already (interactive values); the command starts from the
    // landmarks before the drag.
    measurement::FootLandmarks before =
        dragStart_ && dragStartSide_ == side ? *dragStart_ : currentLandmarks(side);
    dragStart_.reset();
    measurement::FootLandmarks after;
    try {
        after = measurement::withLandmarkMoved(before, key, to_mm);
    } catch (const Error& e) {
        emit message(e.message());
        applyLandmarks(side, before);
        return;
    }
    undo_->push(new LandmarkCommand(this, side, key, std::move(before), std::move(after)));
}

void FootReviewController::overrideMeasurement(const QString& side, const QString& key,
                                               double value_mm) {
    if (!feet_.contains(side)) return;
    const FootReview& r = feet_[side];
    const std::optional<double> before =
        r.isOverridden(key) ? std::optional<double>(r.overrides_mm.value(key)) : std::nullopt;
    undo_->push(new OverrideCommand(this, side, key, before, value_mm));
}

void FootReviewController::resetMeasurement(const QString& side, const QString& key) {
    if (!feet_.contains(side) || !feet_[side].isOverridden(key)) return;
    undo_->push(
        new OverrideCommand(this, side, key, feet_[side].overrides_mm.value(key), std::nullopt));
}

void FootReviewController::applyLandmarks(const QString& side,
                                          const measurement::FootLandmarks& landmarks) {
    if (!feet_.contains(side)) return;
    const quint64 generation = ++generation_[side];
    pendingLandmarks_[side] = landmarks;
    for (const auto& d : measurement::footLandmarkDefinitions())
        view_->moveHandle(side, d.key, measurement::landmarkPosition(landmarks, d.key));
    ++pending_;
    emit status(tr("Re-measuring the %1 foot...").arg(sideName(side)));
    // The exact re-measure off the GUI thread (copies and shared immutable data only).
    pool_.start([this, side, generation, landmarks, mesh = data_[side].mesh,
                 options = data_[side].options] {
        std::shared_ptr<const measurement::FootMeasurements> result;
        QString error;
        try {
            result = std::make_shared<const measurement::FootMeasurements>(
                measurement::measureFoot(mesh->mesh, landmarks, options));
        } catch (const Error& e) {
            error = e.message();
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            this, [this, side, generation, result, error] { finishRemeasure(side, generation, result, error); },
            Qt::QueuedConnection);
    });
}

void FootReviewController::finishRemeasure(const QString& side, quint64 generation,
                                           std::shared_ptr<const measurement::FootMeasurements> result,
                                           const QString& error) {
    --pending_;
    if (generation == generation_.value(side) && feet_.contains(side)) {
        pendingLandmarks_.remove(side);
        FootReview& r = feet_[side];
        if (result)
            r.measurements = *result;
        else
            emit message(error);
        for (const auto& d : measurement::footLandmarkDefinitions())
            view_->moveHandle(side, d.key,
                              measurement::landmarkPosition(r.measurements.landmarks, d.key));
        drawFoot(side, {"ball_girth", "instep_girth", "short_heel_girth"});
        refreshTable();
        emit status(tr("%1 foot re-measured.").arg(sideName(side)));
        emit changed();
    }
    emit remeasured(side);
}

void FootReviewController::applyOverride(const QString& side, const QString& key,
                                         std::optional<double> value_mm) {
    if (!feet_.contains(side)) return;
    if (value_mm)
        feet_[side].overrides_mm[key] = *value_mm;
    else
        feet_[side].overrides_mm.remove(key);
    refreshTable();
    emit changed();
}

void FootReviewController::onDragged(const QString& side, const QString& key,
                                     const Eigen::Vector3d& pos_mm) {
    if (!feet_.contains(side)) return;
    QElapsedTimer t;
    t.start();
    FootReview& r = feet_[side];
    if (!dragStart_ || dragStartSide_ != side) {
        dragStart_ = currentLandmarks(side);
        dragStartSide_ = side;
        ++generation_[side];  // the release re-measures from dragStart_: drop a pending result
        pendingLandmarks_.remove(side);
    }
    try {
        r.measurements =
            measurement::remeasureWithLandmark(data_[side].mesh->mesh, r.measurements, key, pos_mm,
                                               data_[side].options, RemeasureMode::Interactive);
    } catch (const Error&) {
        return;  // e.g. P3 over P4 for a moment; the release reports it
    }
    lastDragMs_ = t.nsecsElapsed() / 1e6;
    drawFoot(side, measurement::measurementsDependingOn(key, data_[side].options));
    refreshTable();
    emit status(tr("%1 on the %2 foot: measurements recomputed in %3 ms")
                     .arg(key, sideName(side), QString::number(lastDragMs_, 'f', 1)));
}

void FootReviewController::drawFoot(const QString& side, const QStringList& keys) {
    const FootReview& r = feet_[side];
    for (const QString& key : keys) {
        const measurement::GirthResult* g = measurement::girthResult(r.measurements, key);
        if (!g) continue;
        const QString curve = side + "_girth_" + key, plane = side + "_plane_" + key;
        if (!g->valid) {
            view_->removeItem(curve);
            view_->removeItem(plane);
            continue;
        }
        view_->showPolyline(curve, g->curve_mm, true, girthColor(key), 3.0);
        view_->showPolygon(plane, measurement::girthPlanePatch(*g, 15.0), girthColor(key), 0.2);
    }
}

void FootReviewController::drawHandles(const QString& side) {
    const FootReview& r = feet_[side];
    QList<widgets::ViewHandle> handles;
    for (const auto& d : measurement::footLandmarkDefinitions()) {
        QStringList names;
        for (const QString& m : measurement::measurementsDependingOn(d.key, data_[side].options))
            names << measurement::footMeasurementDefinition(m).name;
        widgets::ViewHandle h;
        h.id = d.key;
        h.label = d.label;
        h.world_mm = measurement::landmarkPosition(r.measurements.landmarks, d.key);
        h.color = d.key == QLatin1String("toe") ? QColor(120, 220, 120) : QColor(255, 200, 40);
        h.toolTip = tr("%1 (%2 foot): %3\n%4\nUsed by: %5\nDrag to move it on the surface.")
                        .arg(d.label, sideName(side), d.name, d.definition, names.join(", "));
        handles << h;
    }
    view_->setHandles(side, handles, data_[side].meshItem);
}

void FootReviewController::refreshTable() {
    table_->setFeet(feet_);
}

}  // namespace pedis::app
