#pragma once
// RGB -> HSI, the colour space of the line-grid document's background segmentation (§3.2:
// "the study was done in the HSI color space ... the hue component obtained shows a perfect
// uniformity with a sufficiently high saturation component").
//
// The document names the space but prints no conversion (it refers to [MLRF03]); these are
// the standard HSI equations of the geometric derivation (R. C. Gonzalez, R. E. Woods, Digital
// Image Processing, 2nd ed., §6.2.3, eqs. 6.2-2 to 6.2-4), with R, G, B in [0, 1]:
//   theta = arccos( ((R - G) + (R - B)) / 2 / sqrt((R - G)^2 + (R - B)(G - B)) )
//   H = theta if B <= G, else 360 deg - theta
//   S = 1 - 3 min(R, G, B) / (R + G + B)
//   I = (R + G + B) / 3
// Shared by the simulator's tests and the segmentation stage.
#include <cstdint>

namespace pedis::segmentation {

struct Hsi {
    double hue_deg = 0;     ///< [0, 360); 0 where undefined (grey: R = G = B)
    double saturation = 0;  ///< [0, 1]; 0 for grey and black
    double intensity = 0;   ///< [0, 1]
    bool hueDefined = false;  ///< false for grey (R = G = B) and black
};

/// R, G, B in [0, 1].
Hsi rgbToHsi(double r, double g, double b);
/// 8-bit R, G, B.
inline Hsi rgbToHsi8(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    return rgbToHsi(r / 255.0, g / 255.0, b / 255.0);
}

/// Angular distance between two hues in degrees, [0, 180].
double hueDistance_deg(double a_deg, double b_deg);

}  // namespace pedis::segmentation
