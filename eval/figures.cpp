#include "eval/figures.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <stdexcept>

namespace fb {
namespace {

/// One letter per outcome name, for the trajectory captions.
char outcomeCode(const std::string& name) {
  if (name == "success") return 'S';
  if (name == "leader_collision") return 'L';
  if (name == "follower_collision") return 'F';
  if (name == "pair_collision") return 'P';
  if (name == "timeout") return 'T';
  return '?';
}


using Draw = std::function<void(cairo_t*)>;

void render(const std::filesystem::path& stem, int w, int h, const Draw& draw) {
  const std::string png = stem.string() + ".png", svg = stem.string() + ".svg";
  const std::string png_tmp = png + ".tmp", svg_tmp = svg + ".tmp";
  {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cairo_t* cr = cairo_create(s);
    draw(cr);
    cairo_destroy(cr);
    const cairo_status_t st = cairo_surface_write_to_png(s, png_tmp.c_str());
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(png + ": cannot write the figure");
  }
  {
    cairo_surface_t* s = cairo_svg_surface_create(svg_tmp.c_str(), w, h);
    cairo_t* cr = cairo_create(s);
    draw(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    const cairo_status_t st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(svg + ": cannot write the figure");
  }
  std::filesystem::rename(png_tmp, png);
  std::filesystem::rename(svg_tmp, svg);
}

void font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size = 12, bool bold = false) {
  font(cr, size, bold);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

/// Text measurement before a figure's size is known, on a scratch surface.
class Measure {
 public:
  Measure() : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1)), cr_(cairo_create(surface_)) {}
  ~Measure() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  Measure(const Measure&) = delete;
  Measure& operator=(const Measure&) = delete;
  double width(const std::string& s, double size, bool bold = false) const {
    font(cr_, size, bold);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  }
  /// `s` in lines no wider than `max_w`: broken at spaces, and a word too long for a line
  /// (a path) broken after a '/' or, failing that, anywhere.
  std::vector<std::string> wrap(const std::string& s, double size, bool bold, double max_w) const {
    std::vector<std::string> words, lines;
    std::string w;
    for (char c : s) {
      w += c;
      if (c == ' ') words.push_back(w), w.clear();
    }
    if (!w.empty()) words.push_back(w);
    std::string line;
    for (std::string word : words) {
      while (width(line + word, size, bold) > max_w) {
        if (!line.empty()) {
          lines.push_back(trimmed(line)), line.clear();
          continue;
        }
        size_t cut = word.size() - 1;  // the longest prefix that fits, after a '/' if there is one
        while (cut > 1 && width(word.substr(0, cut), size, bold) > max_w) --cut;
        const size_t slash = word.substr(0, cut).find_last_of('/');
        if (slash != std::string::npos && slash > cut / 2) cut = slash + 1;
        lines.push_back(word.substr(0, cut));
        word = word.substr(cut);
      }
      line += word;
    }
    if (!trimmed(line).empty()) lines.push_back(trimmed(line));
    return lines;
  }

