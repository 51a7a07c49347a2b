#pragma once
// The Records page (a dock of the main window): the patient list with a search field, the
// selected patient's timeline of visits, scans and notes, and three tabs: the follow-up plot of
// a wound metric (FollowUpChart) with its values and % changes, the foot measurements over
// visits, and two visits side by side. Buttons add a patient, a visit and a note, attach the
// session open in the main window to the selected visit (with its measurements), and open a
// scan's session folder. Every figure comes from pipeline/records (series, timeline,
// compareVisits); this page only shows them. Nothing it logs names a patient.
//
//   RecordsPage page;  page.connectTo(ConnectionSettings::fromSettings(settings));
//   page.addPatient({.identifier = "MRN-1", .familyName = "Doe"});  // also the button's work
#include <QDate>
#include <QThreadPool>
#include <QWidget>
#include <functional>
#include <memory>

#include "records/FollowUp.h"
#include "records/RecordsDb.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QTabWidget;
class QTableWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace pedis::widgets {
class FollowUpChart;
}

namespace pedis::app {

class RecordsPage : public QWidget {
    Q_OBJECT
  public:
    explicit RecordsPage(QWidget* parent = nullptr);
    ~RecordsPage() override;

    /// Opens (creates, migrates) the records database; returns "" or why it cannot, which the
    /// page also shows. The previous database stays open when the new one fails.
    QString connectTo(const records::ConnectionSettings& settings);
    /// Connects to the preferences' database unless connected already; returns "" or why not.
    QString ensureConnected();
    /// Connects without blocking the GUI: the database is opened (created, migrated) on a worker
    /// thread with its own Qt SQL connection (they are per thread) while the page shows
    /// "connecting..."; once it answers, the page's connection is opened against it on this
    /// thread. Ends with connected() or connectionFailed(why and what to do), also shown.
    void connectInBackground(const records::ConnectionSettings& settings);
    /// connectInBackground() with the preferences' database, unless connected or connecting.
    void ensureConnectedInBackground();
    bool isConnecting() const { return connecting_; }
    QString statusText() const;
    records::RecordsDb* db() const { return db_.get(); }

    /// The session open in the main window ("" for none): what "Attach open session" attaches.
    void setOpenSession(const QString& folder);
    /// Called before the open session (a saved folder) is attached: saves its unsaved edits (the records keep
    /// the saved files' values, which are then those on screen: issue 20, item 1). Returns false
    /// when it was not saved (cancelled); the attach then stops.
    void setSaveBeforeAttach(std::function<bool()> save) { saveBeforeAttach_ = std::move(save); }

    // The buttons' work (the buttons ask with a dialog first). Each returns "" or the error.
    /// Adds a patient and selects it.
    QString addPatient(const records::NewPatient& patient);
    /// Adds a visit on `date` to the selected patient and selects it.
    QString addVisit(const QDate& date);
    /// A note on the selected visit, or on the patient when no visit is selected.
    QString addNote(const QString& text);
    /// Imports the open session's results (measurements.json or wound.json, in the session
    /// folder or its results/ folder) as a scan of the selected visit, after saving the
    /// session's unsaved edits (setSaveBeforeAttach).
    QString attachOpenSession(const QString& site = {});

    bool selectPatient(const QString& idOrIdentifier);
    bool selectVisit(const QString& visitId);
    QString currentPatientId() const;
    QString currentVisitId() const;
    /// Filters the patient list (identifier, family or given name, case-insensitive).
    void setSearch(const QString& text);
    /// The metric of the follow-up tab: wound_area_mm2, wound_depth_mm, wound_volume_mm3, or one
    /// of the eight foot measurements (e.g. ball_girth_mm) with `side` left or right.
    void setMetric(const QString& metric, const QString& side = {});
    /// Fills the comparison tab with visits `a` and `b` of the selected patient.
    void compare(const QString& visitA, const QString& visitB);
    /// Reloads the list and the selected patient's views from the database.
    void refresh();

    const records::Series& series() const { return series_; }
    widgets::FollowUpChart* chart() const { return chart_; }
    QListWidget* patientList() const { return patients_; }
    QTreeWidget* timelineTree() const { return timeline_; }
    QTableWidget* seriesTable() const { return seriesTable_; }
    QTableWidget* footTable() const { return footTable_; }
    QTableWidget* comparisonTable() const { return comparison_; }
    QTabWidget* tabs() const { return tabs_; }

  signals:
    void openSessionRequested(const QString& folder);
    /// For the status bar and the log: never a patient's name or identifier.
    void message(const QString& text);
    void connected();
    void connectionFailed(const QString& why);

  private:
    void showPatient(const QString& patientId);
    void fillSeries();
    void fillFootTable();
    void fillComparison();
    void updateButtons();
    QString fail(const QString& what, const QString& why);
    void askAddPatient();
    void askAddVisit();
    void askAddNote();
    void askAttach();
    void openSelectedScan();

    void finishConnect(quint64 generation, const records::ConnectionSettings& settings,
                       const QString& error);

    std::unique_ptr<records::RecordsDb> db_;
    QThreadPool connector_;          ///< the background connection attempts
    quint64 connectGeneration_ = 0;  ///< the newest attempt; older results are dropped
    bool connecting_ = false;
    records::Timeline timelineData_;
    records::Series series_;
    QString openSession_;
    std::function<bool()> saveBeforeAttach_;
    QLabel* status_ = nullptr;
    QLineEdit* search_ = nullptr;
    QListWidget* patients_ = nullptr;
    QTreeWidget* timeline_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    QComboBox* metric_ = nullptr;
    widgets::FollowUpChart* chart_ = nullptr;
    QTableWidget* seriesTable_ = nullptr;
    QTableWidget* footTable_ = nullptr;
    QComboBox* visitA_ = nullptr;
    QComboBox* visitB_ = nullptr;
    QTableWidget* comparison_ = nullptr;
    QPushButton* addPatient_ = nullptr;
    QPushButton* addVisit_ = nullptr;
    QPushButton* addNote_ = nullptr;
    QPushButton* attach_ = nullptr;
    QPushButton* openScan_ = nullptr;
};

}  // namespace pedis::app
