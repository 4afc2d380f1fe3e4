#pragma once
// What the report reads of one case: its case files (cases/<case>/case.ini, paper.ini) and the
// outputs Makefile.cases made from them (out/<case>/...; an ensemble: out/<case>/s<seed>/...):
// the /summary attributes of mesh.h5, run.h5, cracks.h5 and fibers.h5, the depth history
// (depth.csv), the crack traces and crater (cracks.h5), and cdem-stats' stats.txt.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "report/forrestal.hpp"
#include "report/ini.hpp"
#include "report/radial_cracks.hpp"

namespace cdem::report {

/// The /summary attributes of a cdem HDF5 file and its provenance command line.
class Summary {
 public:
  /// InputError if the file is missing, not of `kind`, or has no /summary.
  static Summary read(const std::string& path, const std::string& kind);
  const std::string& path() const { return path_; }
  const std::string& command() const { return command_; }
  bool has(const std::string& key) const;
  /// InputError "PATH: /summary has no KEY" if absent (or not a number).
  double number(const std::string& key) const;
  std::optional<double> maybe(const std::string& key) const;
  std::string text(const std::string& key) const;

 private:
  std::string path_, command_;
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
};

/// `key = value` (cdem-stats, cdem-cracks) or `key: value` (cdem-run) lines of a text file.
class KeyValues {
 public:
  static KeyValues read(const std::string& path);  ///< InputError if unreadable
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  const std::string& text(const std::string& key) const;  ///< InputError if absent
  double number(const std::string& key) const;            ///< "nan" reads as NaN

 private:
  std::string path_;
  std::map<std::string, std::string> values_;
};

/// The run's history (cdem-history's CSV): time, depth (m, into the target), velocity (m/s,
/// along z: negative while it moves in).
struct History {
  std::vector<double> t, depth, velocity;
  static History read_csv(const std::string& path);  ///< InputError if unreadable or no columns
  /// Depth at time `time` by linear interpolation; NaN beyond the last row.
  double depth_at(double time) const;
  /// Speed into the target at the last row, m/s.
  double final_speed() const;
};

/// One run: out/<case>/ or out/<ensemble>/s<seed>/.
struct SampleData {
  std::string dir;
  long seed = 0;                ///< ensembles: the fibre seed
  Summary run, cracks;
  std::optional<Summary> fibers;
  History history;
  RadialCracks radial;
  /// m: the deepest impacted-face node (-u_z) outside the tunnel (r >= proj-diameter / 2)
  double crater_max_depth = 0;
  double crater_radius = 0;     ///< m: farthest from the axis of those >= 10 % of that deep
};

struct CaseData {
  std::string name;
  Ini input;   ///< cases/<case>/case.ini
  Ini paper;   ///< cases/<case>/paper.ini, or that of the case named by the key paper-case
  bool ensemble = false;
  std::vector<long> seeds;       ///< ensemble-seeds
  Summary mesh;
  std::vector<SampleData> samples;  ///< one, or one per seed
  KeyValues stats;               ///< out/<case>/stats.txt (an ensemble's: the samples averaged)
  ForrestalInput forrestal_in;   ///< the case's projectile and concrete (case.ini)
  ForrestalDepth forrestal;      ///< their semi-empirical depth

  const SampleData& single() const { return samples.front(); }
  /// The paper's label for the case (paper.ini label), or its name.
  std::string label() const;
};

/// The radial-crack rule of a case (radial_cracks.hpp): r_inner = min_span = 2 projectile
/// diameters; the lateral boundary from target = cube (target-size / 2) or cylinder
/// (target-radius) with a tolerance of 1e-6 of it.
RadialCrackRule radial_rule(const Ini& case_ini);

/// Reads everything of a case; InputError naming the first missing file or key.
CaseData load_case(const std::string& cases_dir, const std::string& runs_dir,
                   const std::string& name);

}  // namespace cdem::report
