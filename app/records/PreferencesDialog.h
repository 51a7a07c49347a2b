#pragma once
// Settings > Preferences: where the records live (an SQLite file, default in the user's data
// folder, or a clinic's PostgreSQL database with a "Test connection" button), the language and
// the autosave interval. Stored with QSettings (records group: records::ConnectionSettings;
// "language"; "autosave/interval_s"). The PostgreSQL password is never stored in the settings
// nor logged: it is kept in memory until Pedis quits (~/.pgpass or $PEDIS_PG_PASSWORD give it at
// start-up).
//
//   PreferencesDialog d(this);  d.load(settings);
//   if (d.exec() == QDialog::Accepted) d.save(settings);
#include <QDialog>

#include "records/Connection.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSettings;
class QSpinBox;

namespace pedis::app {

class PreferencesDialog : public QDialog {
    Q_OBJECT
  public:
    /// 1 s: a crash (kill -9) a second after an edit loses nothing (issue 20, item 2).
    static constexpr int kDefaultAutosaveSeconds = 1;
    /// The autosave interval in the settings, s (0 = off).
    static int autosaveSeconds(QSettings& settings);

    explicit PreferencesDialog(QWidget* parent = nullptr);

    /// Fills the fields from `settings`; `password` is the one typed earlier in this run.
    void load(QSettings& settings, const QString& password = {});
    /// Writes the fields (no password) to `settings`.
    void save(QSettings& settings) const;

    /// The records connection of the fields, the typed password included (in memory only).
    records::ConnectionSettings connection() const;
    QString language() const;  ///< "" = the system's
    int autosaveSeconds() const;

    /// Opens the database of the fields and says what happened (also in the dialog): returns
    /// "" on success, else what is wrong and what to do. The message never holds the password.
    QString testConnection();
    QString testResult() const;

  private:
    void updateEnabled();
    QRadioButton* sqlite_;
    QRadioButton* postgres_;
    QLineEdit* sqlitePath_;
    QPushButton* browse_;
    QLineEdit* host_;
    QSpinBox* port_;
    QLineEdit* database_;
    QLineEdit* user_;
    QLineEdit* password_;
    QPushButton* test_;
    QLabel* testResult_;
    QComboBox* language_;
    QSpinBox* autosave_;
    QString passwordEnv_ = QStringLiteral("PEDIS_PG_PASSWORD");
    int connectTimeout_s_ = 10;  ///< kept from the settings (no field: pg_connect_timeout_s)
};

}  // namespace pedis::app
