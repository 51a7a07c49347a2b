#include "Report.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPageLayout>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <algorithm>
#include <cmath>

#include "ImageConvert.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/Images.h"
#include "io/MeshIO.h"
#include "segmentation/wound/WoundTissue.h"

namespace pedis::report {
namespace {

constexpr int kDpi = 300;
constexpr double kMarginMm = 15;

/// The colour of a tissue class in the map and its legend (segmentation::tissueClasses()).
QColor tissueColour(const segmentation::TissueClassInfo& c) { return QColor(c.r, c.g, c.b); }

/// Lays the report out top to bottom, starting new pages as needed.
class Layout {
public:
    Layout(QPagedPaintDevice& device, QPainter& painter)
        : device_(device), p_(painter), dpi_(device.logicalDpiY()) {
        const QRect r = device.pageLayout().paintRectPixels(dpi_);
        width_ = r.width();
        height_ = r.height();
        // Page size including margins, for page fractions.
        const QRect full = device.pageLayout().fullRectPixels(dpi_);
        fullW_ = full.width();
        fullH_ = full.height();
        marginX_ = r.left();
        marginY_ = r.top();
    }
    int width() const { return width_; }
    int y() const { return y_; }
    int page() const { return page_; }
    void skip(int dy) { y_ += dy; }
    /// Makes room for `h` device pixels, starting a new page when they do not fit.
    void ensure(int h) {
        if (y_ + h <= height_ || y_ == 0) return;
        device_.newPage();
        ++page_;
        y_ = 0;
    }
    int px(double mm) const { return int(std::lround(mm / 25.4 * dpi_)); }
    void font(double pt, bool bold = false) {
        QFont f(QStringLiteral("DejaVu Sans"));
        f.setPointSizeF(pt);
        f.setBold(bold);
        p_.setFont(f);
    }
    /// Wrapped text across `w` (the full width by default) at x; returns the height used.
    int text(const QString& s, double pt, bool bold = false, int x = 0, int w = -1, bool advance = true) {
        font(pt, bold);
        if (w < 0) w = width_ - x;
        const QRect bound = p_.boundingRect(QRect(x, 0, w, 100000), Qt::TextWordWrap, s);
        if (advance) ensure(bound.height());
        p_.drawText(QRect(x, y_, w, bound.height()), Qt::TextWordWrap, s);
        if (advance) y_ += bound.height();
        return bound.height();
    }
    QRectF pageFraction(const QRect& r) const {
        return QRectF(double(r.left() + marginX_) / fullW_, double(r.top() + marginY_) / fullH_,
                      double(r.width()) / fullW_, double(r.height()) / fullH_);
    }

private:
    QPagedPaintDevice& device_;
    QPainter& p_;
    int dpi_ = kDpi;
    int width_ = 0, height_ = 0, fullW_ = 1, fullH_ = 1, marginX_ = 0, marginY_ = 0;
    int y_ = 0, page_ = 1;
};

QString kindTitle(const exports::SessionRecord& r) {
    if (r.isWound()) return QStringLiteral("Wound review");
    if (r.kind == QLatin1String("foot-color")) return QStringLiteral("Foot scan (colour cameras)");
    if (r.kind == QLatin1String("mesh")) return QStringLiteral("Foot mesh");
    return QStringLiteral("Foot scan (RGB-D cameras)");
}

void drawHeader(Layout& l, QPainter& p, const exports::SessionRecord& r) {
    l.text(QStringLiteral("Pedis visit report: ") + kindTitle(r), 16, true);
    l.skip(l.px(2));
    const exports::PatientInfo& pi = r.patient;
    QStringList lines;
    if (r.anonymisedRecord || pi.anonymous()) {
        lines << QStringLiteral("Patient: anonymous");
    } else {
        lines << QStringLiteral("Patient: %1").arg(pi.name.isEmpty() ? QStringLiteral("(no name)") : pi.name);
        lines << QStringLiteral("Patient ID: %1").arg(pi.patientId.isEmpty() ? QStringLiteral("-") : pi.patientId);
        if (!pi.birthDate.isEmpty()) lines << QStringLiteral("Date of birth: %1").arg(pi.birthDate);
        if (!pi.sex.isEmpty()) lines << QStringLiteral("Sex: %1").arg(pi.sex);
    }
    if (!r.anonymisedRecord && !pi.visitId.isEmpty()) lines << QStringLiteral("Visit: %1").arg(pi.visitId);
    if (!pi.visitDate.isEmpty()) lines << QStringLiteral("Visit date: %1").arg(pi.visitDate);
    if (!r.anonymisedRecord && !r.sessionId.isEmpty()) lines << QStringLiteral("Session: %1").arg(r.sessionId);
    lines << QStringLiteral("Units: mm; wound area cm2, volume cm3.");
    l.text(lines.join(QLatin1Char('\n')), 10);
    l.skip(l.px(2));
    p.setPen(QPen(Qt::gray, 3));
    p.drawLine(0, l.y(), l.width(), l.y());
    p.setPen(Qt::black);
    l.skip(l.px(3));
}

void drawSnapshots(Layout& l, QPainter& p, const exports::SessionRecord& r, const ReportOptions& o,
                   const SnapshotFunction& snapshot, ReportSummary& summary) {
    if ((r.meshFiles.isEmpty() && o.meshes.empty()) || !snapshot) return;
    std::vector<geometry::TriangleMesh> meshes = o.meshes;  // the review in memory, else the files
    if (meshes.empty())
        for (const QString& f : r.meshFiles) meshes.push_back(io::readMesh(f));
    const QList<SnapshotView> views = snapshotViews(r);
    const int gap = l.px(3);
    const int w = (l.width() - gap * (int(views.size()) - 1)) / int(views.size());
    const int h = w * 3 / 4;
    l.text(QStringLiteral("3D model"), 12, true);
    l.ensure(h + l.px(8));
    QRect all;
    for (int i = 0; i < views.size(); ++i) {
        // Rendered at the printed size (300 dpi), at most 1600 px wide.
        const int rw = std::min(w, 1600), rh = rw * 3 / 4;
        const QImage img = widgets::toQImage(snapshot(meshes, views[i], rw, rh));
        const QRect target(i * (w + gap), l.y(), w, h);
        p.drawImage(target, img);
        all = all.united(target);
        p.save();
        l.font(8);
        p.drawText(QRect(target.left(), target.bottom() + l.px(1), w, l.px(5)), Qt::AlignHCenter, views[i].name);
        p.restore();
    }
    summary.figures.append({QStringLiteral("snapshot"), l.page(), l.pageFraction(all)});
    l.skip(h + l.px(8));
}

void drawTable(Layout& l, QPainter& p, const exports::SessionRecord& r, const ReportOptions& o,
               ReportSummary& summary) {
    l.text(QStringLiteral("Measurements"), 12, true);
    l.skip(l.px(1));
    for (const QString& note : r.notes) l.text(note, 10, false);
    if (r.rows.isEmpty()) return;
    const bool foot = !r.isWound();
    QStringList columns = foot ? QStringList{"Measurement", "Left foot", "Right foot", "Unit"}
                               : QStringList{"Measurement", "Value", "Unit"};
    const int w = l.width();
    const QList<double> share = foot ? QList<double>{0.46, 0.2, 0.2, 0.14} : QList<double>{0.56, 0.26, 0.18};
    l.font(10);
    const int rowH = p.fontMetrics().height() + l.px(1.5);
    auto drawRow = [&](const QStringList& cells, bool bold) {
        l.ensure(rowH);
        l.font(10, bold);
        int x = 0;
        for (int c = 0; c < cells.size(); ++c) {
            const int cw = int(w * share[c]);
            p.drawText(QRect(x + l.px(1), l.y(), cw - l.px(2), rowH), Qt::AlignVCenter | (c == 0 ? Qt::AlignLeft : Qt::AlignRight), cells[c]);
            x += cw;
        }
        l.skip(rowH);
        p.setPen(QPen(Qt::lightGray, 2));
        p.drawLine(0, l.y(), w, l.y());
        p.setPen(Qt::black);
    };
    drawRow(columns, true);
    // One line per definition, in the table's order.
    QList<measurement::MeasurementDefinition> defs;
    for (const auto& row : r.rows)
        if (std::none_of(defs.begin(), defs.end(), [&](const auto& d) { return d.key == row.definition.key; }))
            defs.append(row.definition);
    for (const auto& d : defs) {
        QStringList cells{d.name};
        const QStringList groups = foot ? QStringList{"left", "right"} : QStringList{"wound"};
        for (const QString& g : groups) {
            QString v = QStringLiteral("-");
            for (const auto& row : r.rows)
                if (row.group == g && row.definition.key == d.key) {
                    v = measurement::formatMeasurementValue(row.value, d);
                    if (o.editedRows.contains(g + QLatin1Char('/') + d.key))
                        v += QStringLiteral(" (edited)");
                }
            cells << v;
        }
        cells << d.unit;
        drawRow(cells, false);
        summary.measurementNames << d.name;
    }
    l.skip(l.px(3));
    if (!o.editedRows.isEmpty())
        l.text(QStringLiteral("(edited): the clinician's value, which differs from the pipeline's "
                              "result (a moved landmark, a typed value or an edited outline)."),
               9);
    l.skip(l.px(1));
    l.text(QStringLiteral("Definitions"), 11, true);
    for (const auto& d : defs) {
        const QString loinc = d.loinc.isEmpty() ? QString() : QStringLiteral(" (LOINC %1)").arg(d.loinc);
        l.text(d.name + loinc + QStringLiteral(": ") + d.definition, 9);
        l.skip(l.px(0.8));
    }
    if (foot)
        l.text(QStringLiteral("Girths are the convex-hull perimeters of the planar sections (a tape "
                              "bridges concavities). ") +
                   (r.kind.startsWith(QLatin1String("foot-"))
                        ? QStringLiteral("Weight-bearing: standing on the scanner's platform.")
                        : QStringLiteral("Weight-bearing: not known (measured on an imported mesh).")),
               9);
    l.skip(l.px(4));
}

void drawWoundImages(Layout& l, QPainter& p, const exports::SessionRecord& r, const ReportOptions& o,
                     ReportSummary& summary) {
    if (r.photo.isEmpty()) return;
    const io::RgbImage photo = io::readRgbImage(r.photo);
    io::GrayImage mask = o.outlineMask;  // the edited outline in memory, else the file's
    if (mask.empty() && !r.outlineMask.isEmpty()) mask = io::readGrayImage(r.outlineMask);
    if (!mask.empty() && (mask.width != photo.width || mask.height != photo.height))
        throw Error(QStringLiteral("the outline '%1' is %2 x %3 px but the photo is %4 x %5 px; draw "
                                   "the outline on the first photo again")
                        .arg(r.outlineMask).arg(mask.width).arg(mask.height).arg(photo.width).arg(photo.height));
    // Crop around the wound (the outline's box plus half its size), else the whole photo.
    QRect crop(0, 0, photo.width, photo.height);
    if (!mask.empty()) {
        int x0 = photo.width, y0 = photo.height, x1 = -1, y1 = -1;
        for (int v = 0; v < mask.height; ++v)
            for (int u = 0; u < mask.width; ++u)
                if (mask.at(u, v) > 127) {
                    x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
                }
        if (x1 >= 0) {
            const int pad = std::max(x1 - x0, y1 - y0) / 2 + 20;
            crop = QRect(QPoint(x0 - pad, y0 - pad), QPoint(x1 + pad, y1 + pad)).intersected(crop);
        }
    }
    const int gap = l.px(4);
    const int w = (l.width() - gap) / 2;
    const int h = int(double(w) * crop.height() / crop.width());
    l.ensure(h + l.px(20));
    l.text(QStringLiteral("Wound photo, outline and tissue"), 12, true);
    const QImage full = widgets::toQImage(photo).copy(crop);
    const int shownW = std::min(crop.width(), 1400);
    const QImage shown = full.scaledToWidth(shownW, Qt::SmoothTransformation);
    const double s = double(shownW) / crop.width();

    QImage outlined = shown.convertToFormat(QImage::Format_RGB32);
    QImage tissueMap = shown.convertToFormat(QImage::Format_Grayscale8).convertToFormat(QImage::Format_RGB32);
    QString legend;
    if (!mask.empty()) {
        const segmentation::TissueResult t = segmentation::classifyTissue(photo, mask, segmentation::TissueOptions{});
        // Outline: wound pixels (at the shown scale) with a non-wound neighbour, drawn 2 px wide.
        const auto inside = [&](int x, int y) {
            const int u = crop.left() + int(x / s), v = crop.top() + int(y / s);
            return u >= 0 && v >= 0 && u < mask.width && v < mask.height && mask.at(u, v) > 127;
        };
        for (int y = 0; y < shown.height(); ++y)
            for (int x = 0; x < shown.width(); ++x) {
                const int u = crop.left() + int(x / s), v = crop.top() + int(y / s);
                const int label = (u < photo.width && v < photo.height) ? t.labels.at(u, v) : 0;
                if (const auto* c = label > 0 ? segmentation::tissueClassInfo(segmentation::TissueClass(label)) : nullptr)
                    tissueMap.setPixelColor(x, y, tissueColour(*c));
                if (inside(x, y) && (!inside(x - 2, y) || !inside(x + 2, y) || !inside(x, y - 2) || !inside(x, y + 2)))
                    outlined.setPixelColor(x, y, QColor(255, 230, 0));
            }
        legend = QStringLiteral("Tissue (share of the wound): granulation %1 %, slough %2 %, necrosis %3 %, "
                                "other %4 %; Wound Bed Preparation tissue score %5.")
                     .arg(100 * t.granulation, 0, 'f', 1).arg(100 * t.slough, 0, 'f', 1)
                     .arg(100 * t.necrosis, 0, 'f', 1).arg(100 * t.other, 0, 'f', 1)
                     .arg(t.wbp.isEmpty() ? QStringLiteral("-") : t.wbp);
    } else {
        legend = QStringLiteral("No outline was drawn on this photo: no tissue map.");
    }
    const QRect left(0, l.y(), w, h), right(w + gap, l.y(), w, h);
    p.drawImage(left, outlined);
    summary.figures.append({QStringLiteral("photo"), l.page(), l.pageFraction(left)});
    if (!mask.empty()) {
        p.drawImage(right, tissueMap);
        summary.figures.append({QStringLiteral("tissue"), l.page(), l.pageFraction(right)});
    }
    l.skip(h + l.px(2));
    // Legend swatches.
    l.font(9);
    int x = 0;
    const int sw = l.px(3);
    l.ensure(sw + l.px(2));
    for (const segmentation::TissueClassInfo& c : segmentation::tissueClasses()) {
        const QString name = QString::fromUtf8(c.name);
        p.fillRect(QRect(x, l.y(), sw, sw), tissueColour(c));
        p.drawRect(QRect(x, l.y(), sw, sw));
        const int tw = p.fontMetrics().horizontalAdvance(name);
        p.drawText(QRect(x + sw + l.px(1), l.y() - l.px(1), tw + l.px(2), sw + l.px(2)), Qt::AlignVCenter, name);
        x += sw + tw + l.px(6);
    }
    l.skip(sw + l.px(2));
    l.text(QStringLiteral("Left: photo 1 with the wound outline (yellow). Right: tissue classes. ") + legend, 9);
    l.skip(l.px(4));
}

void drawFollowUp(Layout& l, QPainter& p, const exports::FollowUpSeries& s, ReportSummary& summary) {
    if (s.dates.empty()) return;
    const int h = l.px(70);
    l.ensure(h + l.px(25));
    l.text(QStringLiteral("Follow-up: ") + s.label + QStringLiteral(" (") + s.unit + QStringLiteral(")"), 12, true);
    const QRect box(0, l.y(), l.width(), h);
    const int left = l.px(18), bottom = l.px(10), top = l.px(4), rightPad = l.px(6);
    const QRect plot(box.left() + left, box.top() + top, box.width() - left - rightPad, box.height() - top - bottom);
    const auto [minIt, maxIt] = std::minmax_element(s.values.begin(), s.values.end());
    double lo = std::min(0.0, *minIt), hi = *maxIt;
    if (hi <= lo) hi = lo + 1;
    hi += 0.08 * (hi - lo);
    const qint64 d0 = s.dates.front().toJulianDay(), d1 = std::max<qint64>(s.dates.back().toJulianDay(), d0 + 1);
    const auto X = [&](const QDate& d) { return plot.left() + double(d.toJulianDay() - d0) / double(d1 - d0) * plot.width(); };
    const auto Y = [&](double v) { return plot.bottom() - (v - lo) / (hi - lo) * plot.height(); };
    p.save();
    p.setPen(QPen(Qt::black, 3));
    p.drawLine(plot.bottomLeft(), plot.bottomRight());
    p.drawLine(plot.bottomLeft(), plot.topLeft());
    l.font(8);
    for (int i = 0; i <= 4; ++i) {  // value ticks
        const double v = lo + (hi - lo) * i / 4;
        const int y = int(Y(v));
        p.setPen(QPen(Qt::lightGray, 1));
        p.drawLine(plot.left(), y, plot.right(), y);
        p.setPen(Qt::black);
        p.drawText(QRect(box.left(), y - l.px(3), left - l.px(2), l.px(6)), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(v, 'g', 3));
    }
    QPainterPath path;
    for (std::size_t i = 0; i < s.dates.size(); ++i) {
        const QPointF pt(X(s.dates[i]), Y(s.values[i]));
        if (i == 0) path.moveTo(pt); else path.lineTo(pt);
    }
    p.setPen(QPen(QColor(30, 90, 200), 6));
    p.drawPath(path);
    for (std::size_t i = 0; i < s.dates.size(); ++i) {
        const QPointF pt(X(s.dates[i]), Y(s.values[i]));
        p.setBrush(QColor(30, 90, 200));
        p.drawEllipse(pt, 12, 12);
        p.setPen(Qt::black);
        p.drawText(QRectF(pt.x() - l.px(15), plot.bottom() + l.px(1), l.px(30), l.px(4)), Qt::AlignHCenter,
                   s.dates[i].toString(Qt::ISODate));
        p.drawText(QRectF(pt.x() - l.px(15), pt.y() - l.px(6), l.px(30), l.px(4)), Qt::AlignHCenter,
                   QString::number(s.values[i], 'g', 4));
        p.setPen(QPen(QColor(30, 90, 200), 6));
    }
    p.restore();
    summary.figures.append({QStringLiteral("follow-up"), l.page(), l.pageFraction(box)});
    l.skip(h + l.px(2));
    if (s.values.size() >= 2 && s.values.front() != 0) {
        const double change = 100.0 * (s.values.back() - s.values.front()) / s.values.front();
        l.text(QStringLiteral("Change from %1 to %2: %3 %.")
                   .arg(s.dates.front().toString(Qt::ISODate), s.dates.back().toString(Qt::ISODate))
                   .arg(change, 0, 'f', 1),
               9);
    }
}

/// The series as one table: a row per series, a column per visit date (their union, in order),
/// the change of the last value from the first.
void drawFollowUpTable(Layout& l, QPainter& p, const QList<exports::FollowUpSeries>& series,
                       ReportSummary& summary) {
    std::vector<QDate> dates;
    for (const auto& s : series) dates.insert(dates.end(), s.dates.begin(), s.dates.end());
    std::sort(dates.begin(), dates.end());
    dates.erase(std::unique(dates.begin(), dates.end()), dates.end());
    if (dates.empty()) return;
    l.ensure(l.px(20));
    l.text(QStringLiteral("Follow-up over visits"), 12, true);
    l.skip(l.px(1));
    const int rowH = l.px(5.5), labelW = l.px(52), changeW = l.px(20);
    const int colW = std::max(l.px(14), (l.width() - labelW - changeW) / int(dates.size()));
    const int top = l.y();
    const int startPage = l.page();
    const auto row = [&](const QString& label, const QStringList& cells, const QString& change,
                         bool bold) {
        l.ensure(rowH);
        l.font(7.5, bold);
        p.drawText(QRect(0, l.y(), labelW, rowH), Qt::AlignLeft | Qt::AlignVCenter, label);
        for (int i = 0; i < cells.size(); ++i)
            p.drawText(QRect(labelW + i * colW, l.y(), colW, rowH),
                       Qt::AlignRight | Qt::AlignVCenter, cells[i]);
        p.drawText(QRect(labelW + int(cells.size()) * colW, l.y(), changeW, rowH),
                   Qt::AlignRight | Qt::AlignVCenter, change);
        p.setPen(QPen(Qt::lightGray, 1));
        p.drawLine(0, l.y() + rowH, l.width(), l.y() + rowH);
        p.setPen(Qt::black);
        l.skip(rowH);
    };
    QStringList header;
    for (const QDate& d : dates) header << d.toString(Qt::ISODate);
    row(QStringLiteral("Measurement"), header, QStringLiteral("change %"), true);
    for (const auto& s : series) {
        QStringList cells;
        for (const QDate& d : dates) {
            const auto it = std::find(s.dates.begin(), s.dates.end(), d);
            cells << (it == s.dates.end()
                          ? QStringLiteral("-")
                          : QString::number(s.values[std::size_t(it - s.dates.begin())], 'f', 1));
        }
        QString change = QStringLiteral("-");
        if (s.values.size() >= 2 && s.values.front() != 0)
            change = QString::number(
                100.0 * (s.values.back() - s.values.front()) / s.values.front(), 'f', 1);
        row(s.label + QStringLiteral(" (") + s.unit + QStringLiteral(")"), cells, change, false);
    }
    if (l.page() == startPage)
        summary.figures.append({QStringLiteral("follow-up table"), l.page(),
                                l.pageFraction(QRect(0, top, l.width(), l.y() - top))});
    l.skip(l.px(2));
}

}  // namespace

QList<SnapshotView> snapshotViews(const exports::SessionRecord& record) {
    if (record.isWound())  // camera_1 frame: the camera looks along +z with y down
        return {{QStringLiteral("as photographed"), {0, 0, -1}, {0, -1, 0}},
                {QStringLiteral("oblique, 40 degrees"), Eigen::Vector3d(0.84, 0, -1).normalized(), {0, -1, 0}}};
    return {{QStringLiteral("from the front and above"), Eigen::Vector3d(0.35, 0.8, 1).normalized(), {0, 1, 0}},
            {QStringLiteral("side view from the subject's left"), Eigen::Vector3d(1, 0.25, 0).normalized(), {0, 1, 0}}};
}

ReportSummary paintVisitReport(QPagedPaintDevice& device, const exports::SessionRecord& input,
                               const ReportOptions& options, const SnapshotFunction& snapshot) {
    const exports::SessionRecord r = options.anonymise ? exports::anonymised(input) : input;
    ReportSummary summary;
    QPainter painter;
    if (!painter.begin(&device))
        throw Error(QStringLiteral("cannot start painting the report (printer or PDF not ready)"));
    Layout layout(device, painter);
    drawHeader(layout, painter, r);
    drawSnapshots(layout, painter, r, options, snapshot, summary);
    drawTable(layout, painter, r, options, summary);
    drawWoundImages(layout, painter, r, options, summary);
    if (options.followUpAsTable)
        drawFollowUpTable(layout, painter, options.followUps, summary);
    else
        for (const exports::FollowUpSeries& s : options.followUps)
            drawFollowUp(layout, painter, s, summary);
    summary.pages = layout.page();
    painter.end();
    return summary;
}

ReportSummary writeVisitReport(const exports::SessionRecord& input, const ReportOptions& options,
                               const SnapshotFunction& snapshot, const QString& pdfPath) {
    if (QFileInfo::exists(pdfPath) && !options.overwrite)
        throw Error(QStringLiteral("'%1' exists and is kept; choose another file name or allow "
                                   "replacing it (--overwrite)")
                        .arg(pdfPath));
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    ReportSummary summary;
    {
        QPdfWriter writer(&buffer);
        writer.setResolution(kDpi);
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                         QMarginsF(kMarginMm, kMarginMm, kMarginMm, kMarginMm),
                                         QPageLayout::Millimeter));
        writer.setTitle(QStringLiteral("Pedis visit report"));
        writer.setCreator(QStringLiteral("Pedis " PEDIS_VERSION));
        summary = paintVisitReport(writer, input, options, snapshot);
    }
    writeFileAtomically(pdfPath, buffer.data());
    return summary;
}

}  // namespace pedis::report
