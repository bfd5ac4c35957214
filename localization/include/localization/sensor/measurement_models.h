#pragma once
// The measurement models Mcl weighs by between its laser updates, one per
// kind of measurement. Each is a small class with
//   using Measurement = ...;  // what it weighs by, with its capture `stamp`
//   Result weigh(Belief& belief, const world::Pose2& motion, const Measurement& m);
// where `motion` moves a particle of the last update to its pose at the
// stamp. Mcl::weigh(m) finds the model whose Measurement is m's type. A new
// kind of measurement is its model's file and its line below.

#include <tuple>
#include <type_traits>

#include "localization/sensor/camera_detection.h"
#include "localization/sensor/camera_non_detection.h"
#include "localization/sensor/pose_likelihood.h"
#include "localization/sensor/robot_detection.h"

namespace localization {

using MeasurementModels = std::tuple<
    CameraDetectionModel,     // a camera saw the robot
    CameraNonDetectionModel,  // cameras that are on did not
    PoseLikelihoodModel,      // a log-likelihood of the pose, as a function
    RobotDetectionModel>;     // another robot of the team saw this one, or this one it

// The model of MeasurementModels whose Measurement is M.
template <class M, class Models = MeasurementModels>
struct ModelOf;
template <class M, class First, class... Rest>
struct ModelOf<M, std::tuple<First, Rest...>> {
  using type = std::conditional_t<std::is_same_v<typename First::Measurement, M>, First,
                                  typename ModelOf<M, std::tuple<Rest...>>::type>;
};
template <class M>
struct ModelOf<M, std::tuple<>> {
  using type = void;  // no model weighs an M
};
template <class M>
using ModelOf_t = typename ModelOf<M>::type;

}  // namespace localization
