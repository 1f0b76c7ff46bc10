// Rendering throughput: one frame (render + read back + overlays) and the whole video path
// (render, read back, overlays, H.264 encode through ffmpeg) at 640x480 with llvmpipe.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "rcmsim/render/live_figure.hpp"
#include "rcmsim/render/scene_decor.hpp"
#include "rcmsim/render/scene_renderer.hpp"
#include "rcmsim/render/video_recorder.hpp"
#include "rcmsim/scenario/path_points.hpp"
#include "rcmsim/scenario/scenario_loader.hpp"
#include "rcmsim/sim/world_loader.hpp"

namespace {

// a small arm-like scene: floor, a chain of capsules, a box "trocar", two cameras
const char* kBenchXml = R"(
<mujoco model="render_bench">
  <visual><global offwidth="640" offheight="480"/></visual>
  <option timestep="0.001"/>
  <worldbody>
    <light pos="0.5 -0.5 2" dir="0 0.2 -1" directional="true" castshadow="true"/>
    <geom type="plane" size="1 1 0.05" rgba="0.55 0.55 0.6 1"/>
    <camera name="overview" pos="0.55 -1.2 0.8" xyaxes="1 0 0 0 0.371 0.928"/>
    <camera name="incision" pos="0.55 -0.25 0.35" xyaxes="1 0 0 0 0.371 0.928"/>
    <geom type="box" pos="0.55 0 0.12" size="0.15 0.15 0.12" rgba="0.9 0.6 0.5 1"/>
    <body pos="0 0 0.1">
      <joint type="hinge" axis="0 0 1" damping="1"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.3" size="0.05" rgba="0.9 0.9 0.9 1"/>
      <body pos="0 0 0.3">
        <joint type="hinge" axis="0 1 0" damping="1"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 0.1" size="0.045" rgba="0.9 0.9 0.9 1"/>
        <body pos="0.3 0 0.1">
          <joint type="hinge" axis="0 1 0" damping="1"/>
          <geom type="capsule" fromto="0 0 0 0.25 0 -0.1" size="0.04" rgba="0.9 0.9 0.9 1"/>
          <geom type="cylinder" fromto="0.25 0 -0.1 0.26 0 -0.3" size="0.003" rgba="0.2 0.2 0.2 1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

// the benchmark scene: arg 0 the inline arm scene above, arg 1 the real world of the runner
// (models/world.xml.in at the default WorldConfig, posed at its initial keyframe, with the
// default scenario's reference path)
struct Scene {
  explicit Scene(bool real_world = false) {
    if (real_world) {
      world = rcmsim::sim::loadWorld(RCMSIM_MODEL_DIR "/world.xml.in", rcmsim::sim::WorldConfig{});
      m = world.get();
      d = mj_makeData(m);
      if (m->nkey > 0) mj_resetDataKeyframe(m, d, 0);
      mj_forward(m, d);
      const rcmsim::scenario::Scenario sc =
          rcmsim::scenario::loadScenario(RCMSIM_SCENARIO_DIR "/default.yaml");
      path_W = rcmsim::scenario::pathPointsWorld(sc);
      p_WR = sc.trocar.position;
      for (int i = 0; i < 7; ++i) q0[i] = d->qpos[i];
      return;
    }
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    const std::size_t n = std::strlen(kBenchXml);
    mj_makeEmptyFileVFS(vfs.get(), "bench.xml", static_cast<int>(n));
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "bench.xml")], kBenchXml, n);
    char err[500] = "";
    m = mj_loadXML("bench.xml", vfs.get(), err, sizeof(err));
    if (!m) std::fprintf(stderr, "bench model: %s\n", err);
    d = mj_makeData(m);
    mj_forward(m, d);
    for (int i = 0; i < 2000; ++i) {
      const double s = i / 1999.0;
      path_W.emplace_back(0.55 + 0.03 * std::cos(8 * s), 0.03 * std::sin(8 * s), 0.25 - 0.04 * s);
    }
  }
  ~Scene() {
    mj_deleteData(d);
    if (!world) mj_deleteModel(m);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // moves the arm a little (rad) and updates the poses the renderer reads
  void pose(double t) {
    if (world) {
      d->qpos[0] = q0[0] + 0.05 * std::sin(t);
      d->qpos[1] = q0[1] + 0.03 * std::sin(0.7 * t);
      mj_kinematics(m, d);
      mj_camlight(m, d);
    } else {
      d->qpos[0] = 0.5 * std::sin(t);
      d->qpos[1] = 0.3 * std::sin(0.7 * t);
      mj_kinematics(m, d);
    }
  }

  rcmsim::sim::MjModelPtr world;
  mjModel* m{nullptr};
  mjData* d{nullptr};
  std::vector<Eigen::Vector3d> path_W;
  Eigen::Vector3d p_WR{0.55, 0, 0.25};  // m, incision point in W
  double q0[7]{};                      // rad, initial arm joints (real world)
};

