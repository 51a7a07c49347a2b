#pragma once
#include <QWizardPage>
#include <functional>

namespace pedis::widgets {

/// A wizard page whose completeness is a predicate; refresh() re-evaluates it.
class PredicatePage : public QWizardPage {
  public:
    std::function<bool()> complete;
    bool isComplete() const override { return complete ? complete() : true; }
    void refresh() { emit completeChanged(); }
};

}  // namespace pedis::widgets
