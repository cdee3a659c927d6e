#include "sim/robot/scan_renderer.h"

// OSMesa before any other GL header: it defines the GL types MuJoCo's renderer uses.
#include <GL/osmesa.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "pipeline/core/small_helpers.h"
#include "sim/robot/internal/mujoco_support.h"

#ifdef BIFURC_SANITIZE_BUILD
// LeakSanitizer suppression, in the one object that creates Mesa contexts (so every program
// that renders, and only those, carries it; cmake/BifurcSanitizers.cmake): Mesa 22.3 (Debian
// 12's libOSMesa.so.8) keeps 480 bytes of per-context state (object labels and the
// current-context bookkeeping, allocated in glLabelObjectEXT / OSMesaMakeCurrent) after
// OSMesaDestroyContext, which ScanRenderer calls for every context it creates. Not this
// project's leak; seen in scan_renderer_test and bifurc-render under ASan.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace bifurc {

namespace {
using internal::kDeg;
using internal::kPi;

// Forward direction of a MuJoCo free camera (from the camera towards the target).
Eigen::Vector3d Forward(const RenderCamera& c) {
  const double az = c.azimuth_deg * kDeg, el = c.elevation_deg * kDeg;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}
}  // namespace

RenderCamera CameraFromConfig(const RenderConfig& config, const Eigen::Isometry3d& X_WL) {
  RenderCamera c;
  c.lookat_W = X_WL * Eigen::Vector3d(Eigen::Vector3d(config.lookat_in_L_mm[0],
                                                      config.lookat_in_L_mm[1],
                                                      config.lookat_in_L_mm[2]) *
                                      1e-3);
  c.distance_m = config.distance_mm * 1e-3;
  c.azimuth_deg = config.azimuth_deg;
  c.elevation_deg = config.elevation_deg;
  c.fovy_deg = config.fovy_deg;
  return c;
}

Eigen::Vector2d ProjectToPixel(const RenderCamera& camera, int width_px, int height_px,
                               const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d f = Forward(camera);
  const Eigen::Vector3d eye = camera.lookat_W - camera.distance_m * f;
  const Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(f);
  const Eigen::Vector3d r = p_W - eye;
  const double focal_px = 0.5 * height_px / std::tan(0.5 * camera.fovy_deg * kDeg);
  return {0.5 * width_px + focal_px * r.dot(right) / r.dot(f),
          0.5 * height_px - focal_px * r.dot(up) / r.dot(f)};
}

struct ScanRenderer::Impl {
  mujoco_support::ModelPtr model;
  mujoco_support::DataPtr data;
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;
  int width = 0, height = 0;
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  bool scene_made = false, context_made = false;

  ~Impl() {
    if (context_made) mjr_freeContext(&context);
    if (scene_made) mjv_freeScene(&scene);
    if (gl) OSMesaDestroyContext(gl);
  }
  void MakeCurrent() {
    if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("OSMesa: cannot make the offscreen context current");
  }
};

ScanRenderer::ScanRenderer(const std::string& mjcf, int width_px, int height_px)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.model = mujoco_support::LoadModelFromString(mjcf);
  r.data = mujoco_support::MakeData(r.model.get());
  if (width_px > r.model->vis.global.offwidth || height_px > r.model->vis.global.offheight)
    throw std::runtime_error("render: the scene's offscreen buffer is smaller than the image");
  r.width = width_px;
  r.height = height_px;
  // Software GL context: RGBA, 24-bit depth, 8-bit stencil.
  r.gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!r.gl) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
  r.gl_buffer.assign(static_cast<size_t>(width_px) * height_px * 4, 0);
  r.MakeCurrent();
  // MuJoCo's abstract scene and GPU context, drawing into the offscreen framebuffer.
  mjv_defaultOption(&r.option);
  mjv_defaultScene(&r.scene);
  mjr_defaultContext(&r.context);
  mjv_makeScene(r.model.get(), &r.scene, 2000);
  r.scene_made = true;
  mjr_makeContext(r.model.get(), &r.context, mjFONTSCALE_100);
  r.context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("MuJoCo: offscreen framebuffer not available with OSMesa");
  for (int g = 0; g < mjNGROUP; ++g) {
    r.option.geomgroup[g] = g <= 3;
    r.option.sitegroup[g] = 0;
  }
}

ScanRenderer::~ScanRenderer() = default;

cv::Mat ScanRenderer::Render(const ScanStateSample& state, const RenderCamera& camera,
                             bool show_robot) {
  Impl& r = *impl_;
  r.MakeCurrent();
  mjModel* m = r.model.get();
  mjData* d = r.data.get();
  // State: joint angles and the leg (mocap) pose; kinematics only.
  for (int i = 0; i < 6; ++i) d->qpos[i] = state.q_rad[i];
  const Eigen::Quaterniond q(state.X_WL.linear());
  for (int i = 0; i < 3; ++i) d->mocap_pos[i] = state.X_WL.translation()[i];
  d->mocap_quat[0] = q.w();
  d->mocap_quat[1] = q.x();
  d->mocap_quat[2] = q.y();
  d->mocap_quat[3] = q.z();
  mj_kinematics(m, d);
  // Camera and visibility.
  m->vis.global.fovy = static_cast<float>(camera.fovy_deg);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat_W[i];
  cam.distance = camera.distance_m;
  cam.azimuth = camera.azimuth_deg;
  cam.elevation = camera.elevation_deg;
  r.option.geomgroup[1] = show_robot;
  mjv_updateScene(m, d, &r.option, nullptr, &cam, mjCAT_ALL, &r.scene);
  const mjrRect viewport{0, 0, r.width, r.height};
  mjr_render(viewport, &r.scene, &r.context);
  // Read back (rows bottom-up) and convert to top-down BGR.
  cv::Mat rgb(r.height, r.width, CV_8UC3);
  mjr_readPixels(rgb.data, nullptr, viewport, &r.context);
  cv::Mat bgr;
  cv::flip(rgb, rgb, 0);
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace bifurc
