// Shared helpers of the rendering tests: an inline MJCF model and ffprobe/ffmpeg/PNG readers.
#pragma once

#include <gtest/gtest.h>
#include <lodepng.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

namespace rcmsim::render::test {

// small world: floor, a red falling box, a blue pendulum, cameras "overview" and "incision";
// offwidth/offheight are deliberately smaller than the test frames
inline const char* kTestXml = R"(
<mujoco model="render_test">
  <visual><global offwidth="100" offheight="80"/></visual>
  <option timestep="0.002"/>
  <worldbody>
    <light pos="0.5 -0.5 2" dir="0 0.2 -1" directional="true"/>
    <geom name="floor" type="plane" size="1 1 0.05" rgba="0.55 0.55 0.6 1"/>
    <camera name="overview" pos="0.55 -0.9 0.62" xyaxes="1 0 0 0 0.371 0.928"/>
    <camera name="incision" pos="0.55 -0.25 0.35" xyaxes="1 0 0 0 0.371 0.928"/>
    <site name="incision" pos="0.55 0 0.25" size="0.003"/>
    <body name="box" pos="0.40 0.05 0.35">
      <freejoint/>
      <geom type="box" size="0.05 0.05 0.05" rgba="0.9 0.1 0.1 1"/>
    </body>
    <body name="pendulum" pos="0.72 0 0.45">
      <joint name="hinge" type="hinge" axis="0 1 0" limited="false"/>
      <geom type="capsule" fromto="0 0 0 0.1 0 -0.15" size="0.02" rgba="0.2 0.3 0.9 1"/>
    </body>
  </worldbody>
</mujoco>)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline void failOnMujocoWarning(const char* msg) { ADD_FAILURE() << "MuJoCo warning: " << msg; }

// loads an MJCF string through MuJoCo's virtual file system; MuJoCo warnings fail the test
inline ModelPtr loadXml(const std::string& xml) {
  mju_user_warning = failOnMujocoWarning;
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "model.xml")], xml.data(), xml.size());
  char error[1000] = "";
  ModelPtr m(mj_loadXML("model.xml", vfs.get(), error, sizeof(error)));
  mj_deleteFileVFS(vfs.get(), "model.xml");
  EXPECT_TRUE(m) << error;
  return m;
}

// a helix of radius 5 cm about the vertical through the incision point, above the floor (m)
inline std::vector<Eigen::Vector3d> testPath(int n = 200) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    pts.emplace_back(0.55 + 0.05 * std::cos(6.0 * s), 0.05 * std::sin(6.0 * s), 0.20 + 0.12 * s);
  }
  return pts;
}

// the temporary directories a test binary made, removed when it exits (they hold videos of
// several MB; left behind, every test run added them to /tmp)
struct TempDirs {
  std::vector<std::string> made;
  ~TempDirs() {
    for (const std::string& d : made) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }
};

// a fresh, empty temporary directory, removed at the end of the test binary
inline std::string makeTempDir() {
  static TempDirs dirs;
  char tmpl[] = "/tmp/rcmsim_render_test_XXXXXX";
  const char* dir = mkdtemp(tmpl);
  EXPECT_NE(dir, nullptr);
  if (dir == nullptr) return "/tmp";
  dirs.made.emplace_back(dir);
  return dir;
}

// stdout of a shell command
inline std::string runCapture(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

struct ProbeResult {
  std::string codec;
  std::string pix_fmt;
  int width{0};
  int height{0};
  long frames{-1};
};

// decodes the whole first video stream with ffprobe and reports what it found
inline ProbeResult probeVideo(const std::string& path) {
  const std::string out = runCapture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=nw=1 '" +
      path + "' 2>&1");
  ProbeResult r;
  std::size_t start = 0;
  while (start < out.size()) {
    const std::size_t end = std::min(out.find('\n', start), out.size());
    const std::string line = out.substr(start, end - start);
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) {
      const std::string key = line.substr(0, eq);
      const std::string value = line.substr(eq + 1);
      if (key == "codec_name") r.codec = value;
      if (key == "pix_fmt") r.pix_fmt = value;
      if (key == "width") r.width = std::atoi(value.c_str());
      if (key == "height") r.height = std::atoi(value.c_str());
      if (key == "nb_read_frames") r.frames = std::atol(value.c_str());
    }
    start = end + 1;
  }
  return r;
}

// frame `index` of a video decoded to packed RGB, top row first
inline std::vector<unsigned char> decodeFrame(const std::string& path, int index) {
  const std::string out =
      runCapture("ffmpeg -v error -i '" + path + "' -vf 'select=eq(n\\," + std::to_string(index) +
                 ")' -vframes 1 -f rawvideo -pix_fmt rgb24 - 2>/dev/null");
  return std::vector<unsigned char>(out.begin(), out.end());
}

// decodes a PNG to packed RGB, top row first
inline std::vector<unsigned char> readPng(const std::string& path, unsigned& w, unsigned& h) {
  std::vector<unsigned char> rgb;
  const unsigned err = lodepng::decode(rgb, w, h, path, LCT_RGB, 8);
  EXPECT_EQ(err, 0u) << path << ": " << lodepng_error_text(err);
  return rgb;
}

// variance of all channel values of an RGB image
inline double pixelVariance(const std::vector<unsigned char>& rgb) {
  if (rgb.empty()) return 0.0;
  double sum = 0.0;
  double sq = 0.0;
  for (unsigned char c : rgb) {
    sum += c;
    sq += static_cast<double>(c) * c;
  }
  const double n = static_cast<double>(rgb.size());
  return sq / n - (sum / n) * (sum / n);
}

// number of pixels whose channel `dominant` exceeds both others by margin and is >= min_value
inline long countDominant(const std::vector<unsigned char>& rgb, int dominant, int margin = 60,
                          int min_value = 110) {
  long count = 0;
  for (std::size_t p = 0; p + 2 < rgb.size(); p += 3) {
    const int c = rgb[p + dominant];
    const int o1 = rgb[p + (dominant + 1) % 3];
    const int o2 = rgb[p + (dominant + 2) % 3];
    if (c >= min_value && c >= o1 + margin && c >= o2 + margin) ++count;
  }
  return count;
}

// number of pixels close to an RGB colour (each channel within tol)
inline long countNear(const std::vector<unsigned char>& rgb, int r, int g, int b, int tol) {
  long count = 0;
  for (std::size_t p = 0; p + 2 < rgb.size(); p += 3) {
    if (std::abs(rgb[p] - r) <= tol && std::abs(rgb[p + 1] - g) <= tol &&
        std::abs(rgb[p + 2] - b) <= tol) {
      ++count;
    }
  }
  return count;
}

// yellow: red and green high, blue low
inline long countYellow(const std::vector<unsigned char>& rgb) {
  long count = 0;
  for (std::size_t p = 0; p + 2 < rgb.size(); p += 3) {
    if (rgb[p] > 150 && rgb[p + 1] > 130 && rgb[p + 2] < 90) ++count;
  }
  return count;
}

}  // namespace rcmsim::render::test
