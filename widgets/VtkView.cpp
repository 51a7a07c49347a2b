#include "VtkView.h"

#include <QElapsedTimer>
#include <QEnterEvent>
#include <QKeyEvent>
#include <QLoggingCategory>
#include <QMetaObject>
#include <QMouseEvent>
#include <QMutex>
#include <QPaintEvent>
#include <QPainter>
#include <QScopedValueRollback>
#include <QScreen>
#include <QSet>
#include <QSurfaceFormat>
#include <QThread>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <vtkActor.h>
#include <vtkAutoInit.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkIdTypeArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkStaticCellLocator.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include "VtkViewContext.h"
#include "render/VtkConvert.h"

// Register VTK's OpenGL, interaction-style and font factories wherever VtkView is linked, even
// in executables whose own sources include no VTK header (vtk_module_autoinit only reaches
// translation units that include a VTK module header). Repeated registration is harmless.
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkInteractionStyle);
VTK_MODULE_INIT(vtkRenderingFreeType);

namespace pedis::widgets {

namespace {

// QT_LOGGING_RULES="pedis.view.debug=true": the duration of each frame and warm-up step.
Q_LOGGING_CATEGORY(lcView, "pedis.view", QtWarningMsg)

using geometry::PointCloud;
using geometry::Rgb8;
using geometry::TriangleMesh;

const QColor kDefaultMeshColor(217, 204, 191);  // neutral skin-like grey
const QColor kDefaultCloudColor(90, 170, 235);  // light blue
const QColor kDefaultBackground(38, 44, 52);    // dark slate
constexpr double kPickTolerance = 0.002;        // minimum, fraction of viewport diagonal
constexpr int kClickSlopPx = 3;                 // logical px between press and release
constexpr double kHandleGrabPx = 10;            // logical px from a handle's centre

const char* vtkKeySym(int qtKey) {
    // clang-format off
    static const std::pair<int, const char*> kNames[] = {
        {Qt::Key_Left, "Left"}, {Qt::Key_Right, "Right"}, {Qt::Key_Up, "Up"},
        {Qt::Key_Down, "Down"}, {Qt::Key_PageUp, "Prior"}, {Qt::Key_PageDown, "Next"},
        {Qt::Key_Home, "Home"}, {Qt::Key_End, "End"}, {Qt::Key_Escape, "Escape"},
        {Qt::Key_Return, "Return"}, {Qt::Key_Enter, "KP_Enter"}, {Qt::Key_Space, "space"},
        {Qt::Key_Tab, "Tab"}, {Qt::Key_Backspace, "BackSpace"}, {Qt::Key_Delete, "Delete"},
        {Qt::Key_Shift, "Shift_L"}, {Qt::Key_Control, "Control_L"}, {Qt::Key_Alt, "Alt_L"}};
    // clang-format on
    for (const auto& [key, name] : kNames)
        if (key == qtKey) return name;
    return nullptr;
}

/// A mesh or cloud ready to enter the scene. Built without GL (poly data, mapper, actor,
/// locator), so the GUI thread can build it and hand it to the scene thread.
struct ViewItem {
    QString name;
    bool isCloud = false;
    double pointSizePx = 0;  ///< clouds: logical px
    vtkSmartPointer<vtkPolyData> poly;
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkStaticCellLocator> locator;  ///< meshes: built on a worker or first pick
    bool locatorBuilt = false;
    std::vector<qint64> cellToTriangle;
};

/// An actor drawing `poly`, in its point colours when `pointColors`.
vtkSmartPointer<vtkActor> makeActor(vtkPolyData* poly, bool pointColors) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetScalarVisibility(pointColors);
    if (pointColors) {
        mapper->SetScalarModeToUsePointData();
        mapper->SetColorModeToDirectScalars();
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

/// `buildLocator`: build the picking locator now (workers) instead of on the first pick.
ViewItem makeMeshItem(const QString& name, const TriangleMesh& mesh, QColor color, double opacity,
                      bool buildLocator) {
    const bool vertexColors =
        !color.isValid() && !mesh.colors.empty() && mesh.colors.size() == mesh.vertices_mm.size();
    render::MeshPolyData data = render::meshToPolyData(mesh, vertexColors);
    ViewItem item;
    item.name = name;
    item.poly = data.poly;
    item.cellToTriangle = std::move(data.cellToTriangle);
    item.actor = makeActor(data.poly, vertexColors);
    vtkProperty* prop = item.actor->GetProperty();
    const QColor c = color.isValid() ? color : kDefaultMeshColor;
    prop->SetColor(c.redF(), c.greenF(), c.blueF());
    prop->SetOpacity(std::clamp(opacity, 0.0, 1.0));
    prop->SetSpecular(0.15);
    prop->SetSpecularPower(20);
    if (data.poly->GetNumberOfCells() > 0) {  // VTK logs an error for an empty locator
        item.locator = vtkSmartPointer<vtkStaticCellLocator>::New();
        item.locator->SetDataSet(data.poly);
        if (buildLocator) {
            item.locator->BuildLocator();
            item.locatorBuilt = true;
        }
    }
    return item;
}

/// The point size is set in device pixels when the item enters the scene (Scene::put).
ViewItem makeCloudItem(const QString& name, const PointCloud& cloud, QColor color,
                       double pointSizePx) {
    const bool pointColors =
        !color.isValid() && !cloud.colors.empty() && cloud.colors.size() == cloud.points_mm.size();
    vtkSmartPointer<vtkPolyData> poly = render::cloudToPolyData(cloud, pointColors);
    ViewItem item;
    item.name = name;
    item.isCloud = true;
    item.pointSizePx = std::max(1.0, pointSizePx);
    item.poly = poly;
    item.actor = makeActor(poly, pointColors);
    vtkProperty* prop = item.actor->GetProperty();
    const QColor c = color.isValid() ? color : kDefaultCloudColor;
    prop->SetColor(c.redF(), c.greenF(), c.blueF());
    prop->SetLighting(poly->GetPointData()->GetNormals() != nullptr);  // unlit without normals
    return item;
}

/// An item without geometry: the place of one being built on a worker.
ViewItem placeholderItem(const QString& name) {
    ViewItem item;
    item.name = name;
    item.poly = vtkSmartPointer<vtkPolyData>::New();
    item.actor = makeActor(item.poly, false);
    item.actor->PickableOff();
    return item;
}

vtkSmartPointer<vtkPolyData> polylinePoly(const std::vector<Eigen::Vector3d>& points_mm,
                                          bool closed) {
    vtkNew<vtkPoints> pts;
    for (const auto& p : points_mm) pts->InsertNextPoint(p.x(), p.y(), p.z());
    vtkNew<vtkCellArray> lines;
    const vtkIdType n = static_cast<vtkIdType>(points_mm.size());
    if (n >= 2) {
        lines->InsertNextCell(closed ? n + 1 : n);
        for (vtkIdType i = 0; i < n; ++i) lines->InsertCellPoint(i);
        if (closed) lines->InsertCellPoint(0);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(pts);
    poly->SetLines(lines);
    return poly;
}

vtkSmartPointer<vtkPolyData> polygonPoly(const std::vector<Eigen::Vector3d>& points_mm) {
    vtkNew<vtkPoints> pts;
    for (const auto& p : points_mm) pts->InsertNextPoint(p.x(), p.y(), p.z());
    vtkNew<vtkCellArray> polys;
    if (points_mm.size() >= 3) {
        polys->InsertNextCell(static_cast<vtkIdType>(points_mm.size()));
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(points_mm.size()); ++i)
            polys->InsertCellPoint(i);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(pts);
    poly->SetPolys(polys);
    return poly;
}

/// Drawn flat in one colour and never picked (handles slide over the mesh beneath).
ViewItem makeOverlayItem(const QString& name, vtkPolyData* poly, QColor color) {
    ViewItem item;
    item.name = name;
    item.poly = poly;
    item.actor = makeActor(poly, false);
    item.actor->PickableOff();
    vtkProperty* prop = item.actor->GetProperty();
    prop->SetColor(color.redF(), color.greenF(), color.blueF());
    prop->SetLighting(false);
    return item;
}

struct HandleActors {
    QString group;
    QString snapItem;
    ViewHandle handle;
    vtkSmartPointer<vtkSphereSource> sphere;
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkBillboardTextActor3D> text;
};

/// A handle's sphere and label (not placed: see Impl::placeHandle).
std::unique_ptr<HandleActors> makeHandleProp(const ViewHandle& h, double radius_mm, double dpr) {
    auto prop = std::make_unique<HandleActors>();
    prop->handle = h;
    prop->sphere = vtkSmartPointer<vtkSphereSource>::New();
    prop->sphere->SetRadius(radius_mm);
    prop->sphere->SetThetaResolution(16);
    prop->sphere->SetPhiResolution(12);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(prop->sphere->GetOutputPort());
    prop->actor = vtkSmartPointer<vtkActor>::New();
    prop->actor->SetMapper(mapper);
    prop->actor->PickableOff();
    prop->actor->SetUseBounds(false);
    const QColor c = h.color.isValid() ? h.color : QColor(255, 200, 40);
    prop->actor->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
    prop->text = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    prop->text->SetInput(h.label.toUtf8().constData());
    prop->text->PickableOff();
    prop->text->SetUseBounds(false);
    prop->text->SetDisplayOffset(int(8 * dpr), int(6 * dpr));
    vtkTextProperty* tp = prop->text->GetTextProperty();
    tp->SetFontSize(int(std::lround(13 * dpr)));
    tp->SetBold(true);
    tp->SetColor(1, 1, 1);
    tp->SetBackgroundColor(0, 0, 0);
    tp->SetBackgroundOpacity(0.5);
    return prop;
}

/// The thread every VtkView's scene lives and renders on: one for all views, since VTK's text
/// renderer and GLEW's entry points are process-wide. Jobs run in the order they are posted.
class SceneThread {
  public:
    /// The running thread: started by the first view, stopped after the last (GUI thread).
    static std::shared_ptr<SceneThread> acquire() {
        static std::weak_ptr<SceneThread> running;
        std::shared_ptr<SceneThread> thread = running.lock();
        if (!thread) running = thread = std::make_shared<SceneThread>();
        return thread;
    }
    SceneThread() {
        thread_.setObjectName(QStringLiteral("pedis 3D view"));
        anchor_.moveToThread(&thread_);
        thread_.start();
    }
    ~SceneThread() {
        thread_.quit();
        thread_.wait();
    }
    SceneThread(const SceneThread&) = delete;
    SceneThread& operator=(const SceneThread&) = delete;

    void post(std::function<void()> job) {
        QMetaObject::invokeMethod(&anchor_, std::move(job), Qt::QueuedConnection);
    }
    /// Runs `job` after every job posted before it and waits for it.
    void run(const std::function<void()>& job) {
        if (QThread::currentThread() == &thread_) return job();
        QMetaObject::invokeMethod(&anchor_, job, Qt::BlockingQueuedConnection);
    }

  private:
    QThread thread_;
    QObject anchor_;  ///< lives in thread_: jobs are its queued calls
};

/// World (mm) to normalised device coordinates, as of the scene's last change; the GUI thread
/// places handles and tooltips with it without waiting for the scene.
struct ScreenMap {
    Eigen::Matrix4d worldToNdc = Eigen::Matrix4d::Identity();
    int widthPx = 1, heightPx = 1;  ///< device pixels
    double dpr = 1;
};

/// Size of the view: device pixels of the widget and the screen, and the pixel ratio.
struct ViewSize {
    int widthPx = 1, heightPx = 1;
    double dpr = 1;
    int screenWidthPx = 0, screenHeightPx = 0;
    bool operator==(const ViewSize&) const = default;
};

/// The view's VTK scene. Created, changed, rendered and destroyed on the scene thread only.
struct Scene : std::enable_shared_from_this<Scene> {
    using Item = ViewItem;
    using HandleProp = HandleActors;

    /// What the scene sends to the GUI thread (each posts a queued call to the view).
    struct ToGui {
        std::function<void(QImage)> frame;
        std::function<void()> cameraMoved;
        std::function<void(std::function<void()>)> call;
    };

    Scene(SceneThread* thread, VtkViewContext* context, ToGui toGui, QMutex* screenMutex,
          ScreenMap* screenMap)
        : thread(thread),
          gl(context),
          gui(std::move(toGui)),
          screenMutex(screenMutex),
          screenMap(screenMap) {
        window->SetOwnContext(0);
        window->SetReadyForRendering(false);  // until the context exists
        window->SetFrameBlitModeToNoBlit();   // the frame stays in VTK's display framebuffer
        window->SetMultiSamples(0);
        window->SetForceMaximumHardwareLineWidth(1);
        window->AddRenderer(renderer);
        renderer->SetBackground(kDefaultBackground.redF(), kDefaultBackground.greenF(),
                                kDefaultBackground.blueF());
        renderer->GetActiveCamera();  // create it now: interaction compares its MTime

        interactor->SetRenderWindow(window);
        interactor->EnableRenderOff();  // render requests become frames, see onRenderRequest
        interactor->SetInteractorStyle(style);

        for (unsigned long id :
             {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
              vtkCommand::WindowSupportsOpenGLEvent, vtkCommand::WindowIsDirectEvent,
              vtkCommand::WindowFrameEvent})
            windowObservers.push_back(window->AddObserver(id, this, &Scene::onWindowEvent));
        renderObserver =
            interactor->AddObserver(vtkCommand::RenderEvent, this, &Scene::onRenderRequest);
        interactor->Initialize();
    }

    ~Scene() {
        releaseGL();
        for (unsigned long tag : windowObservers) window->RemoveObserver(tag);
        interactor->RemoveObserver(renderObserver);
    }

    /// The context and VTK's OpenGL state in it. Empty on success, else why there is no 3D.
    QString initGL() {
        const QString error = gl->createContext();
        if (!error.isEmpty()) return error;
        window->SetReadyForRendering(true);
        window->OpenGLInitContext();
        glReady = true;
        return {};
    }

    /// Frees VTK's GL resources, then the context (the view is destroyed).
    void releaseGL() {
        if (!glReady) return;
        glReady = false;  // no more frames
        gl->makeCurrent();
        window->Finalize();
        window->SetReadyForRendering(false);
        gl->destroyContext();
    }

    /// Runs a change from the GUI thread in the view's context (VTK frees VBOs and textures
    /// when props leave the renderer), publishes the camera, and asks for a frame if `redraw`.
    void apply(const std::function<void(Scene&)>& job, bool redraw) {
        if (glReady) gl->makeCurrent();
        job(*this);
        publishScreenMap();
        if (redraw) requestFrame();
    }

    void onWindowEvent(vtkObject*, unsigned long eventId, void* callData) {
        switch (eventId) {
            case vtkCommand::WindowMakeCurrentEvent:
                gl->makeCurrent();
                break;
            case vtkCommand::WindowIsCurrentEvent:
                *static_cast<bool*>(callData) = gl->isCurrent();
                break;
            case vtkCommand::WindowSupportsOpenGLEvent:
                *static_cast<int*>(callData) = 1;
                break;
            case vtkCommand::WindowIsDirectEvent:
                *static_cast<int*>(callData) = 1;
                break;
            case vtkCommand::WindowFrameEvent:
                if (!inRender) requestFrame();  // someone rendered outside renderFrame: show it
                break;
            default:
                break;
        }
    }

    void onRenderRequest(vtkObject*, unsigned long, void*) {
        if (!inRender) requestFrame();
    }

    /// One frame for all the changes queued until it runs (if the view still exists then: a
    /// job queued before the view's teardown may ask for it).
    void requestFrame() {
        if (!glReady || frameQueued) return;
        frameQueued = true;
        thread->post([weak = weak_from_this()] {
            const std::shared_ptr<Scene> self = weak.lock();
            if (!self) return;
            self->frameQueued = false;
            if (self->glReady) self->gui.frame(self->renderFrame());
        });
    }

    /// VTK's window, interactor and frame follow the widget. True when something changed.
    bool setSize(const ViewSize& s) {
        if (s == size) return false;
        size = s;
        interactor->UpdateSize(s.widthPx, s.heightPx);
        const int* cur = window->GetSize();
        if (cur[0] != s.widthPx || cur[1] != s.heightPx) window->SetSize(s.widthPx, s.heightPx);
        if (s.dpr != appliedDpr) {
            appliedDpr = s.dpr;
            window->SetDPI(static_cast<int>(std::lround(72 * s.dpr)));
            for (auto& it : items)
                if (it.isCloud) it.actor->GetProperty()->SetPointSize(it.pointSizePx * s.dpr);
        }
        if (s.screenWidthPx > 0) window->SetScreenSize(s.screenWidthPx, s.screenHeightPx);
        return true;
    }

    void publishScreenMap() {
        vtkMatrix4x4* m = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
            renderer->GetTiledAspectRatio(), -1, 1);
        QMutexLocker lock(screenMutex);
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) screenMap->worldToNdc(r, c) = m->GetElement(r, c);
        screenMap->widthPx = size.widthPx;
        screenMap->heightPx = size.heightPx;
        screenMap->dpr = size.dpr;
    }

    /// Runs an interaction event through the interactor; tells the GUI if the camera moved.
    void forward(unsigned long vtkEvent) {
        vtkCamera* before = renderer->GetActiveCamera();
        const vtkMTimeType t0 = before->GetMTime();
        interactor->InvokeEvent(vtkEvent, nullptr);
        vtkCamera* after = renderer->GetActiveCamera();
        if (after != before || after->GetMTime() != t0) gui.cameraMoved();
    }

    Item* find(const QString& name) {
        auto it =
            std::find_if(items.begin(), items.end(), [&](const Item& i) { return i.name == name; });
        return it == items.end() ? nullptr : &*it;
    }

    /// Replaces or appends an item (a replaced item keeps its visibility).
    void put(Item item) {
        const bool hadGeometry = std::any_of(items.begin(), items.end(), [](const Item& i) {
            return i.poly->GetNumberOfPoints() > 0;
        });
        const bool hasGeometry = item.poly->GetNumberOfPoints() > 0;
        item.actor->SetUseBounds(hasGeometry);  // empty data must not distort camera fitting
        if (item.isCloud) item.actor->GetProperty()->SetPointSize(item.pointSizePx * size.dpr);
        if (Item* old = find(item.name)) {
            item.actor->SetVisibility(old->actor->GetVisibility());
            renderer->RemoveActor(old->actor);
            renderer->AddActor(item.actor);
            *old = std::move(item);
        } else {
            renderer->AddActor(item.actor);
            items.push_back(std::move(item));
        }
        if (!hadGeometry && hasGeometry) renderer->ResetCamera();
    }

    void remove(const QString& name) {
        auto it =
            std::find_if(items.begin(), items.end(), [&](const Item& i) { return i.name == name; });
        if (it == items.end()) return;
        renderer->RemoveActor(it->actor);
        items.erase(it);
    }

    void clear() {
        for (const auto& i : items) renderer->RemoveActor(i.actor);
        items.clear();
        for (const auto& h : handles) {
            renderer->RemoveActor(h->actor);
            renderer->RemoveActor(h->text);
        }
        handles.clear();
    }

    HandleProp* findHandle(const QString& group, const QString& id) {
        for (auto& h : handles)
            if (h->group == group && h->handle.id == id) return h.get();
        return nullptr;
    }

    void placeHandle(HandleProp& h, const Eigen::Vector3d& w) {
        h.handle.world_mm = w;
        h.sphere->SetCenter(w.x(), w.y(), w.z());
        h.text->SetPosition(w.x(), w.y(), w.z());
    }

    void removeHandles(const QString& group) {
        for (auto& h : handles)
            if (h->group == group) {
                renderer->RemoveActor(h->actor);
                renderer->RemoveActor(h->text);
            }
        handles.erase(std::remove_if(handles.begin(), handles.end(),
                                     [&](const auto& h) { return h->group == group; }),
                      handles.end());
    }

    void setHandlesVisible(const QString& group, bool visible) {
        for (auto& h : handles)
            if (h->group == group) {
                h->actor->SetVisibility(visible);
                h->text->SetVisibility(visible);
            }
    }

    /// `dpr`: the view's pixel ratio now (the scene's size may not be known yet).
    void setHandles(const QString& group, const QList<ViewHandle>& list, const QString& snapItem,
                    double radius_mm, double dpr) {
        removeHandles(group);
        for (const ViewHandle& h : list) {
            std::unique_ptr<HandleProp> prop = makeHandleProp(h, radius_mm, dpr);
            prop->group = group;
            prop->snapItem = snapItem;
            placeHandle(*prop, h.world_mm);
            renderer->AddActor(prop->actor);
            renderer->AddActor(prop->text);
            handles.push_back(std::move(prop));
        }
    }

    /// The surface point under device pixel (x, y) (origin top-left), or nullopt.
    std::optional<PickResult> pick(double xPx, double yPxFromTop) {
        const int* winSize = window->GetSize();
        const double x = xPx;
        const double y = winSize[1] - 1 - yPxFromTop;  // VTK display: origin bottom-left
        if (x < 0 || y < 0 || x >= winSize[0] || y >= winSize[1]) return std::nullopt;

        // Points are hit anywhere on their drawn square: widen the tolerance to the largest one.
        double maxPointPx = 0;
        for (const auto& item : items)
            if (item.isCloud && item.actor->GetVisibility())
                maxPointPx = std::max(maxPointPx, item.pointSizePx * size.dpr);
        const double diagonalPx = std::hypot(winSize[0], winSize[1]);
        vtkNew<vtkCellPicker> picker;
        picker->SetTolerance(std::max(kPickTolerance, (0.5 * maxPointPx + 0.5) / diagonalPx));
        for (auto& item : items) {
            if (!item.locator || !item.actor->GetVisibility()) continue;
            if (!item.locatorBuilt) {
                item.locator->BuildLocator();
                item.locatorBuilt = true;
            }
            picker->AddLocator(item.locator);
        }
        if (!picker->Pick(x, y, 0.0, renderer)) return std::nullopt;

        const auto it = std::find_if(items.begin(), items.end(), [&](const Item& i) {
            return i.actor.GetPointer() == picker->GetActor();
        });
        if (it == items.end()) return std::nullopt;  // a prop added by the caller

        PickResult r;
        double p[3];
        picker->GetPickPosition(p);
        r.world_mm = Eigen::Vector3d(p[0], p[1], p[2]);
        r.item = it->name;
        r.cellId = picker->GetCellId();
        if (!it->cellToTriangle.empty() && r.cellId >= 0 &&
            r.cellId < static_cast<qint64>(it->cellToTriangle.size()))
            r.cellId = it->cellToTriangle[static_cast<std::size_t>(r.cellId)];
        r.pointId = picker->GetPointId();
        return r;
    }

    /// Compiles the shaders of one kind of prop the view draws (llvmpipe: 30-150 ms each), on
    /// the first frames after start-up instead of when a stage's result first appears. Renders
    /// the kind alone (the scene hidden), then restores the scene and its camera.
    void warmUpStep() {
        std::vector<vtkSmartPointer<vtkProp>> props;
        const double dpr = size.dpr;
        const auto add = [&](ViewItem item) {
            if (item.isCloud) item.actor->GetProperty()->SetPointSize(item.pointSizePx * dpr);
            props.push_back(item.actor);
        };
        TriangleMesh tri;
        tri.vertices_mm = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
        tri.triangles = {{0, 1, 2}};
        PointCloud cloud;
        cloud.points_mm = tri.vertices_mm;
        const std::vector<Eigen::Vector3d> ring{{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
        switch (warmStep++) {
            case 0:  // meshes: flat (no normals) and smooth, one colour and per-vertex colours
                add(makeMeshItem({}, tri, {}, 1.0, false));
                tri.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
                add(makeMeshItem({}, tri, {}, 1.0, false));
                break;
            case 1:
                tri.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
                add(makeMeshItem({}, tri, QColor(200, 200, 200), 1.0, false));
                tri.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
                add(makeMeshItem({}, tri, {}, 1.0, false));
                break;
            case 2:  // clouds: unlit, lit (normals), per-point colours
                add(makeCloudItem({}, cloud, kDefaultCloudColor, 2.0));
                cloud.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
                add(makeCloudItem({}, cloud, kDefaultCloudColor, 2.0));
                cloud.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
                add(makeCloudItem({}, cloud, {}, 2.0));
                break;
            case 3: {  // overlays: a wide polyline and a translucent polygon (the OIT pass)
                ViewItem line = makeOverlayItem({}, polylinePoly(ring, true), Qt::yellow);
                line.actor->GetProperty()->SetLineWidth(float(3 * dpr));
                add(line);
                ViewItem plane = makeOverlayItem({}, polygonPoly(ring), Qt::cyan);
                plane.actor->GetProperty()->SetOpacity(0.2);
                plane.actor->GetProperty()->BackfaceCullingOff();
                add(plane);
                break;
            }
            default: {  // a handle: lit sphere and billboard label
                ViewHandle h;
                h.label = QStringLiteral("P1");
                std::unique_ptr<HandleActors> handle = makeHandleProp(h, 2.5, dpr);
                handle->actor->SetUseBounds(true);
                props.push_back(handle->actor);
                props.push_back(handle->text);
                break;
            }
        }
        const std::vector<vtkProp*> hidden = render::hideVisibleProps(renderer);
        vtkNew<vtkCamera> saved;
        saved->DeepCopy(renderer->GetActiveCamera());
        for (auto& p : props) renderer->AddViewProp(p);
        renderer->ResetCamera();
        window->Render();
        for (auto& p : props) renderer->RemoveViewProp(p);  // frees their buffers, not shaders
        renderer->GetActiveCamera()->DeepCopy(saved);
        for (vtkProp* p : hidden) p->VisibilityOn();
    }
    static constexpr int kWarmUpSteps = 5;

    /// Renders one frame (device pixels, opaque); null without OpenGL.
    QImage renderFrame() {
        if (!glReady) return {};
        QScopedValueRollback<bool> rendering(inRender, true);
        gl->makeCurrent();
        QElapsedTimer clock;
        clock.start();
        if (warmStep < kWarmUpSteps) {
            warmUpStep();
            if (warmStep < kWarmUpSteps) requestFrame();
            qCDebug(lcView, "shader warm-up step %d: %.1f ms", warmStep,
                    clock.nsecsElapsed() / 1e6);
        }
        window->Render();  // NoBlit: the frame stays in VTK's display framebuffer
        const double renderMs = clock.nsecsElapsed() / 1e6;

        const int* winSize = window->GetSize();
        const int w = winSize[0], h = winSize[1];
        vtkOpenGLState* state = window->GetState();
        vtkOpenGLFramebufferObject* fbo = window->GetDisplayFramebuffer();
        if (!fbo) return {};
        QImage frame(w, h, QImage::Format_RGB32);  // a new one: the GUI may still paint the last
        if (frame.isNull()) return {};
        state->PushFramebufferBindings();
        fbo->Bind(GL_FRAMEBUFFER);
        fbo->ActivateBuffer(0);
        {
            vtkOpenGLState::ScopedglColorMask mask(state);
            vtkOpenGLState::ScopedglClearColor clear(state);
            vtkOpenGLState::ScopedglViewport viewport(state);
            vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
            // Opaque alpha (translucent items leave it below 1): Format_RGB32 needs 0xff.
            state->vtkglDisable(GL_SCISSOR_TEST);
            state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
            state->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
            state->vtkglViewport(0, 0, w, h);
            state->vtkglClear(GL_COLOR_BUFFER_BIT);
        }
        // BGRA bytes are QImage's 0xAARRGGBB on little-endian machines; rows bottom-up.
        state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, w, h, GL_BGRA, GL_UNSIGNED_BYTE, frame.bits());
        state->PopFramebufferBindings();
        frame.mirror(false, true);
        frame.setDevicePixelRatio(size.dpr);
        publishScreenMap();  // the clipping range may have moved with the render
        qCDebug(lcView, "frame %.1f ms (render %.1f ms)", clock.nsecsElapsed() / 1e6, renderMs);
        return frame;
    }

    SceneThread* thread;
    VtkViewContext* gl;
    ToGui gui;
    QMutex* screenMutex;
    ScreenMap* screenMap;
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    std::vector<unsigned long> windowObservers;
    unsigned long renderObserver = 0;

    std::vector<Item> items;
    std::vector<std::unique_ptr<HandleProp>> handles;
    ViewSize size;
    double appliedDpr = 0;
    bool glReady = false;
    bool inRender = false;
    bool frameQueued = false;
    int warmStep = 0;
};

}  // namespace

struct VtkView::Impl {
    /// What the GUI thread keeps of each item, to answer without waiting for the scene.
    struct ItemInfo {
        QString name;
        bool visible = true;
    };
    struct HandleInfo {
        QString group;
        QString snapItem;
        ViewHandle handle;
    };
    struct Drag {
        QString group, id;
        Eigen::Vector3d from = Eigen::Vector3d::Zero();
        bool moved = false;
    };

