#include "cameras/scene_renderer.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "osmesa_api.h"
#include "scene_mesh.h"

namespace cameras {
namespace {

// Every GL and OSMesa call goes through the loaded library (osmesa_api.h).
#define GL (osmesa_api())

// One vertex buffer holding a mesh, drawn as triangles.
struct GpuMesh {
  GLuint buffer = 0;
  GLsizei count = 0;

  void upload(const mesh::Mesh& m) {
    GL.glGenBuffers(1, &buffer);
    GL.glBindBuffer(GL_ARRAY_BUFFER, buffer);
    GL.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.size() * sizeof(mesh::Vertex)), m.data(), GL_STATIC_DRAW);
    count = static_cast<GLsizei>(m.size());
  }
  void draw(bool with_colors) const {
    GL.glBindBuffer(GL_ARRAY_BUFFER, buffer);
    const auto stride = static_cast<GLsizei>(sizeof(mesh::Vertex));
    GL.glVertexPointer(3, GL_FLOAT, stride, reinterpret_cast<const void*>(offsetof(mesh::Vertex, position)));
    GL.glNormalPointer(GL_FLOAT, stride, reinterpret_cast<const void*>(offsetof(mesh::Vertex, normal)));
    if (with_colors) {
      GL.glEnableClientState(GL_COLOR_ARRAY);
      GL.glColorPointer(4, GL_UNSIGNED_BYTE, stride, reinterpret_cast<const void*>(offsetof(mesh::Vertex, color)));
    } else {
      GL.glDisableClientState(GL_COLOR_ARRAY);
    }
    GL.glDrawArrays(GL_TRIANGLES, 0, count);
  }
};

// Where a camera with given intrinsics is rendered: the undistorted canvas
// (larger than the image when the lens distorts) and the map back to it.
struct Target {
  CameraIntrinsics intrinsics;
  int width = 0, height = 0;  // canvas, pixels
  double cx = 0.0, cy = 0.0;  // principal point on the canvas
  bool remap = false;
  cv::Mat map_fixed, map_fraction;  // cv::remap maps (CV_16SC2 + CV_16UC1), image -> canvas
  cv::Mat map_nearest;              // the same, rounded to the nearest canvas pixel (for masks)
  cv::Mat rgba;  // its part of the OSMesa colour buffer (Impl::canvas), top row first
};

Target make_target(const CameraIntrinsics& k) {
  Target t;
  t.intrinsics = k;
  t.width = k.width;
  t.height = k.height;
  t.cx = k.cx;
  t.cy = k.cy;
  if (k.has_distortion()) {
    const PinholeCamera lens(k, CameraPose{});
    cv::Mat map_x(k.height, k.width, CV_32F), map_y(k.height, k.width, CV_32F);
    double lo_u = 0.0, hi_u = k.width - 1.0, lo_v = 0.0, hi_v = k.height - 1.0;
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const Eigen::Vector2d n = lens.undistort({(u - k.cx) / k.fx, (v - k.cy) / k.fy});
        const double uu = k.fx * n.x() + k.cx, vv = k.fy * n.y() + k.cy;
        map_x.at<float>(v, u) = static_cast<float>(uu);
        map_y.at<float>(v, u) = static_cast<float>(vv);
        lo_u = std::min(lo_u, uu), hi_u = std::max(hi_u, uu), lo_v = std::min(lo_v, vv), hi_v = std::max(hi_v, vv);
      }
    }
    // A canvas covering every pixel's source, at most twice the image's size per side.
    const int left = std::min(k.width, static_cast<int>(std::ceil(-lo_u)) + 2);
    const int right = std::min(k.width, static_cast<int>(std::ceil(hi_u - (k.width - 1))) + 2);
    const int top = std::min(k.height, static_cast<int>(std::ceil(-lo_v)) + 2);
    const int bottom = std::min(k.height, static_cast<int>(std::ceil(hi_v - (k.height - 1))) + 2);
    t.width = k.width + left + right;
    t.height = k.height + top + bottom;
    t.cx = k.cx + left;
    t.cy = k.cy + top;
    map_x += static_cast<float>(left);
    map_y += static_cast<float>(top);
    cv::convertMaps(map_x, map_y, t.map_fixed, t.map_fraction, CV_16SC2);
    cv::Mat unused;
    cv::convertMaps(map_x, map_y, t.map_nearest, unused, CV_16SC2, true);
    t.remap = true;
  }
  return t;
}

