// cdem-resistance: the resisting stress on the projectile along a run (its deceleration times its
// mass over the shank area) beside Forrestal's S f_c + N* rho V^2 at the same speed, as CSV; with
// -o, a key: value summary over the tunnel (depth beyond 2 d). The logic is lib/report/resistance.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "crack/text_out.hpp"
#include "io/h5.hpp"
#include "io/schema.hpp"
#include "report/ini.hpp"
#include "report/resistance.hpp"

using namespace cdem;

namespace {

const ToolInfo kInfo{"cdem-resistance",
                     "the projectile's resisting stress along a run beside Forrestal's S f_c + N* rho V^2 (CSV)",
                     "cdem-resistance out/plain-1080/run.h5 --config cases/plain-1080/case.ini -o resistance.csv"};

/// The column of the history named `name`.
std::vector<double> column(const std::vector<double>& d, const std::vector<std::string>& cols, std::size_t nrow,
                           const std::string& name, const std::string& path) {
  for (std::size_t c = 0; c < cols.size(); ++c)
    if (cols[c] == name) {
      std::vector<double> r(nrow);
      for (std::size_t i = 0; i < nrow; ++i) r[i] = d[i * cols.size() + c];
      return r;
    }
  throw InputError(path + ": the history has no column " + name);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app;
  setup_app(app, kInfo);
  std::string run_path, case_path, out = "-";
  double window = 5e-6;
  app.add_option("run", run_path, "Run file (cdem-run)")->required();
  app.add_option("--case", case_path, "The run's case file (the projectile and the concrete)")->required();
  app.add_option("--window", window, "Half-width of the deceleration's least-squares window, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("-o,--output", out, "CSV file (- for stdout)")->capture_default_str();
  return run_tool(app, kInfo, argc, argv, [&] {
    const report::ForrestalInput in = report::forrestal_input(report::Ini::read(case_path));
    h5::File f = h5::File::open(run_path);
    schema::require_kind(f, "run");
    std::vector<hsize_t> dims;
    const std::vector<double> d = f.read<double>("/history/data", &dims);
    if (dims.size() != 2) throw InputError(run_path + ": /history/data is not a table");
    std::vector<std::string> cols;
    {
      std::string s = f.attr_string("/history/data", "columns"), w;
      for (char ch : s + ",") {
        if (ch == ',') {
          cols.push_back(w);
          w.clear();
        } else {
          w += ch;
        }
      }
    }
    if (cols.size() != dims[1]) throw InputError(run_path + ": the history's column names do not match its table");
    const std::size_t n = dims[0];
    const auto rows = report::resistance_history(column(d, cols, n, "t", run_path), column(d, cols, n, "depth", run_path),
                                                 column(d, cols, n, "velocity", run_path), in, window);
    crack::TextFile file(out);  // written under a temporary name, renamed when complete
    std::ostream& os = file.out();
    os << "t,depth,velocity,sigma,sigma_forrestal\n";
    char buf[160];
    double s_model = 0, s_forr = 0;
    std::size_t k = 0;
    for (const auto& r : rows) {
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.6g,%.6g\n", r.t, r.depth, r.velocity, r.sigma, r.sigma_forrestal);
      os << buf;
      if (r.depth > 2 * in.diameter && r.velocity > 0) {
        s_model += r.sigma;
        s_forr += r.sigma_forrestal;
        ++k;
      }
    }
    file.commit();
    if (out != "-") {
      std::printf("tunnel_rows: %zu\n", k);
      if (k) {
        std::printf("tunnel_mean_sigma_MPa: %.1f\ntunnel_mean_forrestal_MPa: %.1f\ntunnel_ratio: %.3f\n", 1e-6 * s_model / k,
                    1e-6 * s_forr / k, s_model / s_forr);
      }
    }
    return 0;
  });
}
