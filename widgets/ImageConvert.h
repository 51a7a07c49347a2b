#pragma once
// The one converter between the pipeline's 8-bit images (io::Image<std::uint8_t>: 1 grey,
// 3 R G B or 4 R G B A channels) and QImage. QtGui only: it is its own library, pedis_qimage,
// linked by the widgets, the PDF report and the webcam source (which do not link the widgets).
//
//   QImage shown = widgets::toQImage(io::readRgbImage(path));
//   io::GrayImage mask = widgets::fromQImage(edited, 1);
#include <QImage>
#include <cstdint>

#include "io/Images.h"

namespace pedis::widgets {

/// A deep copy of `image`: 1 channel as Format_Grayscale8, 3 as Format_RGB888, 4 as
/// Format_RGBA8888 (not premultiplied). A null QImage when `image` is empty, has another channel
/// count or fewer pixels than width x height x channels.
QImage toQImage(const io::Image<std::uint8_t>& image);

/// `image` converted to `channels` (1: Format_Grayscale8, 3: Format_RGB888, 4: Format_RGBA8888)
/// and copied. An empty image when `image` is null or `channels` is another number.
io::Image<std::uint8_t> fromQImage(const QImage& image, int channels);

}  // namespace pedis::widgets
