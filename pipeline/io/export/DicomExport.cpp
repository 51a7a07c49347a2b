#include "io/export/DicomExport.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>

#include <QDate>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/Images.h"

namespace pedis::exports {
namespace {

constexpr const char* kVlPhotographicImageStorage = "1.2.840.10008.5.1.4.1.1.77.1.4";

void put(DcmDataset& ds, const DcmTagKey& tag, const QString& value) {
    const OFCondition c = ds.putAndInsertString(tag, value.toUtf8().constData());
    if (c.bad())
        throw Error(QStringLiteral("DICOM export: cannot set %1: %2")
                        .arg(QString::fromLatin1(DcmTag(tag).getTagName()), QString::fromLatin1(c.text())));
}

/// "Family^Given" from "Given Family" unless it already has carets (DICOM PN).
QString personName(const QString& name) {
    if (name.contains(QLatin1Char('^')) || name.isEmpty()) return name;
    const int space = int(name.lastIndexOf(QLatin1Char(' ')));
    return space < 0 ? name : name.mid(space + 1) + QLatin1Char('^') + name.left(space);
}

QString dicomDate(const QString& isoDate) {
    const QDate d = QDate::fromString(isoDate, Qt::ISODate);
    return d.isValid() ? d.toString(QStringLiteral("yyyyMMdd")) : QString();
}

}  // namespace

void writeDicomPhoto(const SessionRecord& record, const QString& path, const ExportOptions& options) {
    if (record.photo.isEmpty())
        throw Error(QStringLiteral("DICOM export: session '%1' has no wound photo; DICOM photos are "
                                   "exported from wound sessions")
                        .arg(record.folder));
    if (QFileInfo::exists(path) && !options.overwrite)
        throw Error(QStringLiteral("'%1' exists and is kept; choose another file name or allow "
                                   "replacing it (--overwrite)")
                        .arg(path));
    const SessionRecord r = options.anonymise ? anonymised(record) : record;
    const io::RgbImage photo = io::readRgbImage(record.photo);
    // UIDs from the session id: the same session gives the same study, series and instance.
    const QString seed = (r.anonymisedRecord ? QStringLiteral("anonymous:") : QString()) +
                         record.sessionId + QLatin1Char('/') + QFileInfo(record.photo).fileName();

    DcmFileFormat file;
    DcmDataset& ds = *file.getDataset();
    put(ds, DCM_SpecificCharacterSet, QStringLiteral("ISO_IR 192"));  // UTF-8 names
    put(ds, DCM_SOPClassUID, QString::fromLatin1(kVlPhotographicImageStorage));
    put(ds, DCM_SOPInstanceUID, uidFromSeed(seed + QStringLiteral("/instance")));
    // Patient module (type 2: present, empty when unknown or anonymised).
    put(ds, DCM_PatientName, personName(r.patient.name));
    put(ds, DCM_PatientID, r.patient.patientId);
    put(ds, DCM_PatientBirthDate, dicomDate(r.patient.birthDate));
    put(ds, DCM_PatientSex, QStringList{"M", "F", "O"}.contains(r.patient.sex) ? r.patient.sex : QString());
    if (r.anonymisedRecord) {
        put(ds, DCM_PatientIdentityRemoved, QStringLiteral("YES"));
        put(ds, DCM_DeidentificationMethod, QStringLiteral("Pedis: names and identifiers removed"));
    }
    // General Study.
    put(ds, DCM_StudyInstanceUID, uidFromSeed(seed + QStringLiteral("/study")));
    put(ds, DCM_StudyDate, dicomDate(r.patient.visitDate));
    put(ds, DCM_StudyTime, QString());
    put(ds, DCM_ReferringPhysicianName, QString());
    put(ds, DCM_StudyID, QString());
    put(ds, DCM_AccessionNumber, QString());
    put(ds, DCM_StudyDescription, QStringLiteral("Wound assessment"));
    // General Series (XC: external-camera photography).
    put(ds, DCM_Modality, QStringLiteral("XC"));
    put(ds, DCM_SeriesInstanceUID, uidFromSeed(seed + QStringLiteral("/series")));
    put(ds, DCM_SeriesNumber, QStringLiteral("1"));
    put(ds, DCM_Laterality, QString());  // type 2C: which side is not recorded yet
    put(ds, DCM_SeriesDescription, QStringLiteral("Wound photo"));
    // General Equipment.
    put(ds, DCM_Manufacturer, QStringLiteral("Pedis"));
    put(ds, DCM_SoftwareVersions, QStringLiteral(PEDIS_VERSION));
    // General Image, VL Image, Acquisition Context.
    put(ds, DCM_InstanceNumber, QStringLiteral("1"));
    put(ds, DCM_PatientOrientation, QString());
    put(ds, DCM_ImageType, QStringLiteral("ORIGINAL\\PRIMARY"));
    const QString suffix = QFileInfo(record.photo).suffix().toLower();
    const bool jpeg = suffix == QLatin1String("jpg") || suffix == QLatin1String("jpeg");
    put(ds, DCM_LossyImageCompression, jpeg ? QStringLiteral("01") : QStringLiteral("00"));
    if (jpeg) put(ds, DCM_LossyImageCompressionMethod, QStringLiteral("ISO_10918_1"));
    ds.insertEmptyElement(DCM_AcquisitionContextSequence);
    // Image Pixel: 8-bit RGB, interleaved.
    ds.putAndInsertUint16(DCM_SamplesPerPixel, 3);
    put(ds, DCM_PhotometricInterpretation, QStringLiteral("RGB"));
    ds.putAndInsertUint16(DCM_PlanarConfiguration, 0);
    ds.putAndInsertUint16(DCM_Rows, Uint16(photo.height));
    ds.putAndInsertUint16(DCM_Columns, Uint16(photo.width));
    ds.putAndInsertUint16(DCM_BitsAllocated, 8);
    ds.putAndInsertUint16(DCM_BitsStored, 8);
    ds.putAndInsertUint16(DCM_HighBit, 7);
    ds.putAndInsertUint16(DCM_PixelRepresentation, 0);
    if (photo.width > 65535 || photo.height > 65535)
        throw Error(QStringLiteral("DICOM export: the photo is %1 x %2 px; DICOM allows 65535 at most")
                        .arg(photo.width).arg(photo.height));
    const OFCondition px = ds.putAndInsertUint8Array(DCM_PixelData, photo.pixels.data(),
                                                     static_cast<unsigned long>(photo.pixels.size()));
    if (px.bad()) throw Error(QStringLiteral("DICOM export: pixel data: ") + QString::fromLatin1(px.text()));

    // DCMTK writes a file; write it beside the target and move it in atomically.
    QTemporaryDir tmp(QFileInfo(path).absolutePath() + QStringLiteral("/.pedis-dicom-XXXXXX"));
    if (!tmp.isValid())
        throw Error(QStringLiteral("cannot write in '%1'; check that the folder exists and that you "
                                   "may write there")
                        .arg(QFileInfo(path).absolutePath()));
    const QString part = tmp.filePath(QStringLiteral("photo.dcm"));
    const OFCondition saved = file.saveFile(QFile::encodeName(part).constData(), EXS_LittleEndianExplicit);
    if (saved.bad())
        throw Error(QStringLiteral("DICOM export: cannot write '%1': %2").arg(path, QString::fromLatin1(saved.text())));
    writeFileAtomically(path, readWholeFile(part));
}

DicomPhotoSummary readDicomPhoto(const QString& path) {
    DcmFileFormat file;
    const OFCondition c = file.loadFile(QFile::encodeName(path).constData());
    if (c.bad())
        throw Error(QStringLiteral("'%1' is not a readable DICOM file: %2").arg(path, QString::fromLatin1(c.text())));
    DcmDataset& ds = *file.getDataset();
    const auto text = [&](const DcmTagKey& tag) {
        OFString v;
        ds.findAndGetOFStringArray(tag, v);
        return QString::fromUtf8(v.c_str());
    };
    const auto number = [&](const DcmTagKey& tag) {
        Uint16 v = 0;
        ds.findAndGetUint16(tag, v);
        return int(v);
    };
    DicomPhotoSummary s;
    s.sopClassUid = text(DCM_SOPClassUID);
    s.sopInstanceUid = text(DCM_SOPInstanceUID);
    s.modality = text(DCM_Modality);
    s.patientName = text(DCM_PatientName);
    s.patientId = text(DCM_PatientID);
    s.patientIdentityRemoved = text(DCM_PatientIdentityRemoved);
    s.rows = number(DCM_Rows);
    s.columns = number(DCM_Columns);
    s.samplesPerPixel = number(DCM_SamplesPerPixel);
    s.photometric = text(DCM_PhotometricInterpretation);
    const Uint8* pixels = nullptr;
    unsigned long count = 0;
    if (ds.findAndGetUint8Array(DCM_PixelData, pixels, &count).good() && pixels)
        s.pixels = QByteArray(reinterpret_cast<const char*>(pixels), qsizetype(count));
    return s;
}

}  // namespace pedis::exports
