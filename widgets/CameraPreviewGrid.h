#pragma once
// Live previews of every camera of a rig (issue #6, foot workflow part 2): depth in a colour
// map with its range legend (mm), IR, colour; frame rate and status per camera.
//
//   simulation::SimulatedRgbdSource source;
//   widgets::CameraPreviewGrid grid;
//   grid.setSource(&source);   // not owned; frames are produced on the source's thread
//   source.start();
//
// The grid only keeps the latest frame of each camera (queued signals from the source thread)
// and converts it for display at most `displayRate` times a second. A camera that reports
// Disconnected / Failed, or sends nothing for 2 s, shows it; the others go on.
#include <QElapsedTimer>
#include <QImage>
#include <QMap>
#include <QPointer>
#include <QTimer>
#include <QWidget>
#include <deque>

#include "acquisition/FrameSource.h"

class QGridLayout;

namespace pedis::widgets {

class CameraPreviewTile;

class CameraPreviewGrid : public QWidget {
    Q_OBJECT
  public:
    explicit CameraPreviewGrid(QWidget* parent = nullptr);
    ~CameraPreviewGrid() override;

    /// Shows the cameras of `source` (nullptr: none). The source is not owned and must outlive
    /// the grid or be replaced first.
    void setSource(acquisition::FrameSource* source);
    acquisition::FrameSource* source() const { return source_; }
    /// Depth colour map range (mm): nearer is red, farther blue, 0 (no return) black.
    void setDepthRange(double min_mm, double max_mm);
    double depthMin_mm() const { return depthMin_; }
    double depthMax_mm() const { return depthMax_; }

    QStringList cameras() const;
    /// Frames received per second over the last two seconds (0 when none).
    double frameRate(const QString& camera) const;
    acquisition::CameraState state(const QString& camera) const;
    /// The status line of the camera's tile, e.g. "29.8 fps, streaming" or "disconnected: ...".
    QString statusText(const QString& camera) const;
    /// The images the tile shows: "depth", "ir" or "colour" (null when the camera has none).
    QImage image(const QString& camera, const QString& channel) const;
    CameraPreviewTile* tile(const QString& camera) const { return tiles_.value(camera); }

  signals:
    void statusChanged(const QString& camera, const QString& text);

  private:
    struct Camera {
        acquisition::FramePtr latest;
        bool fresh = false;
        std::deque<qint64> arrivals_ms;  ///< receive times of the last two seconds
        qint64 last_ms = -1;
        acquisition::CameraState state = acquisition::CameraState::Connecting;
        QString message;
    };
    void onFrame(const acquisition::FramePtr& frame);
    void onState(const QString& camera, acquisition::CameraState state, const QString& message);
    void refresh();
    QString computeStatus(const QString& camera) const;

    QPointer<acquisition::FrameSource> source_;
    QGridLayout* layout_;
    QMap<QString, Camera> cams_;
    QMap<QString, CameraPreviewTile*> tiles_;
    QList<QMetaObject::Connection> connections_;
    QTimer refreshTimer_;
    QElapsedTimer clock_;
    double depthMin_ = 240, depthMax_ = 750;
};

/// One camera: title, images side by side (depth with its legend, IR, or colour), status.
class CameraPreviewTile : public QWidget {
    Q_OBJECT
  public:
    explicit CameraPreviewTile(const QString& camera, QWidget* parent = nullptr);
    void setImages(const QImage& depth, const QImage& ir, const QImage& colour);
    void setLegend(double min_mm, double max_mm);
    void setStatus(const QString& text, bool bad);
    QImage depth() const { return depth_; }
    QImage ir() const { return ir_; }
    QImage colour() const { return colour_; }
    QString status() const { return status_; }
    bool isBad() const { return bad_; }
    /// Where the depth map's range legend is drawn (logical px; empty without a depth image):
    /// its top row is the near end (legendMin_mm), the bottom row the far end.
    QRect legendBar() const;
    double legendMin_mm() const { return min_; }
    double legendMax_mm() const { return max_; }
    QSize sizeHint() const override { return {360, 240}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    QString camera_, status_;
    bool bad_ = false;
    QImage depth_, ir_, colour_;
    double min_ = 240, max_ = 750;
};

/// Display helper (no algorithm: a colour lookup). Depth in mm -> RGB (0 = black). Grey and
/// colour images: toQImage (ImageConvert.h).
QImage depthToImage(const io::DepthImage& depth, double min_mm, double max_mm);
/// The colour of depth `z_mm` in the range (red near, blue far).
QColor depthColour(double z_mm, double min_mm, double max_mm);

}  // namespace pedis::widgets
