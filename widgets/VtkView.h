#pragma once
// VtkView: a Qt6 widget that shows a VTK 9.1 scene (VTK's own Qt widget is built for Qt5 and must
// never be linked). The scene is rendered by a vtkGenericOpenGLRenderWindow in the view's own
// QOpenGLContext on an off-screen surface, and the frame, read back into a QImage, is painted by
// a plain raster QWidget. No OpenGL is left in the widget tree: a QOpenGLWidget made Qt compose
// the whole top-level window with OpenGL on every repaint (30-70 ms in software GL for a
// progress bar, issue #6).
//
// Items are named meshes and point clouds drawn as given: coordinates are millimetres in the
// item's own frame (normally "world"); the view applies no frame transform, so every item shown
// together must share one frame. Mouse: left rotates, middle or Shift+left pans, wheel or right
// zooms, Ctrl+left spins; key R fits the camera to the visible items.
//
// Latency (issue #6): the shaders of every kind of item are compiled in the first frames after
// start-up (one kind per frame), large data is converted on the view's worker (the shared_ptr
// overloads), and repaints coalesce into one frame per event-loop turn (QWidget::update()); each
// repaint of the view renders one frame, repaints of other widgets render none.
// QT_LOGGING_RULES="pedis.view.debug=true" logs each frame's and each preparation's duration.
//
// Call VtkView::setDefaultSurfaceFormat() before the QApplication is created.
#include <QColor>
#include <QImage>
#include <QPoint>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <QtGlobal>
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "geometry/Mesh.h"

class vtkPolyData;
class vtkProperty;
class vtkRenderer;
class vtkRenderWindow;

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

    /// The scene, for callers that add their own VTK props. Call update() after changing it.
    vtkRenderer* renderer() const;
    vtkRenderWindow* renderWindow() const;

    /// Shows (or replaces) item `name`. An invalid `color` means: the mesh's per-vertex colours
    /// when it has them, else a neutral default. Replacing an item keeps its visibility. The
    /// camera is fitted automatically when the first item enters an empty scene.
    void showMesh(const QString& name, const pedis::geometry::TriangleMesh& mesh, QColor color = {},
                  double opacity = 1.0);
    /// Same for a point cloud; `pointSizePx` is in logical (device-independent) pixels.
    void showCloud(const QString& name, const pedis::geometry::PointCloud& cloud, QColor color = {},
                   double pointSizePx = 2.0);
    /// As above for large shared data (a stage's result): the VTK poly data, actor and picking
    /// locator are built on the view's worker thread and the item enters the scene in a later
    /// event-loop turn; until then an item of that name keeps its old geometry (a new one is
    /// listed by items() without geometry). pickAt() and grabImage() wait for pending items,
    /// resetCamera() fits them once they are in. Null data removes the item.
    void showMesh(const QString& name, std::shared_ptr<const pedis::geometry::TriangleMesh> mesh,
                  QColor color = {}, double opacity = 1.0);
    void showCloud(const QString& name, std::shared_ptr<const pedis::geometry::PointCloud> cloud,
                   QColor color = {}, double pointSizePx = 2.0);
    /// True while items shown from shared data are still being built.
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
    /// then handleReleased. An empty list removes the group.
    void setHandles(const QString& group, const QList<ViewHandle>& handles,
                    const QString& snapItem, double radius_mm = 2.5);
    /// Moves one handle (no signal).
    void moveHandle(const QString& group, const QString& id, const Eigen::Vector3d& world_mm);
    /// Handle position (world mm), nullopt when there is no such handle.
    std::optional<Eigen::Vector3d> handlePosition(const QString& group, const QString& id) const;
    /// Where a handle is drawn, in logical pixels of the widget (nullopt when unknown).
    std::optional<QPoint> handleScreenPosition(const QString& group, const QString& id) const;
    QStringList handleGroups() const;

    /// The rendered frame, in device pixels (renders the scene as it is now).
    QImage grabImage();
    /// Empty when the view can render; else why not (no OpenGL 3.2 context), shown in the view.
    QString renderError() const;

  signals:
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
    /// Forwards a button press to VTK; false for buttons VTK does not use.
    bool forwardButtonPress(QMouseEvent* e);
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    /// Adds (or replaces) item `name`: `poly` flat in `color`, not pickable; returns its property.
    vtkProperty* putOverlay(const QString& name, vtkPolyData* poly, QColor color);
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace pedis::widgets

Q_DECLARE_METATYPE(pedis::widgets::PickResult)