    explicit Impl(VtkView* view) : q(view) {
        renderError = gl.createSurface();
        Scene::ToGui toGui;
        toGui.call = [view](std::function<void()> f) {
            QMetaObject::invokeMethod(view, std::move(f), Qt::QueuedConnection);
        };
        toGui.frame = [this, call = toGui.call](QImage image) {
            call([this, image] {
                frame = image;
                q->update();
            });
        };
        toGui.cameraMoved = [view, call = toGui.call] {
            call([view] { emit view->cameraChanged(); });
        };
        thread->run([&] {
            scene = std::make_shared<Scene>(thread.get(), &gl, toGui, &screenMutex, &screenMap);
            if (renderError.isEmpty()) renderError = scene->initGL();
        });
        if (!renderError.isEmpty())
            qWarning("VtkView: no 3D rendering: %s", qPrintable(renderError));
    }

    ~Impl() {
        // After every queued job; the context goes before the surface (gl, on this thread).
        thread->run([this] { scene.reset(); });
    }

    /// Queues a change of the scene; `redraw`: draw a frame after it.
    void post(std::function<void(Scene&)> job, bool redraw = true) {
        thread->post([s = scene.get(), job = std::move(job), redraw] { s->apply(job, redraw); });
    }

    /// Runs `job` on the scene after the queued changes, at the view's current size, and waits.
    /// What `job` throws reaches the caller.
    void call(const std::function<void(Scene&)>& job, bool redraw = false) {
        const ViewSize now = currentSize();
        std::exception_ptr thrown;
        thread->run([&] {
            try {
                const bool resized = scene->setSize(now);
                scene->apply(job, redraw || resized);
            } catch (...) {
                thrown = std::current_exception();
            }
        });
        postedSize = now;
        if (thrown) std::rethrow_exception(thrown);
    }

