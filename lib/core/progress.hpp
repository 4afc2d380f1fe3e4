#pragma once
// A progress line on stderr with rate and ETA, for long runs. On a terminal, one line redrawn a
// few times per second; into a log or a pipe (make > log, nohup, CI), a plain line a minute, so
// that a long run shows where it is without filling the log. Silent when asked.
#include <chrono>
#include <cstdio>
#include <string>

namespace cdem {

class Progress {
 public:
  /// Seconds between the lines written when stderr is not a terminal.
  static constexpr double kLogInterval = 60.0;

  /// total: the amount of work (steps, time, ...) at completion; quiet: never print; label: the
  /// tool's name, which starts a log line ("cdem-run: 12.5% ... ETA 5m10s").
  Progress(double total, bool quiet, std::string label = "");
  /// The same, written to out (a terminal's redrawn line if terminal, else a line every
  /// interval seconds): for tests.
  Progress(double total, bool quiet, std::string label, std::FILE* out, bool terminal, double interval);
  /// Reports that `done` of `total` is complete; `extra` is appended to the line. Prints at most
  /// a few times per second on a terminal, once per interval into a log.
  void update(double done, const std::string& extra = "");
  /// Ends the line (if one was printed).
  void finish();
  bool active() const { return active_; }
  double elapsed_seconds() const;

 private:
  double total_;
  bool active_;
  bool terminal_;
  double interval_;
  std::string label_;
  std::FILE* out_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace cdem
