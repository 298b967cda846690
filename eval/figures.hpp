#pragma once
// Figures with Cairo, each written as PNG and SVG: the trajectory figure (map, leader solid,
// follower dashed, one panel per run, like the paper's Figure 4) and the formation error over
// time for several delays (like Figure 5).
#include <filesystem>
#include <string>
#include <vector>

#include "world/map.hpp"
#include "world/robots.hpp"

namespace fb {

struct TrajectoryPanel {
  std::string title;
  Map map;
  std::vector<std::vector<Pose2>> leader, follower;  ///< one polyline per episode
  std::vector<std::vector<std::vector<Pose2>>> other_followers;  ///< per episode, followers 2.. (dotted)
  std::vector<std::string> outcomes;                 ///< per episode
};

/// Writes `stem`.png and `stem`.svg (each through a temporary name and a rename).
void writeTrajectoryFigure(const std::vector<TrajectoryPanel>& panels, const std::filesystem::path& stem);

struct ErrorSeries {
  std::string label;         ///< e.g. "delay 4"
  std::vector<double> t_s;   ///< time
  std::vector<double> mean;  ///< mean |d_pair - d_des| over the episodes still running
};
struct ErrorPanel {
  std::string title;
  std::vector<ErrorSeries> series;
};

void writeFormationErrorFigure(const std::vector<ErrorPanel>& panels, const std::filesystem::path& stem);

/// Success rate of one controller against an integer x (a delay, a difficulty bin), with 95%
/// intervals.
struct SuccessCurve {
  std::string label;
  std::vector<int> x;
  std::vector<double> success, lo, hi;  ///< rate and its interval, per x
};
struct SuccessAxis {
  std::string title, x_label;
  std::vector<std::pair<int, std::string>> ticks;  ///< x value -> label; empty: the x values
};
/// One panel: success (0-100%) against x, a line with interval bars per curve; the legend is as
/// wide as its longest label and the title wraps, so neither is ever cut.
void writeSuccessFigure(const std::vector<SuccessCurve>& curves, const SuccessAxis& axis,
                        const std::filesystem::path& stem);

/// Curves over a shared x axis (training episodes, say), one panel per quantity: each series has
/// one colour in every panel, one legend for the figure, and optional marks (dashed vertical
/// lines in the series' colour, such as the curriculum's phase changes). Points with a non-finite y
/// are gaps.
struct LineSeries {
  std::string label;
  std::vector<double> x, y;
  std::vector<double> marks;  ///< x positions
};
struct LinePanel {
  std::string title, y_label;
  std::vector<LineSeries> series;  ///< the same labels, in the same order, in every panel
  bool percent = false;            ///< y in [0, 1], drawn as 0-100%
};
void writeLineFigure(const std::vector<LinePanel>& panels, const std::string& title, const std::string& x_label,
                     const std::filesystem::path& stem);

/// An RGB image of one moment of an episode (row-major, 3 bytes a pixel, `width` x `height`): the
/// room as the trajectory figure draws it, the paths so far (leader solid, follower dashed) and
/// both robots as discs with a heading tick, at `px_per_m` pixels per metre.
struct Frame {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};
Frame renderFrame(const Map& map, const std::vector<Pose2>& leader_path, const std::vector<Pose2>& follower_path,
                  double robot_radius_m, double px_per_m = 40.0);

}  // namespace fb
