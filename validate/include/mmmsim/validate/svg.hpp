#pragma once
// Minimal SVG building blocks for the HTML reports (check and adapt): a plot area mapping
// data to pixels, polylines thinned to at most two points per pixel column (min and max, so
// peaks survive), rectangles, lines and text. Output is plain SVG 1.1 markup.
#include <string>
#include <vector>

namespace mmmsim::validate::svg {

/// Escapes &, <, >, " for HTML/SVG text and attributes.
std::string escape(const std::string& text);
/// Standard base64 (with padding), for images embedded in a report as data: URLs.
std::string base64(const std::string& bytes);

struct Plot {
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;  ///< data range
  int width = 900, height = 160;                       ///< whole SVG in px
  int left = 64, right = 12, top = 18, bottom = 26;    ///< margins in px

  double px(double x) const;
  double py(double y) const;
  /// Opens the <svg> with a frame, y ticks at the range ends and x ticks in seconds; `title`
  /// goes top left.
  std::string begin(const std::string& title, const std::string& x_label = "t [s]") const;
  static std::string end() { return "</svg>\n"; }
  /// Polyline through (x[i], y[i]); non-finite points break the line.
  std::string line(const std::vector<double>& x, const std::vector<double>& y, const std::string& colour, double stroke = 1.2) const;
  std::string hline(double y, const std::string& colour, bool dashed) const;
  /// Full-height band from x0 to x1 (data units).
  std::string band(double x0, double x1, const std::string& colour, double opacity) const;
  /// Rectangle in data x and pixel y.
  std::string bar(double x0, double x1, double y_px, double h_px, const std::string& colour, const std::string& tooltip) const;
  std::string label(double x_px, double y_px, const std::string& text, const std::string& anchor = "start", int size = 11) const;
};

}  // namespace mmmsim::validate::svg