    ViewSize currentSize() const {
        ViewSize s;
        s.dpr = q->devicePixelRatioF();
        const QSize px = q->size() * s.dpr;
        s.widthPx = std::max(1, px.width());
        s.heightPx = std::max(1, px.height());
        if (QScreen* screen = q->screen()) {
            const QSize sc = screen->size() * s.dpr;
            s.screenWidthPx = sc.width();
            s.screenHeightPx = sc.height();
        }
        return s;
    }

    /// Tells the scene the widget's size when it changed (resize, pixel ratio, screen).
    void syncSize() {
        const ViewSize now = currentSize();
        if (now == postedSize) return;
        postedSize = now;
        post([now](Scene& s) { s.setSize(now); });
    }

    /// Logical widget pixels of a world point (origin top-left), from the scene's last camera.
    std::optional<QPointF> toScreen(const Eigen::Vector3d& w) const {
        QMutexLocker lock(&screenMutex);
        const Eigen::Vector4d p = screenMap.worldToNdc * Eigen::Vector4d(w.x(), w.y(), w.z(), 1.0);
        if (!(p.w() > 0)) return std::nullopt;  // behind the camera
        const double dx = (p.x() / p.w() + 1) * screenMap.widthPx / 2;
        const double dy = (p.y() / p.w() + 1) * screenMap.heightPx / 2;
        return QPointF(dx / screenMap.dpr, (screenMap.heightPx - 1 - dy) / screenMap.dpr);
    }

