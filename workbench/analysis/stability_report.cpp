// The stability map's tables: stability.csv, the Markdown maps (terminal and README) and
// report.html.
#include "workbench/analysis/stability_map.hpp"

#include <fmt/format.h>
#include <iterator>
#include <map>

namespace sb {
namespace {

const char* const kColumns[] = {"map",
                                "method",
                                "x_key",
                                "x",
                                "y_key",
                                "y",
                                "outcome",
                                "exit_code",
                                "balance_error",
                                "max_speed_m_s",
                                "speed_bound_m_s",
                                "finite",
                                "stop_step",
                                "stop_time_s",
                                "stop_body",
                                "stop_particle",
                                "wall_time_s",
                                "run",
                                "why"};

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (!v.is_string()) return v.dump();
  std::string s = v.get<std::string>(), q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return s.find_first_of(",\"\n") == std::string::npos ? s : q + "\"";
}

const nlohmann::json* find_cell(const std::vector<nlohmann::json>& rows, std::size_t map,
                                const std::string& x, const std::string& y) {
  for (const auto& r : rows)
    if (r["map"] == map && r["x"] == x && r["y"] == y) return &r;
  return nullptr;
}

// One cell of a map: the outcome and what backs it (where it stopped; balance error and the
// fastest particle against the elastic bound where it finished).
std::string cell_text(const nlohmann::json* r) {
  if (!r) return "-";
  const std::string outcome = (*r)["outcome"];
  if (outcome == "stopped") {
    const double t = (*r)["stop_time_s"];
    const std::string body = (*r)["stop_body"];
    return t >= 0 ? fmt::format("stopped {:.3g} us{}", t * 1e6, body.empty() ? "" : " " + body)
                  : "stopped";
  }
  if (outcome == "refused" || outcome == "failed") return outcome;
  return fmt::format("{} {:+.2f} %, v/bound {:.2f}", outcome,
                     100 * (*r)["balance_error"].get<double>(),
                     (*r)["max_speed_m_s"].get<double>() / (*r)["speed_bound_m_s"].get<double>());
}

const std::map<std::string, const char*>& colours() {
  static const std::map<std::string, const char*> c = {
      {"stable", "#b7e1b7"},  {"warned", "#f3e79b"},  {"above_bound", "#f6b26b"},
      {"stopped", "#ea9999"}, {"refused", "#d0d0d0"}, {"failed", "#9e7bb5"}};
  return c;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s)
    o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

} // namespace

std::string stability_csv(const std::vector<nlohmann::json>& rows) {
  std::string s;
  for (const char* c : kColumns)
    s += std::string(s.empty() ? "" : ",") + c;
  s += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < std::size(kColumns); ++i)
      s += (i ? "," : "") + (r.contains(kColumns[i]) ? csv_cell(r[kColumns[i]]) : std::string());
    s += "\n";
  }
  return s;
}

std::string stability_markdown(const std::vector<StabilityMap>& maps,
                               const std::vector<nlohmann::json>& rows) {
  std::string s;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const auto& map = maps[m];
    s += fmt::format("\n{}: {} (columns) x {} (rows)\n\n| {} \\ {} |", map.method, map.x.label,
                     map.y.label, map.y.label, map.x.label);
    for (const auto& x : map.x.values)
      s += " " + x + " |";
    s += "\n|---|";
    for (std::size_t i = 0; i < map.x.values.size(); ++i)
      s += "---|";
    s += "\n";
    for (const auto& y : map.y.values) {
      s += "| " + y + " |";
      for (const auto& x : map.x.values)
        s += " " + cell_text(find_cell(rows, m, x, y)) + " |";
      s += "\n";
    }
  }
  return s;
}

std::string stability_html(const std::string& case_name, const std::vector<StabilityMap>& maps,
                           const std::vector<nlohmann::json>& rows) {
  std::string s = fmt::format(
      "<!doctype html><html><head><meta charset=\"utf-8\"><title>stability map: {0}</title>"
      "<style>body{{font-family:sans-serif}} td,th{{border:1px solid #888;padding:4px 8px}} "
      "table{{border-collapse:collapse;margin-bottom:1em}}</style></head><body>"
      "<h1>Stability map: {0}</h1><p>Each cell is one run, the other settings at the case's "
      "values. stable: finished, no warning, |v| within the elastic bound of the layer stack; "
      "warned: finished with a warning; above_bound: a particle or node faster than that bound; "
      "stopped: the run stopped itself (exit 3, where and why below); refused: the input was "
      "refused before the run (exit 2); failed: anything else (a crash or a non-finite "
      "number).</p>",
      html_escape(case_name));
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const auto& map = maps[m];
    s += fmt::format("<h2>{}: {} x {}</h2><table><tr><th>{} \\ {}</th>", map.method, map.x.label,
                     map.y.label, map.y.label, map.x.label);
    for (const auto& x : map.x.values)
      s += "<th>" + html_escape(x) + "</th>";
    s += "</tr>";
    for (const auto& y : map.y.values) {
      s += "<tr><th>" + html_escape(y) + "</th>";
      for (const auto& x : map.x.values) {
        const auto* r = find_cell(rows, m, x, y);
        const auto c = r ? colours().find((*r)["outcome"].get<std::string>()) : colours().end();
        s += fmt::format("<td style=\"background:{}\">{}</td>",
                         c == colours().end() ? "#ffffff" : c->second, html_escape(cell_text(r)));
      }
      s += "</tr>";
    }
    s += "</table>";
  }
  s += "<h2>Every run</h2><table><tr><th>map</th><th>method</th><th>point</th><th>outcome</th>"
       "<th>why</th><th>run</th></tr>";
  for (const auto& r : rows)
    s += fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{} = {}, {} = {}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
        r["map"].get<std::size_t>(), r["method"].get<std::string>(),
        html_escape(r["x_key"].get<std::string>()), html_escape(r["x"].get<std::string>()),
        html_escape(r["y_key"].get<std::string>()), html_escape(r["y"].get<std::string>()),
        r["outcome"].get<std::string>(), html_escape(r["why"].get<std::string>()),
        r["run"].get<std::string>());
  return s + "</table></body></html>\n";
}

} // namespace sb
