#pragma once
// The wound photo as a DICOM VL Photographic Image (SOP class 1.2.840.10008.5.1.4.1.1.77.1.4),
// modality XC, 8-bit RGB, explicit VR little endian, with the patient module filled from the
// session (or emptied when anonymising, with Patient Identity Removed = YES). UIDs are derived
// from the session id, so the same session gives the same file. DCMTK stays in the .cpp.
#include <QByteArray>
#include <QString>

#include "io/export/Exports.h"

namespace pedis::exports {

/// Writes `record.photo` as DICOM to `path`. Throws pedis::Error when the record has no photo,
/// the photo cannot be read, or the file cannot be written.
void writeDicomPhoto(const SessionRecord& record, const QString& path, const ExportOptions& options);

/// What a DICOM photo file holds (read back with DCMTK).
struct DicomPhotoSummary {
    QString sopClassUid, sopInstanceUid, modality, patientName, patientId, patientIdentityRemoved;
    int rows = 0, columns = 0, samplesPerPixel = 0;
    QString photometric;
    QByteArray pixels;  ///< interleaved RGB, row 0 at the top
};
/// Throws pedis::Error naming the file when DCMTK cannot read it.
DicomPhotoSummary readDicomPhoto(const QString& path);

}  // namespace pedis::exports
