// VtkView under Xvfb (Mesa llvmpipe): the mesh is drawn, a mouse drag rotates the camera,
// picking hits the surface, and items can be hidden, replaced and removed.
#include <QSignalSpy>
#include <QtTest>
#include <cmath>
#include <map>
#include <utility>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "GuiTestMain.h"
#include "ViewTestUtil.h"
#include "VtkView.h"
#include "geometry/Mesh.h"

using pedis::geometry::PointCloud;
using pedis::geometry::TriangleMesh;
using pedis::widgets::PickResult;
using pedis::widgets::VtkView;

namespace {

const Eigen::Vector3f kCentre(10.f, -5.f, 20.f);  // mm, off the origin on purpose
constexpr float kRadius = 50.f;                   // mm
const QColor kBackground(20, 30, 40);

/// Icosphere: an icosahedron subdivided `levels` times, vertices on the sphere, outward CCW.
/// At 3 levels the facets lie within 0.2 mm of a 50 mm sphere.
TriangleMesh icosphere(float radius, const Eigen::Vector3f& centre, int levels = 3) {
    const float t = (1.f + std::sqrt(5.f)) / 2.f;
    std::vector<Eigen::Vector3f> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                      {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                      {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : v) p.normalize();
    std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back((v[a] + v[b]).normalized());
            return mid[key] = int(v.size()) - 1;
        };
        std::vector<Eigen::Vector3i> next;
        for (const auto& tri : f) {
            const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                      c = midpoint(tri[2], tri[0]);
            next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
        }
        f = std::move(next);
    }
    TriangleMesh m;
    for (const auto& p : v) {
        m.vertices_mm.push_back(centre + radius * p);
        m.normals.push_back(p);
    }
    m.triangles = f;
    return m;
}

bool differs(QColor a, QColor b, int tol = 40) {
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
               std::abs(a.blue() - b.blue()) >
           tol;
}

int countNonBackground(const QImage& img) {
    int n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (differs(img.pixelColor(x, y), kBackground)) ++n;
    return n;
}

QColor centrePixel(const QImage& img) {
    return img.pixelColor(img.width() / 2, img.height() / 2);
}

/// Collects VTK's error and warning messages so that a test fails on any of them.
class VtkMessages : public vtkOutputWindow {
  public:
    static VtkMessages* New();
    vtkTypeMacro(VtkMessages, vtkOutputWindow);
    void DisplayErrorText(const char* text) override { messages << QString::fromUtf8(text); }
    void DisplayWarningText(const char* text) override { messages << QString::fromUtf8(text); }
    QStringList messages;
};
vtkStandardNewMacro(VtkMessages);

}  // namespace

class TestVtkView : public QObject {
    Q_OBJECT
  private:
    /// A shown, exposed 400x300 view with the sphere fitted.
    std::unique_ptr<VtkView> makeView() {
        auto view = std::make_unique<VtkView>();
        view->resize(400, 300);
        view->setBackground(kBackground);
        view->showMesh("sphere", icosphere(kRadius, kCentre), QColor(230, 120, 60));
        view->show();
        if (!QTest::qWaitForWindowExposed(view.get())) return nullptr;
        view->resetCamera();
        return view;
    }

    vtkNew<VtkMessages> vtkMessages_;

  private slots:
    void initTestCase() { vtkOutputWindow::SetInstance(vtkMessages_); }
    void cleanup() {
        const QStringList messages = std::exchange(vtkMessages_->messages, {});
        QVERIFY2(messages.isEmpty(), qPrintable(messages.join('\n')));
    }
    void cleanupTestCase() { vtkOutputWindow::SetInstance(nullptr); }

    void drawsMesh() {
        auto view = makeView();
        QVERIFY(view);
        const QImage img = view->grabImage();
        QVERIFY(!img.isNull());
        QCOMPARE(img.size(), QSize(400, 300) * view->devicePixelRatioF());
        if (qEnvironmentVariableIsSet("QT_SCALE_FACTOR"))  // test_vtkview_hidpi: really scaled
            QCOMPARE(view->devicePixelRatioF(), qEnvironmentVariable("QT_SCALE_FACTOR").toDouble());
        const int drawn = countNonBackground(img);
        QVERIFY2(drawn > img.width() * img.height() / 10, qPrintable(QString::number(drawn)));
        QVERIFY(differs(centrePixel(img), kBackground));
        QVERIFY(!differs(img.pixelColor(2, 2), kBackground, 6));  // corners show the background
        QCOMPARE(view->background(), kBackground);
    }

