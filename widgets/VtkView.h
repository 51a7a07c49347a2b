#pragma once
// VtkView: a Qt6 widget that shows a VTK 9.1 scene (VTK's own Qt widget is built for Qt5 and must
// never be linked). The scene is rendered by a vtkGenericOpenGLRenderWindow in an OpenGL context
// of the view's own on an off-screen surface, on the 3D views' scene thread; each frame, read
// back into a QImage, is painted by a plain raster QWidget. No OpenGL is left in the widget
// tree (a QOpenGLWidget made Qt compose the whole window with OpenGL on every repaint) and no
// frame is rendered on the GUI thread (software GL takes 45-280 ms a frame here, issue #6).
//
// Threads: every VTK object of the scene lives on the scene thread (one for all views: VTK's
// text rendering and GLEW are process-wide). The view's methods are called on the GUI thread;
// scene changes are queued to the scene thread in call order and return at once, and what the
// view answers at once (items, visibility, handles, background) it keeps on the GUI side.
// pickAt(), grabImage() and handleScreenPosition() wait for the scene (up to one frame).
// Changes queued together are drawn in one frame, which arrives in a later event-loop turn.
//
// Items are named meshes and point clouds drawn as given: coordinates are millimetres in the
// item's own frame (normally "world"); the view applies no frame transform, so every item shown
// together must share one frame. Mouse: left rotates, middle or Shift+left pans, wheel or right
// zooms, Ctrl+left spins; key R fits the camera to the visible items.
//
// Latency: the shaders of every kind of item are compiled in the first frames after start-up
// (one kind per frame), and large data (the shared_ptr overloads) is converted on the scene
// thread. QT_LOGGING_RULES="pedis.view.debug=true" logs each frame's and each item's duration.
//
// Call VtkView::setDefaultSurfaceFormat() before the QApplication is created.
#include <QColor>
#include <QImage>
#include <QPoint>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <QtGlobal>
#include <functional>
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "geometry/Mesh.h"

class vtkRenderer;

namespace pedis::widgets {

/// What lies under a pixel of the view.
struct PickResult {
    Eigen::Vector3d world_mm = Eigen::Vector3d::Zero();  ///< hit point, mm, in the items' frame
    QString item;                                        ///< name of the picked item
    qint64 cellId = -1;   ///< triangle index (mesh) or point index (cloud)
    qint64 pointId = -1;  ///< index of the picked cell's vertex nearest to the hit
};

/// A labelled handle the user can drag over a mesh item (e.g. a landmark). World frame, mm.
struct ViewHandle {
    QString id;       ///< unique within its group, e.g. "P6"
    QString label;    ///< drawn beside the handle
    Eigen::Vector3d world_mm = Eigen::Vector3d::Zero();
    QColor color;
    QString toolTip;  ///< shown when the mouse rests on the handle
};

class VtkView : public QWidget {
    Q_OBJECT
  public:
    explicit VtkView(QWidget* parent = nullptr);
    ~VtkView() override;

    /// Sets the default QSurfaceFormat VTK needs (OpenGL 3.2 core, depth 24, no multisampling),
    /// which the view's context uses. Must run before the QApplication is constructed.
    static void setDefaultSurfaceFormat();

    /// Runs `job` on the scene thread with the view's renderer, after the scene changes asked
    /// for before it, then draws a frame; for callers that place the camera or add their own
    /// VTK props. `job` must touch only VTK objects (captured by value or smart pointer), never
    /// widgets. Returns at once.
    void postToScene(std::function<void(vtkRenderer*)> job);
    /// The same, and waits until `job` has run (up to one frame on the GUI thread); what `job`
    /// throws reaches the caller.
    void runInScene(const std::function<void(vtkRenderer*)>& job) const;

