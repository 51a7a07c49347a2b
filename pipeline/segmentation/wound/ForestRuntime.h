#pragma once
// Internal to pedis_segmentation (OpenCV ml types): the parsed forest of a WoundKnowledge.
#include <QByteArray>
#include <memory>
#include <mutex>
#include <opencv2/ml.hpp>

namespace pedis::segmentation {

struct ForestRuntime {
    cv::Ptr<cv::ml::RTrees> model;
    mutable std::mutex mutex;
    static std::shared_ptr<ForestRuntime> fromYaml(const QByteArray& yaml);
    /// One value per feature row: the trees' mean of the 0/1 training labels (wound share).
    cv::Mat predict(const cv::Mat& features) const;
};

}  // namespace pedis::segmentation