    /// The handle drawn nearest to `pos` (logical px) within kHandleGrabPx, if any; `fresh`:
    /// after the queued scene changes (a press), else as last drawn (hover).
    HandleInfo* handleAt(const QPointF& pos, bool fresh) {
        if (handles.empty()) return nullptr;
        if (fresh) call([](Scene&) {});
        HandleInfo* best = nullptr;
        double bestD = kHandleGrabPx;
        for (auto& h : handles) {
            if (hiddenGroups.contains(h.group)) continue;
            const std::optional<QPointF> s = toScreen(h.handle.world_mm);
            if (!s) continue;
            const double dist = std::hypot(s->x() - pos.x(), s->y() - pos.y());
            if (dist <= bestD) bestD = dist, best = &h;
        }
        return best;
    }

    HandleInfo* findHandle(const QString& group, const QString& id) {
        for (auto& h : handles)
            if (h.group == group && h.handle.id == id) return &h;
        return nullptr;
    }

    ItemInfo* find(const QString& name) {
        auto it = std::find_if(items.begin(), items.end(),
                               [&](const ItemInfo& i) { return i.name == name; });
        return it == items.end() ? nullptr : &*it;
    }

    /// Lists item `name` (kept in place and visibility when it exists); returns the number of
    /// this show of the name.
    quint64 list(const QString& name) {
        const quint64 show = ++shows[name];
        if (!find(name)) {
            items.push_back(ItemInfo{name, true});
            emit q->itemAdded(name);
        }
        return show;
    }

