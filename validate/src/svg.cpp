#include "mmmsim/validate/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mmmsim::validate::svg {

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}


std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

double Plot::px(double x) const {
  const double span = x_max > x_min ? x_max - x_min : 1;
  return left + (x - x_min) / span * (width - left - right);
}

double Plot::py(double y) const {
  const double span = y_max > y_min ? y_max - y_min : 1;
  return top + (y_max - y) / span * (height - top - bottom);
}

std::string Plot::begin(const std::string& title, const std::string& x_label) const {
  std::string s = fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" font-family="sans-serif">)",
                              width, height, width, height);
  s += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="#fff" stroke="#999"/>)", left, top, width - left - right,
                   height - top - bottom);
  s += label(left, top - 5, title, "start", 12);
  s += label(left - 4, py(y_max) + 4, fmt::format("{:.4g}", y_max), "end", 10);
  s += label(left - 4, py(y_min) + 4, fmt::format("{:.4g}", y_min), "end", 10);
  for (int i = 0; i <= 5; ++i) {
    const double x = x_min + (x_max - x_min) * i / 5.0;
    s += label(px(x), height - bottom + 13, fmt::format("{:.3g}", x), "middle", 10);
  }
  s += label(width - right, height - 3, x_label, "end", 10);
  return s;
}

std::string Plot::line(const std::vector<double>& x, const std::vector<double>& y, const std::string& colour, double stroke) const {
  // Per pixel column keep the first, min, max and last point, in order.
  std::string s;
  std::string points;
  auto flush = [&] {
    if (!points.empty()) s += fmt::format(R"(<polyline fill="none" stroke="{}" stroke-width="{}" points="{}"/>)", colour, stroke, points);
    points.clear();
  };
  const size_t n = std::min(x.size(), y.size());
  size_t i = 0;
  while (i < n) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      flush();
      ++i;
      continue;
    }
    const long column = std::lround(px(x[i]));
    size_t j = i, lo = i, hi = i;
    while (j < n && std::isfinite(x[j]) && std::isfinite(y[j]) && std::lround(px(x[j])) == column) {
      if (y[j] < y[lo]) lo = j;
      if (y[j] > y[hi]) hi = j;
      ++j;
    }
    size_t keep[4] = {i, std::min(lo, hi), std::max(lo, hi), j - 1};
    size_t last = n;
    for (size_t k : keep) {
      if (k == last) continue;
      points += fmt::format("{:.1f},{:.1f} ", px(x[k]), std::clamp(py(y[k]), -1e4, 1e4));
      last = k;
    }
    i = j;
  }
  flush();
  return s;
}

std::string Plot::hline(double y, const std::string& colour, bool dashed) const {
  if (!std::isfinite(y) || y < y_min || y > y_max) return "";
  return fmt::format(R"(<line x1="{}" x2="{}" y1="{:.1f}" y2="{:.1f}" stroke="{}"{}/>)", left, width - right, py(y), py(y), colour,
                     dashed ? R"( stroke-dasharray="4 3")" : "");
}

std::string Plot::band(double x0, double x1, const std::string& colour, double opacity) const {
  const double a = px(x0), b = std::max(px(x1), a + 1.5);
  return fmt::format(R"(<rect x="{:.1f}" y="{}" width="{:.1f}" height="{}" fill="{}" fill-opacity="{}"/>)", a, top, b - a,
                     height - top - bottom, colour, opacity);
}

std::string Plot::bar(double x0, double x1, double y_px, double h_px, const std::string& colour, const std::string& tooltip) const {
  const double a = px(x0), b = std::max(px(x1), a + 2.0);
  return fmt::format(R"(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="{}"><title>{}</title></rect>)", a, y_px, b - a,
                     h_px, colour, escape(tooltip));
}

std::string Plot::label(double x_px, double y_px, const std::string& text, const std::string& anchor, int size) const {
  return fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="{}" text-anchor="{}">{}</text>)", x_px, y_px, size, anchor, escape(text));
}

}  // namespace mmmsim::validate::svg
