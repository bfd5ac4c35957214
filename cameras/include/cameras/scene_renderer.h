#pragma once
// Off-screen rendering of what a fixed camera sees, with OSMesa (Mesa's
// llvmpipe: no display, no GPU). The static world (floor, walls, furniture)
// is uploaded once as a vertex buffer; per frame only the robot's and the
// moving obstacles' poses change. Lens distortion: the frame is rendered
// undistorted on a canvas large enough for the distorted image's corners,
// then warped with cv::remap through a map precomputed per set of intrinsics.
//
// One OpenGL context per renderer, reused for every frame and every camera;
// not thread-safe (one renderer per thread). DEPENDENCIES.md lists the
// OSMesa pitfalls this follows.

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "cameras/camera_model.h"
#include "cameras/scene.h"
#include "world/geometry.h"

namespace cameras {

struct RendererParams {
  RobotAppearance robot;
  // A team's other robots' looks (each its own marker colours): appearance k >= 1.
  std::vector<RobotAppearance> teammates;
  world::Color background{150, 160, 175};  // what is seen above the walls (no ceiling)
  // Simple shading: a directional light plus ambient, so walls facing
  // different ways differ in brightness.
  Eigen::Vector3d light_towards{0.35, 0.55, 1.0};  // world frame, towards the light (normalized on use)
  double ambient = 0.45;  // fraction of an object's colour lit by ambient light, [0, 1]
  double diffuse = 0.55;  // fraction lit by the directional light at normal incidence, [0, 1]
  // Sensor noise added to every colour frame: Gaussian per pixel and
  // channel, in 8-bit levels (0: clean frames). The sequence of noise images
  // is fixed by noise_seed and the order of render() calls.
  double image_noise_stddev = 0.0;
  std::uint64_t noise_seed = 1;
  double near_clip = 0.05;  // metres
  double far_clip = 200.0;  // metres
};

class SceneRenderer {
 public:
  // Creates the context and uploads the world. Throws std::runtime_error if
  // OSMesa cannot create a context.
  explicit SceneRenderer(const world::WorldGeometry& world, const RendererParams& params = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The camera's view: BGR, 8 bits per channel, intrinsics.width x height,
  // lens distortion (and image noise, if asked for) included.
  cv::Mat render(const PinholeCamera& camera, const DynamicScene& scene);

  // The robot's marker as the camera sees it: CV_8U at the camera's size,
  // 0 elsewhere, 1 on the front colour, 2 on the back colour. With
  // `occlusion`, walls, furniture, obstacles and the robot's body hide it as
  // in render(); without, only the image bounds clip it.
  cv::Mat render_marker_mask(const PinholeCamera& camera, const DynamicScene& scene, bool occlusion = true);

  const RendererParams& params() const { return params_; }
  // Wall seconds spent in render() so far (a run's profile).
  double render_seconds() const { return render_seconds_; }
  // The OpenGL renderer string ("llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string gl_renderer() const;

 private:
  struct Impl;
  RendererParams params_;
  std::unique_ptr<Impl> impl_;
  double render_seconds_ = 0.0;
};

}  // namespace cameras
