// Private to rcmsim_render: an off-screen GL canvas for 2D figures (mjr_figure) saved as PNG.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "rcmsim/render/gl_context.hpp"

namespace rcmsim::render::detail {

/// A white width x height off-screen canvas backed by an empty MuJoCo model's mjrContext.
class PlotCanvas {
 public:
  /// Creates the GL context for a canvas of width x height pixels.
  PlotCanvas(int width, int height);
  ~PlotCanvas();
  PlotCanvas(const PlotCanvas&) = delete;
  PlotCanvas& operator=(const PlotCanvas&) = delete;

  /// Fills the whole canvas with white.
  void clear();
  /// Fills a rectangle with white.
  void clear(const mjrRect& rect);
  /// Draws a figure into rect.
  void figure(const mjrRect& rect, mjvFigure* fig);
  /// Writes the canvas to a PNG file.
  void savePng(const std::string& png_path);

 private:
  GlContext gl_;
  int width_;
  int height_;
  mjModel* model_{nullptr};
  mjrContext con_{};
  bool context_made_{false};
};

/// Returns a figure (heap, about 800 kB) styled for print: white background, black text.
std::unique_ptr<mjvFigure> makePrintFigure();

}  // namespace rcmsim::render::detail
