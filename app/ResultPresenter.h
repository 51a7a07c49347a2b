#pragma once
// Shows a stage's result by its data type, not by its stage id: each handler is registered for
// one core::Data type (the result's own, most derived type) and gets the stage id and the typed
// result.
//
//   ResultPresenter p;
//   p.on<geometry::MeshData>([&](const QString& id, const auto& mesh) { view->showMesh(...); });
//   p.present(id, pipeline.result(id));  // false: no result, or no handler for its type
#include <QString>
#include <functional>
#include <memory>
#include <typeindex>
#include <unordered_map>

#include "core/Stage.h"

namespace pedis::app {

class ResultPresenter {
  public:
    template <class T, class Show>
    void on(Show show) {
        handlers_[std::type_index(typeid(T))] = [show](const QString& id, const core::DataPtr& d) {
            show(id, std::static_pointer_cast<const T>(d));
        };
    }
    /// Calls the handler registered for the result's type. False when there is no result or no
    /// handler for its type.
    bool present(const QString& stageId, const core::DataPtr& result) const {
        if (!result) return false;
        const auto it = handlers_.find(std::type_index(typeid(*result)));
        if (it == handlers_.end()) return false;
        it->second(stageId, result);
        return true;
    }

  private:
    std::unordered_map<std::type_index, std::function<void(const QString&, const core::DataPtr&)>>
        handlers_;
};

}  // namespace pedis::app
