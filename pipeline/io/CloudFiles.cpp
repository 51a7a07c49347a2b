#include "io/CloudFiles.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "core/Error.h"
#include "core/Limits.h"
#include "io/CloudIO.h"
#include "io/MeshIO.h"
#include "io/formats/Formats.h"

namespace pedis::io {

namespace {

// `files` syntax (issue 18): a backslash escapes ',', ';' and itself in a file name; any other
// backslash is literal. Splits at the unescaped `sep`, escapes kept.
QStringList splitUnescaped(const QString& text, QChar sep) {
    QStringList parts{QString()};
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (c == QLatin1Char('\\') && i + 1 < text.size()) {
            parts.last() += c;
            parts.last() += text[++i];
        } else if (c == sep) {
            parts << QString();
        } else {
            parts.last() += c;
        }
    }
    return parts;
}

QString unescaped(const QString& text) {
    QString out;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar n = i + 1 < text.size() ? text[i + 1] : QChar();
        if (text[i] == QLatin1Char('\\') && (n == QLatin1Char(',') || n == QLatin1Char(';') || n == QLatin1Char('\\')))
            ++i;
        out += text[i];
    }
    return out;
}

struct View {
    QString cloud, pose;  ///< pose empty: none
};

/// One "FILE[,POSE]" item. A comma in a file name: escaped (`a\,b.ply`), or unescaped when the
/// whole item names an existing file, or the part before the last comma does (`a,b.ply,pose.txt`).
View parseView(const QString& item) {
    const QStringList parts = splitUnescaped(item, QLatin1Char(','));
    if (parts.size() == 1) return {unescaped(item).trimmed(), {}};
    const QString whole = unescaped(item).trimmed();
    if (QFileInfo(whole).isFile()) return {whole, {}};
    const QString cloud = unescaped(parts.mid(0, parts.size() - 1).join(QLatin1Char(','))).trimmed();
    if (parts.size() > 2 && !QFileInfo(cloud).isFile())
        throw Error(QStringLiteral("'%1': give a view as FILE or FILE,POSE; write a comma in a file name as '\\,' "
                                   "(or give the pose with --pose FILE after its --cloud)").arg(item));
    return {cloud, unescaped(parts.last()).trimmed()};
}

}  // namespace

QString escapeViewFile(const QString& path) {
    QString out;
    for (const QChar c : path) {
        if (c == QLatin1Char('\\') || c == QLatin1Char(',') || c == QLatin1Char(';')) out += QLatin1Char('\\');
        out += c;
    }
    return out;
}

geometry::CameraClouds loadClouds(const LoadCloudsOptions& o) {
    geometry::CameraClouds out;
    bool allPosed = true;
    std::size_t total = 0;
    // The views in the files' units, posed; scaled to mm once the units are known.
    QStringList items;
    for (const QString& item : splitUnescaped(o.files, QLatin1Char(';')))
        if (!item.trimmed().isEmpty()) items << item;
    // Resource limit (issue 18 part 5), before any file is read.
    if (items.size() > limits::kMaxViews)
        throw Error(QStringLiteral("%1 cloud files given, over the limit of %2 views; merge or leave out views")
                        .arg(items.size())
                        .arg(limits::kMaxViews));
    for (const QString& item : items) {
        const View view = parseView(item);
        const QStringList parts = view.pose.isEmpty() ? QStringList{view.cloud} : QStringList{view.cloud, view.pose};
        geometry::PointCloud cloud = io::readCloud(parts[0].trimmed());
        Eigen::Vector3f centre = Eigen::Vector3f::Zero();
        if (parts.size() == 2) {
            // T_world_view, translation in the file's units (as the cloud's).
            const Eigen::Matrix4f Tf = io::readPose4x4(parts[1].trimmed()).cast<float>();
            for (auto& p : cloud.points_mm) p = Tf.topLeftCorner<3, 3>() * p + Tf.topRightCorner<3, 1>();
            for (auto& n : cloud.normals) n = Tf.topLeftCorner<3, 3>() * n;
            centre = Tf.topRightCorner<3, 1>();
        } else {
            allPosed = false;
        }
        cloud.frame = QStringLiteral("world");
        total += cloud.size();
        if (total > formats::kMaxPoints)  // issue 18 part 5
            throw Error(QStringLiteral("the clouds hold more than 50 M points (%1 after '%2'); "
                                       "downsample them first").arg(total).arg(parts[0].trimmed()));
        out.cameras.push_back(QFileInfo(parts[0].trimmed()).completeBaseName());
        out.clouds.push_back(std::move(cloud));
        out.viewpoints_mm.push_back(centre);
    }
    if (out.clouds.empty())
        throw Error(QStringLiteral("no cloud files given; name one PLY or PCD file per view"));
    // A capture of a foot holds thousands of points: a handful is a broken export, and too few
    // to tell the units from.
    constexpr std::size_t kMinPoints = 100;
    if (total < kMinPoints)
        throw Error(QStringLiteral("the clouds (%1 files) hold only %2 finite points in all; a foot scan "
                                   "has thousands: check that the files are complete")
                        .arg(out.clouds.size())
                        .arg(total));
    std::vector<const std::vector<Eigen::Vector3f>*> sets;
    for (const auto& c : out.clouds) sets.push_back(&c.points_mm);
    const InputUnits units = resolveUnits(o.units, o.units == QLatin1String("auto") ? robustExtent(sets) : 0.0,
                                          QStringLiteral("the clouds (%1 files)").arg(out.clouds.size()));
    if (units.toMm != 1.0) {
        const float s = float(units.toMm);
        for (auto& c : out.clouds)
            for (auto& p : c.points_mm) p *= s;
        for (auto& v : out.viewpoints_mm) v *= s;
    }
    out.inputUnits = units.units;
    out.unitsInferred = units.inferred;
    // Without a pose for every view the view centres are unknown: the registration then orients
    // normals away from the foot's centre instead of towards the cameras.
    if (!allPosed) out.viewpoints_mm.clear();
    return out;
}

QString LoadCloudsStage::title() const { return QCoreApplication::translate("Stages", "Load point clouds"); }

QString LoadCloudsStage::validate() const {
    if (options_.files.trimmed().isEmpty())
        return QCoreApplication::translate("Stages", "choose the cloud files (PLY or PCD), one per view");
    return {};
}

std::shared_ptr<const geometry::CameraClouds> LoadCloudsStage::compute(core::StageContext& ctx) const {
    auto out = std::make_shared<geometry::CameraClouds>(loadClouds(options_));
    ctx.report(1.0, out->summary());  // says the units chosen (issue 19 part 1)
    return out;
}

}  // namespace pedis::io
