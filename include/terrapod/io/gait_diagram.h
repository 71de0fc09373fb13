// The paper's gait diagram (Figures 5 to 7) from a tick log (the CSV of `terrapod run --log`):
// a row per leg, ordered round the ring so neighbours are adjacent, against time. Styles as the
// paper's: a thick black bar while the leg steps (lift and transfer), a thick grey bar while it
// is lowered without ground contact, dark grey while it skips an obstacle, orange while it
// searches for a foothold, and a thin dashed line while its foot is on the ground. Beyond the
// paper: a red line between two ring neighbours' rows while both their feet are off the ground
// (Rule 1 by the ground truth, rule1_violations), once each foot has touched the ground (not
// during the release's drop); the ring's last and first legs, whose rows are the bottom and the
// top, get it on both.
#pragma once

#include <string>
#include <vector>

namespace terrapod {

struct GaitLog {
  std::vector<int> ring;                        // paper leg numbers, round the body
  std::vector<double> time;                     // s, one per row
  std::vector<std::vector<std::string>> phase;  // [leg index][row], "support", "lift", ...
  std::vector<std::vector<bool>> contact;       // [leg index][row]
  bool has_contact = false;                     // the log has the contact columns
};

// Reads the columns the diagram needs; throws InputError naming the file and the column or row
// that is missing or malformed.
GaitLog ReadGaitLog(const std::string& path);

// The diagram as an SVG document.
std::string GaitDiagramSvg(const GaitLog& log, const std::string& title);

// Writes text to a file; throws InputError naming it if it cannot.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace terrapod
