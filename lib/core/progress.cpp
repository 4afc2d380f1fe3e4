#include "core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <utility>

namespace cdem {

Progress::Progress(double total, bool quiet, std::string label)
    : Progress(total, quiet, std::move(label), stderr, isatty(STDERR_FILENO) != 0, kLogInterval) {}

Progress::Progress(double total, bool quiet, std::string label, std::FILE* out, bool terminal, double interval)
    : total_(total), active_(!quiet && out != nullptr), terminal_(terminal), interval_(terminal ? 0.25 : interval),
      label_(std::move(label)), out_(out), start_(std::chrono::steady_clock::now()), last_(start_) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double done, const std::string& extra) {
  if (!active_) return;
  auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  double el = elapsed_seconds();
  double frac = total_ > 0 ? done / total_ : 0.0;
  std::string eta = frac > 1e-9 ? format_duration(el * (1.0 - frac) / frac) : "?";
  if (terminal_) {
    std::fprintf(out_, "\r%5.1f%% %s ETA %s   ", 100.0 * frac, extra.c_str(), eta.c_str());
    printed_ = true;
  } else {
    std::fprintf(out_, "%s%s%.1f%% %s ETA %s (%s elapsed)\n", label_.c_str(), label_.empty() ? "" : ": ", 100.0 * frac,
                 extra.c_str(), eta.c_str(), format_duration(el).c_str());
  }
  std::fflush(out_);
}

void Progress::finish() {
  if (active_ && printed_) std::fprintf(out_, "\n");
  printed_ = false;
}

std::string format_duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "?";
  long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

}  // namespace cdem
