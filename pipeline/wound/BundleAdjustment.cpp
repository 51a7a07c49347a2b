#include "wound/BundleAdjustment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include "core/Error.h"
#include "core/Progress.h"

namespace pedis::wound {

void BundleAdjustmentOptions::describe(core::OptionBinder<BundleAdjustmentOptions>& b) {
    using O = BundleAdjustmentOptions;
    b.flag("enabled", &O::enabled,
           "Bundle adjustment of every pose but photo 1's and every sparse point (off: the "
           "registered poses stand)");
    b.integer("min_photos", &O::minPhotos, "photos", 2, 100,
              "Adjust only with at least this many photos (2: also the marker pair alone)");
    b.choice("pair", &O::pair, {QStringLiteral("marker"), QStringLiteral("baseline")},
             "Photo 2: marker = held at the marker stage's pose; baseline = adjusted with its "
             "baseline length held "
             "(the marker's scale)");
    b.choice("loss", &O::loss,
             {QStringLiteral("huber"), QStringLiteral("cauchy"), QStringLiteral("none")},
             "Robust loss on each reprojection residual: huber, cauchy or none (least squares)");
    b.real("loss_scale_px", &O::lossScale_px, "px", 0.05, 50,
           "Residual where the robust loss departs from squares");
    b.integer("max_iterations", &O::maxIterations, "iterations", 1, 1000,
              "Levenberg-Marquardt iterations at most");
    b.real("max_reprojection_px", &O::maxReprojection_px, "px", 0.1, 20,
           "After the adjustment: photo 3+ observations reprojecting farther are dropped, points "
           "whose photo-1 or "
           "photo-2 residual is larger removed");
}

namespace {

/// Pinhole reprojection residual (undistorted px) of a point X (camera-1 frame) in a photo with
/// pose (angle-axis, translation): x = K (R X + t).
struct Reprojection {
    Reprojection(const Eigen::Matrix3d& K, const Eigen::Vector2d& x) : K_(K), x_(x) {}
    template <typename T>
    bool operator()(const T* aa, const T* t, const T* X, T* res) const {
        T p[3];
        ceres::AngleAxisRotatePoint(aa, X, p);
        for (int i = 0; i < 3; ++i) p[i] += t[i];
        const T u = p[0] / p[2], v = p[1] / p[2];
        res[0] = K_(0, 0) * u + K_(0, 1) * v + K_(0, 2) - x_.x();
        res[1] = K_(1, 1) * v + K_(1, 2) - x_.y();
        return true;
    }
    Eigen::Matrix3d K_;
    Eigen::Vector2d x_;
};

/// Reports the solver's iterations and aborts the solve (SOLVER_ABORT, termination USER_FAILURE)
/// once the caller cancels. Runs after every iteration; changes nothing else.
class CancelCallback : public ceres::IterationCallback {
  public:
    CancelCallback(core::Progress& progress, int maxIterations)
        : progress_(progress), maxIterations_(std::max(1, maxIterations)) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
        if (progress_.isCancelled()) return ceres::SOLVER_ABORT;
        progress_.report(0.05 + 0.85 * std::min(1.0, double(summary.iteration) / maxIterations_));
        return ceres::SOLVER_CONTINUE;
    }

  private:
    core::Progress& progress_;
    int maxIterations_;
};

/// RMS reprojection residual over every observation of every photo (undistorted px), from the
/// per-photo residuals (TwoViewReconstruction::computeViewResiduals).
double rms(const std::vector<ViewResidual>& residuals, int* count) {
    double sq = 0;
    int n = 0;
    for (const ViewResidual& v : residuals) {
        sq += v.rms_px * v.rms_px * v.points;
        n += v.points;
    }
    if (count) *count = n;
    return n ? std::sqrt(sq / n) : 0.0;
}

}  // namespace

