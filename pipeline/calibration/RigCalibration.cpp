#include "calibration/RigCalibration.h"
#include "core/SessionFiles.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "core/Session.h"

namespace pedis::calibration {

namespace {

io::RgbImage grayToRgb(int w, int h, const std::vector<std::uint8_t>& g) {
    io::RgbImage out;
    out.width = w;
    out.height = h;
    out.channels = 3;
    out.pixels.resize(std::size_t(w) * h * 3);
    for (std::size_t i = 0; i < g.size() && i * 3 + 2 < out.pixels.size(); ++i)
        out.pixels[3 * i] = out.pixels[3 * i + 1] = out.pixels[3 * i + 2] = g[i];
    return out;
}

void writeJson(const QString& dir, const QString& relative, const QJsonObject& json) {
    acquisition::keepPrevious(dir, relative);
    writeFileAtomically(QDir(dir).filePath(relative), QJsonDocument(json).toJson(QJsonDocument::Indented));
}

}  // namespace

CameraCheck checkTowerCamera(const geometry::Camera& camera, const std::vector<acquisition::FramePtr>& frames,
                             const calibration::TowerCalibrationOptions& options) {
    CameraCheck c;
    c.camera = camera.name;
    c.unit = QStringLiteral("mm");
    try {
        if (frames.empty())
            throw Error(QStringLiteral("%1: no frames were captured; check that the camera is connected").arg(camera.name));
        acquisition::AverageOptions ao;
        ao.maxFrames = int(frames.size());
        acquisition::DepthAccumulator acc(camera, ao);
        for (const auto& f : frames) acc.add(f->depth, f->ir);
        const acquisition::AveragedView view = acc.finish();
        c.image = grayToRgb(view.width, view.height, view.ir);
        calibration::CameraTowerCalibration cal = calibration::calibrateCamera(view, options);
        for (const auto& m : cal.marks) {
            c.points_px.push_back(m.pixel);
            c.pointIds.push_back(m.number);
        }
        c.residual = cal.meanResidual_mm;
        c.maxResidual = cal.maxResidual_mm;
        c.tower = std::move(cal);
        c.solved = true;
    } catch (const Error& e) {
        c.error = e.message();
    } catch (const std::exception& e) {
        c.error = QStringLiteral("%1: %2").arg(camera.name, QString::fromUtf8(e.what()));
    }
    return c;
}

CameraCheck checkLineGridCamera(const geometry::Camera& nominal, const std::vector<acquisition::FramePtr>& frames,
                                const calibration::LineGridPattern3d& pattern,
                                const calibration::LineGridStageOptions& options) {
    CameraCheck c;
    c.camera = nominal.name;
    c.unit = QStringLiteral("px");
    try {
        if (frames.empty() || frames.back()->colour.empty())
            throw Error(QStringLiteral("%1: no colour frame was captured; check that the camera is connected")
                            .arg(nominal.name));
        c.image = frames.back()->colour;
        const calibration::GridDetection det = calibration::detectLineGrid(c.image, options, nominal.name);
        for (const auto& l : det.lines) c.lines.push_back(l.abc);
        calibration::CameraCalibration cal = calibration::calibrateCamera(det, pattern, nominal, options);
        for (const auto& m : cal.matches) {
            c.points_px.push_back(m.pixel);
            c.pointIds.push_back(m.pointId);
        }
        c.residual = cal.rms_px;
        c.maxResidual = cal.max_px;
        c.lineGrid = std::move(cal);
        c.solved = true;
    } catch (const Error& e) {
        c.error = e.message();
    } catch (const std::exception& e) {
        c.error = QStringLiteral("%1: %2").arg(nominal.name, QString::fromUtf8(e.what()));
    }
    return c;
}

QString LastCalibration::summary() const {
    QStringList parts;
    for (const auto& [camera, r] : residuals) parts << QStringLiteral("%1 %2 %3").arg(camera).arg(r, 0, 'f', unit == "px" ? 3 : 2).arg(unit);
    return QCoreApplication::translate("RigCalibration", "Last calibration (%1) %2: %3")
        .arg(method == "tower" ? QCoreApplication::translate("RigCalibration", "tower block")
                               : QCoreApplication::translate("RigCalibration", "line grid"),
             date.toLocalTime().toString("yyyy-MM-dd hh:mm"),
             parts.join(", "));
}

QString calibrationMethodFor(bool depthRig) {
    return depthRig ? QStringLiteral("tower") : QStringLiteral("linegrid");
}

std::optional<LastCalibration> lastCalibration(const QString& sessionDir, const QString& only) {
    std::optional<LastCalibration> best;
    for (const QString method : {QStringLiteral("tower"), QStringLiteral("linegrid")}) {
        if (!only.isEmpty() && method != only) continue;
        const QString rel = core::files::calibrationFile(method);
        const QString path = QDir(sessionDir).filePath(rel);
        if (!QFileInfo::exists(path)) continue;
        try {
            const QJsonObject j = core::readRequiredJsonObjectFile(path, QStringLiteral("fix or remove it"));
            LastCalibration l;
            l.method = method;
            l.folder = sessionDir;
            l.file = rel;
            l.copiedFrom = j.value("copied_from").toString();
            l.date = QDateTime::fromString(j.value("date").toString(), Qt::ISODate);
            l.unit = method == "tower" ? "mm" : "px";
            l.overall = method == "tower" ? j.value("mean_residual_mm").toDouble() : j.value("rms_px").toDouble();
            for (const QJsonValue& v : j.value("cameras").toArray()) {
                const QJsonObject c = v.toObject();
                const QString name = c.value(method == "tower" ? "camera" : "name").toString();
                l.residuals.append({name, c.value(method == "tower" ? "mean_residual_mm" : "rms_px").toDouble()});
                l.serials[name] = c.value("serial").toString();
            }
            if (!best || l.date > best->date) best = l;
        } catch (const Error&) {
            continue;  // unreadable: not shown (the pipeline reports it when it uses the file)
        }
    }
    return best;
}

QString calibrationProblem(const LastCalibration& last, const QList<geometry::Camera>& cameras,
                           const QDateTime& now) {
    if (!last.date.isValid())
        return QCoreApplication::translate(
            "RigCalibration",
            "The saved calibration has no date; calibrate the rig again (Ctrl+Shift+K).");
    const qint64 days = last.date.daysTo(now);
    if (days > kCalibrationMaxAgeDays)
        return QCoreApplication::translate("RigCalibration",
                                           "The calibration is %1 days old (more than %2); "
                                           "calibrate the rig again (Ctrl+Shift+K).")
            .arg(days)
            .arg(kCalibrationMaxAgeDays);
    for (const geometry::Camera& c : cameras) {
        if (!last.serials.contains(c.name))
            return QCoreApplication::translate("RigCalibration",
                                               "%1 is not in the saved calibration; calibrate the "
                                               "rig again (Ctrl+Shift+K).")
                .arg(c.name);
        const QString serial = last.serials.value(c.name);
        if (!serial.isEmpty() && !c.serial.isEmpty() && serial != c.serial)
            return QCoreApplication::translate("RigCalibration",
                                               "%1 was replaced (serial %2, calibrated %3); "
                                               "calibrate the rig again (Ctrl+Shift+K).")
                .arg(c.name, c.serial, serial);
    }
    return {};
}

void adoptCalibration(const LastCalibration& last, const QString& toDir) {
    const QDir from(last.folder), to(toDir);
    if (QFileInfo(from.absolutePath()).canonicalFilePath() ==
        QFileInfo(to.absolutePath()).canonicalFilePath())
        return;
    if (!QDir().mkpath(to.filePath(core::files::kCalibrationFolder)))
        throw Error(QStringLiteral("cannot create the folder %1; check the path and your rights")
                        .arg(to.filePath(core::files::kCalibrationFolder)));
    QJsonObject j = core::readRequiredJsonObjectFile(from.filePath(last.file), QStringLiteral("fix or remove it"));
    j["copied_from"] = from.absolutePath();
    QStringList extra;  // the line grid's pattern and images: the calibration can be redone here
    if (last.method == "linegrid") {
        extra << core::files::kLineGridPoints;
        for (const auto& [camera, r] : last.residuals)
            extra << core::files::lineGridImage(camera);
    }
    for (const QString& rel : extra) {
        if (!QFileInfo::exists(from.filePath(rel))) continue;
        acquisition::keepPrevious(toDir, rel);
        writeFileAtomically(to.filePath(rel), readWholeFile(from.filePath(rel)));
    }
    writeJson(toDir, last.file, j);
}

void recordCalibrationInSession(const QString& sessionDir, const QString& method) {
    const auto last = lastCalibration(sessionDir, method);
    if (!last)
        throw Error(
            QStringLiteral("session '%1' has no %2 calibration; calibrate the rig (Ctrl+Shift+K)")
                .arg(sessionDir, method));
    core::Session s = core::Session::load(sessionDir);
    QJsonObject residuals;
    for (const auto& [camera, r] : last->residuals) residuals[camera] = r;
    QJsonObject c{{"method", last->method},   {"date", last->date.toUTC().toString(Qt::ISODate)},
                  {"file", last->file},       {"unit", last->unit},
                  {"overall", last->overall}, {"residuals", residuals}};
    if (!last->copiedFrom.isEmpty()) c["copied_from"] = last->copiedFrom;
    s.json()["calibration"] = c;
    s.save(sessionDir, core::Session::Overwrite::Allow);
}

CalibrationRun::CalibrationRun(RigCalibrationMethod method, acquisition::FrameSource* source, int framesPerCamera,
                               QObject* parent)
    : QObject(parent),
      method_(method),
      capture_(source, framesPerCamera),
      threshold_(method == RigCalibrationMethod::Tower ? 1.0 : 0.5) {
    checks_.resize(std::size_t(capture_.cameras().size()));
    pool_.setMaxThreadCount(1);
    connect(&capture_, &acquisition::SequentialCapture::progress, this, &CalibrationRun::progress);
    connect(&capture_, &acquisition::SequentialCapture::cameraCaptured, this,
            [this](int index, const QString&) { startCheck(index); });
    connect(&capture_, &acquisition::SequentialCapture::captured, this, [this] {
        capturing_ = false;
        if (checksRunning_ == 0) emit finished();
    });
    connect(&capture_, &acquisition::SequentialCapture::failed, this, [this](const QString& m) {
        capturing_ = false;
        emit failed(m);
    });
}

CalibrationRun::~CalibrationRun() { pool_.waitForDone(); }

void CalibrationRun::setLineGridPattern(const QJsonObject& patternFile) {
    patternFile_ = patternFile;
    // readLineGridPattern reads a file: hand it one.
    QTemporaryDir tmp;
    const QString path = tmp.filePath("linegrid_points.json");
    writeFileAtomically(path, QJsonDocument(patternFile).toJson());
    pattern_ = std::make_shared<const calibration::LineGridPattern3d>(calibration::readLineGridPattern(path));
}

void CalibrationRun::captureAll() {
    for (auto& c : checks_) c.reset();
    capturing_ = true;
    capture_.start();
}

void CalibrationRun::retry(int cameraIndex) {
    if (cameraIndex < 0 || cameraIndex >= int(checks_.size()) || isBusy()) return;
    checks_[std::size_t(cameraIndex)].reset();
    capturing_ = true;
    capture_.start({cameraIndex});
}

bool CalibrationRun::allPass() const {
    for (const auto& c : checks_)
        if (!c || !c->passes(threshold_)) return false;
    return !checks_.empty();
}

void CalibrationRun::startCheck(int index) {
    ++checksRunning_;
    const geometry::Camera camera = capture_.cameras()[index];
    const std::vector<acquisition::FramePtr> frames = capture_.frames(index);
    const RigCalibrationMethod method = method_;
    pool_.start([this, index, camera, frames, method, tower = towerOptions_, line = lineOptions_, pattern = pattern_] {
        auto check = std::make_shared<CameraCheck>(
            method == RigCalibrationMethod::Tower
                ? checkTowerCamera(camera, frames, tower)
                : pattern ? checkLineGridCamera(camera, frames, *pattern, line)
                          : CameraCheck{camera.name, false, tr("no line-grid pattern description was given")});
        QMetaObject::invokeMethod(
            this,
            [this, index, check] {
                checks_[std::size_t(index)] = *check;
                --checksRunning_;
                emit cameraChecked(index);
                if (checksRunning_ == 0 && !capture_.isRunning() && !capturing_) emit finished();
            },
            Qt::QueuedConnection);
    });
}

QString CalibrationRun::save(const QString& dir) {
    if (isBusy()) return tr("The calibration is still running; wait for it to finish.");
    for (std::size_t i = 0; i < checks_.size(); ++i)
        if (!checks_[i] || !checks_[i]->solved)
            return tr("%1 is not calibrated; retry this camera before saving.").arg(capture_.cameras()[int(i)].name);
    try {
        if (!QDir().mkpath(QDir(dir).filePath("calibration")))
            throw Error(tr("cannot create the folder %1; check the path and your rights").arg(dir));
        const QString date = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
        const auto cams = capture_.cameras();
        if (method_ == RigCalibrationMethod::Tower) {
            std::vector<std::vector<acquisition::FramePtr>> frames;
            calibration::TowerCalibration cal;
            double sum = 0;
            int n = 0;
            for (int i = 0; i < cams.size(); ++i) {
                frames.push_back(capture_.frames(i));
                cal.cameras.push_back(*checks_[std::size_t(i)]->tower);
                for (const auto& m : cal.cameras.back().marks) sum += m.residual_mm, ++n;
            }
            cal.meanResidual_mm = n ? sum / n : 0;
            acquisition::writeRgbdFrames(dir, core::files::kTowerFramesFolder, cams, frames);
            QJsonObject j = calibration::toJson(cal);
            j["date"] = date;
            j["threshold_mm"] = threshold_;
            j["frames_per_camera"] = capture_.framesPerCamera();
            writeJson(dir, core::files::calibrationFile(QStringLiteral("tower")), j);
        } else {
            calibration::ColourCalibration cal;
            double sum = 0;
            std::size_t n = 0;
            for (int i = 0; i < cams.size(); ++i) {
                const CameraCheck& c = *checks_[std::size_t(i)];
                const QString rel = core::files::lineGridImage(cams[i].name);
                acquisition::keepPrevious(dir, rel);
                io::writePng(QDir(dir).filePath(rel), c.image);
                cal.cameras.push_back(*c.lineGrid);
                sum += c.lineGrid->rms_px * c.lineGrid->rms_px * double(c.lineGrid->matches.size());
                n += c.lineGrid->matches.size();
            }
            cal.rms_px = n ? std::sqrt(sum / double(n)) : 0.0;
            writeJson(dir, core::files::kLineGridPoints, patternFile_);
            QJsonObject j = cal.toJson();
            j["date"] = date;
            j["threshold_px"] = threshold_;
            writeJson(dir, core::files::calibrationFile(QStringLiteral("linegrid")), j);
        }
    } catch (const Error& e) {
        return e.message();
    }
    return {};
}

}  // namespace pedis::calibration
