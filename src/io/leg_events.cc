#include "terrapod/io/leg_events.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "terrapod/io/csv_table.h"
#include "terrapod/io/input_error.h"

namespace terrapod {
namespace {

// One leg's columns in the log, and its cells in one row.
struct LegColumns {
  int phase, mode, search, foothold, contact, link_contact, foot_x, foot_z;
};

struct LegRow {
  std::string phase, mode, foothold;
  int search = 0;
  bool contact = false, on_link = false;  // on a link with the foot off the ground
  double x = 0.0, z = 0.0;
};

double Number(const CsvTable& table, std::size_t r, int column, const std::string& name) {
  const std::string& cell = table.rows[r][column];
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || !std::isfinite(value)) {
    throw InputError(table.path, "row " + std::to_string(table.line[r]) + ", " + name, "a number",
                     cell);
  }
  return value;
}

bool Flag(const CsvTable& table, std::size_t r, int column, const std::string& name) {
  const std::string& cell = table.rows[r][column];
  if (cell != "0" && cell != "1") {
    throw InputError(table.path, "row " + std::to_string(table.line[r]) + ", " + name, "0 or 1",
                     cell);
  }
  return cell == "1";
}

LegRow ReadLegRow(const CsvTable& table, std::size_t r, const LegColumns& c, const std::string& l) {
  LegRow row;
  row.phase = table.rows[r][c.phase];
  row.mode = table.rows[r][c.mode];
  row.foothold = table.rows[r][c.foothold];
  const double search = Number(table, r, c.search, l + "search");
  if (search < 0 || search != std::floor(search)) {
    throw InputError(table.path, "row " + std::to_string(table.line[r]) + ", " + l + "search",
                     "a whole number, at least 0", table.rows[r][c.search]);
  }
  row.search = static_cast<int>(search);
  row.contact = Flag(table, r, c.contact, l + "contact");
  row.on_link = Flag(table, r, c.link_contact, l + "link_contact") && !row.contact;
  row.x = Number(table, r, c.foot_x, l + "foot_x");
  row.z = Number(table, r, c.foot_z, l + "foot_z");
  return row;
}

// What changed for the leg from one tick to the next, as events. `away` is kept from tick to
// tick: the leg is off its foothold (stepping, lifted back, searching) until it is down again;
// a supporting leg's brief descents under ground accommodation are not events.
void Compare(const LegRow& before, const LegRow& now, double t, int leg, bool& away,
             LegSummary& sum, std::vector<LegEvent>& out) {
  auto add = [&](const std::string& what) { out.push_back({t, leg, what, now.x, now.z}); };
  if (now.phase == "lift" && before.phase != "lift") {
    if (before.foothold == "lift_back" || before.mode == "failed") {
      add("lifted back toward its last foothold");
      ++sum.lifts_back;
    } else {
      add("lifts for a step");
      ++sum.steps;
    }
    away = true;
  }
  if (now.phase == "skip" && before.phase != "skip") {
    add("skips: its move is blocked");
    ++sum.skips;
  }
  if (now.search == 1 && before.search != 1) {
    add("searches: no ground at the bottom of its reach");
    ++sum.searches;
    away = true;
  }
  if (now.mode == "support" && before.mode != "support" && away) {
    std::string what =
        before.search > 0 ? "down at search position " + std::to_string(before.search) : "down";
    if (now.foothold == "trial") what += ", on trial (lower than its last foothold)";
    if (now.foothold == "watched") what += ", watched for sinking";
    add(what);
    away = false;
  }
  if (now.foothold == "lift_back" && before.foothold != "lift_back") {
    add("foothold failed (it sank, or failed its trial)");
    ++sum.footholds_failed;
    away = true;
  } else if (now.mode == "failed" && before.mode != "failed" && before.search > 0) {
    add("search failed after " + std::to_string(before.search) + " positions");
    ++sum.searches_failed;
  }
}

// A rest on a link shorter than this is a shin brushing the ground as the leg moves.
constexpr double kShortestRest = 0.1;  // s

void AddRest(int leg, const LegRow& from, double since, double until, bool to_end,
             std::vector<LegEvent>& out) {
  if (until - since < kShortestRest) return;
  char what[96];
  std::snprintf(what, sizeof what, "rests on a link, foot off the ground, %s%.2f s",
                to_end ? "to the end: " : "", until - since);
  out.push_back({since, leg, what, from.x, from.z});
}

}  // namespace

