// MainWindow's records and preferences (issue #7): the members declared under "Records,
// preferences" in MainWindow.h, kept out of MainWindow.cpp. The autosave and recovery are
// SessionController's.
#include <QSettings>

#include "MainWindow.h"
#include "SessionController.h"
#include "core/Error.h"
#include "records/PreferencesDialog.h"
#include "records/RecordsPage.h"

namespace pedis::app {

void MainWindow::showPreferences() {
    PreferencesDialog dialog(this);
    QSettings settings;
    dialog.load(settings, recordsPassword_);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString language = settings.value("language").toString();
    dialog.save(settings);
    settings.sync();
    applyPreferences(dialog.connection().password);
    if (dialog.language() != language) chooseLanguage(dialog.language());
}

void MainWindow::applyPreferences(const QString& password) {
    recordsPassword_ = password;
    QSettings settings;
    try {
        records::ConnectionSettings c = records::ConnectionSettings::fromSettings(settings);
        c.password = password;
        records_->connectInBackground(c);  // failures reach the log through message()
    } catch (const Error& e) {
        log(tr("Records: %1").arg(e.message()));
    }
    sessions_->setAutosaveInterval(PreferencesDialog::autosaveSeconds(settings));
}

}  // namespace pedis::app
