// The summary as one self-contained HTML page: verdicts, reasons by frequency, the joint × reason
// heat map (cell shade ∝ log of the findings), worst items linked to their reports, errors, timing.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mmmsim/batch/merge.hpp"
#include "mmmsim/validate/svg.hpp"

namespace mmmsim::batch {
using json = nlohmann::ordered_json;
namespace {

// The reports' one HTML escaping (&, <, >, ").
std::string esc(const std::string& s) { return validate::svg::escape(s); }

std::string str(const json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

std::string link(const json& item) {
  const std::string input = esc(item["input"].get<std::string>());
  if (const auto o = item.find("outputs"); o != item.end())
    for (const char* key : {"html", "report"})
      if (o->contains(key)) return fmt::format("<a href=\"{}\">{}</a>", esc((*o)[key].get<std::string>()), input);
  return input;
}

}  // namespace

std::string summaryHtml(const json& s) {
  std::string h = R"(<!doctype html><html><head><meta charset="utf-8"><title>mmmsim batch summary</title><style>
body{font-family:sans-serif;margin:2em;max-width:80em}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}
td.l,th.l{text-align:left}th.v{writing-mode:vertical-rl;transform:rotate(180deg)}.pass{color:#070}.fail{color:#a00}.error{color:#a60}
</style></head><body>
)";
  std::string commands;
  for (const json& c : s["commands"]) commands += (commands.empty() ? "" : ", ") + str(c);
  h += fmt::format("<h1>mmmsim batch {}: {} items</h1>\n<p>", esc(commands), s["items"].get<long long>());
  for (const auto& [v, n] : s["verdicts"].items()) h += fmt::format("<span class=\"{0}\"><b>{0}</b> {1}</span> &nbsp; ", esc(v), n.get<long long>());
  h += "</p>\n<h2>Reason codes by frequency</h2>\n<table><tr><th class=l>code</th><th>findings</th><th>items</th></tr>\n";
  for (const json& r : s["reasons"])
    h += fmt::format("<tr><td class=l>{}</td><td>{}</td><td>{}</td></tr>\n", esc(str(r["code"])), r["findings"].get<long long>(), r["items"].get<long long>());
  h += "</table>\n";

  const json& heat = s["heatmap"];
  if (!heat["rows"].empty()) {
    long long peak = 1;
    for (const json& r : heat["rows"])
      for (const json& c : r["counts"]) peak = std::max(peak, c.get<long long>());
    h += "<h2>Joint × reason (findings across the database)</h2>\n<table><tr><th class=l>joint / pair</th><th>items</th>";
    for (const json& c : heat["codes"]) h += fmt::format("<th class=v>{}</th>", esc(str(c)));
    h += "</tr>\n";
    for (const json& r : heat["rows"]) {
      h += fmt::format("<tr><td class=l>{}</td><td>{}</td>", esc(str(r["name"])), r["items"].get<long long>());
      for (const json& c : r["counts"]) {
        const long long n = c.get<long long>();
        const double f = n > 0 ? std::log1p(static_cast<double>(n)) / std::log1p(static_cast<double>(peak)) : 0.0;
        h += n ? fmt::format("<td style=\"background:rgba(200,30,30,{:.2f})\">{}</td>", 0.1 + 0.8 * f, n) : std::string("<td></td>");
      }
      h += "</tr>\n";
    }
    h += "</table>\n";
  }

  if (!s["worst"].empty()) {
    h += "<h2>Worst items</h2>\n<table><tr><th class=l>item (report)</th><th>findings</th><th class=l>codes</th></tr>\n";
    for (const json& w : s["worst"]) {
      std::string codes;
      for (const auto& [c, n] : w["counts"].items())
        if (n.get<long long>() > 0) codes += fmt::format("{}{} {}", codes.empty() ? "" : ", ", c, n.get<long long>());
      h += fmt::format("<tr><td class=l>{}</td><td>{}</td><td class=l>{}</td></tr>\n", link(w), w["findings"].get<long long>(), esc(codes));
    }
    h += "</table>\n";
  }
  if (!s["errors"].empty()) {
    h += "<h2>Items in error</h2>\n<table><tr><th class=l>item</th><th class=l>message</th></tr>\n";
    for (const json& e : s["errors"]) h += fmt::format("<tr><td class=l>{}</td><td class=l>{}</td></tr>\n", esc(str(e["input"])), esc(str(e["error"])));
    h += "</table>\n";
  }
  const json& t = s["timing"];
  h += fmt::format("<h2>Timing</h2>\n<p>wall {:.1f} s, {:.0f} items/hour; per item: mean {:.1f} ms, median {:.1f} ms, p95 {:.1f} ms, max {:.1f} ms</p>\n",
                   t["wall_s"].get<double>(), t["items_per_hour"].get<double>(), t["item_ms"]["mean"].get<double>(), t["item_ms"]["median"].get<double>(),
                   t["item_ms"]["p95"].get<double>(), t["item_ms"]["max"].get<double>());
  h += "</body></html>\n";
  return h;
}

}  // namespace mmmsim::batch