// render + read back + decor + text + live plot, no encoding; args: shadows, real world,
// side by side, multisamples (-1: the model's, 4 for both scenes)
void BM_RenderFrame(benchmark::State& state) {
  Scene s(state.range(1) != 0);
  rcmsim::render::RendererOptions opt;
  opt.shadows = state.range(0) != 0;
  opt.multisamples = static_cast<int>(state.range(3));
  rcmsim::render::SceneRenderer renderer(s.m, 640, 480, opt);
  rcmsim::render::FrameLayout layout;
  layout.side_by_side = state.range(2) != 0;
  renderer.setLayout(layout);
  rcmsim::render::SceneDecor decor;
  decor.setReferencePath(s.path_W);
  decor.setIncisionPoint(s.p_WR);
  rcmsim::render::LiveErrorFigure figure;
  rcmsim::render::OverlayState overlay;
  overlay.phase = "insertion";
  std::vector<unsigned char> rgb(640 * 480 * 3);
  // warm-up: llvmpipe compiles its shaders on the first frames
  for (int i = 0; i < 3; ++i) renderer.renderFrame(s.d, &decor, &overlay, &figure, rgb.data());
  long k = 0;
  for (auto _ : state) {
    overlay.t_s = 0.033 * k;
    figure.push(overlay.t_s, 1e-6 * (k % 7), 2e-5 * (k % 5));
    decor.pushTipPoint(Eigen::Vector3d(0.55 + 1e-3 * std::cos(0.1 * k), 0, 0.25));
    renderer.renderFrame(s.d, &decor, &overlay, &figure, rgb.data());
    benchmark::DoNotOptimize(rgb.data());
    ++k;
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)
    ->ArgNames({"shadows", "world", "sbs", "msaa"})
    ->Args({0, 0, 0, -1})
    ->Args({1, 0, 0, -1})
    ->Args({0, 1, 0, -1})
    ->Args({0, 1, 1, -1})
    ->Args({0, 1, 0, 0})
    ->Args({0, 1, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->MinTime(2.0);

// the whole video path at 640x480, 30 fps of sim time: one frame per iteration; args: side by
// side, real world, multisamples (-1: the model's, 4 for both scenes; 0: VideoConfig default)
void BM_VideoPipeline(benchmark::State& state) {
  Scene s(state.range(1) != 0);
  rcmsim::render::VideoConfig config;
  config.side_by_side = state.range(0) != 0;
  config.multisamples = static_cast<int>(state.range(2));
  const std::string path = "/tmp/rcmsim_render_bench.mp4";
  long frames = 0;
  double blocked = 0.0;
  {
    rcmsim::render::VideoRecorder rec(s.m, config, path);
    rec.setReferencePath(s.path_W);
    rec.setIncisionPoint(s.p_WR);
    rcmsim::render::OverlayState overlay;
    overlay.phase = "insertion";
    double t = 0.0;
    for (auto _ : state) {
      // 33 control steps of 1 ms = one frame at 30 frames/s
      for (int i = 0; i < 34; ++i) {
        s.pose(t);
        overlay.t_s = t;
        overlay.rcm_error_m = 1e-6 * (1 + std::sin(t));
        overlay.path_error_m = 2e-5 * (1 + std::cos(t));
        overlay.p_WT = s.p_WR + Eigen::Vector3d(0.01 * std::cos(t), 0.01 * std::sin(t), 0.0);
        rec.update(t, s.d, overlay);
        t += 1e-3;
      }
    }
    rec.finish();  // counted: the encoder must drain
    frames = rec.frameCount();
    blocked = rec.encoderBlockedSeconds();
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  state.counters["blocked_s"] = blocked;
}
BENCHMARK(BM_VideoPipeline)
    ->ArgNames({"sbs", "world", "msaa"})
    ->Args({0, 0, 0})
    ->Args({1, 0, 0})
    ->Args({0, 1, -1})
    ->Args({1, 1, -1})
    ->Args({0, 1, 0})
    ->Args({1, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(300);

}  // namespace