LegEvents ReadLegEvents(const std::string& path) {
  const CsvTable table = ReadCsvTable(path);
  const int time = table.RequireColumn("time", "a time column (a log of terrapod run --log)");
  int legs = 0;
  while (table.Column("leg" + std::to_string(legs + 1) + "_phase") >= 0) ++legs;
  if (legs < 1) {
    throw InputError(path, "header",
                     "leg1_phase, leg2_phase, ... columns (a log of terrapod run --log)", "none");
  }
  std::vector<LegColumns> columns(legs);
  for (int i = 0; i < legs; ++i) {
    const std::string l = "leg" + std::to_string(i + 1) + "_";
    const std::string expected = "a " + l + "mode column (a log of terrapod run --log)";
    auto need = [&](const char* name) { return table.RequireColumn(l + name, expected); };
    columns[i] = {need("phase"),   need("mode"),         need("search"), need("foothold"),
                  need("contact"), need("link_contact"), need("foot_x"), need("foot_z")};
  }
  const int drive = table.Column("drive_mode");  // optional
  if (table.rows.empty()) throw InputError(path, "rows", "at least one tick", "none");

  LegEvents result;
  result.per_leg.resize(legs);
  std::vector<LegRow> before(legs);
  std::vector<bool> away(legs, false);
  std::vector<double> link_since(legs, -1.0);
  std::vector<LegRow> link_from(legs);
  std::string drive_before;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const double t = Number(table, r, time, "time");
    for (int i = 0; i < legs; ++i) {
      const std::string l = "leg" + std::to_string(i + 1) + "_";
      const LegRow now = ReadLegRow(table, r, columns[i], l);
      if (r > 0) {
        bool leg_away = away[i];
        Compare(before[i], now, t, i + 1, leg_away, result.per_leg[i], result.events);
        away[i] = leg_away;
      }
      if (now.on_link && link_since[i] < 0) {
        link_since[i] = t;
        link_from[i] = now;
      }
      if (!now.on_link && link_since[i] >= 0) {
        result.per_leg[i].on_link += t - link_since[i];
        AddRest(i + 1, link_from[i], link_since[i], t, false, result.events);
        link_since[i] = -1.0;
      }
      before[i] = now;
    }
    if (drive >= 0) {
      const std::string& mode = table.rows[r][drive];
      if (r > 0 && mode != drive_before) {
        result.events.push_back({t, 0, "driving: " + drive_before + " -> " + mode, 0.0, 0.0});
      }
      drive_before = mode;
    }
  }
  const double end = Number(table, table.rows.size() - 1, time, "time");
  for (int i = 0; i < legs; ++i) {
    if (link_since[i] < 0) continue;
    result.per_leg[i].on_link += end - link_since[i];
    AddRest(i + 1, link_from[i], link_since[i], end, true, result.events);
  }
  std::stable_sort(result.events.begin(), result.events.end(),
                   [](const LegEvent& a, const LegEvent& b) { return a.time < b.time; });
  return result;
}

std::string FormatLegEvents(const LegEvents& events, int leg) {
  std::string text =
      "   time  leg  event                                                      foot x, z (m)\n";
  char line[256];
  for (const LegEvent& e : events.events) {
    if (leg != 0 && e.leg != 0 && e.leg != leg) continue;
    if (e.leg == 0) {
      std::snprintf(line, sizeof line, "%7.2f    -  %s\n", e.time, e.what.c_str());
    } else {
      std::snprintf(line, sizeof line, "%7.2f %4d  %-56s %6.3f %6.3f\n", e.time, e.leg,
                    e.what.c_str(), e.x, e.z);
    }
    text += line;
  }
  text +=
      "\nleg  steps  lifts back  searches  failed searches  failed footholds  skips  on a link "
      "(s)\n";
  for (std::size_t i = 0; i < events.per_leg.size(); ++i) {
    if (leg != 0 && static_cast<int>(i) + 1 != leg) continue;
    const LegSummary& s = events.per_leg[i];
    std::snprintf(line, sizeof line, "%3zu %6d %11d %9d %16d %17d %6d %14.2f\n", i + 1, s.steps,
                  s.lifts_back, s.searches, s.searches_failed, s.footholds_failed, s.skips,
                  s.on_link);
    text += line;
  }
  return text;
}

}  // namespace terrapod