    /// Shows (or replaces) item `name`. An invalid `color` means: the mesh's per-vertex colours
    /// when it has them, else a neutral default. Replacing an item keeps its visibility. The
    /// camera is fitted automatically when the first item enters an empty scene.
    void showMesh(const QString& name, const pedis::geometry::TriangleMesh& mesh, QColor color = {},
                  double opacity = 1.0);
    /// Same for a point cloud; `pointSizePx` is in logical (device-independent) pixels.
    void showCloud(const QString& name, const pedis::geometry::PointCloud& cloud, QColor color = {},
                   double pointSizePx = 2.0);
    /// As above for large shared data (a stage's result): the VTK poly data, actor and picking
    /// locator are built on the scene thread, not the GUI thread. items() lists the item at
    /// once; pickAt(), grabImage() and resetCamera() see it built. Null data removes the item.
    void showMesh(const QString& name, std::shared_ptr<const pedis::geometry::TriangleMesh> mesh,
                  QColor color = {}, double opacity = 1.0);
    void showCloud(const QString& name, std::shared_ptr<const pedis::geometry::PointCloud> cloud,
                   QColor color = {}, double pointSizePx = 2.0);
    /// True while items shown from shared data are still being built on the scene thread.
    bool isPreparing() const;
    /// A polyline (e.g. a girth's section curve), mm in the items' frame; never picked.
    void showPolyline(const QString& name, const std::vector<Eigen::Vector3d>& points_mm,
                      bool closed, QColor color, double lineWidthPx = 2.0);
    /// A filled planar polygon (e.g. a girth plane), translucent; never picked.
    void showPolygon(const QString& name, const std::vector<Eigen::Vector3d>& points_mm,
                     QColor color, double opacity = 0.25);
    void removeItem(const QString& name);
    void setItemVisible(const QString& name, bool visible);
    bool isItemVisible(const QString& name) const;
    /// Item names in the order they were first shown.
    QStringList items() const;
    void clear();

    /// Fits the camera to all visible items (keeps the view direction).
    void resetCamera();
    void setBackground(QColor color);
    QColor background() const;

    /// The surface point under `widgetPosLogicalPx` (Qt logical pixels, origin top-left), or
    /// nullopt when nothing visible is there. Hidden items are never picked.
    std::optional<PickResult> pickAt(QPoint widgetPosLogicalPx) const;
    /// When enabled, a left click without drag (press and release within 3 px) emits picked().
    void setPickingEnabled(bool enabled);
    bool isPickingEnabled() const;

    /// Shows the handles of `group` (replacing that group's handles) as spheres of
    /// `radius_mm` with their labels. A handle dragged with the left button follows the
    /// surface of item `snapItem` under the mouse (it never leaves it) and emits handleDragged,
    /// then handleReleased. The drag's picks run on the scene thread: handleDragged comes in a
    /// later event-loop turn (moves made meanwhile coalesce into the newest), handleReleased
    /// after the last of them. An empty list removes the group.
    void setHandles(const QString& group, const QList<ViewHandle>& handles,
                    const QString& snapItem, double radius_mm = 2.5);
    /// Moves one handle (no signal).
    void moveHandle(const QString& group, const QString& id, const Eigen::Vector3d& world_mm);
    /// Handle position (world mm), nullopt when there is no such handle.
    std::optional<Eigen::Vector3d> handlePosition(const QString& group, const QString& id) const;
    /// Where a handle is drawn, in logical pixels of the widget (nullopt when unknown).
    std::optional<QPoint> handleScreenPosition(const QString& group, const QString& id) const;
    QStringList handleGroups() const;
    /// Shows or hides the handles of `group` (kept across setHandles); hidden handles are
    /// neither drawn nor grabbed.
    void setHandlesVisible(const QString& group, bool visible);
    bool areHandlesVisible(const QString& group) const;

    /// The rendered frame, in device pixels (renders the scene as it is now; waits for it).
    QImage grabImage();
    /// A frame of the scene as `setUp` changes it, then `restore` undoes the change, in one
    /// scene job: the view never shows it (e.g. a report's snapshot). Waits for it.
    QImage grabImageWith(const std::function<void(vtkRenderer*)>& setUp,
                         const std::function<void(vtkRenderer*)>& restore);
    /// Empty when the view can render; else why not (no OpenGL 3.2 context), shown in the view.
    QString renderError() const;

  signals:
    /// An item name not listed before was shown (e.g. to apply the caller's visibility rules).
    void itemAdded(const QString& name);
    void picked(pedis::widgets::PickResult result);
    /// Emitted after mouse, wheel or key interaction changed the camera (not after resetCamera()
    /// or programmatic camera changes).
    void cameraChanged();
    /// A handle moves with the mouse to `world_mm` on its snap item (during the drag).
    void handleDragged(const QString& group, const QString& id, const Eigen::Vector3d& world_mm);
    /// The drag ended; `from_mm` is where the handle was when it was grabbed.
    void handleReleased(const QString& group, const QString& id, const Eigen::Vector3d& from_mm,
                        const Eigen::Vector3d& to_mm);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    /// Forwards a button press to VTK (`repeat` 1: a double click); false for buttons VTK
    /// does not use.
    bool forwardButtonPress(QMouseEvent* e, int repeat = 0);
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace pedis::widgets

Q_DECLARE_METATYPE(pedis::widgets::PickResult)
