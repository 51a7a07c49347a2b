// pedis-cli commands of the wound review (ulcer document).
#include "CliCommands.h"
#include "OutputFolder.h"

// --- wound segmentation and tissue (segmentation) ---
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QTextStream>

#include "core/Error.h"
#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundSegmentation.h"
#include "segmentation/wound/WoundTissue.h"
// --- end wound segmentation and tissue ---

namespace pedis::cli {

// --- wound segmentation and tissue (segmentation): `pedis-cli wound train|eval|segment` ---
namespace {

void parseWoundArgs(QCommandLineParser& p, const QString& name, const QStringList& args) {
    QStringList full = args;
    full.prepend(QStringLiteral("pedis-cli wound ") + name);
    if (!p.parse(full))
        throw UsageError_{QStringLiteral("wound %1: %2 (see 'pedis-cli wound --help')").arg(name, p.errorText())};
}

int intOption(const QCommandLineParser& p, const QString& key, const QString& cmd, int lo, int hi) {
    bool ok = false;
    const int v = p.value(key).toInt(&ok);
    if (!ok || v < lo || v > hi)
        throw UsageError_{QStringLiteral("wound %1: --%2 must be a whole number in %3-%4").arg(cmd, key).arg(lo).arg(hi)};
    return v;
}

segmentation::SegmentOptions segmentOptionsFrom(const QCommandLineParser& p, const QString& cmd) {
    segmentation::SegmentOptions o;
    QVariantMap values;
    for (const QString& a : p.values("set")) {
        const int eq = int(a.indexOf('='));
        if (eq <= 0) throw UsageError_{QStringLiteral("wound %1: --set '%2' must look like key=value").arg(cmd, a)};
        values.insert(a.left(eq), a.mid(eq + 1));
    }
    if (p.isSet("method")) values.insert("method", p.value("method"));
    if (p.isSet("knowledge")) values.insert("knowledge_file", p.value("knowledge"));
    if (p.isSet("net")) values.insert("net_file", p.value("net"));
    if (const QString err = core::applyVariantMap(o, values); !err.isEmpty())
        throw UsageError_{QStringLiteral("wound %1: %2").arg(cmd, err)};
    if (const QString err = o.validate(); !err.isEmpty())
        throw UsageError_{QStringLiteral("wound %1: %2").arg(cmd, err)};
    return o;
}

// The knowledge file when the method uses it (method net needs only its network file).
std::shared_ptr<const segmentation::WoundKnowledge> knowledgeFor(const segmentation::SegmentOptions& o) {
    if (!segmentation::methodUsesKnowledge(o.method)) return std::make_shared<const segmentation::WoundKnowledge>();
    return segmentation::loadWoundKnowledgeCached(segmentation::resolveKnowledgePath(o.knowledgeFile));
}

int woundTrain(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"images", "Folder of labelled photos.", "dir"});
    p.addOption({"masks", "Folder of 0/255 masks with the photos' base names.", "dir"});
    p.addOption({"out", "Knowledge file to write (JSON).", "file"});
    p.addOption({"first", "Index of the first pair (name order).", "n", "0"});
    p.addOption({"count", "Number of pairs (-1 = all).", "n", "-1"});
    p.addOption({"bits", "Colour bins per channel: 2^bits.", "n", "5"});
    p.addOption({"trees", "Forest size.", "n", "40"});
    p.addOption({"depth", "Forest depth.", "n", "14"});
    p.addOption({"samples", "Forest: pixels per class and photo.", "n", "400"});
    p.addOption({"seed", "Sampling seed (deterministic).", "n", "1"});
    p.addOption({"no-forest", "Learn the colour knowledge only."});
    p.addOption({"attribution", "Data set, licence and citation stored in the file.", "text"});
    parseWoundArgs(p, "train", args);
    if (!p.isSet("images") || !p.isSet("masks") || !p.isSet("out"))
        throw UsageError_{QStringLiteral("wound train: give --images DIR --masks DIR --out FILE")};
    checkOutputFile(p.value("out"));  // before the training (issue 18)
    QStringList images, masks;
    segmentation::pairImagesAndMasks(p.value("images"), p.value("masks"), &images, &masks,
                                    intOption(p, "first", "train", 0, 1 << 30),
                                    intOption(p, "count", "train", -1, 1 << 30));
    segmentation::TrainOptions o;
    o.bitsPerChannel = intOption(p, "bits", "train", 3, 8);
    o.trees = intOption(p, "trees", "train", 1, 1000);
    o.maxDepth = intOption(p, "depth", "train", 1, 30);
    o.samplesPerClass = intOption(p, "samples", "train", 10, 100000);
    o.seed = std::uint64_t(intOption(p, "seed", "train", 0, 1 << 30));
    o.trainForest = !p.isSet("no-forest");
    o.attribution = p.value("attribution");
    QElapsedTimer timer;
    timer.start();
    core::CallbackProgress progress([](double f, const QString& m) {
        QTextStream(stderr) << QStringLiteral("\r%1 % %2").arg(int(f * 100), 3).arg(m, -50) << Qt::flush;
    });
    const segmentation::WoundKnowledge k = segmentation::trainWoundKnowledge(images, masks, o, progress);
    segmentation::saveWoundKnowledge(k, p.value("out"));
    {
        QTextStream err(stderr);
        err << Qt::endl;
    }
    printLine(QStringLiteral("wound knowledge from %1 photos (%2 .. %3) written to %4 in %5 s")
                  .arg(k.training.images).arg(k.training.firstImage, k.training.lastImage, p.value("out"))
                  .arg(timer.elapsed() / 1000.0, 0, 'f', 1));
    return Success;
}

