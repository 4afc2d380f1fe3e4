#pragma once
// Markdown pieces of results/paper.md: numbers, relative gaps, tables.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace cdem::report {

/// The mark of a number that is not there (missing in paper.ini, NaN from a run).
inline const char* kNone = "—";

/// `v` with `sig` significant digits, in e-notation below 1e-3 or from 1e6 ("—" for NaN).
std::string fmt(double v, int sig = 4);
std::string fmt(const std::optional<double>& v, int sig = 4);
/// `v` with `decimals` digits after the point ("—" for NaN).
std::string fixed(double v, int decimals);
std::string fixed(const std::optional<double>& v, int decimals);

/// 100 (ours - ref) / ref, NaN if either is NaN or ref is 0.
double relative_pct(double ours, double ref);
/// The gap as "+1.23 %" / "-4.89 %" (two decimals below 10 %, one above), "—" if undefined.
std::string gap(double ours, double ref);
std::string gap(double ours, const std::optional<double>& ref);
/// A signed percentage as gap() prints it.
std::string pct(double value);

/// Mean and sample standard deviation (sd 0 for one value; NaN for none).
struct MeanSd {
  double mean = NAN, sd = NAN;
  std::size_t n = 0;
};
MeanSd mean_sd(const std::vector<double>& v);

/// A pipe table: header, then rows of as many cells.
class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  Table& row(std::vector<std::string> cells);
  std::string str() const;
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace cdem::report
