#include "simulation/colour/ColourFeetSession.h"

#include "geometry/MeshBuilders.h"

#include <QDir>
#include <QJsonDocument>

#include "core/AtomicFile.h"
#include "simulation/RgbdSession.h"
#include "calibration/tower/TowerBlock.h"

namespace pedis::simulation::colour {

ColourSessionSummary writeColourFeetSession(const QString& dir, const measurement::FootPair& feet,
                                            const ColourSimOptions& options, std::uint64_t seed) {
    geometry::TriangleMesh both = feet.left;
    geometry::appendMesh(both, feet.right);
    both.normals = feet.left.normals;  // appendMesh keeps only the geometry
    both.normals.insert(both.normals.end(), feet.right.normals.begin(), feet.right.normals.end());
    const QJsonObject truth = feetGroundTruth(feet);  // before writing: a bad phantom writes nothing
    ColourSessionSummary summary = writeColourSession(dir, both, options, seed);
    QJsonObject gt = truth;
    gt["phantom"] = feet.description;
    writeFileAtomically(QDir(dir).filePath("ground_truth.json"),
                        QJsonDocument(gt).toJson(QJsonDocument::Indented));
    return summary;
}

}  // namespace pedis::simulation::colour
