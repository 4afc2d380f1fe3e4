#include "report/markdown.hpp"

#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace cdem::report {

std::string fmt(double v, int sig) {
  if (!std::isfinite(v)) return std::isnan(v) ? kNone : (v > 0 ? "inf" : "-inf");
  char b[64];
  const double a = std::abs(v);
  if (a != 0 && (a < 1e-3 || a >= 1e6))
    std::snprintf(b, sizeof b, "%.*e", sig - 1, v);
  else
    std::snprintf(b, sizeof b, "%.*g", sig, v);
  return b;
}

std::string fmt(const std::optional<double>& v, int sig) { return v ? fmt(*v, sig) : kNone; }

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return std::isnan(v) ? kNone : (v > 0 ? "inf" : "-inf");
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.00"
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string fixed(const std::optional<double>& v, int decimals) {
  return v ? fixed(*v, decimals) : kNone;
}

double relative_pct(double ours, double ref) {
  if (!std::isfinite(ours) || !std::isfinite(ref) || ref == 0) return NAN;
  return 100 * (ours - ref) / ref;
}

std::string pct(double p) {
  if (!std::isfinite(p)) return kNone;
  if (std::abs(p) < (std::abs(p) < 10 ? 0.005 : 0.05)) p = 0.0;  // no "-0.00 %"
  char b[64];
  std::snprintf(b, sizeof b, "%+.*f %%", std::abs(p) < 10 ? 2 : 1, p);
  return b;
}

std::string gap(double ours, double ref) { return pct(relative_pct(ours, ref)); }

std::string gap(double ours, const std::optional<double>& ref) {
  return ref ? gap(ours, *ref) : kNone;
}

MeanSd mean_sd(const std::vector<double>& v) {
  MeanSd m;
  m.n = v.size();
  if (v.empty()) return m;
  double s = 0;
  for (double x : v) s += x;
  m.mean = s / static_cast<double>(v.size());
  double q = 0;
  for (double x : v) q += (x - m.mean) * (x - m.mean);
  m.sd = v.size() > 1 ? std::sqrt(q / static_cast<double>(v.size() - 1)) : 0.0;
  return m;
}

Table& Table::row(std::vector<std::string> cells) {
  require(cells.size() == header_.size(), "report table: a row of " + std::to_string(cells.size()) +
                                              " cells under " + std::to_string(header_.size()) +
                                              " columns");
  rows_.push_back(std::move(cells));
  return *this;
}

std::string Table::str() const {
  auto line = [](const std::vector<std::string>& c) {
    std::string s = "|";
    for (const auto& x : c) s += " " + x + " |";
    return s + "\n";
  };
  std::string s = line(header_) + "|";
  for (std::size_t i = 0; i < header_.size(); ++i) s += i == 0 ? "---|" : "---:|";
  s += "\n";
  for (const auto& r : rows_) s += line(r);
  return s;
}

}  // namespace cdem::report
