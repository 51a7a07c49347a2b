#include "render/ColourMap.h"

#include <algorithm>
#include <cmath>

namespace pedis::render {

namespace {
/// HSV (each in [0, 1]) to 8-bit RGB, as vtkMath::HSVToRGB then rounding.
geometry::Rgb8 hsvToRgb(double h, double s, double v) {
    const double h6 = std::clamp(h, 0.0, 1.0) * 6.0;
    const int sector = std::min(5, int(h6));
    const double f = h6 - sector;
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
    const double* c = rgb[sector];
    const auto byte = [](double x) {
        return std::uint8_t(std::lround(255 * std::clamp(x, 0.0, 1.0)));
    };
    return {byte(c[0]), byte(c[1]), byte(c[2])};
}
}  // namespace

const std::array<geometry::Rgb8, ColourMap::kSteps>& ColourMap::table() {
    static const std::array<geometry::Rgb8, kSteps> colours = [] {
        std::array<geometry::Rgb8, kSteps> t{};
        constexpr double hueLow = 0.667, hueHigh = 0.0;  // blue (low) to red (high)
        for (int i = 0; i < kSteps; ++i)
            t[std::size_t(i)] = hsvToRgb(hueLow + (hueHigh - hueLow) * i / (kSteps - 1), 1, 1);
        return t;
    }();
    return colours;
}

int ColourMap::step(double value) const {
    const double top = hi > lo ? hi : lo + 1;
    if (!(value > lo)) return 0;  // also NaN
    if (value >= top) return kSteps - 1;
    return std::min(kSteps - 1, int((value - lo) / (top - lo) * kSteps));
}

std::vector<geometry::Rgb8> ColourMap::colours(const std::vector<float>& values) const {
    std::vector<geometry::Rgb8> out(values.size());
    const auto& t = table();
    for (std::size_t i = 0; i < values.size(); ++i) out[i] = t[std::size_t(step(values[i]))];
    return out;
}

}  // namespace pedis::render