 private:
  static std::string trimmed(std::string s) {
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
  }
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

/// Lines of text from (x, y) down, `step` apart.
void lines(cairo_t* cr, double x, double y, const std::vector<std::string>& ls, double size, bool bold, double step) {
  for (size_t i = 0; i < ls.size(); ++i) text(cr, x, y + step * i, ls[i], size, bold);
}

const double kPalette[][3] = {{0.12, 0.47, 0.71}, {1.0, 0.5, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                              {0.58, 0.4, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5},
                              {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}, {0.0, 0.0, 0.0}, {0.4, 0.76, 0.65}};
constexpr size_t kColors = sizeof(kPalette) / sizeof(kPalette[0]);

}  // namespace

namespace {

/// Where a trajectory panel lies in the figure and how it maps metres to pixels.
struct PanelView {
  double ox, oy, margin, title_h, scale;
  Vec2 lo, hi;
  double x(double mx) const { return ox + margin + (mx - lo.x()) * scale; }
  double y(double my) const { return oy + title_h + margin + (hi.y() - my) * scale; }
};

/// The room of a panel: its bounds, obstacles, gates (dashed) and goal circle.
void drawRoom(cairo_t* cr, const Map& m, const PanelView& v) {
  cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, v.x(m.bounds_min.x()), v.y(m.bounds_max.y()), (m.bounds_max.x() - m.bounds_min.x()) * v.scale,
                  (m.bounds_max.y() - m.bounds_min.y()) * v.scale);
  cairo_stroke(cr);
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  for (const Box& b : m.obstacles) {
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    const double hx = b.size.x() / 2, hy = b.size.y() / 2;
    const double cx[4] = {-hx, hx, hx, -hx}, cy[4] = {-hy, -hy, hy, hy};
    for (int i = 0; i < 4; ++i) {
      const double x = b.center.x() + c * cx[i] - s * cy[i], y = b.center.y() + s * cx[i] + c * cy[i];
      if (i == 0) cairo_move_to(cr, v.x(x), v.y(y));
      else cairo_line_to(cr, v.x(x), v.y(y));
    }
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  const double dash_gate[] = {3, 3};
  cairo_set_source_rgb(cr, 0.6, 0.8, 0.6);
  cairo_set_dash(cr, dash_gate, 2, 0);
  for (const Gate& g : m.gates) {
    cairo_move_to(cr, v.x(g.from.x()), v.y(g.from.y()));
    cairo_line_to(cr, v.x(g.to.x()), v.y(g.to.y()));
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
  cairo_set_source_rgb(cr, 0.1, 0.6, 0.1);
  cairo_arc(cr, v.x(m.goal.position.x()), v.y(m.goal.position.y()), m.goal.tolerance_m * v.scale, 0, 2 * M_PI);
  cairo_stroke(cr);
}

/// A panel's episodes, one colour each: the leader solid with a dot at its start, the follower dashed.
void drawEpisodes(cairo_t* cr, const TrajectoryPanel& p, const PanelView& v) {
  auto polyline = [&](const std::vector<Pose2>& t) {
    for (size_t i = 0; i < t.size(); ++i) {
      if (i == 0) cairo_move_to(cr, v.x(t[i].x), v.y(t[i].y));
      else cairo_line_to(cr, v.x(t[i].x), v.y(t[i].y));
    }
    cairo_stroke(cr);
  };
  for (size_t e = 0; e < p.leader.size(); ++e) {
    const double* col = kPalette[e % kColors];
    cairo_set_line_width(cr, 1.8);
    cairo_set_source_rgb(cr, col[0], col[1], col[2]);
    polyline(p.leader[e]);
    const double dash[] = {5, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgba(cr, col[0], col[1], col[2], 0.75);
    cairo_set_line_width(cr, 1.4);
    polyline(p.follower[e]);
    if (e < p.other_followers.size()) {  // the followers after the first, each dotted more finely
      cairo_set_line_width(cr, 1.1);
      for (size_t k = 0; k < p.other_followers[e].size(); ++k) {
        const double dots[] = {1.5 + 0.5 * k, 2.5};
        cairo_set_dash(cr, dots, 2, 0);
        polyline(p.other_followers[e][k]);
      }
    }
    cairo_set_dash(cr, nullptr, 0, 0);
    if (!p.leader[e].empty()) {
      cairo_set_source_rgb(cr, col[0], col[1], col[2]);
      cairo_arc(cr, v.x(p.leader[e][0].x), v.y(p.leader[e][0].y), 3, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

/// The grid of trajectory panels: one scale for every panel, so rooms of different sizes
/// compare (up to 40 px per metre, the largest room's longer side at most 520 px), and room
/// above the rooms for the longest wrapped title.
struct TrajectoryLayout {
  double px_per_m, margin = 20, pw, ph, title_h;
  int cols, rows;
  std::vector<std::vector<std::string>> titles;
  std::vector<std::string> legend;

  TrajectoryLayout(const std::vector<TrajectoryPanel>& panels, const Measure& measure) {
    Vec2 extent{1.0, 1.0};
    for (const auto& p : panels) extent = extent.cwiseMax(p.map.bounds_max - p.map.bounds_min + Vec2(0.4, 0.4));
    px_per_m = std::min(40.0, 520.0 / extent.maxCoeff());
    pw = std::max(340.0, extent.x() * px_per_m + 2 * margin);
    size_t title_lines = 1;
    for (const auto& p : panels) {
      titles.push_back(measure.wrap(p.title, 13, true, pw - 2 * margin));
      title_lines = std::max(title_lines, titles.back().size());
    }
    title_h = 16.0 * title_lines + 8;
    ph = title_h + extent.y() * px_per_m + 2 * margin + 10;
    cols = std::min<int>(pw > 400 ? 3 : 4, panels.size()), rows = (panels.size() + cols - 1) / cols;
    bool several = false;
    for (const auto& p : panels)
      for (const auto& o : p.other_followers) several = several || !o.empty();
    const std::string legend_text =
        std::string(several ? "leader solid, first follower dashed, the others dotted (finer to coarser), dot = start; "
                            : "leader solid, follower dashed, dot = start; ") +
        "green circle = goal, dashed green = gates; "
        "outcomes: S success, T timeout, L / F / P leader / follower / pair collision";
    legend = measure.wrap(legend_text, 11, false, cols * pw - 20);
  }
  PanelView view(size_t k, const Map& m) const {
    return {(k % cols) * pw, (k / cols) * ph, margin, title_h, px_per_m, m.bounds_min - Vec2(0.2, 0.2),
            m.bounds_max + Vec2(0.2, 0.2)};
  }
};

}  // namespace

Frame renderFrame(const Map& map, const std::vector<Pose2>& leader_path, const std::vector<Pose2>& follower_path,
                  double robot_radius_m, double px_per_m) {
  if (!(px_per_m >= 5 && px_per_m <= 200)) throw std::invalid_argument("pixels per metre must be in [5, 200]");
  const PanelView v{0, 0, 10, 0, px_per_m, map.bounds_min - Vec2(0.2, 0.2), map.bounds_max + Vec2(0.2, 0.2)};
  Frame f;
  f.width = static_cast<int>(std::ceil((v.hi.x() - v.lo.x()) * px_per_m + 2 * v.margin));
  f.height = static_cast<int>(std::ceil((v.hi.y() - v.lo.y()) * px_per_m + 2 * v.margin));
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, f.width, f.height);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  drawRoom(cr, map, v);
  TrajectoryPanel p;
  p.leader = {leader_path};
  p.follower = {follower_path};
  drawEpisodes(cr, p, v);
  auto robot = [&](const Pose2& q, const double* col) {
    cairo_set_source_rgb(cr, col[0], col[1], col[2]);
    cairo_arc(cr, v.x(q.x), v.y(q.y), robot_radius_m * px_per_m, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, v.x(q.x), v.y(q.y));
    cairo_line_to(cr, v.x(q.x + robot_radius_m * std::cos(q.theta)), v.y(q.y + robot_radius_m * std::sin(q.theta)));
    cairo_stroke(cr);
  };
  const double follower_col[3] = {1.0, 0.5, 0.05};
  if (!follower_path.empty()) robot(follower_path.back(), follower_col);
  if (!leader_path.empty()) robot(leader_path.back(), kPalette[0]);
  cairo_destroy(cr);
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  f.rgb.resize(size_t(f.width) * f.height * 3);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      uint32_t px;
      std::memcpy(&px, data + size_t(y) * stride + 4 * x, 4);  // native-endian xRGB
      unsigned char* o = &f.rgb[(size_t(y) * f.width + x) * 3];
      o[0] = (px >> 16) & 0xff, o[1] = (px >> 8) & 0xff, o[2] = px & 0xff;
    }
  cairo_surface_destroy(s);
  return f;
}

void writeTrajectoryFigure(const std::vector<TrajectoryPanel>& panels, const std::filesystem::path& stem) {
  if (panels.empty()) return;
  const Measure measure;
  const TrajectoryLayout lay(panels, measure);
  const int w = static_cast<int>(lay.cols * lay.pw), h = static_cast<int>(lay.rows * lay.ph + 16 * lay.legend.size() + 12);
  render(stem, w, h, [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t k = 0; k < panels.size(); ++k) {
      const TrajectoryPanel& p = panels[k];
      const PanelView v = lay.view(k, p.map);
      cairo_set_source_rgb(cr, 0, 0, 0);
      lines(cr, v.ox + v.margin, v.oy + 18, lay.titles[k], 13, true, 16);
      drawRoom(cr, p.map, v);
      drawEpisodes(cr, p, v);
      cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
      // One letter per drawn episode, in the order of their colours, so that it always fits.
      std::string outcomes = "outcomes:";
      for (const auto& o : p.outcomes) outcomes += std::string(" ") + outcomeCode(o);
      text(cr, v.ox + v.margin, v.oy + lay.ph - 4, outcomes, 10);
    }
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    lines(cr, 10, lay.rows * lay.ph + 18, lay.legend, 11, false, 16);
  });
}

namespace {
/// A bold title (its lines from height `title_y` down) and the axes of the plot box (l, t)-(r, b).
void titleAndAxes(cairo_t* cr, const std::vector<std::string>& title, double title_y, double l, double t, double r,
                  double b) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  lines(cr, l, title_y, title, 13, true, 16);
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, l, t);
  cairo_line_to(cr, l, b);
  cairo_line_to(cr, r, b);
  cairo_stroke(cr);
}
}  // namespace

void writeFormationErrorFigure(const std::vector<ErrorPanel>& panels, const std::filesystem::path& stem) {
  if (panels.empty()) return;
  const int cols = std::min<int>(3, panels.size()), rows = (panels.size() + cols - 1) / cols;
  const double pw = 500, legend_w = 95;  // each panel's legend to the right of its axes, clear of the curves
  const Measure measure;
  std::vector<std::vector<std::string>> titles;
  size_t title_lines = 1;
  for (const auto& p : panels) {
    titles.push_back(measure.wrap(p.title, 13, true, pw - 70));
    title_lines = std::max(title_lines, titles.back().size());
  }
  const double title_h = 16.0 * (title_lines - 1) + 16, ph = 300 + title_h;  // the title, then the axis label
  render(stem, static_cast<int>(cols * pw), static_cast<int>(rows * ph), [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (size_t k = 0; k < panels.size(); ++k) {
      const ErrorPanel& p = panels[k];
      const double ox = (k % cols) * pw, oy = (k / cols) * ph;
      const double l = ox + 55, r = ox + pw - 15 - legend_w, t = oy + 30 + title_h, b = oy + ph - 40;
      double tmax = 1.0, emax = 0.1;
      for (const auto& s : p.series) {
        if (!s.t_s.empty()) tmax = std::max(tmax, s.t_s.back());
        for (double v : s.mean) if (std::isfinite(v)) emax = std::max(emax, v);
      }
      emax *= 1.1;
      auto X = [&](double x) { return l + (r - l) * x / tmax; };
      auto Y = [&](double y) { return b - (b - t) * y / emax; };
      titleAndAxes(cr, titles[k], oy + 20, l, t, r, b);
      for (int i = 0; i <= 4; ++i) {
        const double yv = emax * i / 4, xv = tmax * i / 4;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f", yv);
        text(cr, ox + 8, Y(yv) + 4, buf, 10);
        std::snprintf(buf, sizeof buf, "%.0f", xv);
        text(cr, X(xv) - 6, b + 14, buf, 10);
      }
      text(cr, (l + r) / 2 - 20, b + 30, "time (s)", 11);
      text(cr, ox + 8, t - 10, "|d_pair - d_des| (m)", 10);
      for (size_t s = 0; s < p.series.size(); ++s) {
        const auto& se = p.series[s];
        const double* col = kPalette[s % kColors];
        cairo_set_source_rgb(cr, col[0], col[1], col[2]);
        cairo_set_line_width(cr, 1.6);
        bool started = false;
        for (size_t i = 0; i < se.t_s.size(); ++i) {
          if (!std::isfinite(se.mean[i])) continue;
          if (!started) cairo_move_to(cr, X(se.t_s[i]), Y(se.mean[i])), started = true;
          else cairo_line_to(cr, X(se.t_s[i]), Y(se.mean[i]));
        }
        cairo_stroke(cr);
        cairo_rectangle(cr, r + 12, t + 4 + 15 * s, 12, 3);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        text(cr, r + 28, t + 9 + 15 * s, se.label, 10);
      }
    }
  });
}

void writeSuccessFigure(const std::vector<SuccessCurve>& curves, const SuccessAxis& axis,
                        const std::filesystem::path& stem) {
  if (curves.empty()) return;
  const Measure measure;
  double legend_w = 0;
  for (const auto& c : curves) legend_w = std::max(legend_w, measure.width(c.label, 10));
  const double plot_w = 450, W = 60 + plot_w + 50 + legend_w + 15;
  const std::vector<std::string> title = measure.wrap(axis.title, 13, true, W - 80);
  const double t = 40 + 16.0 * (title.size() - 1);
  const double H = std::max(t + 310, t + 40 + 16.0 * curves.size());
  render(stem, static_cast<int>(W), static_cast<int>(H), [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    const double l = 60, r = l + plot_w, b = H - 50;
    int xmin = curves[0].x.empty() ? 0 : curves[0].x.front(), xmax = xmin;
    for (const auto& c : curves)
      for (int x : c.x) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    for (const auto& [x, label] : axis.ticks) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    if (xmax == xmin) xmax = xmin + 1;
    auto X = [&](double d) { return l + 30 + (r - l - 60) * (d - xmin) / (xmax - xmin); };  // clear of the axis
    auto Y = [&](double v) { return b - (b - t) * v; };
    titleAndAxes(cr, title, 24, l, t, r, b);
    for (int i = 0; i <= 4; ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%d%%", 25 * i);
      text(cr, l - 40, Y(0.25 * i) + 4, buf, 10);
      cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
      cairo_move_to(cr, l + 1, Y(0.25 * i));
      cairo_line_to(cr, r, Y(0.25 * i));
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
    }
    std::vector<std::pair<int, std::string>> ticks = axis.ticks;
    if (ticks.empty()) {
      std::set<int> xs;
      for (const auto& c : curves) xs.insert(c.x.begin(), c.x.end());
      for (int x : xs) ticks.push_back({x, std::to_string(x)});
    }
    for (const auto& [x, label] : ticks) text(cr, X(x) - 0.5 * measure.width(label, 10), b + 14, label, 10);
    text(cr, 0.5 * (l + r) - 0.5 * measure.width(axis.x_label, 11), b + 32, axis.x_label, 11);
    text(cr, 8, b + 32, "success (95% interval)", 10);
    for (size_t k = 0; k < curves.size(); ++k) {
      const SuccessCurve& c = curves[k];
      const double* col = kPalette[k % kColors];
      const double off = (static_cast<double>(k) - 0.5 * (curves.size() - 1)) * 3.0;  // keep bars apart
      cairo_set_source_rgb(cr, col[0], col[1], col[2]);
      cairo_set_line_width(cr, 1.8);
      for (size_t i = 0; i < c.x.size(); ++i) {
        if (i == 0) cairo_move_to(cr, X(c.x[i]) + off, Y(c.success[i]));
        else cairo_line_to(cr, X(c.x[i]) + off, Y(c.success[i]));
      }
      cairo_stroke(cr);
      cairo_set_line_width(cr, 1.2);
      for (size_t i = 0; i < c.x.size(); ++i) {
        const double x = X(c.x[i]) + off;
        cairo_move_to(cr, x, Y(c.lo[i]));
        cairo_line_to(cr, x, Y(c.hi[i]));
        cairo_stroke(cr);
        cairo_arc(cr, x, Y(c.success[i]), 2.5, 0, 2 * M_PI);
        cairo_fill(cr);
      }
      cairo_rectangle(cr, r + 20, t + 6 + 16 * k, 14, 3);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, r + 40, t + 11 + 16 * k, c.label, 10);
    }
  });
}

namespace {
/// A tick step of 1, 2, 2.5 or 5 times a power of ten that splits `span` into about four parts.
double niceStep(double span) {
  const double raw = span / 4, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

/// The y range of a panel and its tick step: [0, 1] by quarters for percentages, else from
/// min(0, lowest) to the highest value, widened to whole ticks (a flat series gets a unit range).
struct YAxis {
  double lo, hi, step;
};
YAxis yAxis(const LinePanel& p) {
  if (p.percent) return {0.0, 1.0, 0.25};
  double lo = 0.0, hi = -INFINITY;
  for (const auto& s : p.series)
    for (double v : s.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(hi) || hi <= lo) hi = lo + 1.0;
  const double step = niceStep(hi - lo);
  return {std::floor(lo / step) * step, std::ceil(hi / step) * step, step};
}

/// One series as a polyline in the box, broken at non-finite points, and its marks.
void drawSeries(cairo_t* cr, const LineSeries& s, const std::function<double(double)>& X,
                const std::function<double(double)>& Y, double t, double b) {
  cairo_set_line_width(cr, 1.6);
  bool started = false;
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.y[i])) {
      started = false;
      continue;
    }
    if (!started) cairo_move_to(cr, X(s.x[i]), Y(s.y[i])), started = true;
    else cairo_line_to(cr, X(s.x[i]), Y(s.y[i]));
  }
  cairo_stroke(cr);
  const double dash[] = {4.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_line_width(cr, 1.0);
  for (double m : s.marks) {
    cairo_move_to(cr, X(m), t);
    cairo_line_to(cr, X(m), b);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}
}  // namespace

void writeLineFigure(const std::vector<LinePanel>& panels, const std::string& title, const std::string& x_label,
                     const std::filesystem::path& stem) {
  if (panels.empty()) return;
  const Measure measure;
  const std::vector<LineSeries>& legend = panels.front().series;
  double legend_w = 0;
  for (const auto& s : legend) legend_w = std::max(legend_w, measure.width(s.label, 10));
  const int cols = std::min<int>(2, panels.size()), rows = (panels.size() + cols - 1) / cols;
  const double pw = 420, ph = 250, W = cols * pw + 40 + legend_w + 15;
  const std::vector<std::string> head = measure.wrap(title, 13, true, W - 40);
  const double top = 20 + 16.0 * head.size();
  const double H = std::max(top + rows * ph, top + 30 + 16.0 * legend.size());
  double xmax = 1.0;
  for (const auto& p : panels)
    for (const auto& s : p.series)
      for (double x : s.x) xmax = std::max(xmax, x);
  render(stem, static_cast<int>(W), static_cast<int>(H), [&](cairo_t* cr) {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    lines(cr, 20, 24, head, 13, true, 16);
    for (size_t k = 0; k < panels.size(); ++k) {
      const LinePanel& p = panels[k];
      const double ox = (k % cols) * pw, oy = top + (k / cols) * ph;
      const double l = ox + 60, r = ox + pw - 20, t = oy + 36, b = oy + ph - 42;
      const YAxis ya = yAxis(p);
      const double ylo = ya.lo, yhi = ya.hi;
      auto X = [&](double x) { return l + (r - l) * x / xmax; };
      auto Y = [&](double y) { return b - (b - t) * (y - ylo) / (yhi - ylo); };
      const std::string panel_title = measure.wrap(p.title, 12, true, r - l).front();
      titleAndAxes(cr, {}, 0, l, t, r, b);
      text(cr, l, oy + 16, panel_title, 12, true);
      text(cr, l, t - 6, p.y_label, 10);
      char buf[32];
      for (int i = 0; ylo + i * ya.step <= yhi + 1e-9 * ya.step; ++i) {
        const double yv = ylo + i * ya.step;
        if (p.percent) std::snprintf(buf, sizeof buf, "%.0f%%", 100 * yv);
        else std::snprintf(buf, sizeof buf, "%.4g", std::abs(yv) < 1e-9 * ya.step ? 0.0 : yv);
        text(cr, l - 8 - measure.width(buf, 10), Y(yv) + 4, buf, 10);
      }
      for (int i = 0; i <= 4; ++i) {
        std::snprintf(buf, sizeof buf, "%.0f", xmax * i / 4);
        text(cr, X(xmax * i / 4) - 0.5 * measure.width(buf, 10), b + 14, buf, 10);
      }
      text(cr, 0.5 * (l + r) - 0.5 * measure.width(x_label, 11), b + 30, x_label, 11);
      for (size_t s = 0; s < p.series.size(); ++s) {
        const double* col = kPalette[s % kColors];
        cairo_set_source_rgb(cr, col[0], col[1], col[2]);
        drawSeries(cr, p.series[s], X, Y, t, b);
      }
      cairo_set_source_rgb(cr, 0, 0, 0);
    }
    const double lx = cols * pw + 20;
    for (size_t s = 0; s < legend.size(); ++s) {
      const double* col = kPalette[s % kColors];
      cairo_set_source_rgb(cr, col[0], col[1], col[2]);
      cairo_rectangle(cr, lx, top + 36 + 16 * s, 14, 3);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, lx + 20, top + 41 + 16 * s, legend[s].label, 10);
    }
  });
}

}  // namespace fb
