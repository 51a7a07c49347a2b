#include "AcquisitionController.h"

#include <QActionGroup>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>

#include "CalibrationWizard.h"
#include "CameraPreviewGrid.h"
#include "CaptureDialog.h"
#include "simulation/sources/SimulatedCalibrationSources.h"
#include "workflows/StageIds.h"
#include "core/Error.h"
#include "core/Session.h"
#ifdef PEDIS_HAVE_OPENNI2
#include "acquisition/openni2/OpenNI2Source.h"
#endif
#ifdef PEDIS_HAVE_QT_MULTIMEDIA
#include "devices/WebcamSource.h"
#endif
#include "calibration/RigCalibration.h"

namespace pedis::app {

namespace {
QString settingsKey(const QString& method) {
    return QStringLiteral("acquisition/lastCalibration/") + method;
}
}  // namespace

AcquisitionController::AcquisitionController(QMainWindow* window, QMenu* menu,
                                             std::function<QString()> sessionFolder,
                                             std::function<void(const QString&)> openSession)
    : QObject(window), window_(window), sessionFolder_(std::move(sessionFolder)), openSession_(std::move(openSession)) {
    menu->addSeparator();
    menu->addAction(tr("New &visit..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N), this,
                    [this] { newVisit(); })
        ->setObjectName("actionNewVisit");
    QMenu* rigs = menu->addMenu(tr("&Rig"));
    rigs->setObjectName("rigMenu");
    auto* group = new QActionGroup(this);
    rigGroup_ = group;
    for (const auto& [id, title] : {std::pair{QStringLiteral("sim-rgbd"), tr("Simulated RGB-D rig (4 cameras)")},
                                    std::pair{QStringLiteral("sim-colour"), tr("Simulated colour rig (5 cameras)")}}) {
        QAction* a = rigs->addAction(title);
        a->setCheckable(true);
        a->setChecked(id == rig_);
        a->setData(id);
        rigs_.append({id, title});
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, id = id] { chooseRig(id); });
    }
    QList<std::pair<QString, QString>> real;
#ifdef PEDIS_HAVE_OPENNI2
    real.append({QStringLiteral("openni2"), tr("OpenNI2 depth cameras (%1 connected)").arg(acquisition::OpenNI2Source::deviceUris().size())});
#endif
#ifdef PEDIS_HAVE_QT_MULTIMEDIA
    real.append({QStringLiteral("webcams"), tr("Webcams (%1 connected)").arg(WebcamSource::available())});
#endif
    if (real.isEmpty()) rigs->addAction(tr("Real devices: none built in"))->setEnabled(false);
    for (const auto& [id, title] : real) {
        QAction* a = rigs->addAction(title);
        a->setCheckable(true);
        a->setData(id);
        rigs_.append({id, title});
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, id = id] { chooseRig(id); });
    }
    menu->addAction(tr("Live &previews"), QKeySequence(Qt::CTRL | Qt::Key_L), this, [this] { showPreviews(); })
        ->setObjectName("actionPreviews");
    menu->addAction(tr("&Calibrate the rig..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K), this,
                    [this] { calibrate(); })
        ->setObjectName("actionCalibrate");
    menu->addAction(tr("Capture the &feet..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C), this,
                    [this] { capture(); })
        ->setObjectName("actionCapture");
    calibrationLabel_ = new QLabel(window);
    calibrationLabel_->setObjectName("lastCalibration");
    refreshCalibrationStatus({});
}

AcquisitionController::~AcquisitionController() {
    if (grid_) grid_->setSource(nullptr);
    if (previewSource_) previewSource_->stop();
}

bool AcquisitionController::isDepthRig() const { return rig_ == QLatin1String("sim-rgbd") || rig_ == QLatin1String("openni2"); }

std::unique_ptr<acquisition::FrameSource> AcquisitionController::makeSource(bool calibration, QJsonObject* pattern) const {
    if (rig_ == QLatin1String("sim-colour")) {
        if (!calibration) return std::make_unique<simulation::SimulatedColourSource>(1);
        auto grid = std::make_unique<simulation::SimulatedLineGridSource>(1);
        if (pattern) *pattern = grid->patternFile();
        return grid;
    }
#ifdef PEDIS_HAVE_OPENNI2
    if (rig_ == QLatin1String("openni2")) return std::make_unique<acquisition::OpenNI2Source>();
#endif
#ifdef PEDIS_HAVE_QT_MULTIMEDIA
    if (rig_ == QLatin1String("webcams")) {
        if (calibration)
            throw Error(tr("A webcam is calibrated on its own with Calibrate > Wound camera (chessboard); "
                           "the webcams have no rig calibration."));
        if (WebcamSource::available() == 0) throw Error(tr("No webcam is connected; plug one in and try again."));
        return std::make_unique<WebcamSource>();
    }
#endif
    if (calibration) return simulation::makeSimulatedTowerSource(1);
    return std::make_unique<simulation::SimulatedRgbdSource>(1);
}

void AcquisitionController::chooseRig(const QString& rig) {
    rig_ = rig;
    if (rigGroup_)
        for (QAction* a : rigGroup_->actions()) a->setChecked(a->data().toString() == rig);
    if (dock_ && dock_->isVisible()) showPreviews();
    refreshCalibrationStatus(sessionFolder_ ? sessionFolder_() : QString());
}

void AcquisitionController::showPreviews() {
    if (!grid_) {
        grid_ = new widgets::CameraPreviewGrid(window_);
        dock_ = new QDockWidget(tr("Live previews"), window_);
        dock_->setObjectName("previewsDock");
        dock_->setWidget(grid_);
        window_->addDockWidget(Qt::RightDockWidgetArea, dock_);
    }
    grid_->setSource(nullptr);
    if (previewSource_) previewSource_->stop();
    previewSource_.reset();
    try {
        previewSource_ = makeSource(false);
    } catch (const Error& e) {
        QMessageBox::warning(window_, tr("Live previews"), e.message());
        return;
    }
    grid_->setSource(previewSource_.get());
    previewSource_->start();
    dock_->show();
    dock_->raise();
}

QString AcquisitionController::folderForWriting(const QString& what) {
    const QString open = sessionFolder_ ? sessionFolder_() : QString();
    if (!open.isEmpty()) return open;
    return QFileDialog::getExistingDirectory(window_, tr("Folder of the new visit (%1)").arg(what));
}

void AcquisitionController::calibrate() {
    const QString folder = folderForWriting(tr("calibration"));
    if (!folder.isEmpty()) calibrate(folder);
}

void AcquisitionController::calibrate(const QString& folder) {
    const bool tower = isDepthRig();
    std::unique_ptr<acquisition::FrameSource> source;
    QJsonObject pattern;
    try {
        source = makeSource(true, &pattern);
    } catch (const Error& e) {
        QMessageBox::warning(window_, tr("Calibration"), e.message());
        return;
    }
    widgets::CalibrationWizard wizard(
        tower ? calibration::RigCalibrationMethod::Tower : calibration::RigCalibrationMethod::LineGrid,
        source.get(), folder, tower ? towerFrames_ : 1, window_);
    if (!tower) wizard.run()->setLineGridPattern(pattern);
    wizard.resize(1100, 720);
    connect(&wizard, &QDialog::accepted, this, [this, folder] {
        // The rig's calibration from now on: the next captures reuse it (issue #4).
        QSettings().setValue(settingsKey(calibrationMethod()),
                             QFileInfo(folder).absoluteFilePath());
    });
    wizard.exec();
    source->stop();
    refreshCalibrationStatus(folder);
}

QString AcquisitionController::calibrationMethod() const {
    return calibration::calibrationMethodFor(isDepthRig());
}

std::optional<calibration::LastCalibration> AcquisitionController::currentCalibration(
    const QString& folder) const {
    return savedCalibration(folder, calibrationMethod());
}

std::optional<calibration::LastCalibration> AcquisitionController::savedCalibration(
    const QString& folder, const QString& method) const {
    if (!folder.isEmpty())
        if (auto here = calibration::lastCalibration(folder, method)) return here;
    const QString remembered = QSettings().value(settingsKey(method)).toString();
    if (remembered.isEmpty()) return std::nullopt;
    return calibration::lastCalibration(remembered, method);
}

void AcquisitionController::setShownPipeline(const QString& pipelineId) {
    shownPipeline_ = pipelineId;
    pipelineCalibration_.reset();
    refreshCalibrationStatus(sessionFolder_ ? sessionFolder_() : QString());
}

void AcquisitionController::setPipelineCalibration(core::DataPtr calibration) {
    pipelineCalibration_ = std::move(calibration);
    refreshCalibrationStatus(sessionFolder_ ? sessionFolder_() : QString());
}

void AcquisitionController::showWoundCalibration(const QString& folder) {
    // The camera the wound pipeline uses: its stage's result, else the session's camera file,
    // else (no session) the one the next import uses.
    std::optional<wound::CameraCalibration> c;
    if (auto r = std::dynamic_pointer_cast<const wound::CameraCalibration>(pipelineCalibration_))
        c = *r;
    QString problem;
    QString file = QSettings().value(QStringLiteral("woundCameraFile")).toString();
    bool sessionPhotos = false;
    if (!c && !folder.isEmpty()) {  // the session's camera file (read only when no result)
        file.clear();
        try {
            file = core::Session::load(folder)
                       .stageOptions(workflows::ids::kCalibration)
                       .value("camera_file")
                       .toString();
        } catch (const Error& e) {
            problem = e.message();  // shown instead of a calibration it cannot know
        }
        sessionPhotos = file.isEmpty() && problem.isEmpty();
    }
    if (!c && !file.isEmpty()) {
        try {
            c = wound::readCameraFile(file);
        } catch (const Error& e) {
            problem = e.message();
        }
    }
    calibrationLabel_->setToolTip(
        c && !c->source.isEmpty()
            ? tr("Calibrated from %1").arg(QDir::toNativeSeparators(c->source))
            : QString());
    if (!c) {
        calibrationLabel_->setText(
            !problem.isEmpty() ? tr("Wound camera calibration unreadable: %1").arg(problem)
            : sessionPhotos ? tr("Wound camera: calibrated from this session's chessboard photos "
                                 "when the pipeline runs")
                            : tr("No wound camera calibration: calibrate it (Calibrate > Wound "
                                 "camera) before importing photos"));
        calibrationLabel_->setStyleSheet(
            sessionPhotos && problem.isEmpty() ? QString() : QStringLiteral("color: #b00020;"));
        return;
    }
    const QDateTime when = QDateTime::fromString(c->calibratedUtc, Qt::ISODate);
    const QString date = when.isValid() ? when.toLocalTime().toString("yyyy-MM-dd hh:mm")
                                        : tr("from this session's chessboard photos");
    calibrationLabel_->setText(
        tr("Wound camera %1: chessboard calibration %2, RMS %3 px (%4 photos)")
            .arg(c->camera, date)
            .arg(c->rms_px, 0, 'f', 2)
            .arg(c->images.size()));
    calibrationLabel_->setStyleSheet({});
}

void AcquisitionController::capture() {
    const QString open = sessionFolder_ ? sessionFolder_() : QString();
    if (open.isEmpty()) return newVisit();
    QMessageBox box(QMessageBox::Question, tr("Capture"),
                    tr("Capture the open visit %1 again? Its frames are kept aside in the visit's "
                       "folder; the patient and visit stay the same.")
                        .arg(QDir::toNativeSeparators(open)),
                    QMessageBox::Cancel, window_);
    QPushButton* again = box.addButton(tr("Capture again"), QMessageBox::AcceptRole);
    QPushButton* fresh = box.addButton(tr("New visit..."), QMessageBox::ActionRole);
    box.setDefaultButton(fresh);
    box.exec();
    if (box.clickedButton() == again) return capture(open);
    if (box.clickedButton() == fresh) newVisit();
}

void AcquisitionController::newVisit() {
    QStringList titles;
    int current = 0;
    for (const auto& [id, title] : rigs_) {
        if (id == rig_) current = int(titles.size());
        titles << title;
    }
    bool ok = false;
    const QString title = QInputDialog::getItem(window_, tr("New visit"), tr("Rig of this visit:"),
                                                titles, current, false, &ok);
    if (!ok) return;
    const QString rig = rigs_.value(int(titles.indexOf(title))).first;
    const QString folder =
        QFileDialog::getExistingDirectory(window_, tr("Folder of the new visit (an empty one)"));
    if (folder.isEmpty()) return;
    const QString error = newVisit(rig, folder);
    if (!error.isEmpty()) QMessageBox::warning(window_, tr("New visit"), error);
}

QString AcquisitionController::newVisit(const QString& rig, const QString& folder) {
    const bool known =
        std::any_of(rigs_.begin(), rigs_.end(), [&](const auto& r) { return r.first == rig; });
    if (!known) {
        QStringList ids;
        for (const auto& r : rigs_) ids << r.first;
        return tr("Unknown rig '%1'; choose one of: %2.").arg(rig, ids.join(", "));
    }
    if (QFileInfo::exists(QDir(folder).filePath("session.json")))
        return tr("%1 already holds a visit; choose an empty folder for the new one (or open that "
                  "visit and capture it again).")
            .arg(QDir::toNativeSeparators(folder));
    chooseRig(rig);
    capture(folder);
    return {};
}

void AcquisitionController::capture(const QString& folder) {
    std::unique_ptr<acquisition::FrameSource> source;
    try {
        source = makeSource(false);
    } catch (const Error& e) {
        QMessageBox::warning(window_, tr("Capture"), e.message());
        return;
    }
    // The rig's saved calibration is what the capture's pipeline uses: refuse without one, ask
    // when it is stale, copy it into the new session.
    const auto calibration = currentCalibration(folder);
    if (!calibration) {
        QMessageBox::warning(
            window_, tr("Capture"),
            tr("This rig has no saved calibration. Calibrate it first (Workflow > Calibrate the "
               "rig, Ctrl+Shift+K), then capture."));
        return;
    }
    const QString problem = calibration::calibrationProblem(*calibration, source->cameras(),
                                                          QDateTime::currentDateTimeUtc());
    if (!problem.isEmpty() &&
        QMessageBox::question(
            window_, tr("Capture"), tr("%1\n\nCapture with this calibration anyway?").arg(problem),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
        return;
    try {
        calibration::adoptCalibration(*calibration, folder);
    } catch (const Error& e) {
        QMessageBox::warning(window_, tr("Capture"), e.message());
        return;
    }
    widgets::CaptureDialog dialog(source.get(), folder, isDepthRig() ? depthFrames_ : colourFrames_,
                                  window_);
    if (rig_.startsWith(QLatin1String("sim-")))
        dialog.setSilenceTimeout(120000);  // first frames are rendered
    dialog_ = &dialog;
    bool written = false;
    connect(&dialog, &widgets::CaptureDialog::sessionWritten, this, [&] { written = true; });
    dialog.start();
    dialog.exec();
    dialog_ = nullptr;
    source->stop();
    if (!written) return;
    try {
        calibration::recordCalibrationInSession(folder, calibrationMethod());
    } catch (const Error& e) {
        QMessageBox::warning(window_, tr("Capture"), e.message());
    }
    if (openSession_) openSession_(folder);
}

void AcquisitionController::setRecordsShown(bool shown) {
    if (recordsShown_ == shown) return;
    recordsShown_ = shown;
    refreshCalibrationStatus(sessionFolder_ ? sessionFolder_() : QString());
}

void AcquisitionController::refreshCalibrationStatus(const QString& folder) {
    const bool rigPipeline =
        shownPipeline_ == QLatin1String("foot") || shownPipeline_ == QLatin1String("foot-color");
    calibrationLabel_->setVisible(!recordsShown_ &&
                                  (rigPipeline || shownPipeline_ == QLatin1String("wound")));
    if (shownPipeline_ == QLatin1String("wound")) return showWoundCalibration(folder);
    if (!rigPipeline) {  // a mesh or clouds review: no calibration involved
        calibrationLabel_->clear();
        calibrationLabel_->setToolTip({});
        return;
    }
    // An open session's pipeline says which rig it came from; a new visit (or a calibration
    // folder of the wizard) uses the chosen rig.
    const bool sessionOpen = sessionFolder_ && !sessionFolder_().isEmpty();
    const QString method = shownPipeline_ == QLatin1String("foot-color")
                               ? calibration::calibrationMethodFor(false)
                           : sessionOpen ? calibration::calibrationMethodFor(true)
                                         : calibrationMethod();
    const auto last = savedCalibration(folder, method);
    if (!last && pipelineCalibration_ && !folder.isEmpty()) {  // the session's own frames
        QString text = pipelineCalibration_->summary();
        if (auto t = std::dynamic_pointer_cast<const calibration::TowerCalibration>(
                pipelineCalibration_))
            text = tr("Tower block calibration from this session's frames: mean residual %1 mm, %2 "
                      "cameras")
                       .arg(t->meanResidual_mm, 0, 'f', 2)
                       .arg(t->cameras.size());
        else if (auto c = std::dynamic_pointer_cast<const calibration::ColourCalibration>(
                     pipelineCalibration_))
            text = tr("Line-grid calibration from this session's images: RMS %1 px, %2 cameras")
                       .arg(c->rms_px, 0, 'f', 3)
                       .arg(c->cameras.size());
        calibrationLabel_->setText(text);
        calibrationLabel_->setStyleSheet({});
        calibrationLabel_->setToolTip(tr("%1\nNo calibration saved by the wizard; calibrate the "
                                         "rig (Ctrl+Shift+K) to reuse one")
                                          .arg(pipelineCalibration_->summary()));
        return;
    }
    if (!last) {
        calibrationLabel_->setText(
            tr("No calibration saved for this rig: calibrate it (Ctrl+Shift+K) before capturing"));
        calibrationLabel_->setStyleSheet(QStringLiteral("color: #b00020;"));
        calibrationLabel_->setToolTip({});
        return;
    }
    if (!rigCameras_.contains(rig_)) {
        try {
            rigCameras_[rig_] = makeSource(false)->cameras();
        } catch (const Error&) {
            // no device: only the age is checked
        }
    }
    // The chosen rig's cameras are compared only with a calibration of that rig.
    const QList<geometry::Camera> cameras =
        method == calibrationMethod() ? rigCameras_.value(rig_) : QList<geometry::Camera>{};
    const QString problem =
        calibration::calibrationProblem(*last, cameras, QDateTime::currentDateTimeUtc());
    calibrationLabel_->setText(
        problem.isEmpty() ? last->summary() : last->summary() + QStringLiteral(" - ") + problem);
    calibrationLabel_->setStyleSheet(problem.isEmpty() ? QString()
                                                       : QStringLiteral("color: #b00020;"));
    calibrationLabel_->setToolTip(
        last->copiedFrom.isEmpty() ? tr("Saved in %1").arg(QDir::toNativeSeparators(last->folder))
                                   : tr("Saved in %1, copied from %2")
                                         .arg(QDir::toNativeSeparators(last->folder),
                                              QDir::toNativeSeparators(last->copiedFrom)));
}

}  // namespace pedis::app
