// The progress report of a run (docs/usage.md "Progress"). On a terminal one line is
// redrawn in place with '\r' after every frame:
//   brazilian  t = 123.4 us (41%)  frame 12  2345 steps/s  ETA <= 1m 23s  peak 9.81 MPa
// ("<=": the post-peak stop criterion may end the run before the expected end).
// Elsewhere (a log file, a pipe) a plain line is printed each time another 10% of the
// expected simulated time is reached, or every 10 frames when no end is known in advance.
// Messages (reload results, warnings) go through note(), which keeps the two apart.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace rockfrac::app {

struct ProgressSample {
  double time = 0.0;          // simulated [s]
  double expected_end = 0.0;  // simulated time of the expected end [s]; 0 = unknown
  std::int64_t frame = 0;
  double steps_per_second = 0.0;  // leap-frog steps per wall-clock second
  double eta_seconds = -1.0;      // wall time to the expected end; < 0 = unknown
  bool may_end_earlier = false;   // a criterion that cannot be foreseen (the post-peak drop)
                                  // may end the run first: the ETA is an upper bound
  double peak_stress = 0.0;       // [Pa]
};

class ProgressLine {
 public:
  ProgressLine(std::ostream& out, bool terminal, std::string name);
  void update(const ProgressSample& sample);
  // Prints a message on its own line (ending the redrawn line first).
  void note(const std::string& message);
  // Ends the redrawn line.
  void finish();

 private:
  std::string text(const ProgressSample& sample) const;
  std::ostream& out_;
  bool terminal_;
  std::string name_;
  bool line_open_ = false;
  int last_decile_ = -1;
  std::size_t last_width_ = 0;
};

// "1h 02m", "3m 07s", "42s"
std::string format_duration(double seconds);

}  // namespace rockfrac::app
