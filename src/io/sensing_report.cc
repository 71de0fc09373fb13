#include "terrapod/io/sensing_report.h"

#include <cstdio>

#include "terrapod/io/csv_table.h"
#include "terrapod/io/input_error.h"

namespace terrapod {
namespace {

// a share in percent, "-" when there is nothing to share
std::string Percent(long part, long whole) {
  if (whole <= 0) return "-";
  char text[16];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * part / whole);
  return text;
}

std::string Row(const std::string& name, const SensingCounts& c) {
  const long loaded = c.loaded_on + c.loaded_off;
  const long unloaded = c.unloaded_on + c.unloaded_off;
  const long unknown = c.unknown_on + c.unknown_off;
  const std::string on_link =
      c.has_link_contact ? Percent(c.loaded_off_on_link, c.loaded_off) : std::string("-");
  char text[200];
  std::snprintf(text, sizeof text, "%-5s %8ld %8s %9s %8s %13s %10s %15s %12s\n", name.c_str(),
                c.ticks, Percent(loaded, c.ticks).c_str(), Percent(unloaded, c.ticks).c_str(),
                Percent(unknown, c.ticks).c_str(), Percent(c.loaded_off, loaded).c_str(),
                on_link.c_str(), Percent(c.unloaded_on, unloaded).c_str(),
                Percent(c.supporting_off, c.supporting).c_str());
  return text;
}

}  // namespace

SensingCounts& SensingCounts::operator+=(const SensingCounts& o) {
  ticks += o.ticks;
  loaded_on += o.loaded_on;
  loaded_off += o.loaded_off;
  unloaded_on += o.unloaded_on;
  unloaded_off += o.unloaded_off;
  unknown_on += o.unknown_on;
  unknown_off += o.unknown_off;
  supporting += o.supporting;
  supporting_off += o.supporting_off;
  loaded_off_on_link += o.loaded_off_on_link;
  has_link_contact = has_link_contact || o.has_link_contact;
  return *this;
}

SensingReport ReadSensingReport(const std::string& path) {
  const CsvTable table = ReadCsvTable(path);
  int legs = 0;
  while (table.Column("leg" + std::to_string(legs + 1) + "_support") >= 0) ++legs;
  if (legs < 1) {
    throw InputError(path, "header",
                     "leg1_support, leg2_support, ... columns (a log of terrapod run --log)",
                     "none");
  }
  struct Columns {
    int support, contact, phase, link_contact;  // link_contact -1 in an older log
  };
  std::vector<Columns> columns(legs);
  for (int i = 0; i < legs; ++i) {
    const std::string l = "leg" + std::to_string(i + 1) + "_";
    const std::string expected = "a " + l + "contact and a " + l + "phase column";
    columns[i] = {table.Column(l + "support"), table.RequireColumn(l + "contact", expected),
                  table.RequireColumn(l + "phase", expected), table.Column(l + "link_contact")};
  }
  SensingReport report;
  report.legs.resize(legs);
  for (int i = 0; i < legs; ++i) report.legs[i].has_link_contact = columns[i].link_contact >= 0;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (int i = 0; i < legs; ++i) {
      const std::string& reading = table.rows[r][columns[i].support];
      const std::string where =
          "row " + std::to_string(table.line[r]) + ", leg" + std::to_string(i + 1) + "_";
      const bool on = table.Flag(r, columns[i].contact);
      SensingCounts& c = report.legs[i];
      ++c.ticks;
      if (reading == "loaded") {
        ++(on ? c.loaded_on : c.loaded_off);
        if (!on && columns[i].link_contact >= 0) {
          c.loaded_off_on_link += table.Flag(r, columns[i].link_contact);
        }
      } else if (reading == "unloaded") {
        ++(on ? c.unloaded_on : c.unloaded_off);
      } else if (reading == "unknown") {
        ++(on ? c.unknown_on : c.unknown_off);
      } else {
        throw InputError(path, where + "support", "loaded, unloaded or unknown", reading);
      }
      if (table.rows[r][columns[i].phase] == "support") {
        ++c.supporting;
        c.supporting_off += !on;
      }
    }
  }
  if (table.rows.empty()) throw InputError(path, "rows", "at least one tick", "none");
  for (const SensingCounts& c : report.legs) report.all += c;
  return report;
}

std::string FormatSensingReport(const SensingReport& report) {
  std::string text =
      "leg      ticks   loaded  unloaded  unknown  false loaded  on a link  false unloaded  "
      "support off\n";
  for (std::size_t i = 0; i < report.legs.size(); ++i) {
    text += Row(std::to_string(i + 1), report.legs[i]);
  }
  text += Row("all", report.all);
  text +=
      "(loaded, unloaded, unknown: share of the ticks; false loaded: of the loaded readings, the "
      "foot off the ground;\n on a link: of those, the leg resting on a link (its shin) instead; "
      "false unloaded: of the unloaded ones, the foot on it;\n support off: of the ticks the leg "
      "was held as supporting, the foot off the ground)\n";
  return text;
}

}  // namespace terrapod
