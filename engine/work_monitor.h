// Hooks of long engine work (the seed generation of the specimen): a cancel poll and a
// progress line, so that the app can stop the work on SIGINT/SIGTERM and show that it is
// alive, while the engine knows nothing of signals or terminals.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace rockfrac {

struct WorkMonitor {
  // Polled every few milliseconds of work; true ends the work with WorkCancelled.
  std::function<bool()> cancelled;
  // One line of progress ("seeds: 1234 accepted, 5.2e8 trial points ..."), every few seconds.
  std::function<void(const std::string&)> progress;
};

// Thrown when WorkMonitor::cancelled returned true; the message says what was stopped.
class WorkCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rockfrac
