// `terrapod events LOG.csv [--leg N]`: what each leg did in a run (steps, landings, foothold
// searches and failures, lifts back, skips, rests on a link) and the driving module's changes
// of mode, from its tick log.
#include <cstdio>
#include <memory>
#include <string>

#include "subcommands.h"
#include "terrapod/io/input_error.h"
#include "terrapod/io/leg_events.h"

namespace terrapod::cli {

void AddEventsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "events",
      "List what each leg did (steps, landings, foothold searches and failures, skips, rests on "
      "a link), from a tick log (terrapod run --log)");
  auto log = std::make_shared<std::string>();
  auto leg = std::make_shared<int>(0);
  cmd->add_option("log", *log, "A CSV tick log written by terrapod run --log")->required();
  cmd->add_option("--leg", *leg, "Only this leg's events (1 = front left, ...; default: all)");
  cmd->callback([log, leg] {
    const LegEvents events = ReadLegEvents(*log);
    const int legs = static_cast<int>(events.per_leg.size());
    if (*leg < 0 || *leg > legs) {
      throw InputError("--leg", "", "a leg of the log, 1 to " + std::to_string(legs),
                       std::to_string(*leg));
    }
    std::fputs(FormatLegEvents(events, *leg).c_str(), stdout);
  });
}

}  // namespace terrapod::cli