// OpenGL projection (column-major) for a pinhole with OpenCV's pixel
// convention on a width x height canvas whose row 0 is the top
// (OSMESA_Y_UP = 0): pixel centre u lands at window x = u + 0.5.
void load_projection(double fx, double fy, double cx, double cy, int width, int height, double n, double f) {
  GLdouble p[16] = {0};
  p[0] = 2.0 * fx / width;
  p[5] = 2.0 * fy / height;
  p[8] = 1.0 - (2.0 * cx + 1.0) / width;
  p[9] = (2.0 * cy + 1.0) / height - 1.0;
  p[10] = -(f + n) / (f - n);
  p[11] = -1.0;
  p[14] = -2.0 * f * n / (f - n);
  GL.glMatrixMode(GL_PROJECTION);
  GL.glLoadMatrixd(p);
}

// World -> OpenGL eye frame: OpenCV's camera frame with y and z negated.
void load_view(const CameraPose& pose) {
  const Eigen::Matrix3d r = pose.world_from_camera.transpose();
  const Eigen::Vector3d t = -r * pose.position;
  GLdouble m[16] = {0};
  for (int row = 0; row < 3; ++row) {
    const double sign = row == 0 ? 1.0 : -1.0;
    for (int col = 0; col < 3; ++col) m[col * 4 + row] = sign * r(row, col);
    m[12 + row] = sign * t(row);
  }
  m[15] = 1.0;
  GL.glMatrixMode(GL_MODELVIEW);
  GL.glLoadMatrixd(m);
}

void push_pose(const world::Pose2& pose) {
  GL.glPushMatrix();
  GL.glTranslated(pose.x, pose.y, 0.0);
  GL.glRotated(pose.theta * 180.0 / M_PI, 0.0, 0.0, 1.0);
}

}  // namespace

struct SceneRenderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> bootstrap_buffer = std::vector<std::uint8_t>(16 * 16 * 4);
  GpuMesh world, cylinder, box;
  // Per appearance (RendererParams::robot, then its teammates).
  struct RobotMeshes {
    GpuMesh body, front, back;
  };
  std::vector<RobotMeshes> robots;
  std::vector<Target> targets;
  // One OSMesa colour buffer, as large as the largest target, for all of
  // them: each draws into its bottom-left corner (glViewport), seen through
  // Target::rgba. Mesa's OSMesaMakeCurrent with another size or buffer leaked
  // about 0.8 MB per switch (two cameras of different canvases: 2 GB per
  // simulated minute); with one buffer it is called once per growth only.
  cv::Mat canvas;  // CV_8UC4, top row first (OSMESA_Y_UP = 0)
  bool canvas_bound = false;
  const Target* bound = nullptr;
  std::string gl_renderer;
  cv::RNG noise;  // cv::RNG: a fixed, seeded generator (never cv::theRNG)
  // Drawing 900 000 normals per VGA frame costs ~10 ms; a table four frames
  // long, read from a random offset each frame, costs one addition.
  cv::Mat noise_table;  // 1 x N, CV_16S

  const cv::Mat& noise_for(const cv::Size& size, double stddev) {
    const int n = size.area() * 3;
    if (noise_table.cols < 4 * n) {
      noise_table.create(1, std::max(4 * n, 1 << 22), CV_16S);
      noise.fill(noise_table, cv::RNG::NORMAL, 0.0, stddev);
    }
    return noise_table;
  }

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  // Here rather than in ~SceneRenderer so that a constructor that throws
  // half-way still releases the context.
  ~Impl() {
    if (!context) return;
    // Delete our buffers in our own context, then unbind before destroying it
    // (destroying the current context crashes at exit: DEPENDENCIES.md).
    GL.OSMesaMakeCurrent(context, bootstrap_buffer.data(), GL_UNSIGNED_BYTE, 16, 16);
    std::vector<GpuMesh*> meshes{&world, &cylinder, &box};
    for (RobotMeshes& r : robots)
      for (GpuMesh* m : {&r.body, &r.front, &r.back}) meshes.push_back(m);
    for (GpuMesh* m : meshes)
      if (m->buffer) GL.glDeleteBuffers(1, &m->buffer);
    GL.glFinish();
    GL.OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    GL.OSMesaDestroyContext(context);
  }

  Target& target_for(const CameraIntrinsics& k) {
    for (Target& t : targets)
      if (t.intrinsics == k) return t;
    targets.push_back(make_target(k));
    bound = nullptr;  // the vector may have moved the bound target
    const Target& added = targets.back();
    if (added.width > canvas.cols || added.height > canvas.rows) {
      canvas.create(std::max(canvas.rows, added.height), std::max(canvas.cols, added.width), CV_8UC4);
      canvas_bound = false;
    }
    // Window row y of a viewport at the origin is the canvas's row rows - 1 - y.
    for (Target& t : targets) t.rgba = canvas(cv::Rect(0, canvas.rows - t.height, t.width, t.height));
    return targets.back();
  }

  void bind(const Target& t) {
    if (!canvas_bound || GL.OSMesaGetCurrentContext() != context) {
      if (!GL.OSMesaMakeCurrent(context, canvas.ptr<std::uint8_t>(), GL_UNSIGNED_BYTE, canvas.cols, canvas.rows))
        throw std::runtime_error("OSMesaMakeCurrent failed");
      GL.OSMesaPixelStore(OSMESA_Y_UP, 0);
      canvas_bound = true;
      bound = nullptr;
    }
    if (bound == &t) return;
    GL.glViewport(0, 0, t.width, t.height);
    bound = &t;
  }
};