    void usesVertexColoursWithoutColour() {
        auto view = makeView();
        QVERIFY(view);
        TriangleMesh green = icosphere(kRadius, kCentre);
        green.colors.assign(green.vertices_mm.size(), {0, 255, 0});
        view->showMesh("sphere", green);  // replaces the orange sphere
        QCOMPARE(view->items(), QStringList{"sphere"});
        const QColor c = centrePixel(view->grabImage());
        QVERIFY2(c.green() > c.red() + 60 && c.green() > c.blue() + 60, qPrintable(c.name()));
    }

    void translucentMeshBlendsWithBackground() {
        auto view = makeView();
        QVERIFY(view);
        const QColor opaque = centrePixel(view->grabImage());
        view->showMesh("sphere", icosphere(kRadius, kCentre), QColor(230, 120, 60), 0.4);
        const QColor half = centrePixel(view->grabImage());
        QVERIFY2(differs(half, kBackground) && differs(half, opaque),
                 qPrintable(half.name() + " " + opaque.name()));
    }

    void dragRotatesCamera() {
        auto view = makeView();
        QVERIFY(view);
        view->grabImage();
        const Eigen::Vector3d before = pedis::test::cameraPosition(view.get());
        QSignalSpy changed(view.get(), &VtkView::cameraChanged);
        QSignalSpy picked(view.get(), &VtkView::picked);
        view->setPickingEnabled(true);  // a drag is no click: picked must stay silent

        const QPoint c = view->rect().center();
        pedis::test::dragWithMoves(view.get(), c, c + QPoint(60, 25), 10);
        const double moved = (pedis::test::cameraPosition(view.get()) - before).norm();
        QVERIFY2(moved > 1.0, qPrintable(QString::number(moved)));
        QTRY_VERIFY(changed.count() > 0);  // sent from the scene thread
        QCOMPARE(picked.count(), 0);
        // The rotated sphere is still drawn.
        QVERIFY(differs(centrePixel(view->grabImage()), kBackground));
    }

    void wheelZooms() {
        auto view = makeView();
        QVERIFY(view);
        const double d0 = pedis::test::cameraDistance(view.get());
        QSignalSpy changed(view.get(), &VtkView::cameraChanged);
        const QPointF c = QPointF(view->rect().center());
        QWheelEvent wheel(c, view->mapToGlobal(c), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view.get(), &wheel);
        QVERIFY(pedis::test::cameraDistance(view.get()) < d0);
        QTRY_COMPARE(changed.count(), 1);

        // R fits the camera again (VTK's own shortcut); other VTK keys such as 3 (stereo) or
        // e/q (exit) are not forwarded.
        QTest::keyClick(view.get(), Qt::Key_3);
        QTest::keyClick(view.get(), Qt::Key_E);
        view->runInScene([](vtkRenderer*) {});  // the keys are through VTK: its signals queued
        QCoreApplication::processEvents();
        QCOMPARE(changed.count(), 1);
        QTest::keyClick(view.get(), Qt::Key_R);
        QTRY_COMPARE(changed.count(), 2);
        QVERIFY(std::abs(pedis::test::cameraDistance(view.get()) - d0) < 1e-6 * d0);
        QVERIFY(differs(centrePixel(view->grabImage()), kBackground));
    }

