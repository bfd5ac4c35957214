#include "localization/sensor/detection_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/particles.h"

namespace localization {

DetectionLikelihood::DetectionLikelihood(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance,
                                         double outlier_weight, double outlier_density)
    : mean_x_(mean.x()), mean_y_(mean.y()) {
  const double a = covariance(0, 0), b = covariance(0, 1), d = covariance(1, 1);
  const double det = a * d - b * b;
  info_xx_ = d / det;
  info_xy_ = -b / det;
  info_yy_ = a / det;
  log_gaussian_peak_ = std::log1p(-outlier_weight) - std::log(2.0 * M_PI * std::sqrt(det));
  log_outlier_ = outlier_weight > 0.0 ? std::log(outlier_weight * outlier_density)
                                      : -std::numeric_limits<double>::infinity();
}

double DetectionLikelihood::at(double x, double y) const {
  const double dx = x - mean_x_, dy = y - mean_y_;
  const double mahalanobis_sq = info_xx_ * dx * dx + 2.0 * info_xy_ * dx * dy + info_yy_ * dy * dy;
  // In log space: far from the mean the Gaussian underflows, and with eps 0
  // the ratio between two far particles must still be the Gaussian's.
  return log_add_exp(log_gaussian_peak_ - 0.5 * mahalanobis_sq, log_outlier_);
}

DetectionModel::DetectionModel(const DetectionModelParams& params, const world::OccupancyGrid& map) : params_(params) {
  if (!(params.outlier_weight >= 0.0 && params.outlier_weight < 1.0))
    throw std::invalid_argument("DetectionModel: outlier_weight must be in [0, 1)");
  const double free_area = static_cast<double>(map.count(world::OccupancyGrid::kFree)) * map.resolution() * map.resolution();
  if (!(free_area > 0.0)) throw std::invalid_argument("DetectionModel: the map has no free cell");
  outlier_density_ = 1.0 / free_area;
}

DetectionLikelihood DetectionModel::operator()(const DetectionObservation& detection) const {
  const Eigen::Matrix2d& c = detection.covariance;
  const bool symmetric = std::abs(c(0, 1) - c(1, 0)) <= 1e-12 * std::max(1.0, std::abs(c(0, 1)));
  if (!detection.position.allFinite() || !c.allFinite() || !symmetric || !(c(0, 0) > 0.0) ||
      !(c(0, 0) * c(1, 1) - c(0, 1) * c(0, 1) > 0.0))
    throw std::invalid_argument("DetectionModel: detection from camera '" + detection.camera_id +
                                "' has a non-finite position or a covariance that is not symmetric positive definite");
  return DetectionLikelihood(detection.position, c, params_.outlier_weight, outlier_density_);
}

}  // namespace localization
