#include "RecordsPage.h"

#include <QComboBox>
#include <QDateEdit>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <map>

#include "FollowUpChart.h"
#include "core/Error.h"
#include "core/SessionFiles.h"
#include "measurement/MeasurementDefinitions.h"
#include "records/SessionImport.h"

namespace pedis::app {

namespace {
constexpr int kIdRole = Qt::UserRole;
constexpr int kFolderRole = Qt::UserRole + 1;

QString number(const std::optional<double>& v, int decimals = 2) {
    return v ? QString::number(*v, 'f', decimals) : QStringLiteral("–");
}

QTableWidget* makeTable(QWidget* parent, const QString& name) {
    auto* t = new QTableWidget(parent);
    t->setObjectName(name);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->verticalHeader()->hide();
    t->horizontalHeader()->setStretchLastSection(true);
    return t;
}

/// Decimals of `metric`'s values in display units (cm2, cm3, mm): the measurement panels' and the
/// report's (MeasurementDefinition::decimals), so that a value reads the same everywhere.
int displayDecimals(const QString& metric) {
    if (const auto d = measurement::findMeasurementDefinition(records::resultsKey(metric)))
        return d->decimals;
    return metric.endsWith("_mm2") || metric.endsWith("_mm3") ? 2 : 1;  // cm2, cm3; mm
}

void setRow(QTableWidget* t, int row, const QStringList& cells) {
    for (int c = 0; c < cells.size(); ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        t->setItem(row, c, item);
    }
}
}  // namespace

RecordsPage::RecordsPage(QWidget* parent) : QWidget(parent) {
    setObjectName("recordsPage");
    status_ = new QLabel(this);
    status_->setObjectName("recordsStatus");
    status_->setWordWrap(true);

    search_ = new QLineEdit(this);
    search_->setObjectName("patientSearch");
    search_->setPlaceholderText(tr("Search patients"));
    search_->setClearButtonEnabled(true);
    patients_ = new QListWidget(this);
    patients_->setObjectName("patientList");
    addPatient_ = new QPushButton(tr("Add patient..."), this);
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(search_);
    leftLayout->addWidget(patients_, 1);
    leftLayout->addWidget(addPatient_);

    timeline_ = new QTreeWidget(this);
    timeline_->setObjectName("timeline");
    timeline_->setHeaderLabels({tr("Visit, scan or note"), tr("Details")});
    addVisit_ = new QPushButton(tr("Add visit..."), this);
    addNote_ = new QPushButton(tr("Add note..."), this);
    attach_ = new QPushButton(tr("Attach open session"), this);
    attach_->setToolTip(
        tr("Records the session open in the main window, with its measurements, "
           "as a scan of the selected visit."));
    openScan_ = new QPushButton(tr("Open scan's session"), this);
    auto* middle = new QWidget(this);
    auto* middleLayout = new QVBoxLayout(middle);
    middleLayout->setContentsMargins(0, 0, 0, 0);
    middleLayout->addWidget(timeline_, 1);
    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {addVisit_, addNote_, attach_, openScan_}) buttons->addWidget(b);
    middleLayout->addLayout(buttons);

    // Follow-up of one wound metric.
    metric_ = new QComboBox(this);
    metric_->setObjectName("metric");
    metric_->addItem(tr("Wound area"), "wound_area_mm2");
    metric_->addItem(tr("Wound depth"), "wound_depth_mm");
    metric_->addItem(tr("Wound volume"), "wound_volume_mm3");
    // The eight foot measurements of each side ("metric|side").
    metric_->insertSeparator(metric_->count());
    for (const QString side : {QStringLiteral("left"), QStringLiteral("right")})
        for (const char* m : {"foot_length_mm", "foot_width_mm", "ball_girth_mm", "instep_girth_mm",
                              "short_heel_girth_mm", "metatarsus_height_mm", "tarsus_height_mm",
                              "talus_height_mm"}) {
            const QString name = QString::fromLatin1(m).section('_', 0, -2).replace('_', ' ');
            metric_->addItem(
                side == "left" ? tr("Left foot: %1").arg(name) : tr("Right foot: %1").arg(name),
                QString::fromLatin1(m) + '|' + side);
        }
    chart_ = new widgets::FollowUpChart(this);
    chart_->setObjectName("followUpChart");
    seriesTable_ = makeTable(this, "seriesTable");
    // Every header readable in every language ("From previous [%]" was cut to "rom previous [%").
    seriesTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    auto* followUp = new QWidget(this);
    auto* followLayout = new QVBoxLayout(followUp);
    followLayout->addWidget(metric_);
    followLayout->addWidget(chart_, 3);
    followLayout->addWidget(seriesTable_, 2);