    /// Shows `item`, built on this thread.
    void put(ViewItem item) {
        list(item.name);  // (the count matters only for items built on the scene thread)
        post([item = std::move(item)](Scene& s) { s.put(item); });
    }

    /// Shows the item `make` builds on the scene thread.
    void putBuilt(const QString& name, std::function<ViewItem()> make) {
        const quint64 show = list(name);
        ++building;
        post([this, name, show, make = std::move(make)](Scene& s) {
            QElapsedTimer clock;
            clock.start();
            try {
                s.put(make());
            } catch (const std::exception& e) {
                qWarning("VtkView: cannot prepare %s for display: %s", qPrintable(name), e.what());
                s.remove(name);
                s.gui.call([this, name, show] {
                    if (shows[name] != show) return;  // shown again since: that one is listed
                    items.erase(std::remove_if(items.begin(), items.end(),
                                               [&](const ItemInfo& i) { return i.name == name; }),
                                items.end());
                });
            }
            qCDebug(lcView, "%s prepared on the scene thread in %.1f ms", qPrintable(name),
                    clock.nsecsElapsed() / 1e6);
            s.gui.call([this] { --building; });
        });
    }

    /// Mouse position and modifiers for VTK's next event, in device pixels.
    struct Pointer {
        int x = 0, y = 0;
        bool ctrl = false, shift = false, alt = false;
        int repeat = 0;
    };
    Pointer pointer(const QPointF& posLogical, Qt::KeyboardModifiers mods, int repeat = 0) const {
        const double dpr = q->devicePixelRatioF();
        return Pointer{static_cast<int>(std::lround(posLogical.x() * dpr)),
                       static_cast<int>(std::lround(posLogical.y() * dpr)),
                       bool(mods & Qt::ControlModifier),
                       bool(mods & Qt::ShiftModifier),
                       bool(mods & Qt::AltModifier),
                       repeat};
    }

