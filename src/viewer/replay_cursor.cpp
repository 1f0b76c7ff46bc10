#include "rcmsim/viewer/replay_cursor.hpp"

namespace rcmsim::viewer {
namespace {

constexpr double kFigureRate = 30.0;  // figure samples per simulated second (the video's fps)
constexpr double kTraceSpan = 30.0;   // s of rows the trace is rebuilt from on a seek

}  // namespace

ReplayCursor::ReplayCursor(const ReplayLog& log, render::SceneDecor& decor)
    : log_(log), decor_(decor), figure_(std::make_unique<render::LiveErrorFigure>()) {
  seek(log.startTime());
}

void ReplayCursor::seek(double t_s) {
  log_.at(t_s, state_);
  // the trace ring keeps the last points, the figure its last samples: older rows are not needed
  decor_.clearTrace();
  for (long long i = log_.rowAt(state_.t_s - kTraceSpan); i <= state_.row; ++i) decor_.pushTipPoint(log_.tipOf(i));
  figure_ = std::make_unique<render::LiveErrorFigure>();
  figure_row_ = log_.rowAt(state_.t_s - render::LiveErrorFigure::kCapacity / kFigureRate);
  next_figure_t_ = log_.timeOf(figure_row_);
  feedFigure();
}

void ReplayCursor::advance(double t_s) {
  if (t_s < state_.t_s) {
    seek(t_s);
    return;
  }
  const long long before = state_.row;
  log_.at(t_s, state_);
  for (long long i = before + 1; i <= state_.row; ++i) decor_.pushTipPoint(log_.tipOf(i));
  feedFigure();
}

void ReplayCursor::feedFigure() {
  for (; figure_row_ <= state_.row; ++figure_row_) {
    const double t = log_.timeOf(figure_row_);
    if (t + 1e-9 < next_figure_t_) continue;
    log_.at(t, scratch_);
    figure_->push(t, scratch_.rcm_error_m, scratch_.path_error_m);
    next_figure_t_ += 1.0 / kFigureRate;
  }
}

}  // namespace rcmsim::viewer
