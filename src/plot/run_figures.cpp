#include "rcmsim/plot/run_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rcmsim::plot {

std::size_t RunSeries::insertionBegin() const {
  if (t_switch_s < 0.0) return t_s.size();
  return static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), t_switch_s) - t_s.begin());
}

namespace {

constexpr std::size_t kMaxPoints = 4000;  // per series and panel: plenty for 1200 px
constexpr double kFloor_um = 1e-3;        // 1 nm: a zero error stays drawable on a log axis
const char* kRcmColor = "#c81e1e";
const char* kTaskColor = "#1f4fd8";
const char* kSwitchColor = "#777777";
const char* kPalette[8] = {"#c81e1e", "#1f4fd8", "#138a36", "#8e44ad",
                           "#e67e22", "#000000", "#17a2b8", "#8c5a2b"};

void checkRun(const RunSeries& r, const char* what) {
  const std::size_t n = r.t_s.size();
  if (n < 2) throw PlotError(std::string(what) + ": need at least 2 samples, got " + std::to_string(n));
  if (r.rcm_error_m.size() != n || r.task_error_m.size() != n) {
    throw PlotError(std::string(what) + ": " + std::to_string(n) + " times but " +
                    std::to_string(r.rcm_error_m.size()) + " RCM and " +
                    std::to_string(r.task_error_m.size()) + " task errors");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(r.t_s[i]) || !std::isfinite(r.rcm_error_m[i]) || !std::isfinite(r.task_error_m[i])) {
      throw PlotError(std::string(what) + ": sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && r.t_s[i] < r.t_s[i - 1]) {
      throw PlotError(std::string(what) + ": time decreases at sample " + std::to_string(i));
    }
  }
}

double um(double m) { return std::max(std::abs(m) * 1e6, kFloor_um); }

// t, RCM (um), task (um) over [begin, end), thinned keeping the larger error's peaks
std::string errorBlock(const std::string& name, const RunSeries& r, std::size_t begin, std::size_t end) {
  std::vector<double> peak(r.t_s.size());
  for (std::size_t i = 0; i < peak.size(); ++i) peak[i] = std::max(r.rcm_error_m[i], r.task_error_m[i]);
  std::vector<std::vector<double>> cols(3);
  for (std::size_t i : thinKeepingPeaks(peak, begin, end, kMaxPoints)) {
    cols[0].push_back(r.t_s[i]);
    cols[1].push_back(um(r.rcm_error_m[i]));
    cols[2].push_back(um(r.task_error_m[i]));
  }
  return dataBlock(name, cols);
}

const char* kLogAxis =
    "  set logscale y\n"
    "  set format y \"10^{%T}\"\n"
    "  set grid xtics ytics mytics lc rgb \"#dddddd\"\n"
    "  set xlabel \"time [s]\"\n";

std::string switchArrow(double t) {
  if (!(t >= 0.0)) return "";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  set arrow 1 from %.9g, graph 0 to %.9g, graph 1 nohead dashtype 2 lc rgb \"%s\"\n"
                "  set label 1 \"approach | insertion\" at %.9g, graph 0.04 right offset -0.5,0 tc rgb \"%s\"\n",
                t, t, kSwitchColor, t, kSwitchColor);
  return buf;
}

}  // namespace

