#include "VtkView.h"

#include <QElapsedTimer>
#include <QEnterEvent>
#include <QFuture>
#include <QKeyEvent>
#include <QLoggingCategory>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QPointer>
#include <QPromise>
#include <QScopedValueRollback>
#include <QScreen>
#include <QSurfaceFormat>
#include <QThreadPool>
#include <QTimer>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <cstring>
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
#include <vtkNew.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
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
/// locator), so workers can build it and hand it to the GUI thread.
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

/// `dpr`: the view's device pixel ratio.
ViewItem makeCloudItem(const QString& name, const PointCloud& cloud, QColor color,
                       double pointSizePx, double dpr) {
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
    prop->SetPointSize(item.pointSizePx * dpr);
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

}  // namespace

struct VtkView::Impl {
    using Item = ViewItem;

    using HandleProp = HandleActors;
    struct Drag {
        HandleProp* prop = nullptr;
        Eigen::Vector3d from = Eigen::Vector3d::Zero();
        bool moved = false;
    };

    explicit Impl(VtkView* view) : q(view) {
        pool.setMaxThreadCount(1);
        pool.setObjectName(QStringLiteral("pedis view"));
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
        interactor->EnableRenderOff();  // render requests become update(), see onRenderRequest
        interactor->SetInteractorStyle(style);

        for (unsigned long id :
             {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent,
              vtkCommand::WindowSupportsOpenGLEvent, vtkCommand::WindowIsDirectEvent,
              vtkCommand::WindowFrameEvent})
            windowObservers.push_back(window->AddObserver(id, this, &Impl::onWindowEvent));
        renderObserver =
            interactor->AddObserver(vtkCommand::RenderEvent, this, &Impl::onRenderRequest);
        interactor->Initialize();
        initGL();
    }

    ~Impl() {
        pool.waitForDone();
        releaseGL();
        for (unsigned long tag : windowObservers) window->RemoveObserver(tag);
        interactor->RemoveObserver(renderObserver);
    }

    /// The view's context and VTK's OpenGL state in it; on failure the view paints the reason.
    void initGL() {
        renderError = gl.create();
        if (!renderError.isEmpty()) {
            qWarning("VtkView: no 3D rendering: %s", qPrintable(renderError));
            return;
        }
        syncSize();
        window->SetReadyForRendering(true);
        window->OpenGLInitContext();
        glReady = true;
    }

    void onWindowEvent(vtkObject*, unsigned long eventId, void* callData) {
        switch (eventId) {
            case vtkCommand::WindowMakeCurrentEvent:
                gl.makeCurrent();
                break;
            case vtkCommand::WindowIsCurrentEvent:
                *static_cast<bool*>(callData) = gl.isCurrent();
                break;
            case vtkCommand::WindowSupportsOpenGLEvent:
                *static_cast<int*>(callData) = 1;
                break;
            case vtkCommand::WindowIsDirectEvent:
                *static_cast<int*>(callData) = 1;
                break;
            case vtkCommand::WindowFrameEvent:
                if (!inPaint) q->update();  // someone rendered outside paintEvent: show it
                break;
            default:
                break;
        }
    }

    void onRenderRequest(vtkObject*, unsigned long, void*) {
        if (!inPaint) q->update();
    }

    /// Device-pixel size of the widget; VTK's window, interactor and frame must match it.
    void syncSize() {
        const double dpr = q->devicePixelRatioF();
        const QSize px = q->size() * dpr;
        const int w = std::max(1, px.width()), h = std::max(1, px.height());
        interactor->UpdateSize(w, h);
        const int* cur = window->GetSize();
        if (cur[0] != w || cur[1] != h) window->SetSize(w, h);
        if (dpr != appliedDpr) {
            appliedDpr = dpr;
            window->SetDPI(static_cast<int>(std::lround(72 * dpr)));
            for (auto& it : items)
                if (it.isCloud) it.actor->GetProperty()->SetPointSize(it.pointSizePx * dpr);
        }
        if (QScreen* screen = q->screen()) {
            const QSize s = screen->size() * dpr;
            window->SetScreenSize(s.width(), s.height());
        }
    }

