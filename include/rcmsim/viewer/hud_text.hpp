// The viewer's heads-up display as text: what a live run or a replay shows at one instant.
#pragma once

#include <limits>

#include <cstddef>

namespace rcmsim::viewer {

/// The values of the HUD. A value that does not apply is NaN (the trocar force in kinematic
/// mode, a ratio a replay does not know) and printed as "-".
struct HudValues {
  const char* state{""};      ///< "running", "paused", "ended (path_end)", "replay", ...
  double t_s{0.0};            ///< s, simulated (or replayed) time
  double t_end_s{0.0};        ///< s, the run's end at the latest
  const char* phase{""};      ///< approach, insertion, done
  double rcm_error_m{0.0};    ///< m
  double path_error_m{0.0};   ///< m (NaN in the approach)
  double trocar_force_n{0.0};  ///< N
  double speed_scale{1.0};    ///< 1, sigma of the secondary task
  double velocity_ratio{0.0};      ///< 1, of the limit (peak so far; replay: at that row)
  double acceleration_ratio{0.0};  ///< 1 (NaN: not known)
  double jerk_ratio{0.0};          ///< 1 (NaN: not known)
  long long limited_steps{0};      ///< steps (rows, in a replay) the safety net changed so far
  double perturbation_n{0.0};      ///< N, the push now (0: none)
  long long perturbations{0};      ///< pushes so far (-1: not known)
  double speed{1.0};               ///< the replay or run speed factor (+inf: as fast as it can)
  double realtime_factor{0.0};     ///< simulated s per wall s over the last second (NaN: none)
  const char* selected{""};        ///< the selected body's name ("" none)
  /// m, the arm's clearance to the patient and table (NaN: no patient; the line is left out)
  double clearance_m{std::numeric_limits<double>::quiet_NaN()};
};

/// Writes the HUD's labels and values, one line each, into the two buffers (as mjr_overlay
/// draws them side by side); never allocates, truncates to the sizes.
void formatHud(const HudValues& v, char* labels, std::size_t labels_size, char* values,
               std::size_t values_size);

/// The help overlay: every key and mouse action of the view (live or replay), as label and
/// value columns.
const char* helpLabels(bool replay);
const char* helpValues(bool replay);

}  // namespace rcmsim::viewer