void writeErrorFigure(const std::string& dir, const RunSeries& r, const std::string& stem,
                      const FigureSize& size) {
  checkRun(r, "error figure");
  const std::size_t n = r.t_s.size();
  const std::size_t ins = r.insertionBegin();
  const bool split = ins > 0 && ins + 1 < n;
  std::string data = errorBlock("all", r, 0, n);
  if (split) data += errorBlock("ins", r, ins, n);
  std::ostringstream p;
  p << (split ? "  set multiplot layout 1,2\n" : "") << kLogAxis
    << "  set ylabel \"error [µm]\"\n  set key top right opaque box lc rgb \"#bbbbbb\"\n"
    << "  set title \"" << (split ? "(a) whole run" : "whole run") << "\"\n"
    << switchArrow(split ? r.t_switch_s : -1.0)
    << "  plot $all using 1:2 with lines lw 1.5 lc rgb \"" << kRcmColor << "\" title \"RCM error\", \\\n"
    << "       $all using 1:3 with lines lw 1.5 lc rgb \"" << kTaskColor
    << "\" title \"task error (|TR|, then path)\"\n"
    << "  unset arrow 1\n  unset label 1\n";
  if (split) {
    p << "  set title \"(b) insertion phase\"\n"
      << "  plot $ins using 1:2 with lines lw 1.5 lc rgb \"" << kRcmColor << "\" title \"RCM error\", \\\n"
      << "       $ins using 1:3 with lines lw 1.5 lc rgb \"" << kTaskColor << "\" title \"path error\"\n"
      << "  unset multiplot\n";
  }
  drawFigure(dir, stem, "rcmsim errors: RCM and task error over time, um, log axis", data, p.str(), size);
}

namespace {

std::string pointsBlock(const std::string& name, const std::vector<Eigen::Vector3d>& pts,
                        std::size_t begin, const Eigen::Vector3d& origin_W, const char* what) {
  std::vector<std::vector<double>> cols(3);
  const std::size_t n = pts.size() > begin ? pts.size() - begin : 0;
  const std::size_t stride = std::max<std::size_t>(1, (n + kMaxPoints - 1) / kMaxPoints);
  for (std::size_t i = begin; i < pts.size(); i += stride) {
    if (!pts[i].allFinite()) throw PlotError(std::string("path figure: ") + what + " point " + std::to_string(i) + " is not finite");
    const Eigen::Vector3d mm = 1e3 * (pts[i] - origin_W);
    for (int c = 0; c < 3; ++c) cols[c].push_back(mm[c]);
  }
  if (!pts.empty() && (pts.size() - 1 - begin) % stride != 0) {  // keep the last point
    const Eigen::Vector3d mm = 1e3 * (pts.back() - origin_W);
    for (int c = 0; c < 3; ++c) cols[c].push_back(mm[c]);
  }
  return dataBlock(name, cols);
}

}  // namespace