    /// Sends a mouse event to VTK's interactor on the scene thread (frames when it renders).
    void forwardMouse(unsigned long vtkEvent, const Pointer& p) {
        post(
            [vtkEvent, p](Scene& s) {
                s.interactor->SetEventInformationFlipY(p.x, p.y, p.ctrl, p.shift, 0, p.repeat);
                s.interactor->SetAltKey(p.alt);
                s.forward(vtkEvent);
            },
            false);
    }

    /// Sends a key event; returns its Latin-1 character (0 if none). `alsoChar`: VTK's
    /// CharEvent follows the key press (its keyboard shortcuts).
    char forwardKey(QKeyEvent* e, unsigned long vtkEvent, bool (*alsoChar)(char)) {
        const QString text = e->text();
        char code = 0;
        if (text.size() == 1 && text[0].unicode() >= 32 && text[0].unicode() < 127)
            code = static_cast<char>(text[0].unicode());
        const Qt::KeyboardModifiers mods = e->modifiers();
        const char* sym = vtkKeySym(e->key());
        const std::string keySym = sym ? sym : (code ? std::string(1, code) : std::string());
        const bool ctrl = mods & Qt::ControlModifier, shift = mods & Qt::ShiftModifier,
                   alt = mods & Qt::AltModifier, repeat = e->isAutoRepeat();
        const bool chr = alsoChar && alsoChar(code);
        post(
            [=](Scene& s) {
                s.interactor->SetKeyEventInformation(ctrl, shift, code, repeat,
                                                     keySym.empty() ? nullptr : keySym.c_str());
                s.interactor->SetAltKey(alt);
                s.forward(vtkEvent);
                if (chr) s.forward(vtkCommand::CharEvent);
            },
            false);
        return chr ? code : 0;
    }

    /// Moves the dragged handle towards `pos` (logical px): picks there on the scene thread
    /// without waiting for it (the GUI thread never waits for a frame during a drag).
    void dragTo(QPoint pos) {
        dragTarget = pos;
        if (!dragPicking) pickForDrag();
    }

    void pickForDrag() {
        if (!drag || !dragTarget) return;
        const double dpr = q->devicePixelRatioF();
        const QPoint pos = *std::exchange(dragTarget, std::nullopt);
        dragPicking = true;
        post(
            [this, x = pos.x() * dpr, y = pos.y() * dpr, size = currentSize()](Scene& s) {
                s.setSize(size);
                const std::optional<PickResult> hit = s.pick(x, y);
                s.gui.call([this, hit] { onDragPicked(hit); });
            },
            false);
    }

    void onDragPicked(const std::optional<PickResult>& hit) {
        dragPicking = false;
        if (!drag) return;  // the handles were replaced meanwhile
        HandleInfo* h = findHandle(drag->group, drag->id);
        if (h && hit && hit->item == h->snapItem) {
            q->moveHandle(h->group, h->handle.id, hit->world_mm);
            drag->moved = true;
            emit q->handleDragged(h->group, h->handle.id, hit->world_mm);
        }
        if (!drag) return;  // a handleDragged slot replaced the handles
        if (dragTarget)
            pickForDrag();
        else if (dragReleased)
            finishDrag();
    }

    /// Ends the drag where the handle is now (after its last pick).
    void finishDrag() {
        if (!drag) return;
        const Drag done = *std::exchange(drag, std::nullopt);
        dragTarget.reset();
        dragReleased = false;
        if (done.moved)
            if (HandleInfo* h = findHandle(done.group, done.id))
                emit q->handleReleased(done.group, done.id, done.from, h->handle.world_mm);
    }

    VtkView* q;
    std::shared_ptr<SceneThread> thread = SceneThread::acquire();
    /// Before scene: the surface (this thread) outlives the context (the scene's thread).
    VtkViewContext gl;
    mutable QMutex screenMutex;
    ScreenMap screenMap;
    /// Lives on `thread`, touched only by its jobs; the one owner (frames hold weak pointers).
    std::shared_ptr<Scene> scene;
    QString renderError;  ///< why the view cannot render (empty when it can)
    QImage frame;         ///< the last frame, device pixels
    ViewSize postedSize;
    QColor background = kDefaultBackground;
    std::vector<ItemInfo> items;
    std::map<QString, quint64> shows;  ///< per item name: how many times it was shown
    QSet<QString> hiddenGroups;        ///< handle groups not drawn (setHandlesVisible)
    std::vector<HandleInfo> handles;
    std::optional<Drag> drag;
    /// The drag's picks run on the scene thread, one at a time; moves meanwhile coalesce into
    /// the newest position, and a release waits for the pick in flight.
    std::optional<QPoint> dragTarget;  ///< logical px, not yet picked
    bool dragPicking = false, dragReleased = false;
    int building = 0;  ///< items being built on the scene thread
    bool pickingEnabled = false;
    std::optional<QPoint> leftPressPos;  ///< logical px, for click-vs-drag
    int wheelAccumulator = 0;            ///< 1/8 degree units, for high-resolution wheels
};

VtkView::VtkView(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>(this)) {
    setAttribute(Qt::WA_OpaquePaintEvent);  // the frame covers the widget: no background first
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(64, 64);
    setAccessibleName(tr("3D view"));
    setAccessibleDescription(
        tr("Left drag rotates, middle or Shift+left drag pans, wheel or right drag zooms, "
           "R fits the view."));
}

VtkView::~VtkView() = default;

void VtkView::setDefaultSurfaceFormat() {
    QSurfaceFormat fmt;
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setVersion(3, 2);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    fmt.setRedBufferSize(8);
    fmt.setGreenBufferSize(8);
    fmt.setBlueBufferSize(8);
    fmt.setAlphaBufferSize(8);
    fmt.setDepthBufferSize(24);
    fmt.setStencilBufferSize(8);
    fmt.setSamples(0);
    QSurfaceFormat::setDefaultFormat(fmt);
}

void VtkView::postToScene(std::function<void(vtkRenderer*)> job) {
    d_->post([job = std::move(job)](Scene& s) { job(s.renderer); });
}

void VtkView::runInScene(const std::function<void(vtkRenderer*)>& job) const {
    d_->call([&](Scene& s) { job(s.renderer); }, true);
}

void VtkView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    if (!d_->renderError.isEmpty()) {
        painter.fillRect(rect(), background());
        painter.setPen(Qt::white);
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                         tr("No 3D view: %1").arg(d_->renderError));
        return;
    }
    d_->syncSize();  // a pixel-ratio or screen change repaints without resizing
    const QSizeF frameSize = d_->frame.deviceIndependentSize();
    if (d_->frame.isNull() || frameSize.width() < width() || frameSize.height() < height())
        painter.fillRect(rect(), background());  // the frame for a new size is on its way
    if (!d_->frame.isNull()) painter.drawImage(QPoint(0, 0), d_->frame);
}