    footTable_ = makeTable(this, "footTable");

    visitA_ = new QComboBox(this);
    visitA_->setObjectName("visitA");
    visitB_ = new QComboBox(this);
    visitB_->setObjectName("visitB");
    comparison_ = makeTable(this, "comparisonTable");
    auto* compareTab = new QWidget(this);
    auto* compareLayout = new QVBoxLayout(compareTab);
    auto* pick = new QHBoxLayout;
    pick->addWidget(new QLabel(tr("Visit A"), this));
    pick->addWidget(visitA_, 1);
    pick->addWidget(new QLabel(tr("Visit B"), this));
    pick->addWidget(visitB_, 1);
    compareLayout->addLayout(pick);
    compareLayout->addWidget(comparison_, 1);

    tabs_ = new QTabWidget(this);
    tabs_->setObjectName("recordsTabs");
    tabs_->addTab(followUp, tr("Follow-up"));
    tabs_->addTab(footTable_, tr("Foot measurements"));
    tabs_->addTab(compareTab, tr("Compare visits"));

    auto* splitter = new QSplitter(Qt::Vertical, this);
    auto* top = new QSplitter(Qt::Horizontal, splitter);
    top->addWidget(left);
    top->addWidget(middle);
    top->setStretchFactor(1, 2);
    splitter->addWidget(top);
    splitter->addWidget(tabs_);
    splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(status_);
    layout->addWidget(splitter, 1);

    connect(search_, &QLineEdit::textChanged, this, &RecordsPage::setSearch);
    connect(patients_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        showPatient(item ? item->data(kIdRole).toString() : QString());
    });
    connect(timeline_, &QTreeWidget::currentItemChanged, this, [this] { updateButtons(); });
    connect(timeline_, &QTreeWidget::itemDoubleClicked, this, [this] { openSelectedScan(); });
    connect(metric_, &QComboBox::currentIndexChanged, this, [this] { fillSeries(); });
    connect(visitA_, &QComboBox::currentIndexChanged, this, [this] { fillComparison(); });
    connect(visitB_, &QComboBox::currentIndexChanged, this, [this] { fillComparison(); });
    connect(addPatient_, &QPushButton::clicked, this, &RecordsPage::askAddPatient);
    connect(addVisit_, &QPushButton::clicked, this, &RecordsPage::askAddVisit);
    connect(addNote_, &QPushButton::clicked, this, &RecordsPage::askAddNote);
    connect(attach_, &QPushButton::clicked, this, &RecordsPage::askAttach);
    connect(openScan_, &QPushButton::clicked, this, &RecordsPage::openSelectedScan);
    status_->setText(tr("Records: not connected."));
    updateButtons();
}

RecordsPage::~RecordsPage() {
    ++connectGeneration_;
    connector_.waitForDone();  // an attempt in flight ends within its connect timeout
}

QString RecordsPage::statusText() const {
    return status_->text();
}

void RecordsPage::connectInBackground(const records::ConnectionSettings& settings) {
    const quint64 generation = ++connectGeneration_;
    connecting_ = true;
    status_->setText(tr("Records: connecting to %1...").arg(settings.describe()));
    connector_.start([this, generation, settings] {
        QString error;
        try {
            records::RecordsDb probe(settings);  // this thread's own connection, closed here
        } catch (const Error& e) {
            error = e.message();
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            this,
            [this, generation, settings, error] { finishConnect(generation, settings, error); },
            Qt::QueuedConnection);
    });
}

void RecordsPage::ensureConnectedInBackground() {
    if (db_ || connecting_) return;
    try {
        QSettings settings;
        connectInBackground(records::ConnectionSettings::fromSettings(settings));
    } catch (const Error& e) {
        status_->setText(tr("Records: cannot connect: %1").arg(e.message()));
        emit connectionFailed(e.message());
    }
}

void RecordsPage::finishConnect(quint64 generation, const records::ConnectionSettings& settings,
                                const QString& error) {
    if (generation != connectGeneration_) return;  // a newer attempt, or the page is closing
    connecting_ = false;
    const QString why = error.isEmpty() ? connectTo(settings) : error;
    if (why.isEmpty()) {
        emit connected();
        return;
    }
    status_->setText(tr("Records: cannot connect: %1").arg(why));
    emit message(tr("Records: %1").arg(why));
    emit connectionFailed(why);
}