void writePathFigure(const std::string& dir, const std::vector<Eigen::Vector3d>& ref_points_W,
                     const RunSeries& r, const Eigen::Vector3d& origin_W, const std::string& stem,
                     const FigureSize& size) {
  if (ref_points_W.size() < 2) throw PlotError("path figure: the reference path needs 2 points");
  if (!origin_W.allFinite()) throw PlotError("path figure: the origin is not finite");
  const std::size_t ins = std::min(r.insertionBegin(), r.p_WT.size());
  const bool has_tip = ins < r.p_WT.size();
  std::string data = pointsBlock("ref", ref_points_W, 0, origin_W, "reference");
  if (has_tip) data += pointsBlock("tip", r.p_WT, ins, origin_W, "tip");
  // round tick steps (1, 2 or 5 times a power of ten) for about 4 ticks along each world axis
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  auto extend = [&](const std::vector<Eigen::Vector3d>& pts, std::size_t from) {
    for (std::size_t i = from; i < pts.size(); ++i) {
      const Eigen::Vector3d mm = 1e3 * (pts[i] - origin_W);
      lo = lo.cwiseMin(mm);
      hi = hi.cwiseMax(mm);
    }
  };
  extend(ref_points_W, 0);
  if (has_tip) extend(r.p_WT, ins);
  auto step = [](double span) {
    const double raw = std::max(span, 1e-3) / 4.0;
    const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
    const double f = raw / p10;
    return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * p10;
  };
  // equal scales on every axis: one step for all of them
  const double sx = step((hi - lo).maxCoeff()), sy = sx, sz = sx;
  const std::string tip_xz = has_tip ? ", $tip using 1:3 with lines lw 1.2 lc rgb \"black\" title \"tool tip (insertion)\"" : "";
  const std::string tip_yz = has_tip ? ", $tip using 2:3 with lines lw 1.2 lc rgb \"black\" title \"tool tip (insertion)\"" : "";
  const std::string tip_3d = has_tip ? ", $tip using 1:2:3 with lines lw 1.2 lc rgb \"black\" notitle" : "";
  const char* ref_style = "with lines lw 5 lc rgb \"#9cc2ff\"";
  std::ostringstream p;
  p << "  set multiplot layout 1,3 title \"reference path and tool tip, mm from the incision point (world axes)\"\n"
    << "  set grid lc rgb \"#dddddd\"\n  set key below\n"
    << "  set size ratio -1\n"
    << "  set xtics " << sx << "\n  set ytics " << sz << "\n"
    << "  set title \"x-z\"\n  set xlabel \"x [mm]\"\n  set ylabel \"z [mm]\"\n"
    << "  plot $ref using 1:3 " << ref_style << " title \"reference\"" << tip_xz << "\n"
    << "  set xtics " << sy << "\n"
    << "  set title \"y-z\"\n  set xlabel \"y [mm]\"\n"
    << "  plot $ref using 2:3 " << ref_style << " title \"reference\"" << tip_yz << "\n"
    << "  set size noratio\n  set title \"3D, equal scales\"\n  set view equal xyz\n  set view 62, 30, 0.62\n"
    << "  set xyplane 0\n  set border 895 lc rgb \"#888888\"\n  set key off\n"
    << "  set xlabel \"x [mm]\"\n  set ylabel \"y [mm]\"\n  set zlabel \"z [mm]\" rotate parallel\n"
    << "  set xtics " << sx << "\n  set ytics " << sy << "\n  set ztics " << sz << "\n"
    << "  splot $ref using 1:2:3 " << ref_style << " notitle" << tip_3d << "\n"
    << "  unset multiplot\n"
    << "  set xtics autofreq\n  set ytics autofreq\n  set ztics autofreq\n  set key on\n  set border 31\n";
  drawFigure(dir, stem, "rcmsim path: reference against the tool tip, mm", data, p.str(), size);
}

void writeForceFigure(const std::string& dir, const RunSeries& r, const std::string& stem,
                      const FigureSize& size) {
  const std::size_t n = r.t_s.size();
  if (n < 2 || r.trocar_force_n.size() != n || r.trocar_displacement_m.size() != n) {
    throw PlotError("force figure: need at least 2 samples of time, force and displacement");
  }
  std::vector<double> force_or_zero(n);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    any = any || std::isfinite(r.trocar_force_n[i]);
    force_or_zero[i] = std::isfinite(r.trocar_force_n[i]) ? r.trocar_force_n[i] : 0.0;
  }
  if (!any) throw PlotError("force figure: no trocar force was measured (kinematic mode)");
  std::vector<std::vector<double>> cols(3);
  for (std::size_t i : thinKeepingPeaks(force_or_zero, 0, n, kMaxPoints)) {
    cols[0].push_back(r.t_s[i]);
    cols[1].push_back(r.trocar_force_n[i]);
    cols[2].push_back(1e6 * r.trocar_displacement_m[i]);
  }
  std::ostringstream p;
  p << "  set multiplot layout 2,1\n  set grid lc rgb \"#dddddd\"\n  set key top left\n"
    << "  set xlabel \"time [s]\"\n" << switchArrow(r.t_switch_s)
    << "  set title \"trocar force\"\n  set ylabel \"force [N]\"\n"
    << "  plot $f using 1:2 with lines lw 1.5 lc rgb \"#c81e1e\" title \"tool on trocar\"\n"
    << "  set title \"trocar displacement from its anchor\"\n  set ylabel \"displacement [µm]\"\n"
    << "  plot $f using 1:3 with lines lw 1.5 lc rgb \"#1f4fd8\" title \"trocar centre\"\n"
    << "  unset arrow 1\n  unset label 1\n  unset multiplot\n";
  drawFigure(dir, stem, "rcmsim force: trocar force (N) and displacement (um) over time",
             dataBlock("f", cols), p.str(), size);
}

