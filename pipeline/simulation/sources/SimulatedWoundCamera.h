#pragma once
// The simulated wound camera, live (issue #6, wound workflow part 1): one phone-like colour
// camera looking at the simulated leg with its ulcer and marker card (simulation/wound), or at
// the printed 9 x 6 chessboard for the calibration wizard. It stands at one of a few poses (the
// simulator's two wound photos, or its chessboard photos); setPose() moves it, setDefocus()
// blurs it as a camera out of focus or moving. Each pose is rendered once (on the source's
// thread) and then streamed at 10 fps.
//
//   SimulatedWoundCamera cam(SimulatedWoundCamera::Scene::Wound, /*seed*/ 31);
//   cam.start();            // frames of pose 0 (photo 1's viewpoint)
//   cam.setPose(1);         // the camera moved sideways (photo 2's viewpoint)
#include <QMutex>
#include <atomic>
#include <map>
#include <memory>

#include "acquisition/FrameSource.h"
#include "simulation/wound/WoundOptions.h"

namespace pedis::simulation::wound {
class WoundPhantom;
}

namespace pedis::simulation {

class SimulatedWoundCamera : public acquisition::ThreadedSource {
    Q_OBJECT
  public:
    enum class Scene { Wound, Chessboard };
    /// 800 x 600 px, fx = fy = 1000 px (the field of view of the wound tests' 1600 x 1200 photos).
    static simulation::wound::WoundSimOptions previewOptions();

    SimulatedWoundCamera(Scene scene, std::uint64_t seed = 1, QObject* parent = nullptr);
    SimulatedWoundCamera(Scene scene, const simulation::wound::WoundSimOptions& options,
                         std::uint64_t seed, QObject* parent = nullptr);
    ~SimulatedWoundCamera() override;
    QList<geometry::Camera> cameras() const override;  ///< one camera, "wound_camera"
    QString description() const override;

    Scene scene() const { return scene_; }
    const simulation::wound::WoundSimOptions& options() const { return options_; }
    /// Poses: the wound photos (options.photoCount) or the chessboard photos
    /// (options.chessboardPhotos).
    int poseCount() const;
    int pose() const { return pose_; }
    /// Moves the camera to pose k (0 <= k < poseCount()); any thread.
    void setPose(int k);
    /// Gaussian blur of sigma_px (px) over every frame, 0 = in focus; any thread.
    void setDefocus(double sigma_px);

  protected:
    acquisition::Frame produce(int cameraIndex, qint64 sequence) override;

  private:
    Scene scene_;
    simulation::wound::WoundSimOptions options_;
    std::uint64_t seed_;
    std::atomic_int pose_{0};
    std::atomic<double> defocus_{0};
    // Source thread only.
    std::unique_ptr<simulation::wound::WoundPhantom> phantom_;
    std::vector<geometry::Camera> poses_;
    std::map<int, io::RgbImage> rendered_;
};

}  // namespace pedis::simulation
