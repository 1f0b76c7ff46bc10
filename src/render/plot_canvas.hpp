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
  /// Creates the GL context for a canvas of width x height pixels, with MuJoCo font scale
  /// `font_scale` (an mjtFontScale value; -1: 200 from 700 px high, else 150).
  PlotCanvas(int width, int height, int font_scale = -1);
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
  /// Height of a text line in px (normal or big font).
  int charHeight(bool big) const { return big ? con_.charHeightBig : con_.charHeight; }
  /// Width of a text in px (normal or big font).
  int textWidth(const std::string& s, bool big) const;
  /// Fills a rectangle; (x, y) is its bottom-left corner in px (GL convention, y up).
  void rect(int x, int y, int w, int h, const float rgb[3]);
  /// Draws text in a box anchored at (x, y): align -1 left edge, 0 centre, +1 right edge at x;
  /// the box's vertical centre is at y.
  void text(const std::string& s, int x, int y, int align, bool big, const float rgb[3],
            const float bg[3]);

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