int woundEval(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"images", "Folder of photos.", "dir"});
    p.addOption({"masks", "Folder of reference 0/255 masks.", "dir"});
    p.addOption({"first", "Index of the first pair (name order).", "n", "0"});
    p.addOption({"count", "Number of pairs (-1 = all).", "n", "-1"});
    p.addOption({"method", "net (default), forest, knowledge, gradient or combined.", "m"});
    p.addOption({"knowledge", "Knowledge file (default: the shipped one).", "file"});
    p.addOption({"net", "Method net: ONNX network (default: the shipped one).", "file"});
    p.addOption({"set", "Segmentation option, e.g. theta=0.6.", "key=value"});
    p.addOption({"names", "Evaluate exactly the photos named in FILE, one a line (e.g. "
                 "tools/wound/fuseg_report_split.txt); not with --first/--count.", "file"});
    p.addOption({"fp-min-area-percent", "Photos without wound: a prediction larger than this share "
                 "of the photo is a false positive.", "percent", "0"});
    p.addOption({"json", "Print JSON."});
    parseWoundArgs(p, "eval", args);
    if (!p.isSet("images") || !p.isSet("masks"))
        throw UsageError_{QStringLiteral("wound eval: give --images DIR --masks DIR")};
    if (p.isSet("names") && (p.isSet("first") || p.isSet("count")))
        throw UsageError_{QStringLiteral("wound eval: give either --names FILE or --first/--count")};
    const segmentation::SegmentOptions o = segmentOptionsFrom(p, "eval");
    QStringList images, masks;
    segmentation::pairImagesAndMasks(p.value("images"), p.value("masks"), &images, &masks,
                                    intOption(p, "first", "eval", 0, 1 << 30),
                                    intOption(p, "count", "eval", -1, 1 << 30));
    if (p.isSet("names"))
        segmentation::selectPairsByName(&images, &masks, segmentation::readNameList(p.value("names")),
                                        p.value("names"));
    const auto k = knowledgeFor(o);
    segmentation::EvaluationSummary s;
    bool ok = false;
    s.falsePositiveMinPercent = p.value("fp-min-area-percent").toDouble(&ok);
    if (!ok || s.falsePositiveMinPercent < 0 || s.falsePositiveMinPercent > 100)
        throw UsageError_{QStringLiteral("wound eval: --fp-min-area-percent must be a number in 0-100")};
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < images.size(); ++i) {
        const io::GrayImage pred = segmentation::segmentWound(io::readRgbImage(images[i]), *k, o);
        s.add(segmentation::compareMasks(pred, io::readGrayImage(masks[i])));
    }
    s.finish();
    s.secondsPerImage = timer.elapsed() / 1000.0 / images.size();
    // Issue #21: small wounds (reference under 1 % of the photo) and photos without wound; null
    // when the set has none.
    const auto orNull = [](int n, double v) { return n ? QJsonValue(v) : QJsonValue(); };
    const QJsonObject j{{"dice_mean", s.diceMean}, {"dice_pooled", s.dicePooled}, {"iou_mean", s.iouMean},
                        {"precision", s.precision}, {"recall", s.recall}, {"images", s.images},
                        {"small_images", s.smallImages},
                        {"small_below_percent", s.smallBelowPercent},
                        {"small_dice_mean", orNull(s.smallImages, s.smallDiceMean)},
                        {"small_dice_pooled", orNull(s.smallImages, s.smallDicePooled)},
                        {"empty_images", s.emptyImages},
                        {"empty_false_positive_rate", orNull(s.emptyImages, s.emptyFalsePositiveRate)},
                        {"empty_mean_predicted_percent", orNull(s.emptyImages, s.emptyMeanPredictedPercent)},
                        {"fp_min_area_percent", s.falsePositiveMinPercent},
                        {"method", o.method}, {"seconds_per_image", s.secondsPerImage}};
    if (p.isSet("json")) printLine(QString::fromUtf8(QJsonDocument(j).toJson(QJsonDocument::Compact)));
    else
        printLine(QStringLiteral("%1 on %2 photos: dice_mean %3, dice_pooled %4, iou_mean %5, precision %6, recall %7; "
                                 "small wounds (%8 photos): dice_mean %9, dice_pooled %10; "
                                 "no wound (%11 photos): false-positive rate %12, mean predicted area %13 %")
                      .arg(o.method).arg(s.images).arg(s.diceMean, 0, 'f', 3).arg(s.dicePooled, 0, 'f', 3)
                      .arg(s.iouMean, 0, 'f', 3).arg(s.precision, 0, 'f', 3).arg(s.recall, 0, 'f', 3)
                      .arg(s.smallImages).arg(s.smallDiceMean, 0, 'f', 3).arg(s.smallDicePooled, 0, 'f', 3)
                      .arg(s.emptyImages).arg(s.emptyFalsePositiveRate, 0, 'f', 3)
                      .arg(s.emptyMeanPredictedPercent, 0, 'f', 3));
    return Success;
}

