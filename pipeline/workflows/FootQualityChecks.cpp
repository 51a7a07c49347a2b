#include "workflows/FootQualityChecks.h"

#include <algorithm>

#include "geometry/Mesh.h"
#include "measurement/MeasureFootStage.h"
#include "reconstruction/rgbd/FeetRegistration.h"
#include "workflows/StageIds.h"

namespace pedis::workflows {

namespace {

template <class T>
std::shared_ptr<const T> resultAs(const core::Pipeline& pipeline, const QString& id) {
    return pipeline.hasStage(id) ? std::dynamic_pointer_cast<const T>(pipeline.result(id)) : nullptr;
}

struct CheckedFoot {
    QString side;
    measurement::FootValues values;
    measurement::FootQualityOptions options;
};

}  // namespace

measurement::QualityReport footQuality(const core::Pipeline& pipeline, const FootReviews* review) {
    measurement::QualityReport report;
    // The measure stages with a result, as Results.cpp writes them: "<side>_measure", or the
    // foot-mesh pipeline's one "measure" (its side by anatomy).
    QList<QPair<QString, QString>> stages;  // {side, measure stage}
    for (const QString& side : ids::feet())
        if (resultAs<measurement::FootMeasurementData>(pipeline, ids::footMeasure(side)))
            stages.append({side, ids::footMeasure(side)});
    const QString single = QString::fromLatin1(ids::kMeasure);
    if (auto m = resultAs<measurement::FootMeasurementData>(pipeline, single))
        stages.append({measurement::footSideName(m->measurements.landmarks.side), single});

    const auto registered = resultAs<reconstruction::FeetClouds>(pipeline, QString::fromLatin1(ids::kRegister));
    const double minOverlap =
        registered ? pipeline.stage(QString::fromLatin1(ids::kRegister)).options().value("min_overlap", 0.1).toDouble()
                   : 0.0;
    std::vector<CheckedFoot> checked;
    for (const auto& [side, stageId] : stages) {
        const auto m = resultAs<measurement::FootMeasurementData>(pipeline, stageId);
        measurement::MeasureFootOptions all;
        core::applyVariantMap(all, pipeline.stage(stageId).options());
        CheckedFoot foot{side,
                         review && review->contains(side) ? measurement::footValues(review->value(side))
                                                          : measurement::footValues(m->measurements),
                         static_cast<const measurement::FootQualityOptions&>(all)};
        report.feet << side;
        report.flags << measurement::ratioFlags(side, foot.values, foot.options);
        if (auto mesh = resultAs<geometry::MeshData>(pipeline, ids::meshOfMeasure(stageId)))
            if (auto f = measurement::soleFlag(side, mesh->mesh, foot.values, foot.options)) report.flags << *f;
        if (registered) {
            std::vector<measurement::ViewFit> views;
            for (const reconstruction::ViewRegistration& d : registered->diagnostics)
                if (d.foot == side) views.push_back({d.camera, d.converged, d.overlap, d.rms_mm, d.refused});
            report.flags << measurement::registrationFlags(side, views, minOverlap, foot.options);
        }
        checked.push_back(std::move(foot));
    }
    if (checked.size() == 2) {
        measurement::FootQualityOptions pair = checked[0].options;
        pair.maxLengthAsymmetry_mm =
            std::min(checked[0].options.maxLengthAsymmetry_mm, checked[1].options.maxLengthAsymmetry_mm);
        const bool leftFirst = checked[0].side == QLatin1String("left");
        const double left = (leftFirst ? checked[0] : checked[1]).values.length_mm;
        const double right = (leftFirst ? checked[1] : checked[0]).values.length_mm;
        if (auto f = measurement::lengthAsymmetryFlag(left, right, pair)) report.flags.prepend(*f);
    }
    return report;
}

}  // namespace pedis::workflows
