#include "core/PipelineModel.h"

namespace pedis::core {

PipelineModel::PipelineModel(Pipeline* pipeline, QObject* parent)
    : QAbstractTableModel(parent), pipeline_(pipeline), ids_(pipeline->stageIds()) {
    connect(pipeline, &Pipeline::stageStateChanged, this, &PipelineModel::onStageChanged);
}

int PipelineModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(ids_.size());
}

int PipelineModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QString PipelineModel::statusText(StageStatus s) {
    switch (s) {
        case StageStatus::Idle: return tr("idle");
        case StageStatus::Queued: return tr("queued");
        case StageStatus::Running: return tr("running");
        case StageStatus::Done: return tr("done");
        case StageStatus::Failed: return tr("failed");
        case StageStatus::Cancelled: return tr("cancelled");
    }
    return {};
}

QVariant PipelineModel::data(const QModelIndex& index, int role) const {
    if (!pipeline_ || !index.isValid() || index.row() >= ids_.size()) return {};
    const QString& id = ids_[index.row()];
    const StageState st = pipeline_->state(id);
    switch (role) {
        case StageIdRole: return id;
        case StatusRole: return int(st.status);
        case ProgressRole: return st.progress;
        case Qt::ToolTipRole: return st.message;
        case Qt::DisplayRole:
            switch (index.column()) {
                case TitleColumn: return pipeline_->stage(id).title();
                case StatusColumn: return statusText(st.status);
                case ProgressColumn: return int(std::lround(st.progress * 100));
                case DurationColumn:
                    return st.durationMs < 0 ? QVariant()
                                             : QVariant(QString::number(st.durationMs / 1000.0, 'f', 2));
                case MessageColumn: return st.message;
            }
    }
    return {};
}

QVariant PipelineModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case TitleColumn: return tr("Stage");
        case StatusColumn: return tr("Status");
        case ProgressColumn: return tr("Progress (%)");
        case DurationColumn: return tr("Time (s)");
        case MessageColumn: return tr("Message");
    }
    return {};
}

QString PipelineModel::stageIdAt(int row) const { return ids_.value(row); }

int PipelineModel::rowOf(const QString& stageId) const { return int(ids_.indexOf(stageId)); }

void PipelineModel::onStageChanged(const QString& id) {
    int row = int(ids_.indexOf(id));
    if (row < 0) {  // a stage added after the model was made
        beginInsertRows({}, int(ids_.size()), int(ids_.size()));
        ids_.append(id);
        endInsertRows();
        return;
    }
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

}  // namespace pedis::core
