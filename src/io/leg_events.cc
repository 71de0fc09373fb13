#include "terrapod/io/leg_events.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

LegRow ReadLegRow(const CsvTable& table, std::size_t r, const LegColumns& c) {
  LegRow row;
  row.phase = table.rows[r][c.phase];
  row.mode = table.rows[r][c.mode];
  row.foothold = table.rows[r][c.foothold];
  const double search = table.Number(r, c.search);
  if (search < 0 || search != std::floor(search)) {
    throw InputError(table.path,
                     "row " + std::to_string(table.line[r]) + ", " + table.header[c.search],
                     "a whole number, at least 0", table.rows[r][c.search]);
  }
  row.search = static_cast<int>(search);
  row.contact = table.Flag(r, c.contact);
  row.on_link = table.Flag(r, c.link_contact) && !row.contact;
  row.x = table.Number(r, c.foot_x);
  row.z = table.Number(r, c.foot_z);
  return row;
}

// What is kept of a leg from one tick to the next.
struct LegTrack {
  LegRow before;             // its last row
  bool away = false;         // off its foothold (stepping, lifted back, searching) until down again
  double link_since = -1.0;  // s, when its rest on a link began, or -1
  LegRow link_from;          // the row it began in
};

// What changed for the leg from one tick to the next, as events. A supporting leg's brief
// descents under ground accommodation are not events (it is not away).
void Compare(const LegRow& now, double t, int leg, LegTrack& track, LegSummary& sum,
             std::vector<LegEvent>& out) {
  const LegRow& before = track.before;
  bool& away = track.away;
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

// Ends the leg's rest on a link at `until`: counted, and listed where it began if it lasted.
void EndRest(int leg, double until, bool to_end, LegTrack& track, LegSummary& sum,
             std::vector<LegEvent>& out) {
  const double lasted = until - track.link_since;
  sum.on_link += lasted;
  if (lasted >= kShortestRest) {
    char what[96];
    std::snprintf(what, sizeof what, "rests on a link, foot off the ground, %s%.2f s",
                  to_end ? "to the end: " : "", lasted);
    out.push_back({track.link_since, leg, what, track.link_from.x, track.link_from.z});
  }
  track.link_since = -1.0;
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
  std::vector<LegTrack> tracks(legs);
  std::string drive_before;
  double t = 0.0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    t = table.Number(r, time);
    for (int i = 0; i < legs; ++i) {
      LegTrack& track = tracks[i];
      const LegRow now = ReadLegRow(table, r, columns[i]);
      if (r > 0) Compare(now, t, i + 1, track, result.per_leg[i], result.events);
      if (now.on_link && track.link_since < 0) {
        track.link_since = t;
        track.link_from = now;
      }
      if (!now.on_link && track.link_since >= 0) {
        EndRest(i + 1, t, false, track, result.per_leg[i], result.events);
      }
      track.before = now;
    }
    if (drive >= 0) {
      const std::string& mode = table.rows[r][drive];
      if (r > 0 && mode != drive_before) {
        result.events.push_back({t, 0, "driving: " + drive_before + " -> " + mode, 0.0, 0.0});
      }
      drive_before = mode;
    }
  }
  for (int i = 0; i < legs; ++i) {  // rests still going on at the end of the log
    if (tracks[i].link_since >= 0)
      EndRest(i + 1, t, true, tracks[i], result.per_leg[i], result.events);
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