    /// Runs an event through the interactor and reports camera changes it caused.
    void forward(unsigned long vtkEvent, void* callData = nullptr) {
        vtkCamera* before = renderer->GetActiveCamera();
        const vtkMTimeType t0 = before->GetMTime();
        interactor->InvokeEvent(vtkEvent, callData);
        vtkCamera* after = renderer->GetActiveCamera();
        if (after != before || after->GetMTime() != t0) emit q->cameraChanged();
    }

    void setMouseInfo(const QPointF& posLogical, Qt::KeyboardModifiers mods, int repeat = 0) {
        const double dpr = q->devicePixelRatioF();
        interactor->SetEventInformationFlipY(static_cast<int>(std::lround(posLogical.x() * dpr)),
                                             static_cast<int>(std::lround(posLogical.y() * dpr)),
                                             (mods & Qt::ControlModifier) ? 1 : 0,
                                             (mods & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
        interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
    }

    /// Returns the Latin-1 character of the key (0 if none) after setting VTK's key state.
    char setKeyInfo(QKeyEvent* e) {
        const QString text = e->text();
        char code = 0;
        if (text.size() == 1 && text[0].unicode() >= 32 && text[0].unicode() < 127)
            code = static_cast<char>(text[0].unicode());
        const Qt::KeyboardModifiers mods = e->modifiers();
        const char* sym = vtkKeySym(e->key());
        const std::string codeSym(1, code);
        interactor->SetKeyEventInformation(
            (mods & Qt::ControlModifier) ? 1 : 0, (mods & Qt::ShiftModifier) ? 1 : 0, code,
            e->isAutoRepeat() ? 1 : 0, sym ? sym : (code ? codeSym.c_str() : nullptr));
        interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
        return code;
    }

    HandleProp* findHandle(const QString& group, const QString& id) {
        for (auto& h : handles)
            if (h->group == group && h->handle.id == id) return h.get();
        return nullptr;
    }

    /// Logical widget pixels of a world point (origin top-left).
    QPointF toScreen(const Eigen::Vector3d& w) {
        syncSize();
        renderer->SetWorldPoint(w.x(), w.y(), w.z(), 1.0);
        renderer->WorldToDisplay();
        const double* d = renderer->GetDisplayPoint();
        const double dpr = q->devicePixelRatioF();
        const int* size = window->GetSize();
        return {d[0] / dpr, (size[1] - 1 - d[1]) / dpr};
    }

    /// The handle drawn nearest to `pos` (logical px) within kHandleGrabPx, if any.
    HandleProp* handleAt(const QPointF& pos) {
        HandleProp* best = nullptr;
        double bestD = kHandleGrabPx;
        for (auto& h : handles) {
            if (!h->actor->GetVisibility()) continue;
            const QPointF s = toScreen(h->handle.world_mm);
            const double dist = std::hypot(s.x() - pos.x(), s.y() - pos.y());
            if (dist <= bestD) bestD = dist, best = h.get();
        }
        return best;
    }

    void placeHandle(HandleProp& h, const Eigen::Vector3d& w) {
        h.handle.world_mm = w;
        h.sphere->SetCenter(w.x(), w.y(), w.z());
        h.text->SetPosition(w.x(), w.y(), w.z());
        q->update();
    }

    void removeHandles(const QString& group) {
        withContext([&] {
            for (auto& h : handles)
                if (h->group == group) {
                    renderer->RemoveActor(h->actor);
                    renderer->RemoveActor(h->text);
                }
        });
        if (drag && drag->prop->group == group) drag.reset();
        handles.erase(std::remove_if(handles.begin(), handles.end(),
                                     [&](const auto& h) { return h->group == group; }),
                      handles.end());
    }

    Item* find(const QString& name) {
        auto it =
            std::find_if(items.begin(), items.end(), [&](const Item& i) { return i.name == name; });
        return it == items.end() ? nullptr : &*it;
    }

    /// Replaces or appends an item; GL resources of a replaced actor are freed in our context.
    void put(Item item) {
        const bool hadGeometry = std::any_of(items.begin(), items.end(), [](const Item& i) {
            return i.poly->GetNumberOfPoints() > 0;
        });
        const bool hasGeometry = item.poly->GetNumberOfPoints() > 0;
        item.actor->SetUseBounds(hasGeometry);  // empty data must not distort camera fitting
        if (Item* old = find(item.name)) {
            item.actor->SetVisibility(old->actor->GetVisibility());
            withContext([&] { renderer->RemoveActor(old->actor); });
            renderer->AddActor(item.actor);
            *old = std::move(item);
        } else {
            renderer->AddActor(item.actor);
            items.push_back(std::move(item));
        }
        if (!hadGeometry && hasGeometry) renderer->ResetCamera();
        q->update();
    }

    /// Shows item `name` once `make` (run on the view's worker) has built it; an item of that
    /// name stays drawn until then (a new name gets an empty placeholder: order, visibility
    /// and items() as for showMesh). A newer show, removeItem or clear supersedes it.
    void putLater(const QString& name, std::function<Item()> make) {
        const quint64 serial = ++lastSerial;
        if (!find(name)) put(placeholderItem(name));
        auto promise = std::make_shared<QPromise<std::shared_ptr<Item>>>();
        QFuture<std::shared_ptr<Item>> future = promise->future();
        promise->start();
        pool.start([promise, make = std::move(make), name] {
            std::shared_ptr<Item> item;
            QElapsedTimer clock;
            clock.start();
            try {
                item = std::make_shared<Item>(make());
            } catch (const std::exception& e) {
                qWarning("VtkView: cannot prepare %s for display: %s", qPrintable(name), e.what());
            }
            qCDebug(lcView, "%s prepared on the worker in %.1f ms", qPrintable(name),
                    clock.nsecsElapsed() / 1e6);
            promise->addResult(item);
            promise->finish();
        });
        pending[name] = Pending{serial, future};
        QPointer<VtkView> view(q);
        future.then(q, [view, name, serial](const std::shared_ptr<Item>&) {
            if (view) view->d_->land(name, serial);
        });
    }

    /// Puts the prepared item `name` into the scene (waits for its worker if needed).
    void land(const QString& name, quint64 serial) {
        auto it = pending.find(name);
        if (it == pending.end() || it->second.serial != serial) return;  // superseded
        std::shared_ptr<Item> item = it->second.future.result();
        pending.erase(it);
        if (item) {
            put(std::move(*item));
        } else if (Item* placeholder = find(name)) {
            withContext([&] { renderer->RemoveActor(placeholder->actor); });
            items.erase(items.begin() + (placeholder - items.data()));
        }
        if (pending.empty() && resetCameraWhenLanded) {
            resetCameraWhenLanded = false;
            renderer->ResetCamera();
            q->update();
        }
    }

    /// Lands every prepared item now (picking and grabbing see the whole scene).
    void landAll() {
        while (!pending.empty()) land(pending.begin()->first, pending.begin()->second.serial);
    }

    void dropPending(const QString& name) { pending.erase(name); }

    /// Compiles the shaders of one kind of prop the view draws (llvmpipe: 30-150 ms each), on
    /// the first frames after start-up instead of when a stage's result first appears. Renders
    /// the kind alone (the scene hidden), then restores the scene and its camera. In render().
    void warmUpStep() {
        std::vector<vtkSmartPointer<vtkProp>> props;
        const double dpr = q->devicePixelRatioF();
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
                add(makeCloudItem({}, cloud, kDefaultCloudColor, 2.0, dpr));
                cloud.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
                add(makeCloudItem({}, cloud, kDefaultCloudColor, 2.0, dpr));
                cloud.colors = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
                add(makeCloudItem({}, cloud, {}, 2.0, dpr));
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
        std::vector<vtkProp*> hidden;
        vtkPropCollection* all = renderer->GetViewProps();
        all->InitTraversal();
        while (vtkProp* p = all->GetNextProp())
            if (p->GetVisibility()) {
                p->VisibilityOff();
                hidden.push_back(p);
            }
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

    /// Renders one frame into `frame` (device pixels, opaque). In paintEvent and grabImage.
    void render() {
        if (!glReady) return;
        syncSize();
        QScopedValueRollback<bool> rendering(inPaint, true);
        gl.makeCurrent();
        QElapsedTimer clock;
        clock.start();
        if (warmStep < kWarmUpSteps) {
            warmUpStep();
            if (warmStep < kWarmUpSteps) QTimer::singleShot(0, q, [this] { q->update(); });
            qCDebug(lcView, "shader warm-up step %d: %.1f ms", warmStep,
                    clock.nsecsElapsed() / 1e6);
        }
        window->Render();  // NoBlit: the frame stays in VTK's display framebuffer
        const double renderMs = clock.nsecsElapsed() / 1e6;

        const int* size = window->GetSize();
        const int w = size[0], h = size[1];
        if (frame.size() != QSize(w, h) || frame.format() != QImage::Format_RGB32)
            frame = QImage(w, h, QImage::Format_RGB32);
        vtkOpenGLState* state = window->GetState();
        vtkOpenGLFramebufferObject* fbo = window->GetDisplayFramebuffer();
        if (!fbo || frame.isNull()) return;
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
        frame.setDevicePixelRatio(q->devicePixelRatioF());
        qCDebug(lcView, "frame %.1f ms (render %.1f ms)", clock.nsecsElapsed() / 1e6, renderMs);
    }

    /// Runs `f` with the view's context current (VTK frees VBOs and textures when props leave
    /// the renderer; with another context current it would free that context's names).
    template <class F>
    void withContext(F&& f) {
        if (glReady) gl.makeCurrent();
        f();
    }

    /// Frees VTK's GL resources while the context exists (the view is destroyed).
    void releaseGL() {
        if (!glReady) return;
        gl.makeCurrent();
        window->Finalize();
        window->SetReadyForRendering(false);
        glReady = false;
        gl.doneCurrent();
    }

    /// First member: destroyed last, after every VTK object that may hold GL names.
    VtkViewContext gl;
    QString renderError;  ///< why the view cannot render (empty when it can)
    QImage frame;         ///< the last frame, device pixels
    VtkView* q;
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    std::vector<unsigned long> windowObservers;
    unsigned long renderObserver = 0;

    std::vector<Item> items;
    std::vector<std::unique_ptr<HandleProp>> handles;
    std::optional<Drag> drag;
    bool glReady = false;
    bool inPaint = false;
    double appliedDpr = 0;
    bool pickingEnabled = false;
    struct Pending {
        quint64 serial = 0;
        QFuture<std::shared_ptr<Item>> future;
    };
    std::map<QString, Pending> pending;  ///< items being built on `pool`
    quint64 lastSerial = 0;
    bool resetCameraWhenLanded = false;
    int warmStep = 0;
    /// One thread: items land in the order they were shown. Not the global pool (Qt's raster
    /// painting waits on that one).
    QThreadPool pool;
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

vtkRenderer* VtkView::renderer() const {
    return d_->renderer;
}
vtkRenderWindow* VtkView::renderWindow() const {
    return d_->window;
}

void VtkView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    if (!d_->glReady) {
        painter.fillRect(rect(), background());
        painter.setPen(Qt::white);
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                         tr("No 3D view: %1").arg(d_->renderError));
        return;
    }
    d_->render();
    painter.drawImage(QPoint(0, 0), d_->frame);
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
    d_->dropPending(name);
    d_->put(makeMeshItem(name, mesh, color, opacity, false));
}

void VtkView::showMesh(const QString& name, std::shared_ptr<const geometry::TriangleMesh> mesh,
                       QColor color, double opacity) {
    if (!mesh) return removeItem(name);
    d_->putLater(name, [name, mesh = std::move(mesh), color, opacity] {
        return makeMeshItem(name, *mesh, color, opacity, true);
    });
}

void VtkView::showCloud(const QString& name, const geometry::PointCloud& cloud, QColor color,
                        double pointSizePx) {
    d_->dropPending(name);
    d_->put(makeCloudItem(name, cloud, color, pointSizePx, devicePixelRatioF()));
}

void VtkView::showCloud(const QString& name, std::shared_ptr<const geometry::PointCloud> cloud,
                        QColor color, double pointSizePx) {
    if (!cloud) return removeItem(name);
    d_->putLater(name,
                 [name, cloud = std::move(cloud), color, pointSizePx, dpr = devicePixelRatioF()] {
                     return makeCloudItem(name, *cloud, color, pointSizePx, dpr);
                 });
}

bool VtkView::isPreparing() const {
    return !d_->pending.empty();
}

vtkProperty* VtkView::putOverlay(const QString& name, vtkPolyData* poly, QColor color) {
    ViewItem item = makeOverlayItem(name, poly, color);
    vtkProperty* prop = item.actor->GetProperty();
    d_->dropPending(name);
    d_->put(std::move(item));
    return prop;
}

void VtkView::showPolyline(const QString& name, const std::vector<Eigen::Vector3d>& points_mm,
                           bool closed, QColor color, double lineWidthPx) {
    vtkProperty* prop = putOverlay(name, polylinePoly(points_mm, closed), color);
    prop->SetLineWidth(float(lineWidthPx * devicePixelRatioF()));
}

void VtkView::showPolygon(const QString& name, const std::vector<Eigen::Vector3d>& points_mm,
                          QColor color, double opacity) {
    vtkProperty* prop = putOverlay(name, polygonPoly(points_mm), color);
    prop->SetOpacity(std::clamp(opacity, 0.0, 1.0));
    prop->BackfaceCullingOff();
}

void VtkView::setHandles(const QString& group, const QList<ViewHandle>& handles,
                         const QString& snapItem, double radius_mm) {
    d_->removeHandles(group);
    for (const ViewHandle& h : handles) {
        std::unique_ptr<Impl::HandleProp> prop = makeHandleProp(h, radius_mm, devicePixelRatioF());
        prop->group = group;
        prop->snapItem = snapItem;
        d_->placeHandle(*prop, h.world_mm);
        d_->renderer->AddActor(prop->actor);
        d_->renderer->AddActor(prop->text);
        d_->handles.push_back(std::move(prop));
    }
    if (!handles.isEmpty()) setMouseTracking(true);  // hover tooltips
    update();
}

void VtkView::moveHandle(const QString& group, const QString& id, const Eigen::Vector3d& world_mm) {
    if (Impl::HandleProp* h = d_->findHandle(group, id)) d_->placeHandle(*h, world_mm);
}

std::optional<Eigen::Vector3d> VtkView::handlePosition(const QString& group,
                                                       const QString& id) const {
    if (Impl::HandleProp* h = d_->findHandle(group, id)) return h->handle.world_mm;
    return std::nullopt;
}

std::optional<QPoint> VtkView::handleScreenPosition(const QString& group, const QString& id) const {
    if (Impl::HandleProp* h = d_->findHandle(group, id))
        return d_->toScreen(h->handle.world_mm).toPoint();
    return std::nullopt;
}

QStringList VtkView::handleGroups() const {
    QStringList groups;
    for (const auto& h : d_->handles)
        if (!groups.contains(h->group)) groups << h->group;
    return groups;
}

void VtkView::removeItem(const QString& name) {
    d_->dropPending(name);
    auto& items = d_->items;
    auto it = std::find_if(items.begin(), items.end(),
                           [&](const Impl::Item& i) { return i.name == name; });
    if (it == items.end()) return;
    d_->withContext([&] { d_->renderer->RemoveActor(it->actor); });
    items.erase(it);
    update();
}

void VtkView::setItemVisible(const QString& name, bool visible) {
    if (Impl::Item* item = d_->find(name)) {
        item->actor->SetVisibility(visible);
        update();
    }
}

bool VtkView::isItemVisible(const QString& name) const {
    const Impl::Item* item = d_->find(name);
    return item && item->actor->GetVisibility();
}

QStringList VtkView::items() const {
    QStringList names;
    for (const auto& i : d_->items) names << i.name;
    return names;
}

void VtkView::clear() {
    d_->pending.clear();
    d_->resetCameraWhenLanded = false;
    d_->withContext([&] {
        for (const auto& i : d_->items) d_->renderer->RemoveActor(i.actor);
    });
    d_->items.clear();
    for (const QString& g : handleGroups()) d_->removeHandles(g);
    update();
}

void VtkView::resetCamera() {
    if (!d_->pending.empty()) {  // fit the items being prepared too, once they are in
        d_->resetCameraWhenLanded = true;
        return;
    }
    d_->renderer->ResetCamera();  // bounds of visible props only; no-op for an empty scene
    update();
}

void VtkView::setBackground(QColor color) {
    d_->renderer->SetBackground(color.redF(), color.greenF(), color.blueF());
    update();
}

QColor VtkView::background() const {
    double rgb[3];
    d_->renderer->GetBackground(rgb);
    return QColor::fromRgbF(float(rgb[0]), float(rgb[1]), float(rgb[2]));
}

std::optional<PickResult> VtkView::pickAt(QPoint pos) const {
    d_->landAll();   // a mesh still being prepared is picked too
    d_->syncSize();  // picking works before the first paint too
    const double dpr = devicePixelRatioF();
    const int* size = d_->window->GetSize();
    const double x = pos.x() * dpr;
    const double y = size[1] - 1 - pos.y() * dpr;  // VTK display coordinates: origin bottom-left
    if (x < 0 || y < 0 || x >= size[0] || y >= size[1]) return std::nullopt;

    // Points are hit anywhere on their drawn square: widen the tolerance to the largest one.
    double maxPointPx = 0;
    for (const auto& item : d_->items)
        if (item.isCloud && item.actor->GetVisibility())
            maxPointPx = std::max(maxPointPx, item.pointSizePx * dpr);
    const double diagonalPx = std::hypot(size[0], size[1]);
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(std::max(kPickTolerance, (0.5 * maxPointPx + 0.5) / diagonalPx));
    for (auto& item : d_->items) {
        if (!item.locator || !item.actor->GetVisibility()) continue;
        if (!item.locatorBuilt) {
            item.locator->BuildLocator();
            item.locatorBuilt = true;
        }
        picker->AddLocator(item.locator);
    }
    if (!picker->Pick(x, y, 0.0, d_->renderer)) return std::nullopt;

    const auto it = std::find_if(d_->items.begin(), d_->items.end(), [&](const Impl::Item& i) {
        return i.actor.GetPointer() == picker->GetActor();
    });
    if (it == d_->items.end()) return std::nullopt;  // a prop added by the caller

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

void VtkView::setPickingEnabled(bool enabled) {
    d_->pickingEnabled = enabled;
}
bool VtkView::isPickingEnabled() const {
    return d_->pickingEnabled;
}

QImage VtkView::grabImage() {
    d_->landAll();
    d_->render();
    return d_->frame;
}

void VtkView::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton && e->modifiers() == Qt::NoModifier)
        if (Impl::HandleProp* h = d_->handleAt(e->position())) {
            d_->drag = Impl::Drag{h, h->handle.world_mm, false};
            QToolTip::hideText();
            e->accept();
            return;
        }
    d_->setMouseInfo(e->position(), e->modifiers());
    if (!forwardButtonPress(e)) return QWidget::mousePressEvent(e);
    e->accept();
}

void VtkView::mouseDoubleClickEvent(QMouseEvent* e) {
    // VTK sees the second click as a press with repeat count 1.
    d_->setMouseInfo(e->position(), e->modifiers(), 1);
    if (!forwardButtonPress(e)) return QWidget::mouseDoubleClickEvent(e);
    e->accept();
}

bool VtkView::forwardButtonPress(QMouseEvent* e) {
    switch (e->button()) {
        case Qt::LeftButton:
            d_->leftPressPos = e->position().toPoint();
            d_->forward(vtkCommand::LeftButtonPressEvent, e);
            return true;
        case Qt::MiddleButton:
            d_->forward(vtkCommand::MiddleButtonPressEvent, e);
            return true;
        case Qt::RightButton:
            d_->forward(vtkCommand::RightButtonPressEvent, e);
            return true;
        default:
            return false;
    }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
    if (d_->drag) {
        Impl::HandleProp* h = d_->drag->prop;
        const auto hit = pickAt(e->position().toPoint());
        if (hit && hit->item == h->snapItem) {
            d_->placeHandle(*h, hit->world_mm);
            d_->drag->moved = true;
            emit handleDragged(h->group, h->handle.id, hit->world_mm);
        }
        e->accept();
        return;
    }
    if (e->buttons() == Qt::NoButton && !d_->handles.empty()) {
        if (Impl::HandleProp* h = d_->handleAt(e->position()))
            QToolTip::showText(e->globalPosition().toPoint(), h->handle.toolTip, this);
        else
            QToolTip::hideText();
    }
    d_->setMouseInfo(e->position(), e->modifiers());
    d_->forward(vtkCommand::MouseMoveEvent, e);
    e->accept();
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
    if (d_->drag && e->button() == Qt::LeftButton) {
        const Impl::Drag drag = *std::exchange(d_->drag, std::nullopt);
        if (drag.moved)
            emit handleReleased(drag.prop->group, drag.prop->handle.id, drag.from,
                                drag.prop->handle.world_mm);
        e->accept();
        return;
    }
    d_->setMouseInfo(e->position(), e->modifiers());
    switch (e->button()) {
        case Qt::LeftButton: {
            d_->forward(vtkCommand::LeftButtonReleaseEvent, e);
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
            d_->forward(vtkCommand::MiddleButtonReleaseEvent, e);
            break;
        case Qt::RightButton:
            d_->forward(vtkCommand::RightButtonReleaseEvent, e);
            break;
        default:
            QWidget::mouseReleaseEvent(e);
            return;
    }
    e->accept();
}

void VtkView::wheelEvent(QWheelEvent* e) {
    d_->setMouseInfo(e->position(), e->modifiers());
    d_->wheelAccumulator += e->angleDelta().y();
    while (d_->wheelAccumulator >= 120) {
        d_->forward(vtkCommand::MouseWheelForwardEvent, e);
        d_->wheelAccumulator -= 120;
    }
    while (d_->wheelAccumulator <= -120) {
        d_->forward(vtkCommand::MouseWheelBackwardEvent, e);
        d_->wheelAccumulator += 120;
    }
    e->accept();
}

void VtkView::keyPressEvent(QKeyEvent* e) {
    const char code = d_->setKeyInfo(e);
    d_->forward(vtkCommand::KeyPressEvent, e);
    // Only VTK's harmless shortcuts: r = fit camera, w/s = wireframe/surface. Others (3 =
    // stereo, e/q = exit, j/t = joystick, f = fly-to, p = pick...) make no sense here.
    if (code != 0 && std::strchr("rRwWsS", code)) {
        d_->forward(vtkCommand::CharEvent, e);
        e->accept();
    } else {
        QWidget::keyPressEvent(e);  // let shortcuts and parents see it
    }
}

void VtkView::keyReleaseEvent(QKeyEvent* e) {
    d_->setKeyInfo(e);
    d_->forward(vtkCommand::KeyReleaseEvent, e);
    QWidget::keyReleaseEvent(e);
}

void VtkView::enterEvent(QEnterEvent* e) {
    d_->setMouseInfo(e->position(), e->modifiers());
    d_->forward(vtkCommand::EnterEvent, e);
    QWidget::enterEvent(e);
}

void VtkView::leaveEvent(QEvent* e) {
    d_->forward(vtkCommand::LeaveEvent, e);
    QWidget::leaveEvent(e);
}

}  // namespace pedis::widgets
