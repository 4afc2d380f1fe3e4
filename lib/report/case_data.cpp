#include "report/case_data.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/schema.hpp"

namespace cdem::report {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  std::size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::string join(const std::string& a, const std::string& b) {
  return (std::filesystem::path(a) / b).string();
}

bool exists(const std::string& p) { return std::filesystem::exists(p); }

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  return out;
}

SampleData load_sample(const std::string& dir, const Ini& input, bool fibres) {
  SampleData s;
  s.dir = dir;
  s.run = Summary::read(join(dir, "run.h5"), "run");
  s.cracks = Summary::read(join(dir, "cracks.h5"), "cracks");
  if (fibres) s.fibers = Summary::read(join(dir, "fibers.h5"), "fibers");
  s.history = History::read_csv(join(dir, "depth.csv"));

  h5::File f = h5::File::open(join(dir, "cracks.h5"));
  std::vector<double> seg;
  std::vector<std::int32_t> nodes;
  std::size_t ns = 0, np = 0;
  if (f.has("/cracks/segments") && !f.shape("/cracks/segments").empty() &&
      f.shape("/cracks/segments")[0] > 0) {
    seg = f.read_table<double>("/cracks/segments", 4, &ns);
    nodes = f.read_table<std::int32_t>("/cracks/segment_nodes", 2, &ns);
  }
  s.radial = count_radial_cracks(seg, nodes, radial_rule(input));
  if (f.has("/cracks/crater") && !f.shape("/cracks/crater").empty() &&
      f.shape("/cracks/crater")[0] > 0) {
    // Nodes within the shank radius of the axis are in the tunnel (carried along by the nose),
    // not in the crater around it.
    const double r_tunnel = 0.5 * input.number("proj-diameter");
    const std::vector<double> c = f.read_table<double>("/cracks/crater", 3, &np);
    auto r_of = [&](std::size_t i) { return std::hypot(c[3 * i], c[3 * i + 1]); };
    for (std::size_t i = 0; i < np; ++i)
      if (r_of(i) >= r_tunnel) s.crater_max_depth = std::max(s.crater_max_depth, c[3 * i + 2]);
    for (std::size_t i = 0; i < np; ++i)
      if (s.crater_max_depth > 0 && r_of(i) >= r_tunnel && c[3 * i + 2] >= 0.1 * s.crater_max_depth)
        s.crater_radius = std::max(s.crater_radius, r_of(i));
  }
  return s;
}

}  // namespace

// ---- Summary ----------------------------------------------------------------------------------

Summary Summary::read(const std::string& path, const std::string& kind) {
  require(exists(path), path + ": missing (make -f Makefile.cases makes it)");
  h5::File f = h5::File::open(path);
  schema::require_kind(f, kind);
  Summary s;
  s.path_ = path;
  if (f.has_attr("/", "cdem_command")) s.command_ = f.attr_string("/", "cdem_command");
  require(f.has("/summary"), path + ": no /summary");
  for (const std::string& k : f.attr_names("/summary")) {
    switch (f.attr_class("/summary", k)) {
      case h5::File::AttrClass::Integer:
        s.numbers_[k] = static_cast<double>(f.attr_int("/summary", k));
        break;
      case h5::File::AttrClass::Float:
        s.numbers_[k] = f.attr_double("/summary", k);
        break;
      case h5::File::AttrClass::String:
        s.texts_[k] = f.attr_string("/summary", k);
        break;
      default:
        break;
    }
  }
  return s;
}

bool Summary::has(const std::string& key) const {
  return numbers_.count(key) != 0 || texts_.count(key) != 0;
}

double Summary::number(const std::string& key) const {
  auto it = numbers_.find(key);
  require(it != numbers_.end(), path_ + ": /summary has no number " + key);
  return it->second;
}

std::optional<double> Summary::maybe(const std::string& key) const {
  auto it = numbers_.find(key);
  if (it == numbers_.end()) return std::nullopt;
  return it->second;
}

std::string Summary::text(const std::string& key) const {
  auto it = texts_.find(key);
  require(it != texts_.end(), path_ + ": /summary has no text " + key);
  return it->second;
}

// ---- KeyValues --------------------------------------------------------------------------------

KeyValues KeyValues::read(const std::string& path) {
  std::ifstream in(path);
  require(static_cast<bool>(in), path + ": missing (make -f Makefile.cases makes it)");
  KeyValues kv;
  kv.path_ = path;
  std::string line;
  while (std::getline(in, line)) {
    std::size_t eq = line.find(" = ");
    std::size_t len = 3;
    if (eq == std::string::npos) eq = line.find(": "), len = 2;
    if (eq == std::string::npos) continue;
    kv.values_[trim(line.substr(0, eq))] = trim(line.substr(eq + len));
  }
  return kv;
}