QString RecordsPage::connectTo(const records::ConnectionSettings& settings) {
    ++connectGeneration_;  // a background attempt still running is superseded
    connecting_ = false;
    try {
        auto db = std::make_unique<records::RecordsDb>(settings);
        db_ = std::move(db);
    } catch (const Error& e) {
        status_->setText(tr("Records: cannot connect: %1").arg(e.message()));
        return e.message();
    }
    status_->setText(tr("Records: %1").arg(db_->settings().describe()));
    emit message(tr("Records database: %1").arg(db_->settings().describe()));
    refresh();
    return {};
}

QString RecordsPage::ensureConnected() {
    if (db_) return {};
    try {
        QSettings settings;
        return connectTo(records::ConnectionSettings::fromSettings(settings));
    } catch (const Error& e) {
        status_->setText(tr("Records: cannot connect: %1").arg(e.message()));
        return e.message();
    }
}

void RecordsPage::setOpenSession(const QString& folder) {
    openSession_ = folder;
    updateButtons();
}

QString RecordsPage::fail(const QString& what, const QString& why) {
    const QString text = tr("%1: %2").arg(what, why);
    status_->setText(text);
    return why;
}

QString RecordsPage::addPatient(const records::NewPatient& patient) {
    if (!db_)
        return fail(tr("Add patient"),
                    tr("connect to a records database first (Settings > Preferences)"));
    if (patient.identifier.trimmed().isEmpty() || patient.familyName.trimmed().isEmpty())
        return fail(tr("Add patient"), tr("give the patient's identifier and family name"));
    try {
        const records::Patient p = db_->addPatient(patient);
        search_->clear();
        refresh();
        selectPatient(p.id);
    } catch (const Error& e) {
        return fail(tr("Add patient"), e.message());
    }
    emit message(tr("Patient added."));
    return {};
}

QString RecordsPage::addVisit(const QDate& date) {
    if (!db_ || currentPatientId().isEmpty())
        return fail(tr("Add visit"), tr("select a patient first"));
    if (!date.isValid()) return fail(tr("Add visit"), tr("choose the visit's date"));
    try {
        const records::Visit v = db_->addVisit(currentPatientId(), date);
        showPatient(currentPatientId());
        selectVisit(v.id);
        emit message(tr("Visit %1 added.").arg(v.number));
    } catch (const Error& e) {
        return fail(tr("Add visit"), e.message());
    }
    return {};
}

QString RecordsPage::addNote(const QString& text) {
    if (!db_ || currentPatientId().isEmpty())
        return fail(tr("Add note"), tr("select a patient first"));
    if (text.trimmed().isEmpty()) return fail(tr("Add note"), tr("the note is empty"));
    try {
        const QString visit = currentVisitId();
        db_->addNote(currentPatientId(), visit, text.trimmed());
        showPatient(currentPatientId());
        if (!visit.isEmpty()) selectVisit(visit);
    } catch (const Error& e) {
        return fail(tr("Add note"), e.message());
    }
    emit message(tr("Note added."));
    return {};
}

QString RecordsPage::attachOpenSession(const QString& site) {
    if (openSession_.isEmpty())
        return fail(tr("Attach session"), tr("open or save a session first"));
    const QString visit = currentVisitId();
    if (!db_ || visit.isEmpty())
        return fail(tr("Attach session"), tr("select the visit the session belongs to"));
    // What is on screen is what the records keep: unsaved edits are saved first (in place).
    if (saveBeforeAttach_ && !saveBeforeAttach_())
        return fail(tr("Attach session"),
                    tr("the session was not saved; save it to attach the values on screen"));
    if (!core::files::holdsResults(core::files::resultsFolderOf(openSession_)))
        return fail(tr("Attach session"),
                    tr("the session has no measurements yet: run its pipeline (Pipeline > Run) "
                       "and save the session, then attach it"));
    try {
        // Results written by `pedis-cli run --out SESSION/results` or saved into the session
        // (readSessionResults takes the session's results folder).
        db_->addScan(visit, records::readSessionResults(openSession_, QString(), site));
        showPatient(currentPatientId());
        selectVisit(visit);
    } catch (const Error& e) {
        return fail(tr("Attach session"), e.message());
    }
    status_->setText(tr("Session attached to the visit."));  // no failure of before stays
    emit message(status_->text());
    return {};
}