void writeClearanceFigure(const std::string& dir, const RunSeries& r, const std::string& stem,
                          const FigureSize& size) {
  const std::size_t n = r.t_s.size();
  if (n < 2 || r.clearance_m.size() != n) {
    throw PlotError("clearance figure: need at least 2 samples of time and clearance");
  }
  // the thinning keeps peaks: of the negated clearance, so that its minima stay
  std::vector<double> neg(n);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    any = any || std::isfinite(r.clearance_m[i]);
    neg[i] = std::isfinite(r.clearance_m[i]) ? -r.clearance_m[i] : 0.0;
  }
  if (!any) throw PlotError("clearance figure: no clearance was measured (no patient)");
  std::vector<std::vector<double>> cols(2);
  for (std::size_t i : thinKeepingPeaks(neg, 0, n, kMaxPoints)) {
    cols[0].push_back(r.t_s[i]);
    cols[1].push_back(1e3 * r.clearance_m[i]);
  }
  std::ostringstream p;
  p << "  set grid lc rgb \"#dddddd\"\n  set key top left\n"
    << "  set xlabel \"time [s]\"\n" << switchArrow(r.t_switch_s)
    << "  set title \"the arm's clearance to the patient and the table (its nearest part)\"\n"
    << "  set ylabel \"clearance [mm]\"\n"
    << "  plot $c using 1:2 with lines lw 1.5 lc rgb \"#e0560d\" title \"smallest distance\"\n"
    << "  unset arrow 1\n  unset label 1\n";
  drawFigure(dir, stem, "rcmsim clearance: the arm's smallest distance to patient and table (mm) over time",
             dataBlock("c", cols), p.str(), size);
}

void writeCompareFigure(const std::string& dir,
                        const std::vector<std::pair<std::string, const RunSeries*>>& runs,
                        const std::string& stem, const FigureSize& size) {
  if (runs.empty() || runs.size() > 8) {
    throw PlotError("compare figure: need 1 to 8 runs, got " + std::to_string(runs.size()));
  }
  std::string data;
  std::vector<std::size_t> drawn;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunSeries& r = *runs[k].second;
    checkRun(r, ("compare figure: " + runs[k].first).c_str());
    const std::size_t ins = r.insertionBegin();
    if (ins + 1 >= r.t_s.size()) continue;
    data += errorBlock("run" + std::to_string(k), r, ins, r.t_s.size());
    drawn.push_back(k);
  }
  std::ostringstream p;
  p << "  set multiplot layout 1,2\n" << kLogAxis << "  set ylabel \"error [µm]\"\n"
    << "  set key top right opaque box lc rgb \"#bbbbbb\"\n";
  for (int panel = 0; panel < 2; ++panel) {
    p << "  set title \"" << (panel == 0 ? "(a) RCM error, insertion" : "(b) path error, insertion") << "\"\n";
    if (drawn.empty()) {
      p << "  set label 2 \"no run reached the insertion\" at graph 0.5, 0.5 center\n"
        << "  plot [0:1][1:10] NaN notitle\n  unset label 2\n";
      continue;
    }
    p << "  plot ";
    for (std::size_t j = 0; j < drawn.size(); ++j) {
      const std::size_t k = drawn[j];
      p << (j ? ", \\\n       " : "") << "$run" << k << " using 1:" << (panel == 0 ? 2 : 3)
        << " with lines lw 1.5 lc rgb \"" << kPalette[k] << "\" title " << quoted(runs[k].first)
        << " noenhanced";
    }
    p << "\n";
  }
  p << "  unset multiplot\n";
  drawFigure(dir, stem, "rcmsim compare: RCM and path error of each run over its insertion, um", data,
             p.str(), size);
}

}  // namespace rcmsim::plot