SceneRenderer::SceneRenderer(const world::WorldGeometry& world, const RendererParams& params)
    : params_(params), impl_(std::make_unique<Impl>()) {
  assert(params.near_clip > 0.0 && params.far_clip > params.near_clip && params.image_noise_stddev >= 0.0);
  impl_->noise = cv::RNG(params.noise_seed);
  impl_->context = GL.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->context) throw std::runtime_error("OSMesaCreateContextExt failed (is libOSMesa installed?)");
  if (!GL.OSMesaMakeCurrent(impl_->context, impl_->bootstrap_buffer.data(), GL_UNSIGNED_BYTE, 16, 16))
    throw std::runtime_error("OSMesaMakeCurrent failed");
  // The GL calls come from libOSMesa's own handle (osmesa_api.h); NULL here would be a context not current.
  const auto* name = reinterpret_cast<const char*>(GL.glGetString(GL_RENDERER));
  if (!name) throw std::runtime_error("glGetString(GL_RENDERER) returned NULL: OSMesa made no context current");
  impl_->gl_renderer = name;
  impl_->world.upload(mesh::world_mesh(world));
  std::vector<const RobotAppearance*> looks{&params.robot};
  for (const RobotAppearance& a : params.teammates) looks.push_back(&a);
  impl_->robots.resize(looks.size());
  for (std::size_t k = 0; k < looks.size(); ++k) {
    impl_->robots[k].body.upload(mesh::robot_body_mesh(*looks[k]));
    impl_->robots[k].front.upload(mesh::marker_half_mesh(*looks[k], true));
    impl_->robots[k].back.upload(mesh::marker_half_mesh(*looks[k], false));
  }
  impl_->cylinder.upload(mesh::unit_cylinder_mesh({255, 255, 255}));
  impl_->box.upload(mesh::unit_box_mesh({255, 255, 255}));

  GL.glEnable(GL_DEPTH_TEST);
  GL.glEnable(GL_CULL_FACE);
  GL.glEnable(GL_NORMALIZE);  // obstacle meshes are scaled
  GL.glEnableClientState(GL_VERTEX_ARRAY);
  GL.glEnableClientState(GL_NORMAL_ARRAY);
  GL.glShadeModel(GL_FLAT);
  GL.glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  GL.glEnable(GL_COLOR_MATERIAL);
  const auto a = static_cast<GLfloat>(params.ambient), d = static_cast<GLfloat>(params.diffuse);
  const GLfloat ambient[4] = {a, a, a, 1.0f}, diffuse[4] = {d, d, d, 1.0f}, none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  GL.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  GL.glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  GL.glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  GL.glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  GL.glEnable(GL_LIGHT0);
  GL.glFinish();
}

SceneRenderer::~SceneRenderer() = default;

std::string SceneRenderer::gl_renderer() const { return impl_->gl_renderer; }