void VtkView::resizeEvent(QResizeEvent* e) {
    d_->syncSize();
    QWidget::resizeEvent(e);
}

QString VtkView::renderError() const {
    return d_->renderError;
}

void VtkView::showMesh(const QString& name, const geometry::TriangleMesh& mesh, QColor color,
                       double opacity) {
    d_->put(makeMeshItem(name, mesh, color, opacity, false));
}

void VtkView::showMesh(const QString& name, std::shared_ptr<const geometry::TriangleMesh> mesh,
                       QColor color, double opacity) {
    if (!mesh) return removeItem(name);
    d_->putBuilt(name, [name, mesh = std::move(mesh), color, opacity] {
        return makeMeshItem(name, *mesh, color, opacity, true);
    });
}

void VtkView::showCloud(const QString& name, const geometry::PointCloud& cloud, QColor color,
                        double pointSizePx) {
    d_->put(makeCloudItem(name, cloud, color, pointSizePx));
}

void VtkView::showCloud(const QString& name, std::shared_ptr<const geometry::PointCloud> cloud,
                        QColor color, double pointSizePx) {
    if (!cloud) return removeItem(name);
    d_->putBuilt(name, [name, cloud = std::move(cloud), color, pointSizePx] {
        return makeCloudItem(name, *cloud, color, pointSizePx);
    });
}

bool VtkView::isPreparing() const {
    return d_->building > 0;
}

void VtkView::showPolyline(const QString& name, const std::vector<Eigen::Vector3d>& points_mm,
                           bool closed, QColor color, double lineWidthPx) {
    ViewItem item = makeOverlayItem(name, polylinePoly(points_mm, closed), color);
    item.actor->GetProperty()->SetLineWidth(float(lineWidthPx * devicePixelRatioF()));
    d_->put(std::move(item));
}

void VtkView::showPolygon(const QString& name, const std::vector<Eigen::Vector3d>& points_mm,
                          QColor color, double opacity) {
    ViewItem item = makeOverlayItem(name, polygonPoly(points_mm), color);
    item.actor->GetProperty()->SetOpacity(std::clamp(opacity, 0.0, 1.0));
    item.actor->GetProperty()->BackfaceCullingOff();
    d_->put(std::move(item));
}

void VtkView::setHandles(const QString& group, const QList<ViewHandle>& handles,
                         const QString& snapItem, double radius_mm) {
    auto& mine = d_->handles;
    mine.erase(std::remove_if(mine.begin(), mine.end(),
                              [&](const Impl::HandleInfo& h) { return h.group == group; }),
               mine.end());
    if (d_->drag && d_->drag->group == group) d_->drag.reset(), d_->dragTarget.reset();
    for (const ViewHandle& h : handles) mine.push_back(Impl::HandleInfo{group, snapItem, h});
    d_->post([group, handles, snapItem, radius_mm, dpr = devicePixelRatioF(),
              visible = !d_->hiddenGroups.contains(group)](Scene& s) {
        s.setHandles(group, handles, snapItem, radius_mm, dpr);
        s.setHandlesVisible(group, visible);
    });
    if (!handles.isEmpty()) setMouseTracking(true);  // hover tooltips
}

void VtkView::moveHandle(const QString& group, const QString& id, const Eigen::Vector3d& world_mm) {
    Impl::HandleInfo* h = d_->findHandle(group, id);
    if (!h) return;
    h->handle.world_mm = world_mm;
    d_->post([group, id, world_mm](Scene& s) {
        if (Scene::HandleProp* p = s.findHandle(group, id)) s.placeHandle(*p, world_mm);
    });
}

std::optional<Eigen::Vector3d> VtkView::handlePosition(const QString& group,
                                                       const QString& id) const {
    if (Impl::HandleInfo* h = d_->findHandle(group, id)) return h->handle.world_mm;
    return std::nullopt;
}

std::optional<QPoint> VtkView::handleScreenPosition(const QString& group, const QString& id) const {
    Impl::HandleInfo* h = d_->findHandle(group, id);
    if (!h) return std::nullopt;
    d_->call([](Scene&) {});  // the camera after the queued changes
    if (const std::optional<QPointF> s = d_->toScreen(h->handle.world_mm)) return s->toPoint();
    return std::nullopt;
}

void VtkView::setHandlesVisible(const QString& group, bool visible) {
    if (visible == !d_->hiddenGroups.contains(group)) return;
    if (visible)
        d_->hiddenGroups.remove(group);
    else
        d_->hiddenGroups.insert(group);
    if (!visible && d_->drag && d_->drag->group == group) d_->drag.reset();
    d_->post([group, visible](Scene& s) { s.setHandlesVisible(group, visible); });
}

bool VtkView::areHandlesVisible(const QString& group) const {
    return !d_->hiddenGroups.contains(group);
}

QStringList VtkView::handleGroups() const {
    QStringList groups;
    for (const auto& h : d_->handles)
        if (!groups.contains(h.group)) groups << h.group;
    return groups;
}

void VtkView::removeItem(const QString& name) {
    auto& items = d_->items;
    const auto it = std::find_if(items.begin(), items.end(),
                                 [&](const Impl::ItemInfo& i) { return i.name == name; });
    if (it == items.end()) return;
    items.erase(it);
    d_->post([name](Scene& s) { s.remove(name); });
}

void VtkView::setItemVisible(const QString& name, bool visible) {
    Impl::ItemInfo* item = d_->find(name);
    if (!item || item->visible == visible) return;
    item->visible = visible;
    d_->post([name, visible](Scene& s) {
        if (Scene::Item* i = s.find(name)) i->actor->SetVisibility(visible);
    });
}

bool VtkView::isItemVisible(const QString& name) const {
    const Impl::ItemInfo* item = d_->find(name);
    return item && item->visible;
}