bool RecordsPage::selectPatient(const QString& idOrIdentifier) {
    if (!db_) return false;
    const auto p = db_->findPatient(idOrIdentifier);
    if (!p) return false;
    for (int i = 0; i < patients_->count(); ++i)
        if (patients_->item(i)->data(kIdRole).toString() == p->id) {
            patients_->setCurrentRow(i);
            return true;
        }
    search_->clear();  // hidden by the filter
    for (int i = 0; i < patients_->count(); ++i)
        if (patients_->item(i)->data(kIdRole).toString() == p->id) {
            patients_->setCurrentRow(i);
            return true;
        }
    return false;
}

bool RecordsPage::selectVisit(const QString& visitId) {
    for (int i = 0; i < timeline_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = timeline_->topLevelItem(i);
        if (item->data(0, kIdRole).toString() == visitId) {
            timeline_->setCurrentItem(item);
            return true;
        }
    }
    return false;
}

QString RecordsPage::currentPatientId() const {
    return patients_->currentItem() ? patients_->currentItem()->data(kIdRole).toString()
                                    : QString();
}

QString RecordsPage::currentVisitId() const {
    QTreeWidgetItem* item = timeline_->currentItem();
    while (item && item->parent()) item = item->parent();
    return item ? item->data(0, kIdRole).toString() : QString();
}

void RecordsPage::setSearch(const QString& text) {
    if (search_->text() != text) search_->setText(text);  // re-enters through textChanged
    const QString needle = text.trimmed();
    for (int i = 0; i < patients_->count(); ++i) {
        QListWidgetItem* item = patients_->item(i);
        item->setHidden(!needle.isEmpty() && !item->text().contains(needle, Qt::CaseInsensitive));
    }
}

void RecordsPage::setMetric(const QString& metric, const QString& side) {
    const int i = metric_->findData(side.isEmpty() ? metric : metric + '|' + side);
    if (i >= 0) metric_->setCurrentIndex(i);
}

void RecordsPage::refresh() {
    const QString selected = currentPatientId();
    const QSignalBlocker block(patients_);
    patients_->clear();
    if (db_) {
        try {
            for (const records::Patient& p : db_->patients()) {
                QString text =
                    QStringLiteral("%1, %2 (%3)").arg(p.familyName, p.givenName, p.identifier);
                if (p.givenName.isEmpty())
                    text = QStringLiteral("%1 (%2)").arg(p.familyName, p.identifier);
                auto* item = new QListWidgetItem(text, patients_);
                item->setData(kIdRole, p.id);
                if (p.id == selected) patients_->setCurrentItem(item);
            }
        } catch (const Error& e) {
            fail(tr("Records"), e.message());
        }
    }
    setSearch(search_->text());
    showPatient(currentPatientId());
}

void RecordsPage::showPatient(const QString& patientId) {
    timeline_->clear();
    timelineData_ = {};
    if (db_ && !patientId.isEmpty()) {
        try {
            timelineData_ = records::timeline(*db_, patientId);
        } catch (const Error& e) {
            fail(tr("Records"), e.message());
        }
    }
    for (const records::TimelineVisit& tv : timelineData_.visits) {
        auto* v = new QTreeWidgetItem(
            timeline_, {tr("Visit %1").arg(tv.visit.number), tv.visit.date.toString(Qt::ISODate)});
        v->setData(0, kIdRole, tv.visit.id);
        for (const records::Scan& s : tv.scans) {
            const QString what = s.kind == "wound" ? tr("Wound scan") : tr("Foot scan");
            auto* item = new QTreeWidgetItem(
                v, {s.site.isEmpty() ? what : QStringLiteral("%1 (%2)").arg(what, s.site),
                    QDir::toNativeSeparators(s.sessionFolder)});
            item->setData(0, kIdRole, s.id);
            item->setData(0, kFolderRole, s.sessionFolder);
            item->setToolTip(1, tr("%n measurement(s); double-click to open the session", nullptr,
                                   int(s.measurements.size())));
        }
        for (const records::Note& n : tv.notes) new QTreeWidgetItem(v, {tr("Note"), n.text});
        v->setExpanded(true);
    }
    for (const records::Note& n : timelineData_.patientNotes)
        new QTreeWidgetItem(timeline_, {tr("Note"), n.text});
    timeline_->resizeColumnToContents(0);

    for (QComboBox* c : {visitA_, visitB_}) {
        const QSignalBlocker block(c);
        c->clear();
        for (const records::TimelineVisit& tv : timelineData_.visits)
            c->addItem(
                tr("Visit %1 (%2)").arg(tv.visit.number).arg(tv.visit.date.toString(Qt::ISODate)),
                tv.visit.id);
    }
    if (visitA_->count() >= 2) {  // by default the first and the last visit
        const QSignalBlocker a(visitA_), b(visitB_);
        visitA_->setCurrentIndex(0);
        visitB_->setCurrentIndex(visitB_->count() - 1);
    }
    fillSeries();
    fillFootTable();
    fillComparison();
    updateButtons();
}