namespace {

enum class Pass { color, mask_occluded, mask_only };

template <class RobotMeshes>
void draw_scene(const RendererParams& params, const DynamicScene& scene, Pass pass, const GpuMesh& world,
                const std::vector<RobotMeshes>& robots, const GpuMesh& cylinder, const GpuMesh& box) {
  const bool color = pass == Pass::color;
  if (color) {
    GL.glEnable(GL_LIGHTING);
    const Eigen::Vector3d l = params.light_towards.normalized();
    const GLfloat light[4] = {static_cast<GLfloat>(l.x()), static_cast<GLfloat>(l.y()), static_cast<GLfloat>(l.z()),
                              0.0f};  // w = 0: directional, fixed in the world (view matrix is loaded)
    GL.glLightfv(GL_LIGHT0, GL_POSITION, light);
  } else {
    GL.glDisable(GL_LIGHTING);
    GL.glColor4ub(0, 0, 0, 255);  // occluders draw as "not marker"
  }
  if (pass != Pass::mask_only) {
    world.draw(color);
    for (const MovingObstacle& o : scene.obstacles) {
      push_pose(o.pose);
      if (o.shape == MovingObstacle::Shape::cylinder)
        GL.glScaled(o.radius, o.radius, o.height);
      else
        GL.glScaled(o.size.x(), o.size.y(), o.height);
      if (color) GL.glColor4ub(o.color.r, o.color.g, o.color.b, 255);
      (o.shape == MovingObstacle::Shape::cylinder ? cylinder : box).draw(false);
      if (!color) GL.glColor4ub(0, 0, 0, 255);
      GL.glPopMatrix();
    }
    // The team's other robots, whole; occluders in a mask.
    for (const DynamicScene::OtherRobot& r : scene.others) {
      const RobotMeshes& m = robots.at(r.appearance);
      push_pose(r.pose);
      for (const GpuMesh* part : {&m.body, &m.front, &m.back}) part->draw(color);
      GL.glPopMatrix();
    }
  }
  if (scene.robot) {
    const RobotMeshes& m = robots.at(scene.robot_appearance);
    push_pose(*scene.robot);
    if (pass != Pass::mask_only) m.body.draw(color);
    if (!color) GL.glColor4ub(1, 0, 0, 255);
    m.front.draw(color);
    if (!color) GL.glColor4ub(2, 0, 0, 255);
    m.back.draw(color);
    GL.glPopMatrix();
  }
}

}  // namespace

cv::Mat SceneRenderer::render(const PinholeCamera& camera, const DynamicScene& scene) {
  const auto start = std::chrono::steady_clock::now();
  const CameraIntrinsics& k = camera.intrinsics();
  const Target& t = impl_->target_for(k);
  impl_->bind(t);
  const world::Color& bg = params_.background;
  GL.glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  GL.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load_projection(k.fx, k.fy, t.cx, t.cy, t.width, t.height, params_.near_clip, params_.far_clip);
  load_view(camera.pose());
  draw_scene(params_, scene, Pass::color, impl_->world, impl_->robots, impl_->cylinder, impl_->box);
  GL.glFinish();  // the buffer is complete only after this (otherwise black frames)
  cv::Mat bgr;
  if (t.remap) {
    cv::Mat warped;
    cv::remap(t.rgba, warped, t.map_fixed, t.map_fraction, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
              cv::Scalar(bg.r, bg.g, bg.b, 255));
    cv::cvtColor(warped, bgr, cv::COLOR_RGBA2BGR);
  } else {
    cv::cvtColor(t.rgba, bgr, cv::COLOR_RGBA2BGR);
  }
  if (params_.image_noise_stddev > 0.0) {
    const cv::Mat& table = impl_->noise_for(bgr.size(), params_.image_noise_stddev);
    const int n = bgr.rows * bgr.cols * 3;
    const int offset = impl_->noise.uniform(0, table.cols - n);
    const cv::Mat noise(bgr.rows, bgr.cols, CV_16SC3, const_cast<std::int16_t*>(table.ptr<std::int16_t>()) + offset);
    cv::add(bgr, noise, bgr, cv::noArray(), CV_8U);  // saturating
  }
  render_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bgr;
}

cv::Mat SceneRenderer::render_marker_mask(const PinholeCamera& camera, const DynamicScene& scene, bool occlusion) {
  const CameraIntrinsics& k = camera.intrinsics();
  const Target& t = impl_->target_for(k);
  impl_->bind(t);
  GL.glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  GL.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  load_projection(k.fx, k.fy, t.cx, t.cy, t.width, t.height, params_.near_clip, params_.far_clip);
  load_view(camera.pose());
  draw_scene(params_, scene, occlusion ? Pass::mask_occluded : Pass::mask_only, impl_->world, impl_->robots,
             impl_->cylinder, impl_->box);
  GL.glFinish();
  cv::Mat red;
  cv::extractChannel(t.rgba, red, 0);
  if (!t.remap) return red;
  cv::Mat warped;
  cv::remap(red, warped, t.map_nearest, cv::Mat(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  return warped;
}

}  // namespace cameras