    void handleSlidesOverItsMesh() {
        auto view = makeView();
        QVERIFY(view);
        // The sphere's point facing the camera (which looks down -Z).
        const Eigen::Vector3d front = kCentre.cast<double>() + Eigen::Vector3d(0, 0, kRadius);
        pedis::widgets::ViewHandle h;
        h.id = "H";
        h.label = "H";
        h.world_mm = front;
        h.toolTip = "a handle";
        view->setHandles("marks", {h}, "sphere", 3.0);
        QCOMPARE(view->handleGroups(), QStringList({"marks"}));
        QVERIFY(!view->pickAt(view->rect().center()).value().item.isEmpty());  // not the handle
        const Eigen::Vector3d camBefore = pedis::test::cameraPosition(view.get());
        QSignalSpy dragged(view.get(), &VtkView::handleDragged);
        QSignalSpy released(view.get(), &VtkView::handleReleased);
        const QPoint from = *view->handleScreenPosition("marks", "H");
        QVERIFY((from - view->rect().center()).manhattanLength() <= 2);
        // At a hand's pace (the picks run on the scene thread; moves meanwhile coalesce).
        pedis::test::dragWithMoves(view.get(), from, from + QPoint(40, -30), 10,
                                   [](int) { QTest::qWait(20); });
        QTRY_COMPARE(released.count(), 1);
        QVERIFY2(dragged.count() >= 5, qPrintable(QString::number(dragged.count())));
        const Eigen::Vector3d at = *view->handlePosition("marks", "H");
        const double r = (at - kCentre.cast<double>()).norm();
        QVERIFY2(std::abs(r - kRadius) < 2.0, qPrintable(QString::number(r)));  // on the surface
        QVERIFY(at.x() > front.x() + 5 && at.y() > front.y() + 5);              // right and up
        QCOMPARE(released.first().at(2).value<Eigen::Vector3d>(), front);
        QCOMPARE(released.first().at(3).value<Eigen::Vector3d>(), at);
        // A handle drag does not rotate the view.
        QVERIFY(pedis::test::cameraPosition(view.get()) == camBefore);
        // Dragged off the mesh, it stays at the last surface point.
        const QPoint now = *view->handleScreenPosition("marks", "H");
        pedis::test::dragWithMoves(view.get(), now, QPoint(3, 3), 10,
                                   [](int) { QTest::qWait(20); });
        QTRY_COMPARE(released.count(), 2);
        QVERIFY(std::abs((*view->handlePosition("marks", "H") - kCentre.cast<double>()).norm() -
                         kRadius) < 2.0);
        view->setHandles("marks", {}, "sphere");
        QVERIFY(view->handleGroups().isEmpty());
    }

    void picksSurface() {
        auto view = makeView();
        QVERIFY(view);
        const QPoint c = view->rect().center();
        const std::optional<PickResult> hit = view->pickAt(c);
        QVERIFY(hit.has_value());
        QCOMPARE(hit->item, QString("sphere"));
        const double r = (hit->world_mm - kCentre.cast<double>()).norm();
        QVERIFY2(std::abs(r - kRadius) < 2.0, qPrintable(QString::number(r)));
        QVERIFY(hit->cellId >= 0 && hit->cellId < 1280);
        QVERIFY(hit->pointId >= 0 && hit->pointId < 642);
        // The hit faces the camera.
        const Eigen::Vector3d eye = pedis::test::cameraPosition(view.get());
        QVERIFY((eye - hit->world_mm).norm() < (eye - kCentre.cast<double>()).norm());

        // Off-centre picks land where the pixel is: project the hit back to display coordinates
        // (origin bottom-left, device pixels) and compare with the clicked pixel.
        const double dpr = view->devicePixelRatioF();
        int heightPx = 0;
        view->runInScene([&](vtkRenderer* r) { heightPx = r->GetRenderWindow()->GetSize()[1]; });
        for (const QPoint offset : {QPoint(0, -40), QPoint(55, 0), QPoint(-30, 35)}) {
            const QPoint p = c + offset;
            const auto off = view->pickAt(p);
            QVERIFY(off.has_value());
            QVERIFY(std::abs((off->world_mm - kCentre.cast<double>()).norm() - kRadius) < 2.0);
            double d[3];
            view->runInScene([&](vtkRenderer* r) {
                r->SetWorldPoint(off->world_mm.x(), off->world_mm.y(), off->world_mm.z(), 1.0);
                r->WorldToDisplay();
                r->GetDisplayPoint(d);
            });
            QVERIFY2(std::abs(d[0] - p.x() * dpr) < 1.5 &&
                         std::abs(d[1] - (heightPx - 1 - p.y() * dpr)) < 1.5,
                     qPrintable(QString("%1 %2").arg(d[0]).arg(d[1])));
        }
        // Camera looks down -Z with +Y up: above the centre means larger y.
        QVERIFY(view->pickAt(c + QPoint(0, -40))->world_mm.y() > kCentre.y() + 10);

        QVERIFY(!view->pickAt(QPoint(2, 2)).has_value());
        QVERIFY(!view->pickAt(QPoint(397, 297)).has_value());
        QVERIFY(!view->pickAt(QPoint(-5, 10)).has_value());  // outside the widget

        view->setItemVisible("sphere", false);
        QVERIFY(!view->pickAt(c).has_value());  // hidden items are not picked
    }