void RecordsPage::fillSeries() {
    series_ = {};
    const QString patient = currentPatientId();
    const QString metric = metric_->currentData().toString().section('|', 0, 0);
    const QString side = metric_->currentData().toString().section('|', 1);
    if (db_ && !patient.isEmpty()) {
        try {
            series_ = records::series(*db_, patient, metric, side);
        } catch (const Error& e) {
            fail(tr("Follow-up"), e.message());
        }
    }
    series_.metric = metric;
    series_.side = side;
    if (series_.unit.isEmpty())  // no value yet: the unit is the metric name's suffix
        series_.unit = series_.metric.section('_', -1);
    // The wound entries name the metric ("Wound area"); a foot entry reads as its key and side.
    const int decimals = displayDecimals(metric);
    chart_->setSeries(series_, side.isEmpty() ? metric_->currentText() : QString(), decimals);
    const auto [unit, factor] = widgets::FollowUpChart::displayUnit(series_.unit);
    seriesTable_->clear();
    seriesTable_->setColumnCount(6);
    seriesTable_->setHorizontalHeaderLabels({tr("Visit"), tr("Date"), tr("Day"),
                                             tr("Value [%1]").arg(unit), tr("From previous [%]"),
                                             tr("From first [%]")});
    seriesTable_->setRowCount(int(series_.points.size()));
    for (int r = 0; r < series_.points.size(); ++r) {
        const records::SeriesPoint& p = series_.points[r];
        setRow(seriesTable_, r,
               {QString::number(p.visitNumber), p.date.toString(Qt::ISODate),
                QString::number(p.day), QString::number(p.value * factor, 'f', decimals),
                number(p.changeFromPreviousPct, 1), number(p.changeFromBaselinePct, 1)});
    }
}

void RecordsPage::fillFootTable() {
    footTable_->clear();
    footTable_->setRowCount(0);
    struct Row {
        QString metric, side;
        records::Series s;
    };
    QList<Row> rows;
    std::map<std::pair<QDate, int>, QString> visits;  // (date, number) -> visit id, in order
    const QString patient = currentPatientId();
    if (db_ && !patient.isEmpty()) {
        try {
            for (const QString& m : records::knownMetrics("foot"))
                for (const QString side : {QStringLiteral("left"), QStringLiteral("right")}) {
                    records::Series s = records::series(*db_, patient, m, side);
                    if (s.points.isEmpty()) continue;
                    for (const records::SeriesPoint& p : s.points)
                        visits[{p.date, p.visitNumber}] = p.visitId;
                    rows.append({m, side, std::move(s)});
                }
        } catch (const Error& e) {
            fail(tr("Foot measurements"), e.message());
        }
    }
    QStringList headers{tr("Measurement"), tr("Side")};
    QStringList visitIds;
    for (const auto& [key, id] : visits) {
        headers << tr("Visit %1\n%2").arg(key.second).arg(key.first.toString(Qt::ISODate));
        visitIds << id;
    }
    headers << tr("Change, last from first [%]");
    footTable_->setColumnCount(int(headers.size()));
    footTable_->setHorizontalHeaderLabels(headers);
    footTable_->setRowCount(int(rows.size()));
    for (int r = 0; r < rows.size(); ++r) {
        QStringList cells{rows[r].metric, rows[r].side == "left" ? tr("left") : tr("right")};
        for (const QString& id : visitIds) {
            QString cell = QStringLiteral("–");
            for (const records::SeriesPoint& p : rows[r].s.points)
                if (p.visitId == id)
                    cell = QString::number(p.value, 'f', displayDecimals(rows[r].metric));
            cells << cell;
        }
        cells << number(rows[r].s.points.last().changeFromBaselinePct, 1);
        setRow(footTable_, r, cells);
    }
    footTable_->resizeColumnsToContents();
}

void RecordsPage::compare(const QString& visitA, const QString& visitB) {
    visitA_->setCurrentIndex(visitA_->findData(visitA));
    visitB_->setCurrentIndex(visitB_->findData(visitB));
    fillComparison();
}

