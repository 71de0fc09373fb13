#include "terrapod/io/gait_diagram.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "terrapod/io/csv_table.h"
#include "terrapod/io/input_error.h"

namespace terrapod {
namespace {

// the ring from the token columns: token_A_B for consecutive ring neighbours A, B
std::vector<int> RingFromHeader(const std::vector<std::string>& header, int leg_count) {
  std::vector<int> ring;
  for (const std::string& name : header) {
    int a = 0, b = 0;
    if (std::sscanf(name.c_str(), "token_%d_%d", &a, &b) == 2) ring.push_back(a);
  }
  if (static_cast<int>(ring.size()) != leg_count) {  // an older log: paper order
    ring.clear();
    for (int i = 1; i <= leg_count; ++i) ring.push_back(i);
  }
  return ring;
}

const char* StyleOf(const std::string& phase) {
  if (phase == "lift" || phase == "transfer") return "stroke=\"#000\" stroke-width=\"6\"";
  if (phase == "descend") return "stroke=\"#999\" stroke-width=\"6\"";
  if (phase == "skip") return "stroke=\"#555\" stroke-width=\"6\"";
  if (phase == "search") return "stroke=\"#e08000\" stroke-width=\"6\"";
  return nullptr;
}

}  // namespace

GaitLog ReadGaitLog(const std::string& path) {
  const CsvTable table = ReadCsvTable(path);
  const int time = table.RequireColumn("time", "a time column");
  int legs = 0;
  while (table.Column("leg" + std::to_string(legs + 1) + "_phase") >= 0) ++legs;
  if (legs < 1) throw InputError(path, "header", "leg1_phase, leg2_phase, ... columns", "none");
  std::vector<int> phase(legs), contact(legs);
  for (int i = 0; i < legs; ++i) {
    const std::string l = "leg" + std::to_string(i + 1) + "_";
    phase[i] = table.Column(l + "phase");
    contact[i] = table.Column(l + "contact");  // optional
  }

  GaitLog log;
  log.ring = RingFromHeader(table.header, legs);
  log.has_contact = std::all_of(contact.begin(), contact.end(), [](int c) { return c >= 0; });
  log.phase.resize(legs);
  log.contact.resize(legs);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<std::string>& cells = table.rows[r];
    log.time.push_back(table.Number(r, time));
    for (int i = 0; i < legs; ++i) {
      log.phase[i].push_back(cells[phase[i]]);
      log.contact[i].push_back(contact[i] >= 0 && cells[contact[i]] == "1");
    }
  }
  if (log.time.empty()) throw InputError(path, "rows", "at least one tick", "none");
  return log;
}

std::string GaitDiagramSvg(const GaitLog& log, const std::string& title) {
  const double t0 = log.time.front(), t1 = std::max(log.time.back(), t0 + 1e-3);
  const double left = 60, right = 20, top = 40, row_height = 26;
  const double width = 1000, plot = width - left - right;
  const int rows = static_cast<int>(log.ring.size());
  const double height = top + rows * row_height + 50;  // room below the axis for its label
  auto x = [&](double t) { return left + (t - t0) / (t1 - t0) * plot; };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << left << "\" y=\"20\" font-size=\"14\">" << title << "</text>\n";
  for (int r = 0; r < rows; ++r) {
    const int leg = log.ring[r] - 1;
    const double y = top + r * row_height + row_height / 2;
    svg << "<text x=\"10\" y=\"" << y + 4 << "\">leg " << leg + 1 << "</text>\n";
    // runs of one style: a phase bar, or the thin dashed line of a foot on the ground
    std::size_t start = 0;
    auto style_at = [&](std::size_t k) -> std::string {
      const char* s = StyleOf(log.phase[leg][k]);
      if (s) return s;
      return log.contact[leg][k] ? "stroke=\"#000\" stroke-width=\"1\" stroke-dasharray=\"3,3\""
                                 : "";
    };
    for (std::size_t k = 1; k <= log.time.size(); ++k) {
      if (k < log.time.size() && style_at(k) == style_at(start)) continue;
      const std::string style = style_at(start);
      const double end = k < log.time.size() ? log.time[k] : log.time.back();
      if (!style.empty()) {
        svg << "<line x1=\"" << x(log.time[start]) << "\" y1=\"" << y << "\" x2=\"" << x(end)
            << "\" y2=\"" << y << "\" " << style << "/>\n";
      }
      start = k;
    }
  }
  // Rule 1 by the ground truth: both neighbours' feet off the ground, once each foot has touched
  // the ground (not the drop of the release)
  std::size_t landed = 0;
  for (const std::vector<bool>& c : log.contact) {
    landed =
        std::max(landed, static_cast<std::size_t>(std::find(c.begin(), c.end(), true) - c.begin()));
  }
  // pairs of ring neighbours (two legs make one pair, not two)
  const int pairs = !log.has_contact || rows < 2 ? 0 : (rows == 2 ? 1 : rows);
  for (int r = 0; r < pairs; ++r) {
    const int a = log.ring[r] - 1, b = log.ring[(r + 1) % rows] - 1;
    std::vector<double> ys = {top + (r + 1) * row_height};
    if (r == rows - 1) ys = {top, top + rows * row_height};  // the pair round the ring's end
    const auto both_off = [&](std::size_t k) { return !log.contact[a][k] && !log.contact[b][k]; };
    for (std::size_t k = landed; k < log.time.size(); ++k) {
      if (!both_off(k)) continue;
      std::size_t end = k;
      while (end + 1 < log.time.size() && both_off(end + 1)) ++end;
      const double t_end = end + 1 < log.time.size() ? log.time[end + 1] : log.time.back();
      for (double y : ys) {
        svg << "<line x1=\"" << x(log.time[k]) << "\" y1=\"" << y << "\" x2=\""
            << std::max(x(t_end), x(log.time[k]) + 1) << "\" y2=\"" << y
            << "\" stroke=\"#d00\" stroke-width=\"3\"/>\n";
      }
      k = end;
    }
  }
  const double axis = top + rows * row_height + 10;
  svg << "<line x1=\"" << left << "\" y1=\"" << axis << "\" x2=\"" << left + plot << "\" y2=\""
      << axis << "\" stroke=\"#000\"/>\n";
  const double span = t1 - t0;
  const double tick = span > 60 ? 10 : (span > 20 ? 5 : (span > 5 ? 1 : 0.5));
  for (double t = std::ceil(t0 / tick) * tick; t <= t1 + 1e-9; t += tick) {
    svg << "<line x1=\"" << x(t) << "\" y1=\"" << axis << "\" x2=\"" << x(t) << "\" y2=\""
        << axis + 4 << "\" stroke=\"#000\"/><text x=\"" << x(t) - 8 << "\" y=\"" << axis + 18
        << "\">" << t << "</text>\n";
  }
  svg << "<text x=\"" << left + plot - 40 << "\" y=\"" << axis + 32 << "\">time, s</text>\n";
  if (log.has_contact) {
    svg << "<text x=\"" << left << "\" y=\"" << axis + 32
        << "\" fill=\"#d00\">red: two ring neighbours' feet both off the ground</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write the file: " + std::strerror(errno));
  out << text;
  if (!out) throw InputError(path + ": cannot write the file: " + std::strerror(errno));
}

}  // namespace terrapod