    void clickEmitsPicked() {
        auto view = makeView();
        QVERIFY(view);
        QSignalSpy picked(view.get(), &VtkView::picked);
        const QPoint c = view->rect().center();
        QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, c);
        QCOMPARE(picked.count(), 0);  // picking is off by default

        view->setPickingEnabled(true);
        QTest::mouseClick(view.get(), Qt::LeftButton, Qt::NoModifier, c, 300);
        QCOMPARE(picked.count(), 1);
        const auto result = picked.at(0).at(0).value<PickResult>();
        QCOMPARE(result.item, QString("sphere"));
        QVERIFY(std::abs((result.world_mm - kCentre.cast<double>()).norm() - kRadius) < 2.0);
    }

    void itemsHideRemoveClear() {
        auto view = makeView();
        QVERIFY(view);
        PointCloud cloud;
        for (int i = 0; i < 200; ++i)
            cloud.points_mm.emplace_back(kCentre + Eigen::Vector3f(200.f + i, 0.f, 0.f));
        view->showCloud("cloud", cloud, QColor(255, 255, 0), 3.0);
        QCOMPARE(view->items(), QStringList({"sphere", "cloud"}));

        view->setItemVisible("sphere", false);
        QVERIFY(!view->isItemVisible("sphere"));
        view->resetCamera();  // fits the cloud only
        QImage img = view->grabImage();
        QVERIFY(countNonBackground(img) > 0);
        // The cloud crosses the middle of the view: a pick returns one of its points.
        const auto onCloud = view->pickAt(view->rect().center());
        QVERIFY(onCloud.has_value());
        QCOMPARE(onCloud->item, QString("cloud"));
        QVERIFY(onCloud->pointId >= 0 && onCloud->pointId < 200);
        QCOMPARE(onCloud->cellId, onCloud->pointId);  // one vertex cell per point
        QVERIFY(std::abs(onCloud->world_mm.x() - (kCentre.x() + 200 + onCloud->pointId)) < 1e-3);
        view->setItemVisible("sphere", true);
        view->showMesh("sphere", icosphere(kRadius, kCentre));  // replace: still one entry
        QCOMPARE(view->items(), QStringList({"sphere", "cloud"}));
        QVERIFY(view->isItemVisible("sphere"));

        view->removeItem("cloud");
        view->removeItem("no such item");
        QCOMPARE(view->items(), QStringList{"sphere"});
        view->resetCamera();
        QVERIFY(differs(centrePixel(view->grabImage()), kBackground));

        view->clear();
        QVERIFY(view->items().isEmpty());
        view->resetCamera();  // empty scene: must not crash
        img = view->grabImage();
        QCOMPARE(countNonBackground(img), 0);
        QVERIFY(!view->pickAt(view->rect().center()).has_value());

        // The view is usable again after clear.
        view->showMesh("again", icosphere(kRadius, kCentre));
        QVERIFY(differs(centrePixel(view->grabImage()), kBackground));
    }

    void survivesReparenting() {
        // Docking moves the view to another window; its off-screen context is its own and stays.
        auto view = makeView();
        QVERIFY(view);
        QWidget host;
        host.resize(420, 320);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));
        VtkView* raw = view.release();
        raw->setParent(&host);  // host owns it now
        raw->resize(400, 300);
        raw->show();
        QTest::qWait(50);
        QVERIFY(differs(centrePixel(raw->grabImage()), kBackground));
        QVERIFY(raw->pickAt(raw->rect().center()).has_value());
    }

    void twoViewsKeepTheirOwnScenes() {
        auto a = makeView();
        auto b = makeView();
        QVERIFY(a && b);
        b->showCloud("dots", PointCloud{{}, {kCentre}, {}, {}});
        QVERIFY(differs(centrePixel(a->grabImage()), kBackground));
        b->removeItem("sphere");  // frees b's buffers in b's context, not in a's
        a->update();
        b->update();
        QTest::qWait(50);
        QVERIFY(differs(centrePixel(a->grabImage()), kBackground));
        QCOMPARE(a->items(), QStringList{"sphere"});
        QCOMPARE(b->items(), QStringList{"dots"});
        a.reset();  // destroying one view leaves the other working
        QVERIFY(countNonBackground(b->grabImage()) > 0);
    }

    void grabImageWithLeavesTheViewAsItWas() {
        // A report's snapshot: the scene changed, drawn and restored in one scene job.
        auto view = makeView();
        QVERIFY(view);
        QTRY_VERIFY(differs(centrePixel(view->grab().toImage()), kBackground));
        const Eigen::Vector3d eye = pedis::test::cameraPosition(view.get());
        vtkActor* sphere = nullptr;
        const QImage shot = view->grabImageWith(
            [&](vtkRenderer* r) {
                sphere = vtkActor::SafeDownCast(r->GetViewProps()->GetLastProp());
                if (sphere) sphere->VisibilityOff();
                r->GetActiveCamera()->Azimuth(90);
            },
            [&](vtkRenderer* r) {
                if (sphere) sphere->VisibilityOn();
                r->GetActiveCamera()->Azimuth(-90);
            });
        QVERIFY(sphere);
        QCOMPARE(countNonBackground(shot), 0);  // the snapshot: sphere hidden
        QVERIFY((pedis::test::cameraPosition(view.get()) - eye).norm() < 1e-6);
        QVERIFY(view->isItemVisible("sphere"));
        // The view never painted the snapshot: every frame it paints shows the sphere.
        for (int i = 0; i < 5; ++i) {
            QVERIFY(differs(centrePixel(view->grab().toImage()), kBackground));
            QTest::qWait(20);
        }
    }

    void framesArriveWithoutWaiting() {
        // Scene changes return at once; the frame showing them is painted in a later turn.
        auto view = makeView();
        QVERIFY(view);
        QTRY_VERIFY(differs(centrePixel(view->grab().toImage()), kBackground));
        view->setItemVisible("sphere", false);
        QTRY_COMPARE(countNonBackground(view->grab().toImage()), 0);
        view->showMesh("moved", icosphere(kRadius, kCentre + Eigen::Vector3f(0, 0, -10)));
        QTRY_VERIFY(countNonBackground(view->grab().toImage()) > 1000);
    }

    void emptyMeshDoesNotBreakCamera() {
        auto view = makeView();
        QVERIFY(view);
        view->showMesh("empty", TriangleMesh{});
        view->showCloud("empty cloud", PointCloud{});
        view->resetCamera();
        QVERIFY(differs(centrePixel(view->grabImage()), kBackground));
        QCOMPARE(view->pickAt(view->rect().center())->item, QString("sphere"));

        // An empty first item must not stop the first real one from being fitted.
        VtkView fresh;
        fresh.resize(200, 200);
        fresh.setBackground(kBackground);
        fresh.showMesh("empty", TriangleMesh{});
        fresh.showMesh("sphere", icosphere(kRadius, kCentre));
        fresh.show();
        QVERIFY(QTest::qWaitForWindowExposed(&fresh));
        QVERIFY(differs(centrePixel(fresh.grabImage()), kBackground));

        // Out-of-range triangle indices are dropped; cell ids still name input triangles.
        TriangleMesh bad = icosphere(kRadius, kCentre);
        bad.triangles.insert(bad.triangles.begin(), Eigen::Vector3i(0, 1, 100000));
        view->clear();
        view->showMesh("bad", bad);
        const auto hit = view->pickAt(view->rect().center());
        QVERIFY(hit.has_value());
        QVERIFY(hit->cellId >= 1 && hit->cellId <= 1280);
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestVtkView)
#include "test_vtkview.moc"