void RecordsPage::fillComparison() {
    comparison_->clear();
    comparison_->setRowCount(0);
    comparison_->setColumnCount(7);
    const QString a = visitA_->currentData().toString(), b = visitB_->currentData().toString();
    comparison_->setHorizontalHeaderLabels({tr("Kind"), tr("Measurement"), tr("Side"),
                                            visitA_->currentText(), visitB_->currentText(),
                                            tr("Difference B - A"), tr("Change [%]")});
    if (!db_ || a.isEmpty() || b.isEmpty()) return;
    records::VisitComparison c;
    try {
        c = records::compareVisits(*db_, a, b);
    } catch (const Error& e) {
        fail(tr("Compare visits"), e.message());
        return;
    }
    comparison_->setRowCount(int(c.rows.size()));
    for (int r = 0; r < c.rows.size(); ++r) {
        const records::ComparisonRow& row = c.rows[r];
        setRow(comparison_, r,
               {row.kind, QStringLiteral("%1 [%2]").arg(row.metric, row.unit), row.side,
                number(row.a), number(row.b), number(row.difference), number(row.changePct, 1)});
    }
    comparison_->resizeColumnsToContents();
}

void RecordsPage::updateButtons() {
    const bool patient = db_ && !currentPatientId().isEmpty();
    addPatient_->setEnabled(bool(db_));
    addVisit_->setEnabled(patient);
    addNote_->setEnabled(patient);
    attach_->setEnabled(patient && !currentVisitId().isEmpty() && !openSession_.isEmpty());
    QTreeWidgetItem* item = timeline_->currentItem();
    openScan_->setEnabled(item && !item->data(0, kFolderRole).toString().isEmpty());
}

void RecordsPage::openSelectedScan() {
    QTreeWidgetItem* item = timeline_->currentItem();
    const QString folder = item ? item->data(0, kFolderRole).toString() : QString();
    if (folder.isEmpty()) return;
    if (!QFileInfo::exists(QDir(folder).filePath("session.json"))) {
        fail(tr("Open session"), tr("the session folder %1 is not there any more; was it moved to "
                                    "another disk?")
                                     .arg(QDir::toNativeSeparators(folder)));
        return;
    }
    emit openSessionRequested(folder);
}

void RecordsPage::askAddPatient() {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Add patient"));
    auto* form = new QFormLayout(&dialog);
    auto* identifier = new QLineEdit(&dialog);
    auto* family = new QLineEdit(&dialog);
    auto* given = new QLineEdit(&dialog);
    auto* birth = new QLineEdit(&dialog);
    birth->setPlaceholderText(tr("YYYY-MM-DD"));
    auto* sex = new QLineEdit(&dialog);
    form->addRow(tr("Identifier (MRN)"), identifier);
    form->addRow(tr("Family name"), family);
    form->addRow(tr("Given name"), given);
    form->addRow(tr("Birth date"), birth);
    form->addRow(tr("Sex"), sex);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(box);
    connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString error =
        addPatient({identifier->text().trimmed(), family->text().trimmed(), given->text().trimmed(),
                    birth->text().trimmed(), sex->text().trimmed()});
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Add patient"), error);
}

void RecordsPage::askAddVisit() {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Add visit"));
    auto* form = new QFormLayout(&dialog);
    auto* date = new QDateEdit(QDate::currentDate(), &dialog);
    date->setCalendarPopup(true);
    date->setDisplayFormat("yyyy-MM-dd");
    form->addRow(tr("Date of the visit"), date);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(box);
    connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString error = addVisit(date->date());
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Add visit"), error);
}

void RecordsPage::askAddNote() {
    bool ok = false;
    const QString text = QInputDialog::getMultiLineText(this, tr("Add note"),
                                                        currentVisitId().isEmpty()
                                                            ? tr("Note about the patient:")
                                                            : tr("Note about the selected visit:"),
                                                        {}, &ok);
    if (!ok) return;
    const QString error = addNote(text);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Add note"), error);
}

void RecordsPage::askAttach() {
    bool ok = false;
    const QString site = QInputDialog::getText(this, tr("Attach open session"),
                                               tr("Anatomical site (optional, e.g. left heel):"),
                                               QLineEdit::Normal, {}, &ok);
    if (!ok) return;
    const QString error = attachOpenSession(site);
    if (!error.isEmpty()) QMessageBox::warning(this, tr("Attach session"), error);
}

}  // namespace pedis::app