QStringList VtkView::items() const {
    QStringList names;
    for (const auto& i : d_->items) names << i.name;
    return names;
}

void VtkView::clear() {
    d_->items.clear();
    d_->handles.clear();
    d_->drag.reset();
    d_->post([](Scene& s) { s.clear(); });
}

void VtkView::resetCamera() {
    // Queued after the items being built: they are fitted too.
    d_->post([](Scene& s) { s.renderer->ResetCamera(); });  // visible props; empty: no-op
}

void VtkView::setBackground(QColor color) {
    d_->background = color;
    d_->post([color](Scene& s) {
        s.renderer->SetBackground(color.redF(), color.greenF(), color.blueF());
    });
}

QColor VtkView::background() const {
    return d_->background;
}

std::optional<PickResult> VtkView::pickAt(QPoint pos) const {
    const double dpr = devicePixelRatioF();
    std::optional<PickResult> hit;
    d_->call([&](Scene& s) { hit = s.pick(pos.x() * dpr, pos.y() * dpr); });
    return hit;
}

void VtkView::setPickingEnabled(bool enabled) {
    d_->pickingEnabled = enabled;
}
bool VtkView::isPickingEnabled() const {
    return d_->pickingEnabled;
}

QImage VtkView::grabImage() {
    QImage image;
    d_->call([&](Scene& s) { image = s.renderFrame(); });
    return image;
}

QImage VtkView::grabImageWith(const std::function<void(vtkRenderer*)>& setUp,
                              const std::function<void(vtkRenderer*)>& restore) {
    QImage image;
    d_->call([&](Scene& s) {
        setUp(s.renderer);
        image = s.renderFrame();
        restore(s.renderer);
    });
    return image;
}

void VtkView::mousePressEvent(QMouseEvent* e) {
    if (d_->drag) d_->finishDrag();  // released, its last pick still on the way
    if (e->button() == Qt::LeftButton && e->modifiers() == Qt::NoModifier)
        if (Impl::HandleInfo* h = d_->handleAt(e->position(), true)) {
            d_->drag = Impl::Drag{h->group, h->handle.id, h->handle.world_mm, false};
            d_->dragTarget.reset();
            d_->dragReleased = false;
            QToolTip::hideText();
            e->accept();
            return;
        }
    if (!forwardButtonPress(e)) return QWidget::mousePressEvent(e);
    e->accept();
}

void VtkView::mouseDoubleClickEvent(QMouseEvent* e) {
    // VTK sees the second click as a press with repeat count 1.
    if (!forwardButtonPress(e, 1)) return QWidget::mouseDoubleClickEvent(e);
    e->accept();
}

bool VtkView::forwardButtonPress(QMouseEvent* e, int repeat) {
    const Impl::Pointer p = d_->pointer(e->position(), e->modifiers(), repeat);
    switch (e->button()) {
        case Qt::LeftButton:
            d_->leftPressPos = e->position().toPoint();
            d_->forwardMouse(vtkCommand::LeftButtonPressEvent, p);
            return true;
        case Qt::MiddleButton:
            d_->forwardMouse(vtkCommand::MiddleButtonPressEvent, p);
            return true;
        case Qt::RightButton:
            d_->forwardMouse(vtkCommand::RightButtonPressEvent, p);
            return true;
        default:
            return false;
    }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
    if (d_->drag) {
        if (!d_->dragReleased) d_->dragTo(e->position().toPoint());
        e->accept();
        return;
    }
    if (e->buttons() == Qt::NoButton && !d_->handles.empty()) {
        if (Impl::HandleInfo* h = d_->handleAt(e->position(), false))
            QToolTip::showText(e->globalPosition().toPoint(), h->handle.toolTip, this);
        else
            QToolTip::hideText();
    }
    d_->forwardMouse(vtkCommand::MouseMoveEvent, d_->pointer(e->position(), e->modifiers()));
    e->accept();
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
    if (d_->drag && e->button() == Qt::LeftButton) {
        if (d_->dragPicking || d_->dragTarget)
            d_->dragReleased = true;  // ends after the picks on the way
        else
            d_->finishDrag();
        e->accept();
        return;
    }
    const Impl::Pointer p = d_->pointer(e->position(), e->modifiers());
    switch (e->button()) {
        case Qt::LeftButton: {
            d_->forwardMouse(vtkCommand::LeftButtonReleaseEvent, p);
            const std::optional<QPoint> press = std::exchange(d_->leftPressPos, std::nullopt);
            const QPoint release = e->position().toPoint();
            if (d_->pickingEnabled && press) {
                const QPoint delta = release - *press;
                if (delta.x() * delta.x() + delta.y() * delta.y() <= kClickSlopPx * kClickSlopPx)
                    if (auto hit = pickAt(release)) emit picked(*hit);
            }
            break;
        }
        case Qt::MiddleButton:
            d_->forwardMouse(vtkCommand::MiddleButtonReleaseEvent, p);
            break;
        case Qt::RightButton:
            d_->forwardMouse(vtkCommand::RightButtonReleaseEvent, p);
            break;
        default:
            QWidget::mouseReleaseEvent(e);
            return;
    }
    e->accept();
}

void VtkView::wheelEvent(QWheelEvent* e) {
    const Impl::Pointer p = d_->pointer(e->position(), e->modifiers());
    d_->wheelAccumulator += e->angleDelta().y();
    while (d_->wheelAccumulator >= 120) {
        d_->forwardMouse(vtkCommand::MouseWheelForwardEvent, p);
        d_->wheelAccumulator -= 120;
    }
    while (d_->wheelAccumulator <= -120) {
        d_->forwardMouse(vtkCommand::MouseWheelBackwardEvent, p);
        d_->wheelAccumulator += 120;
    }
    e->accept();
}

void VtkView::keyPressEvent(QKeyEvent* e) {
    // Only VTK's harmless shortcuts: r = fit camera, w/s = wireframe/surface. Others (3 =
    // stereo, e/q = exit, j/t = joystick, f = fly-to, p = pick...) make no sense here.
    const auto harmless = [](char code) { return code != 0 && std::strchr("rRwWsS", code); };
    if (d_->forwardKey(e, vtkCommand::KeyPressEvent, +harmless) != 0)
        e->accept();
    else
        QWidget::keyPressEvent(e);  // let shortcuts and parents see it
}

void VtkView::keyReleaseEvent(QKeyEvent* e) {
    d_->forwardKey(e, vtkCommand::KeyReleaseEvent, nullptr);
    QWidget::keyReleaseEvent(e);
}

void VtkView::enterEvent(QEnterEvent* e) {
    d_->forwardMouse(vtkCommand::EnterEvent, d_->pointer(e->position(), e->modifiers()));
    QWidget::enterEvent(e);
}

void VtkView::leaveEvent(QEvent* e) {
    d_->forwardMouse(vtkCommand::LeaveEvent, d_->pointer({}, {}));
    QWidget::leaveEvent(e);
}

}  // namespace pedis::widgets
