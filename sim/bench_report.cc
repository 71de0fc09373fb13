#include "sim/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>

#include "sim/result_json.h"

namespace terrapod::sim {
namespace {

constexpr int kMaxDifficulty = 5;

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::vector<std::string> ControllersInOrder(const std::vector<BenchRun>& runs) {
  std::vector<std::string> names;
  for (const BenchRun& run : runs) {
    if (std::find(names.begin(), names.end(), run.result.controller) == names.end()) {
      names.push_back(run.result.controller);
    }
  }
  return names;
}

std::string Outcome(const BenchRun& run) {
  const RunMetrics& m = run.result.metrics;
  if (!run.error.empty()) return "error";
  if (m.success) return "success";
  if (m.fell) return "fell";
  if (m.stuck) return "stuck";
  return AllMet(m.expectations) ? "timeout" : "unmet";
}

BenchSummary Summary(const std::vector<const BenchRun*>& runs, const std::string& family,
                     const std::string& controller) {
  BenchSummary s;
  s.family = family;
  s.controller = controller;
  double speed = 0.0, speed_bl = 0.0;
  std::vector<double> margins;
  for (const BenchRun* run : runs) {
    const RunMetrics& m = run->result.metrics;
    ++s.runs;
    if (run->error.empty() && m.rule1_violations == 0) ++s.rule1_clean;
    if (!run->error.empty()) {
      ++s.errors;
    } else if (m.success) {
      ++s.successes;
      speed += m.mean_speed;
      speed_bl += m.mean_speed / run->bench_case.body_length;
      // -infinity when, at some tick, no foot touched the ground
      if (m.min_stability_margin) {
        s.least_margin = std::min(s.least_margin.value_or(INFINITY), *m.min_stability_margin);
        margins.push_back(*m.min_stability_margin);
      }
    } else if (m.fell) {
      ++s.falls;
    } else if (m.stuck) {
      ++s.stuck;
    } else if (!AllMet(m.expectations)) {
      ++s.unmet;
    } else {
      ++s.timeouts;
    }
  }
  if (s.successes > 0) {
    s.mean_speed = speed / s.successes;
    s.mean_speed_bl = speed_bl / s.successes;
  }
  if (!margins.empty()) {
    std::sort(margins.begin(), margins.end());
    const std::size_t n = margins.size();
    s.median_margin = n % 2 ? margins[n / 2] : (margins[n / 2 - 1] + margins[n / 2]) / 2;
  }
  return s;
}

std::string OrDash(const std::optional<double>& v, const char* format, double scale) {
  return v ? Format(format, *v * scale) : std::string("-");
}

nlohmann::json OrNull(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::vector<BenchSummary> Summarize(const std::vector<BenchRun>& runs) {
  std::set<std::string> families;
  for (const BenchRun& run : runs) families.insert(run.bench_case.family);
  const std::vector<std::string> controllers = ControllersInOrder(runs);
  std::vector<BenchSummary> summaries;
  auto add = [&](const std::string& family, bool all) {
    for (const std::string& controller : controllers) {
      std::vector<const BenchRun*> chosen;
      for (const BenchRun& run : runs) {
        if (run.result.controller == controller && (all || run.bench_case.family == family)) {
          chosen.push_back(&run);
        }
      }
      if (!chosen.empty()) summaries.push_back(Summary(chosen, family, controller));
    }
  };
  for (const std::string& family : families) add(family, false);
  add("all", true);
  return summaries;
}

std::string SummaryTable(const std::vector<BenchSummary>& summaries) {
  std::string text;
  char line[512];
  int width = 14;  // the family column: as wide as its longest name (a variants folder's)
  for (const BenchSummary& s : summaries) {
    width = std::max(width, static_cast<int>(std::min<std::size_t>(s.family.size(), 200)));
  }
  std::snprintf(line, sizeof line, "%-*s %-13s %5s %8s %7s %6s %6s %6s %6s %8s %6s %8s %8s %8s\n",
                width, "family", "controller", "runs", "success", "cm/s", "BL/s", "falls", "stuck",
                "unmet", "timeout", "error", "least mm", "median", "no R1");
  text += line;
  for (const BenchSummary& s : summaries) {
    std::snprintf(line, sizeof line,
                  "%-*s %-13s %5d %7.0f%% %7s %6s %6d %6d %6d %8d %6d %8s %8s %8d\n", width,
                  s.family.c_str(), s.controller.c_str(), s.runs, 100.0 * s.success_rate(),
                  OrDash(s.mean_speed, "%.2f", 100.0).c_str(),
                  OrDash(s.mean_speed_bl, "%.3f", 1.0).c_str(), s.falls, s.stuck, s.unmet,
                  s.timeouts, s.errors, OrDash(s.least_margin, "%.1f", 1000.0).c_str(),
                  OrDash(s.median_margin, "%.1f", 1000.0).c_str(), s.rule1_clean);
    text += line;
  }
  return text;
}

std::string RunsCsv(const std::vector<BenchRun>& runs) {
  std::string text =
      "file,family,difficulty,robot,controller,seed,outcome,success,fell,stuck,goal_time_s,"
      "sim_time_s,distance_m,mean_speed_m_s,mean_speed_bl_s,min_stability_margin_m,"
      "rule1_violations,rule1_commanded_violations,joint_limit_hits,yaw_change_deg,"
      "foothold_searches,foothold_failures,skips,start\n";
  // per run, the legs' counts summed (results.json has them per leg)
  const auto total = [](const RunMetrics& m, const std::array<int, kMaxLegs>& counts) {
    return std::to_string(std::accumulate(counts.begin(), counts.begin() + m.leg_count, 0));
  };
  for (const BenchRun& run : runs) {
    const RunMetrics& m = run.result.metrics;
    const BenchCase& c = run.bench_case;
    text += c.file + "," + c.family + "," + std::to_string(c.difficulty) + "," + run.result.robot +
            "," + run.result.controller + "," + std::to_string(run.result.seed) + "," +
            Outcome(run) + "," + (m.success ? "1" : "0") + "," + (m.fell ? "1" : "0") + "," +
            (m.stuck ? "1" : "0") + "," + (m.goal_time ? Format("%.2f", *m.goal_time) : "") + "," +
            Format("%.2f", m.sim_time) + "," + Format("%.4f", m.distance) + "," +
            Format("%.5f", m.mean_speed) + "," + Format("%.5f", m.mean_speed / c.body_length) +
            "," +
            (m.min_stability_margin && std::isfinite(*m.min_stability_margin)
                 ? Format("%.5f", *m.min_stability_margin)
                 : "") +
            "," + std::to_string(m.rule1_violations) + "," +
            std::to_string(m.rule1_commanded_violations) + "," +
            std::to_string(m.joint_limit_hits) + "," + Format("%.1f", m.yaw_change * 180.0 / M_PI) +
            "," + total(m, m.foothold_searches) + "," + total(m, m.foothold_failures) + "," +
            total(m, m.skips) + "," + std::to_string(c.start) + "\n";
  }
  return text;
}

nlohmann::json BenchJson(const std::vector<BenchRun>& runs,
                         const std::vector<BenchSummary>& summaries) {
  nlohmann::json out;
  out["runs"] = nlohmann::json::array();
  for (const BenchRun& run : runs) {
    nlohmann::json j = ToJson(run.result);
    j["file"] = run.bench_case.file;
    j["family"] = run.bench_case.family;
    j["difficulty"] = run.bench_case.difficulty;
    j["start"] = run.bench_case.start;
    j["outcome"] = Outcome(run);
    j["error"] = run.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(run.error);
    j["wall_time_s"] = run.wall_time;
    out["runs"].push_back(j);
  }
  out["summary"] = nlohmann::json::array();
  for (const BenchSummary& s : summaries) {
    out["summary"].push_back({{"family", s.family},
                              {"controller", s.controller},
                              {"runs", s.runs},
                              {"successes", s.successes},
                              {"success_rate", s.success_rate()},
                              {"falls", s.falls},
                              {"stuck", s.stuck},
                              {"unmet", s.unmet},
                              {"timeouts", s.timeouts},
                              {"errors", s.errors},
                              {"mean_speed_on_success", OrNull(s.mean_speed)},
                              {"mean_speed_on_success_bl_s", OrNull(s.mean_speed_bl)},
                              {"least_stability_margin_on_success", OrNull(s.least_margin)},
                              {"median_least_stability_margin_on_success", OrNull(s.median_margin)},
                              {"runs_without_rule1_violations", s.rule1_clean}});
  }
  return out;
}

std::string SuccessByDifficultySvg(const std::vector<BenchRun>& runs) {
  constexpr double kWidth = 640, kHeight = 400, kLeft = 60, kRight = 170, kTop = 40, kBottom = 50;
  const double plot_w = kWidth - kLeft - kRight, plot_h = kHeight - kTop - kBottom;
  auto px = [&](int d) { return kLeft + plot_w * (d - 1) / (kMaxDifficulty - 1); };
  auto py = [&](double rate) { return kTop + plot_h * (1.0 - rate); };
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Format("%.0f", kWidth) +
                    "\" height=\"" + Format("%.0f", kHeight) +
                    "\" font-family=\"sans-serif\" font-size=\"12\">\n"
                    "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
                    "<text x=\"" +
                    Format("%.0f", kLeft) +
                    "\" y=\"24\" font-size=\"15\">Success rate by difficulty</text>\n";
  // axes, grid and ticks
  for (int k = 0; k <= 4; ++k) {
    const double y = py(k / 4.0);
    svg += "<line x1=\"" + Format("%.1f", kLeft) + "\" y1=\"" + Format("%.1f", y) + "\" x2=\"" +
           Format("%.1f", kLeft + plot_w) + "\" y2=\"" + Format("%.1f", y) +
           "\" stroke=\"#ddd\"/>\n<text x=\"" + Format("%.1f", kLeft - 8) + "\" y=\"" +
           Format("%.1f", y + 4) + "\" text-anchor=\"end\">" + Format("%.0f", 25.0 * k) +
           "%</text>\n";
  }
  for (int d = 1; d <= kMaxDifficulty; ++d) {
    svg += "<text x=\"" + Format("%.1f", px(d)) + "\" y=\"" + Format("%.1f", kTop + plot_h + 18) +
           "\" text-anchor=\"middle\">" + std::to_string(d) + "</text>\n";
  }
  svg += "<text x=\"" + Format("%.1f", kLeft + plot_w / 2) + "\" y=\"" +
         Format("%.1f", kHeight - 10) + "\" text-anchor=\"middle\">difficulty</text>\n";
  svg += "<rect x=\"" + Format("%.1f", kLeft) + "\" y=\"" + Format("%.1f", kTop) + "\" width=\"" +
         Format("%.1f", plot_w) + "\" height=\"" + Format("%.1f", plot_h) +
         "\" fill=\"none\" stroke=\"black\"/>\n";

  const std::vector<std::string> controllers = ControllersInOrder(runs);
  for (std::size_t c = 0; c < controllers.size(); ++c) {
    const char* colour = colours[c % 5];
    std::string points;
    std::string dots;
    for (int d = 1; d <= kMaxDifficulty; ++d) {
      int n = 0, ok = 0;
      for (const BenchRun& run : runs) {
        if (run.result.controller != controllers[c] || run.bench_case.difficulty != d) continue;
        ++n;
        if (run.error.empty() && run.result.metrics.success) ++ok;
      }
      if (n == 0) continue;
      const double x = px(d), y = py(static_cast<double>(ok) / n);
      points += Format("%.1f", x) + "," + Format("%.1f", y) + " ";
      dots += "<circle cx=\"" + Format("%.1f", x) + "\" cy=\"" + Format("%.1f", y) +
              "\" r=\"4\" fill=\"" + colour + "\"><title>" + controllers[c] + ", difficulty " +
              std::to_string(d) + ": " + std::to_string(ok) + " of " + std::to_string(n) +
              "</title></circle>\n";
    }
    svg += "<polyline fill=\"none\" stroke=\"" + std::string(colour) +
           "\" stroke-width=\"2\" points=\"" + points + "\"/>\n" + dots;
    const double ly = kTop + 20 + 22 * c;
    svg += "<line x1=\"" + Format("%.1f", kLeft + plot_w + 15) + "\" y1=\"" + Format("%.1f", ly) +
           "\" x2=\"" + Format("%.1f", kLeft + plot_w + 40) + "\" y2=\"" + Format("%.1f", ly) +
           "\" stroke=\"" + colour + "\" stroke-width=\"2\"/>\n<text x=\"" +
           Format("%.1f", kLeft + plot_w + 46) + "\" y=\"" + Format("%.1f", ly + 4) + "\">" +
           controllers[c] + "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace terrapod::sim
