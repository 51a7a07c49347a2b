#pragma once
// A table model of a Pipeline's stages for the GUI's stage list (and anything else that wants
// rows): one row per stage; columns title, status, progress (0-100), duration (s), message.
#include <QAbstractTableModel>
#include <QPointer>

#include "core/Pipeline.h"

namespace pedis::core {

class PipelineModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { TitleColumn, StatusColumn, ProgressColumn, DurationColumn, MessageColumn,
                  ColumnCount };
    enum Role { StageIdRole = Qt::UserRole + 1, StatusRole, ProgressRole };

    explicit PipelineModel(Pipeline* pipeline, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    QString stageIdAt(int row) const;
    int rowOf(const QString& stageId) const;

    static QString statusText(StageStatus s);  ///< translated

private:
    void onStageChanged(const QString& id);
    QPointer<Pipeline> pipeline_;
    QStringList ids_;
};

}  // namespace pedis::core
