#include "simulation/colour/ColourRig.h"

#include <cmath>

#include "core/Error.h"

namespace pedis::simulation::colour {

const std::vector<SkinTone>& skinTones() {
    static const std::vector<SkinTone> tones = {
        {QStringLiteral("light"), {243, 231, 219}},   // MST 2 #F3E7DB
        {QStringLiteral("medium"), {215, 189, 150}},  // MST 5 #D7BD96
        {QStringLiteral("dark"), {58, 49, 42}},       // MST 9 #3A312A
    };
    return tones;
}

QStringList skinToneNames() {
    QStringList names;
    for (const auto& t : skinTones()) names << t.name;
    return names;
}

std::array<int, 3> skinToneSrgb(const QString& name) {
    for (const auto& t : skinTones())
        if (t.name == name) return t.srgb;
    throw Error(QStringLiteral("unknown skin tone '%1'; choose one of: %2")
                    .arg(name, skinToneNames().join(QStringLiteral(", "))));
}

QString ColourSimOptions::validate() const {
    for (const auto& field : core::binderOf<ColourSimOptions>().fields()) {
        QString error;
        core::coerceOption(field.spec, field.get(*this), &error);
        if (!error.isEmpty()) return error;
    }
    return {};
}

ColourRig defaultColourRig(const ColourSimOptions& o) {
    geometry::Intrinsics k;
    k.width = o.width_px;
    k.height = o.height_px;
    k.fx = k.fy = 0.5 * o.width_px / std::tan(0.5 * o.horizontalFov_deg * M_PI / 180.0);
    k.cx = 0.5 * (o.width_px - 1);
    k.cy = 0.5 * (o.height_px - 1);

    const Eigen::Vector3d aim(0, o.aimHeight_mm, 0);
    const double r = o.ringRadius_mm, h = o.ringHeight_mm;
    const Eigen::Vector3d eyes[4] = {{0, h, r}, {r, h, 0}, {0, h, -r}, {-r, h, 0}};
    ColourRig rig;
    for (int i = 0; i < 5; ++i) {
        geometry::Camera c;
        c.name = QStringLiteral("colour_%1").arg(i + 1);
        c.serial = QStringLiteral("sim-colour-%1").arg(i + 1);
        c.intrinsics = k;
        c.T_world_camera = i < 4 ? geometry::lookAt(eyes[i], aim, Eigen::Vector3d::UnitY())
                                 : geometry::lookAt({0, -o.soleCameraDistance_mm, 0}, {0, 0, 0},
                                             Eigen::Vector3d::UnitZ());  // toes up in the image
        rig.cameras.push_back(c);
    }
    return rig;
}

Eigen::AlignedBox3d colourRigWorkingVolume() {
    return Eigen::AlignedBox3d(Eigen::Vector3d(-175, 0, -155), Eigen::Vector3d(175, 160, 155));
}

}  // namespace pedis::simulation::colour
