#include "PreferencesDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QEventLoop>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>

#include "Translations.h"
#include "core/Error.h"
#include "records/RecordsDb.h"

namespace pedis::app {

int PreferencesDialog::autosaveSeconds(QSettings& settings) {
    return std::clamp(settings.value("autosave/interval_s", kDefaultAutosaveSeconds).toInt(), 0,
                      3600);
}

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent) {
    setObjectName("preferencesDialog");
    setWindowTitle(tr("Preferences"));

    auto* records = new QGroupBox(tr("Records database"), this);
    sqlite_ = new QRadioButton(tr("SQLite file on this workstation"), records);
    sqlite_->setObjectName("backendSqlite");
    postgres_ = new QRadioButton(tr("PostgreSQL database shared by the clinic"), records);
    postgres_->setObjectName("backendPostgres");
    sqlitePath_ = new QLineEdit(records);
    sqlitePath_->setObjectName("sqlitePath");
    sqlitePath_->setPlaceholderText(
        QDir::toNativeSeparators(records::ConnectionSettings::defaultSqlitePath()));
    browse_ = new QPushButton(tr("Browse..."), records);
    host_ = new QLineEdit(records);
    host_->setObjectName("pgHost");
    port_ = new QSpinBox(records);
    port_->setObjectName("pgPort");
    port_->setRange(1, 65535);
    database_ = new QLineEdit(records);
    database_->setObjectName("pgDatabase");
    user_ = new QLineEdit(records);
    user_->setObjectName("pgUser");
    password_ = new QLineEdit(records);
    password_->setObjectName("pgPassword");
    password_->setEchoMode(QLineEdit::Password);
    password_->setToolTip(
        tr("Not saved: used until Pedis quits. To connect at start-up, put it in "
           "~/.pgpass (mode 0600) or in the environment variable PEDIS_PG_PASSWORD."));
    test_ = new QPushButton(tr("Test connection"), records);
    test_->setObjectName("testConnection");
    testResult_ = new QLabel(records);
    testResult_->setObjectName("testResult");
    testResult_->setWordWrap(true);
    testResult_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(sqlitePath_, 1);
    pathRow->addWidget(browse_);
    auto* form = new QFormLayout;
    form->addRow(sqlite_);
    form->addRow(tr("File"), pathRow);
    form->addRow(postgres_);
    form->addRow(tr("Host"), host_);
    form->addRow(tr("Port"), port_);
    form->addRow(tr("Database"), database_);
    form->addRow(tr("User"), user_);
    form->addRow(tr("Password"), password_);
    form->addRow(test_, testResult_);
    records->setLayout(form);

    auto* general = new QGroupBox(tr("General"), this);
    language_ = new QComboBox(general);
    language_->setObjectName("language");
    for (const auto& [code, name] : availableLanguages())
        language_->addItem(code.isEmpty() ? tr("System default") : name, code);
    autosave_ = new QSpinBox(general);
    autosave_->setObjectName("autosaveInterval");
    autosave_->setRange(0, 3600);
    autosave_->setSuffix(tr(" s"));
    autosave_->setSpecialValueText(tr("off"));
    autosave_->setToolTip(tr("After each edit of the open session, its autosave is written this "
                             "long after it (1 s, the default: half a second after it), so that "
                             "a crash loses no edit. Off: only Save keeps the edits."));
    auto* generalForm = new QFormLayout(general);
    generalForm->addRow(tr("Language (at the next start)"), language_);
    generalForm->addRow(tr("Autosave the open session after"), autosave_);

    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(records);
    layout->addWidget(general);
    layout->addWidget(box);

    connect(box, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(sqlite_, &QRadioButton::toggled, this, &PreferencesDialog::updateEnabled);
    connect(test_, &QPushButton::clicked, this, [this] { testConnection(); });
    connect(browse_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Records database file"), sqlitePath_->text(), tr("SQLite (*.sqlite *.db)"),
            nullptr,
            QFileDialog::DontConfirmOverwrite);  // an existing file is opened, never replaced
        if (!path.isEmpty()) sqlitePath_->setText(path);
    });
    QSettings defaults;
    load(defaults);
}

