#pragma once
// Re-measurement of an edited wound outline on an existing reconstruction (issue #6, wound
// review): the clinician corrects the segmentation of photo 1 in the GUI, and every edit gives
// new measurements (WoundMeasurement.h), tissue fractions and WBP score (segmentation), the
// depth of each mesh vertex below the reference surface and the edge lifted onto it.
//
//   WoundRemeasurer m(reconstruction, mesh, photo1, measureOptions, tissueOptions);
//   WoundReviewResult r = m.measure(editedMask);   // thread-safe: const, run it on a worker
//
// The mesh's depth seen through each pixel is rasterised once, in the constructor; measure()
// does only what depends on the mask. Frames and units: camera_1, mm after the marker scale
// (baseline units when the reconstruction is relative only, see WoundData.h).
#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <memory>
#include <vector>

#include "geometry/Mesh.h"
#include "io/Images.h"
#include "wound/WoundData.h"
#include "wound/WoundMeasurement.h"
#include "segmentation/wound/WoundTissue.h"

namespace pedis::wound {

struct WoundReviewResult {
    WoundMeasurements measurements;  ///< !metric: relative only (no mm, cm2, cm3)
    segmentation::TissueResult tissue;
    /// Per mesh vertex: depth below the reference surface (mm when metric; positive under the
    /// skin).
    std::vector<float> vertexDepth;
    std::vector<std::uint8_t>
        vertexInWound;  ///< per mesh vertex: 1 when photo 1 sees it inside the outline
    std::vector<Eigen::Vector3d> edge_camera1;  ///< closed wound edge on the reference surface
    double seconds = 0;                         ///< wall-clock time of measure()
};

class WoundRemeasurer {
  public:
    /// `photo1` is the first photo (RGB, the reconstruction's size). Throws pedis::Error when
    /// the photo's size differs from the camera's or the mesh is empty.
    WoundRemeasurer(std::shared_ptr<const TwoViewReconstruction> reconstruction,
                    std::shared_ptr<const geometry::TriangleMesh> mesh, io::RgbImage photo1,
                    WoundMeasureOptions measureOptions, segmentation::TissueOptions tissueOptions);
    ~WoundRemeasurer();
    /// `mask`: photo-1 size, non-zero inside the wound edge. Throws pedis::Error (empty mask,
    /// wound touching the photo border, too little of the wound or its skin ring reconstructed).
    WoundReviewResult measure(const io::GrayImage& mask) const;
    int width() const;
    int height() const;

  private:
    struct Impl;
    std::shared_ptr<const Impl> d_;
};

/// wound.json of a reviewed wound: measurements (or relative only), tissue fractions, WBP score,
/// the clinician's exudate score (0-3) and "review": {"outline_mask", "edited"}.
QJsonObject reviewedWoundJson(const WoundReviewResult& r, int exudateScore,
                              const QString& outlineMask, bool edited);

/// The 3D view's depth colour map of a review: the range spans the wound bed's depths, 0 to the
/// deepest vertex inside the outline (the reference surface is extrapolated far from the skin
/// ring, so vertices outside would stretch it), and `mesh` with every vertex coloured by its
/// depth (render::ColourMap: blue shallow, red deep). Pure; the review computes it on a worker.
struct WoundDepthMap {
    double lo = 0, hi = 1;  ///< the colour map's range (mm when metric)
    std::shared_ptr<const geometry::TriangleMesh> mesh;  ///< the mesh with depth colours
};
/// Throws pedis::Error when `r` has not one depth per vertex of `mesh`.
WoundDepthMap woundDepthMap(const WoundReviewResult& r, const geometry::TriangleMesh& mesh);

}  // namespace pedis::wound