int woundSegment(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("image", "Wound photo (PNG or JPEG).");
    p.addOption({"out", "Mask PNG to write (255 inside the wound).", "mask"});
    p.addOption({"tissue", "Also write the tissue label PNG (0 outside, 1-4).", "png"});
    p.addOption({"method", "net (default), forest, knowledge, gradient or combined.", "m"});
    p.addOption({"knowledge", "Knowledge file (default: the shipped one).", "file"});
    p.addOption({"net", "Method net: ONNX network (default: the shipped one).", "file"});
    p.addOption({"set", "Segmentation option, e.g. theta=0.6.", "key=value"});
    p.addOption({"exudate", "Exudate score 1-3 entered by the clinician (0 = not assessed).", "n", "0"});
    p.addOption({"json", "Print JSON."});
    parseWoundArgs(p, "segment", args);
    if (p.positionalArguments().size() != 1 || !p.isSet("out"))
        throw UsageError_{QStringLiteral("wound segment: give IMAGE --out MASK.png")};
    checkOutputFile(p.value("out"));  // before any work (issue 18)
    if (p.isSet("tissue")) checkOutputFile(p.value("tissue"), QStringLiteral("--tissue"));
    const segmentation::SegmentOptions o = segmentOptionsFrom(p, "segment");
    const auto k = knowledgeFor(o);
    const io::RgbImage photo = io::readRgbImage(p.positionalArguments().first());
    const io::GrayImage mask = segmentation::segmentWound(photo, *k, o);
    io::writePng(p.value("out"), mask);
    segmentation::TissueOptions to;
    to.exudateScore = intOption(p, "exudate", "segment", 0, 3);
    const segmentation::TissueResult t = segmentation::classifyTissue(photo, mask, to);
    if (p.isSet("tissue")) io::writePng(p.value("tissue"), t.labels);
    const QJsonObject j{{"method", o.method}, {"wound_pixels", double(t.woundPixels)},
                        {"tissue", QJsonObject{{"granulation", t.granulation}, {"slough", t.slough},
                                               {"necrosis", t.necrosis}, {"other", t.other}}},
                        {"tissue_unmatched", t.unmatched}, {"wbp_tissue", t.wbp},
                        {"exudate_score", to.exudateScore}};
    if (p.isSet("json")) printLine(QString::fromUtf8(QJsonDocument(j).toJson(QJsonDocument::Compact)));
    else
        printLine(QStringLiteral("%1: %2 wound pixels; granulation %3 %, slough %4 %, necrosis %5 %, other %6 %; WBP %7")
                      .arg(p.value("out")).arg(t.woundPixels).arg(100 * t.granulation, 0, 'f', 1)
                      .arg(100 * t.slough, 0, 'f', 1).arg(100 * t.necrosis, 0, 'f', 1)
                      .arg(100 * t.other, 0, 'f', 1).arg(t.wbp.isEmpty() ? QStringLiteral("-") : t.wbp));
    return Success;
}

int cmdWoundSegmentation(const QStringList& args) {
    if (args.isEmpty())
        throw UsageError_{QStringLiteral("wound: give a subcommand: train, eval or segment")};
    const QString sub = args.first();
    if (sub == "train") return woundTrain(args.mid(1));
    if (sub == "eval") return woundEval(args.mid(1));
    if (sub == "segment") return woundSegment(args.mid(1));
    throw UsageError_{QStringLiteral("wound: unknown subcommand '%1'; choose train, eval or segment").arg(sub)};
}

}  // namespace
// --- end wound segmentation and tissue ---

QList<Command> woundReconstructionCommands();  // WoundReconstructionCommands.cpp: calibrate, measure-wound

QList<Command> woundCommands() {
    return woundReconstructionCommands() + QList<Command>{
        {"wound", "2D wound segmentation and tissue: learn the knowledge, evaluate, segment a photo.",
         "train --images DIR --masks DIR --out FILE [--first N] [--count N] [--no-forest] | "
         "eval --images DIR --masks DIR [--first N --count N | --names FILE] [--method M] "
         "[--knowledge FILE] [--net FILE.onnx] [--fp-min-area-percent P] [--json] | "
         "segment IMAGE --out MASK.png [--tissue LABELS.png] [--method M] [--exudate 1-3] [--json]",
         cmdWoundSegmentation},
    };
}

}  // namespace pedis::cli