const std::string& KeyValues::text(const std::string& key) const {
  auto it = values_.find(key);
  require(it != values_.end(), path_ + ": no " + key);
  return it->second;
}

double KeyValues::number(const std::string& key) const {
  const std::string& v = text(key);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  require(end != v.c_str(), path_ + ": " + key + " = '" + v + "' is not a number");
  return x;
}

// ---- History ----------------------------------------------------------------------------------

History History::read_csv(const std::string& path) {
  std::ifstream in(path);
  require(static_cast<bool>(in), path + ": missing (make -f Makefile.cases makes it)");
  std::string line;
  require(static_cast<bool>(std::getline(in, line)), path + ": empty");
  const std::vector<std::string> head = split_csv(line);
  int it = -1, id = -1, iv = -1;
  for (std::size_t j = 0; j < head.size(); ++j) {
    if (head[j] == "t") it = static_cast<int>(j);
    if (head[j] == "depth") id = static_cast<int>(j);
    if (head[j] == "velocity") iv = static_cast<int>(j);
  }
  require(it >= 0 && id >= 0 && iv >= 0, path + ": needs the columns t, depth, velocity");
  History h;
  while (std::getline(in, line)) {
    const std::vector<std::string> c = split_csv(line);
    if (c.size() < head.size()) continue;
    h.t.push_back(std::strtod(c[it].c_str(), nullptr));
    h.depth.push_back(std::strtod(c[id].c_str(), nullptr));
    h.velocity.push_back(std::strtod(c[iv].c_str(), nullptr));
  }
  require(!h.t.empty(), path + ": no rows");
  return h;
}

double History::depth_at(double time) const {
  if (t.empty() || time > t.back() || time < t.front()) return NAN;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] >= time) {
      const double w = t[i] > t[i - 1] ? (time - t[i - 1]) / (t[i] - t[i - 1]) : 1.0;
      return depth[i - 1] + w * (depth[i] - depth[i - 1]);
    }
  return depth.back();
}

double History::final_speed() const { return velocity.empty() ? NAN : -velocity.back(); }

// ---- CaseData ---------------------------------------------------------------------------------

std::string CaseData::label() const { return paper.text_or("label", name); }

RadialCrackRule radial_rule(const Ini& c) {
  RadialCrackRule r;
  const double d = c.number("proj-diameter");
  r.r_inner = 2 * d;
  r.min_span = 2 * d;
  const std::string target = c.text_or("target", "cube");
  if (target == "cylinder") {
    r.radius = c.number("target-radius");
    r.boundary_tol = 1e-6 * r.radius;
  } else {
    r.half_width = 0.5 * c.number("target-size");
    r.boundary_tol = 1e-6 * r.half_width;
  }
  return r;
}

CaseData load_case(const std::string& cases_dir, const std::string& runs_dir,
                   const std::string& name) {
  CaseData c;
  c.name = name;
  c.input = Ini::read(join(join(cases_dir, name), "case.ini"));
  const std::string own_paper = join(join(cases_dir, name), "paper.ini");
  if (exists(own_paper)) {
    c.paper = Ini::read(own_paper);
  } else if (c.input.has("paper-case")) {
    c.paper = Ini::read(join(join(cases_dir, c.input.text("paper-case")), "paper.ini"));
  }
  c.seeds = c.input.integers("ensemble-seeds");
  c.ensemble = !c.seeds.empty();
  const bool fibres = c.input.has("fiber-fraction");
  const std::string dir = join(runs_dir, name);
  c.mesh = Summary::read(join(dir, "mesh.h5"), "mesh");
  if (c.ensemble) {
    for (long seed : c.seeds) {
      c.samples.push_back(load_sample(join(dir, "s" + std::to_string(seed)), c.input, fibres));
      c.samples.back().seed = seed;
    }
  } else {
    c.samples.push_back(load_sample(dir, c.input, fibres));
    c.samples.back().seed = static_cast<long>(c.input.maybe_number("seed").value_or(1));
  }
  c.stats = KeyValues::read(join(dir, "stats.txt"));
  c.forrestal_in = forrestal_input(c.input);
  c.forrestal = forrestal_depth(c.forrestal_in);
  return c;
}

}  // namespace cdem::report
