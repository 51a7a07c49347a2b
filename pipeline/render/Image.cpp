#include "render/Image.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <QFileInfo>
#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "core/AtomicFile.h"
#include "core/Error.h"

namespace pedis::render {

void writePng(const RgbaImage& image, const QString& path) {
    if (image.empty()) throw Error(QStringLiteral("cannot write '%1': the image is empty").arg(path));
    vtkNew<vtkImageData> data;
    data->SetDimensions(image.width, image.height, 1);
    data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
    const std::size_t row = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y)  // VTK images start at the bottom row
        std::memcpy(dst + std::size_t(image.height - 1 - y) * row, image.rgba.data() + y * row, row);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(data);
    writer->WriteToMemoryOn();
    writer->Write();
    auto* bytes = writer->GetResult();
    if (!bytes || bytes->GetNumberOfValues() == 0)
        throw Error(QStringLiteral("cannot encode the PNG for '%1'").arg(path));
    writeFileAtomically(path, QByteArray(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                         qsizetype(bytes->GetNumberOfValues())));
}

RgbaImage readPng(const QString& path) {
    if (!QFileInfo::exists(path)) throw Error(QStringLiteral("no image at '%1'").arg(path));
    vtkNew<vtkPNGReader> reader;
    const QByteArray p = path.toLocal8Bit();
    if (!reader->CanReadFile(p.constData()))
        throw Error(QStringLiteral("'%1' is not a readable PNG").arg(path));
    reader->SetFileName(p.constData());
    reader->Update();
    vtkImageData* data = reader->GetOutput();
    int dims[3];
    data->GetDimensions(dims);
    const int channels = data->GetNumberOfScalarComponents();
    RgbaImage img;
    img.width = dims[0];
    img.height = dims[1];
    img.rgba.resize(std::size_t(img.width) * img.height * 4);
    const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* s = src + (std::size_t(img.height - 1 - y) * img.width + x) * channels;
            std::uint8_t* d = img.rgba.data() + (std::size_t(y) * img.width + x) * 4;
            d[0] = s[0];
            d[1] = channels >= 3 ? s[1] : s[0];
            d[2] = channels >= 3 ? s[2] : s[0];
            d[3] = channels == 4 ? s[3] : (channels == 2 ? s[1] : 255);
        }
    return img;
}

ImageDifference compareImages(const RgbaImage& a, const RgbaImage& b, int pixelThreshold) {
    ImageDifference d;
    d.sameSize = a.width == b.width && a.height == b.height && !a.empty();
    if (!d.sameSize) {
        d.meanAbsDiff = 255;
        d.fractionDifferent = 1;
        return d;
    }
    const std::size_t n = std::size_t(a.width) * a.height;
    double sum = 0;
    std::size_t different = 0;
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c]));
            sum += diff;
            worst = std::max(worst, diff);
        }
        if (worst > pixelThreshold) ++different;
    }
    d.meanAbsDiff = sum / (3.0 * n);
    d.fractionDifferent = double(different) / n;
    return d;
}

}  // namespace pedis::render
