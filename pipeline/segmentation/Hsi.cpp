#include "segmentation/Hsi.h"

#include <algorithm>
#include <cmath>

namespace pedis::segmentation {

Hsi rgbToHsi(double r, double g, double b) {
    Hsi out;
    const double sum = r + g + b;
    out.intensity = sum / 3;
    if (sum <= 0) return out;
    out.saturation = 1 - 3 * std::min({r, g, b}) / sum;
    const double num = 0.5 * ((r - g) + (r - b));
    const double den = std::sqrt((r - g) * (r - g) + (r - b) * (g - b));
    if (den <= 1e-12) return out;  // grey: hue undefined
    const double theta = std::acos(std::clamp(num / den, -1.0, 1.0)) * 180.0 / M_PI;
    out.hue_deg = b <= g ? theta : 360.0 - theta;
    if (out.hue_deg >= 360.0) out.hue_deg -= 360.0;
    out.hueDefined = true;
    return out;
}

double hueDistance_deg(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 360.0);
    return d > 180.0 ? 360.0 - d : d;
}

}  // namespace pedis::segmentation