void PreferencesDialog::load(QSettings& settings, const QString& password) {
    records::ConnectionSettings c;
    try {
        c = records::ConnectionSettings::fromSettings(settings);
    } catch (const Error& e) {
        testResult_->setText(e.message());  // a bad stored backend: start from the defaults
    }
    sqlite_->setChecked(c.backend == records::ConnectionSettings::Backend::SQLite);
    postgres_->setChecked(c.backend == records::ConnectionSettings::Backend::PostgreSQL);
    sqlitePath_->setText(c.sqlitePath);
    host_->setText(c.host);
    port_->setValue(c.port);
    database_->setText(c.database);
    user_->setText(c.user);
    password_->setText(password);
    passwordEnv_ = c.passwordEnv;
    connectTimeout_s_ = c.connectTimeout_s;
    const int lang = language_->findData(settings.value("language").toString());
    language_->setCurrentIndex(std::max(0, lang));
    autosave_->setValue(autosaveSeconds(settings));
    updateEnabled();
}

void PreferencesDialog::save(QSettings& settings) const {
    connection().toSettings(settings);  // toSettings never writes the password
    settings.setValue("language", language());
    settings.setValue("autosave/interval_s", autosaveSeconds());
}

records::ConnectionSettings PreferencesDialog::connection() const {
    records::ConnectionSettings c =
        postgres_->isChecked() ? records::ConnectionSettings::postgres(
                                     host_->text().trimmed(), port_->value(),
                                     database_->text().trimmed(), user_->text().trimmed())
                               : records::ConnectionSettings::sqlite(sqlitePath_->text().trimmed());
    c.passwordEnv = passwordEnv_;
    c.connectTimeout_s = connectTimeout_s_;
    c.password = password_->text();
    return c;
}

QString PreferencesDialog::language() const {
    return language_->currentData().toString();
}

int PreferencesDialog::autosaveSeconds() const {
    return autosave_->value();
}

QString PreferencesDialog::testConnection() {
    const records::ConnectionSettings c = connection();
    QString error;
    if (c.backend == records::ConnectionSettings::Backend::PostgreSQL && c.host.isEmpty())
        error = tr("Give the PostgreSQL server's host name or address.");
    else if (c.backend == records::ConnectionSettings::Backend::PostgreSQL && c.database.isEmpty())
        error = tr("Give the name of the clinic's database.");
    if (error.isEmpty()) {
        testResult_->setText(tr("Connecting..."));
        test_->setEnabled(false);
        // On a worker thread (its own Qt SQL connection); the dialog keeps painting meanwhile
        // (no input: nothing re-enters) for up to the connect timeout.
        QString describe;
        int version = 0;
        QEventLoop wait;
        QThread* worker = QThread::create([&] {
            try {
                const records::RecordsDb db(c);
                describe = db.settings().describe();
                version = db.schemaVersion();
            } catch (const Error& e) {
                error = e.message();
            } catch (const std::exception& e) {
                error = QString::fromUtf8(e.what());
            }
        });
        connect(worker, &QThread::finished, &wait, &QEventLoop::quit);
        worker->start();
        wait.exec(QEventLoop::ExcludeUserInputEvents);
        worker->wait();
        delete worker;
        test_->setEnabled(true);
        if (error.isEmpty()) {
            testResult_->setText(
                tr("Connected to %1 (records schema version %2).").arg(describe).arg(version));
            return {};
        }
    }
    if (!c.password.isEmpty()) error.replace(c.password, QStringLiteral("***"));  // never shown
    testResult_->setText(tr("Cannot connect: %1").arg(error));
    return error;
}

QString PreferencesDialog::testResult() const {
    return testResult_->text();
}

void PreferencesDialog::updateEnabled() {
    const bool pg = postgres_->isChecked();
    sqlitePath_->setEnabled(!pg);
    browse_->setEnabled(!pg);
    for (QWidget* w : std::initializer_list<QWidget*>{host_, port_, database_, user_, password_})
        w->setEnabled(pg);
}

}  // namespace pedis::app
