#include "plot_canvas.hpp"

#include <cstring>

#include "rcmsim/render/png_writer.hpp"
#include "rcmsim/render/render_error.hpp"

namespace rcmsim::render::detail {

PlotCanvas::PlotCanvas(int width, int height, int font_scale) : width_(width), height_(height) {
  // an empty model whose only job is to size the off-screen buffer
  const std::string xml = "<mujoco><visual><global offwidth=\"" + std::to_string(width) +
                          "\" offheight=\"" + std::to_string(height) +
                          "\"/><quality shadowsize=\"0\"/></visual><worldbody/></mujoco>";
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "rcmsim_plot_canvas.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw RenderError("plot canvas: VFS file creation failed");
  }
  const int idx = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[idx], xml.data(), xml.size());
  char error[500] = "";
  model_ = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteFileVFS(vfs.get(), name);
  if (model_ == nullptr) throw RenderError(std::string("plot canvas: ") + error);
  mjr_defaultContext(&con_);
  if (font_scale < 0) font_scale = height >= 700 ? mjFONTSCALE_200 : mjFONTSCALE_150;
  mjr_makeContext(model_, &con_, font_scale);
  context_made_ = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    throw RenderError("plot canvas: off-screen framebuffer not available");
  }
}

PlotCanvas::~PlotCanvas() {
  try {
    gl_.makeCurrent();
  } catch (...) {
  }
  if (context_made_) mjr_freeContext(&con_);
  if (model_) mj_deleteModel(model_);
}

void PlotCanvas::clear() { clear(mjrRect{0, 0, width_, height_}); }

void PlotCanvas::clear(const mjrRect& rect) {
  gl_.makeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjr_rectangle(rect, 1.0f, 1.0f, 1.0f, 1.0f);
}

void PlotCanvas::figure(const mjrRect& rect, mjvFigure* fig) {
  gl_.makeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjr_figure(rect, fig, &con_);
}

void PlotCanvas::savePng(const std::string& png_path) {
  gl_.makeCurrent();
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width_) * height_ * 3);
  mjr_readPixels(rgb.data(), nullptr, mjrRect{0, 0, width_, height_}, &con_);
  writePngRgb(png_path, rgb.data(), width_, height_, true);
}

std::unique_ptr<mjvFigure> makePrintFigure() {
  auto fig = std::make_unique<mjvFigure>();
  mjv_defaultFigure(fig.get());
  mjvFigure& f = *fig;
  f.flg_legend = 1;
  f.flg_extend = 0;
  f.flg_ticklabel[0] = 1;
  f.flg_ticklabel[1] = 1;
  f.linewidth = 2.0f;
  f.gridwidth = 1.0f;
  f.gridsize[0] = 6;
  f.gridsize[1] = 6;
  const float grid[3] = {0.75f, 0.75f, 0.75f};
  for (int c = 0; c < 3; ++c) {
    f.gridrgb[c] = grid[c];
    f.textrgb[c] = 0.0f;
    f.figurergba[c] = 1.0f;
    f.panergba[c] = 1.0f;
    f.legendrgba[c] = 0.95f;
  }
  f.figurergba[3] = 1.0f;
  f.panergba[3] = 1.0f;
  f.legendrgba[3] = 0.9f;
  std::strncpy(f.minwidth, "0000.0", sizeof(f.minwidth) - 1);
  return fig;
}

int PlotCanvas::textWidth(const std::string& s, bool big) const {
  int w = 0;
  for (unsigned char c : s) {
    if (c < 127) w += big ? con_.charWidthBig[c] : con_.charWidth[c];
  }
  return w;
}

void PlotCanvas::rect(int x, int y, int w, int h, const float rgb[3]) {
  if (w <= 0 || h <= 0) return;
  gl_.makeCurrent();
  mjr_rectangle(mjrRect{x, y, w, h}, rgb[0], rgb[1], rgb[2], 1.0f);
}

void PlotCanvas::text(const std::string& s, int x, int y, int align, bool big, const float rgb[3],
                      const float bg[3]) {
  if (s.empty()) return;
  gl_.makeCurrent();
  const int w = textWidth(s, big) + 2;
  const int h = charHeight(big) + 2;
  const int left = align < 0 ? x : (align == 0 ? x - w / 2 : x - w);
  mjr_label(mjrRect{left, y - h / 2, w, h}, big ? mjFONT_BIG : mjFONT_NORMAL, s.c_str(), bg[0],
            bg[1], bg[2], 1.0f, rgb[0], rgb[1], rgb[2], &con_);
}

}  // namespace rcmsim::render::detail