TwoViewReconstruction bundleAdjust(const TwoViewReconstruction& in,
                                   const BundleAdjustmentOptions& o, core::Progress& progress) {
    TwoViewReconstruction r = in;
    if (!o.enabled) {
        r.bundle = BundleReport{};
        r.bundle.note = QStringLiteral("off");
        return r;
    }
    if (r.viewCount() < o.minPhotos) {
        r.bundle = BundleReport{};
        r.bundle.note = QStringLiteral("%1 photos (fewer than %2): the registered poses stand")
                            .arg(r.viewCount())
                            .arg(o.minPhotos);
        return r;
    }
    const Eigen::Matrix3d K = r.intrinsics.K();
    const int views = r.viewCount();
    const std::size_t n = r.points_camera1.size();
    BundleReport rep;
    rep.run = true;
    rep.photos = views;
    rep.points = int(n);
    r.computeViewResiduals();
    rep.initialRms_px = rms(r.viewResiduals, &rep.observations);

    // Parameters: per photo angle-axis + translation, per point its position.
    std::vector<std::array<double, 6>> cams(static_cast<std::size_t>(views));
    for (int k = 0; k < views; ++k) {
        const Eigen::Isometry3d T = r.pose(k);
        const Eigen::Matrix3d R = T.linear();
        ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R.data()),
                                         cams[std::size_t(k)].data());
        for (int i = 0; i < 3; ++i) cams[std::size_t(k)][std::size_t(3 + i)] = T.translation()(i);
    }
    std::vector<std::array<double, 3>> X(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) X[i][std::size_t(a)] = r.points_camera1[i](a);

    std::unique_ptr<ceres::LossFunction> loss;  // shared by every residual, outlives the problem
    if (o.loss == QLatin1String("huber"))
        loss = std::make_unique<ceres::HuberLoss>(o.lossScale_px);
    else if (o.loss == QLatin1String("cauchy"))
        loss = std::make_unique<ceres::CauchyLoss>(o.lossScale_px);
    ceres::Problem::Options po;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < views; ++k)
            if (const Eigen::Vector2d x = r.pixel(k, i); x.allFinite())
                problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Reprojection, 2, 3, 3, 3>(
                                             new Reprojection(K, x)),
                                         loss.get(), cams[std::size_t(k)].data(),
                                         cams[std::size_t(k)].data() + 3, X[i].data());
    // Gauge: photo 1 is the model frame; photo 2's baseline length (the marker's scale) is kept.
    problem.SetParameterBlockConstant(cams[0].data());
    problem.SetParameterBlockConstant(cams[0].data() + 3);
    if (Eigen::Vector3d(cams[1][3], cams[1][4], cams[1][5]).norm() <= 0)
        throw Error(
            QStringLiteral("bundle adjustment: photo 2 has no baseline; take the photos again, "
                           "10-20 degrees apart (§2.3)"));
    if (o.pair == QLatin1String("marker")) {
        problem.SetParameterBlockConstant(cams[1].data());
        problem.SetParameterBlockConstant(cams[1].data() + 3);
    } else {
        problem.SetManifold(cams[1].data() + 3, new ceres::SphereManifold<3>());
    }

    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_SCHUR;  // a few cameras: their reduced system is small
    so.max_num_iterations = o.maxIterations;
    so.num_threads = 1;  // deterministic
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    CancelCallback cancel(progress, o.maxIterations);
    so.callbacks.push_back(&cancel);
    progress.throwIfCancelled();
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    progress.throwIfCancelled();  // an aborted solve ends here, before its USER_FAILURE is read
    if (!summary.IsSolutionUsable())
        throw Error(
            QStringLiteral(
                "bundle adjustment: the solver failed (%1); set bundle.enabled=false to keep the "
                "registered poses, or leave the further photos out")
                .arg(QString::fromStdString(summary.message)));
    rep.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    rep.note =
        QString::fromStdString(ceres::TerminationTypeToString(summary.termination_type)).toLower();

    for (int k = 1; k < views; ++k) {
        Eigen::Matrix3d R;
        ceres::AngleAxisToRotationMatrix(cams[std::size_t(k)].data(),
                                         ceres::ColumnMajorAdapter3x3(R.data()));
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = R;
        T.translation() = Eigen::Vector3d(cams[std::size_t(k)][3], cams[std::size_t(k)][4],
                                          cams[std::size_t(k)][5]);
        if (k == 1)
            r.T_camera2_camera1 = T;
        else
            r.extraViews[std::size_t(k - 2)].T_camera_camera1 = T;
    }
    // Outliers: photo 3+ observations dropped, points the pair does not support removed.
    const double thr2 = o.maxReprojection_px * o.maxReprojection_px;
    const Eigen::Vector2d nan = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    TwoViewReconstruction out = r;
    out.points_camera1.clear();
    out.pixels1.clear();
    out.pixels2.clear();
    out.colours.clear();
    for (auto& v : out.pixelsExtra) v.clear();
    double sq12 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p(X[i][0], X[i][1], X[i][2]);
        bool keep = true;
        double e[2] = {0, 0};
        for (int k = 0; k < views && keep; ++k) keep = (r.pose(k) * p).z() > 0;
        for (int k = 0; k < 2 && keep; ++k) {
            e[k] = ((K * (r.pose(k) * p)).hnormalized() - r.pixel(k, i)).squaredNorm();
            keep = e[k] <= thr2;
        }
        if (!keep) {
            ++rep.removedPoints;
            continue;
        }
        sq12 += e[0] + e[1];
        out.points_camera1.push_back(p);
        out.pixels1.push_back(r.pixels1[i]);
        out.pixels2.push_back(r.pixels2[i]);
        if (i < r.colours.size()) out.colours.push_back(r.colours[i]);
        for (int k = 2; k < views; ++k) {
            Eigen::Vector2d x = r.pixel(k, i);
            if (x.allFinite() && ((K * (r.pose(k) * p)).hnormalized() - x).squaredNorm() > thr2) {
                x = nan;
                ++rep.droppedObservations;
            }
            out.pixelsExtra[std::size_t(k - 2)].push_back(x);
        }
    }
    if (out.points_camera1.size() < 0.5 * double(n))
        throw Error(
            QStringLiteral(
                "bundle adjustment: only %1 of %2 points reproject within %3 px afterwards; the "
                "photos disagree (the skin or the marker moved between them); take them again, or "
                "set bundle.enabled=false")
                .arg(out.points_camera1.size())
                .arg(n)
                .arg(o.maxReprojection_px));
    out.computeViewResiduals();
    rep.finalRms_px = rms(out.viewResiduals, nullptr);
    out.bundle = rep;
    out.densePoints = int(out.points_camera1.size());
    out.reprojectionRms_px =
        std::sqrt(sq12 / std::max<std::size_t>(1, 2 * out.points_camera1.size()));
    out.rotationDeg = Eigen::AngleAxisd(out.T_camera2_camera1.linear()).angle() * 180 / M_PI;
    return out;
}

QString BundleAdjustmentStage::title() const {
    return QCoreApplication::translate("Stages", "Bundle adjustment of all photos");
}

QString BundleAdjustmentStage::validate() const {
    if (options_.maxIterations < 1) return QStringLiteral("max_iterations must be at least 1");
    return {};
}

std::shared_ptr<const TwoViewReconstruction> BundleAdjustmentStage::compute(
    core::StageContext& ctx) const {
    auto in = ctx.input<TwoViewReconstruction>("reconstruction");
    QElapsedTimer clock;
    clock.start();
    auto out = std::make_shared<TwoViewReconstruction>(bundleAdjust(*in, options_, ctx));
    const BundleReport& b = out->bundle;
    ctx.report(1.0, b.run ? QStringLiteral(
                                "%1 photos, %2 points: rms %3 -> %4 px in %5 iterations (%6 ms)")
                                .arg(b.photos)
                                .arg(b.points)
                                .arg(b.initialRms_px, 0, 'f', 3)
                                .arg(b.finalRms_px, 0, 'f', 3)
                                .arg(b.iterations)
                                .arg(clock.elapsed())
                          : QStringLiteral("not run: ") + b.note);
    return out;
}

}  // namespace pedis::wound
