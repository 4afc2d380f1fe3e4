#include "report/paper_report.hpp"

#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "report/markdown.hpp"

namespace cdem::report {

namespace {

using Opt = std::optional<double>;
const CaseData* ptr(const std::optional<CaseData>& c) { return c ? &*c : nullptr; }

// ---- what one run says ------------------------------------------------------------------------

bool at_rest(const SampleData& s) { return s.run.text("stop_reason") == "projectile at rest"; }

double depth_mm(const SampleData& s) { return s.run.number("depth_mm"); }
double main_area(const SampleData& s) { return s.cracks.number("largest_main_crack_area_m2"); }
double all_area(const SampleData& s) { return s.cracks.number("total_crack_area_m2"); }

// "at rest at 0.62 ms" / "end time at 1.000 ms, 20.7 m/s"
std::string run_end(const SampleData& s) {
  const double t = s.run.number("end_time");
  std::string out = s.run.text("stop_reason") + " at " + fixed(1e3 * t, 3) + " ms";
  if (!at_rest(s)) out += ", " + fmt(s.history.final_speed(), 3) + " m/s";
  return out;
}

// Depth with a star when the run stopped before the projectile came to rest.
std::string depth_cell(const SampleData& s) { return fixed(depth_mm(s), 1) + (at_rest(s) ? "" : " *"); }

std::vector<double> over_samples(const CaseData& c, double (*f)(const SampleData&)) {
  std::vector<double> v;
  for (const auto& s : c.samples) v.push_back(f(s));
  return v;
}

// One number for a case: the run's, or the ensemble's mean.
double value(const CaseData& c, double (*f)(const SampleData&)) {
  return c.ensemble ? mean_sd(over_samples(c, f)).mean : f(c.single());
}

std::string value_cell(const CaseData& c, double (*f)(const SampleData&), int sig) {
  if (!c.ensemble) return fmt(f(c.single()), sig);
  const MeanSd m = mean_sd(over_samples(c, f));
  return fmt(m.mean, sig) + " ± " + fmt(m.sd, 2);
}

std::string depth_value_cell(const CaseData& c) {
  if (!c.ensemble) return depth_cell(c.single());
  const MeanSd m = mean_sd(over_samples(c, depth_mm));
  bool all_rest = true;
  for (const auto& s : c.samples) all_rest = all_rest && at_rest(s);
  return fixed(m.mean, 1) + " ± " + fixed(m.sd, 1) + (all_rest ? "" : " *");
}

std::string end_cell(const CaseData& c) {
  if (!c.ensemble) return run_end(c.single());
  std::map<std::string, int> reasons;
  for (const auto& s : c.samples) ++reasons[s.run.text("stop_reason")];
  std::string out;
  for (const auto& [r, n] : reasons) out += (out.empty() ? "" : ", ") + std::to_string(n) + " x " + r;
  return out + " (" + std::to_string(c.samples.size()) + " samples)";
}

std::string case_cell(const CaseData& c) {
  return "`" + c.name + "`" + (c.ensemble ? " (" + std::to_string(c.samples.size()) + " samples)" : "");
}

Opt paper_num(const CaseData& c, const std::string& key) { return c.paper.maybe_number(key); }
std::string paper_text(const CaseData& c, const std::string& key) { return c.paper.text_or(key, kNone); }

double stat(const CaseData& c, const std::string& key) {
  return c.stats.has(key) ? c.stats.number(key) : NAN;
}

std::vector<const CaseData*> present(std::initializer_list<const CaseData*> l) {
  std::vector<const CaseData*> v;
  for (const CaseData* c : l)
    if (c) v.push_back(c);
  return v;
}

// ---- sections ---------------------------------------------------------------------------------

void depth_section(std::ostream& o, const PaperCases& pc) {
  o << "## Penetration depth (Sec. 4.1-4.2, Fig. 11, 13)\n\n";
  Table t({"case", "experiment (mm)", "paper CDEM (mm)", "Forrestal (mm)", "ours (mm)",
           "ours vs experiment", "ours vs paper CDEM", "ours vs Forrestal", "run ended"});
  for (const CaseData* c : present({ptr(pc.plain), ptr(pc.frc1), ptr(pc.frc3), ptr(pc.frc2),
                                    ptr(pc.ens1), ptr(pc.ens3)})) {
    const double ours = value(*c, depth_mm);
    const double forr = 1e3 * c->forrestal.depth;
    t.row({case_cell(*c), fmt(paper_num(*c, "depth-experiment-mm"), 5),
           fmt(paper_num(*c, "depth-cdem-mm"), 5),
           fixed(forr, 1) + (c->forrestal.valid ? "" : " (P < 2d)"), depth_value_cell(*c),
           gap(ours, paper_num(*c, "depth-experiment-mm")), gap(ours, paper_num(*c, "depth-cdem-mm")),
           gap(ours, forr), end_cell(*c)});
  }
  o << t.str() << "\n";
  o << "\\* the run stopped before the projectile came to rest: the depth at its last step (a lower "
       "bound). Ensembles: mean ± standard deviation over the samples.\n\n";

  // The FRC depths against plain's (Fig. 11).
  if (pc.plain && (pc.frc1 || pc.frc3 || pc.ens1 || pc.ens3)) {
    const CaseData& p = *pc.plain;
    o << "### The FRC depths against plain concrete (Fig. 11)\n\n";
    Table f({"case", "paper", "ours (mm)", "ours - plain (mm)", "relative", "at t_c: ours - plain (mm)",
             "t_c (s)"});
    for (const CaseData* c : present({ptr(pc.frc1), ptr(pc.frc3), ptr(pc.ens1), ptr(pc.ens3)})) {
      const double ours = value(*c, depth_mm), base = depth_mm(p.single());
      // t_c: the time before which the paper finds the curves close (frc paper.ini), or plain's.
      Opt tc = paper_num(*c, "curves-close-before-s");
      if (!tc && pc.frc1) tc = paper_num(*pc.frc1, "curves-close-before-s");
      std::string at_tc = kNone;
      if (tc) {
        std::vector<double> d;
        for (const auto& s : c->samples) d.push_back(s.history.depth_at(*tc));
        at_tc = fixed(1e3 * (mean_sd(d).mean - p.single().history.depth_at(*tc)), 2);
      }
      f.row({case_cell(*c), paper_text(*c, "depth-text"), depth_value_cell(*c), fixed(ours - base, 2),
             gap(ours, base), at_tc, fmt(tc, 3)});
    }
    o << f.str() << "\n";
  }

  // The semi-empirical depth's inputs, so that it can be checked by hand.
  o << "### Semi-empirical depth (Forrestal et al. 1994, S of Frew et al. 1998)\n\n"
       "For each case's projectile (case.ini: rigid tangent ogive, m = proj-density x volume) "
       "and concrete (f_c = 2 C tan(45 deg + phi/2), Eq. 20): N* = (8 psi - 1)/(24 psi^2), "
       "S = 82.6 f_c^-0.544 (f_c in MPa), V1^2 = (m V^2 - pi d^3 S f_c/2)/(m + pi d^3 N* rho/2), "
       "P = 2m/(pi d^2 rho N*) ln(1 + N* rho V1^2/(S f_c)) + 2d. It ignores fibres, target size "
       "and projectile deformation: a second reference beside the experiment.\n\n";
  Table fr({"case", "m (g)", "d (mm)", "CRH", "V (m/s)", "rho (kg/m3)", "f_c (MPa)", "N*", "S", "P (mm)"});
  std::set<std::string> seen;
  for (const CaseData* c : present({ptr(pc.plain), ptr(pc.frc1), ptr(pc.frc3), ptr(pc.frc2),
                                    ptr(pc.ens1), ptr(pc.ens3)})) {
    const ForrestalInput& in = c->forrestal_in;
    fr.row({case_cell(*c), fmt(1e3 * in.mass, 4), fmt(1e3 * in.diameter, 3), fmt(in.crh, 3),
            fmt(in.velocity, 4), fmt(in.density, 4), fmt(in.strength / 1e6, 4),
            fmt(c->forrestal.nose_factor, 4), fmt(c->forrestal.S, 4), fixed(1e3 * c->forrestal.depth, 1)});
  }
  o << fr.str() << "\n";
}

void main_crack_section(std::ostream& o, const PaperCases& pc) {
  o << "## Main-crack surface area (Sec. 4.3, Fig. 14)\n\n"
       "Ours: the largest main crack (crack surfaces joined through common edges) and the total of "
       "all crack surfaces, quarter model (docs/cracks.md). The paper's \"total area of the "
       "patches\" of Fig. 14 does not say which patches, nor whether it is the quarter's.\n\n";
  Table t({"case", "paper (m2)", "ours: largest (m2)", "gap", "ours: all cracks (m2)", "gap",
           "paper: vs plain", "ours: vs plain (largest)", "ours: vs plain (all)", "crack faces"});
  const double p_main = pc.plain ? main_area(pc.plain->single()) : NAN;
  const double p_all = pc.plain ? all_area(pc.plain->single()) : NAN;
  for (const CaseData* c : present({ptr(pc.plain), ptr(pc.frc1), ptr(pc.frc3), ptr(pc.ens1),
                                    ptr(pc.ens3), ptr(pc.frc2)})) {
    const Opt paper = paper_num(*c, "main-crack-area-m2");
    const bool vs_plain = c != ptr(pc.plain) && c != ptr(pc.frc2);
    const Opt paper_red = paper_num(*c, "main-crack-reduction-pct");
    t.row({case_cell(*c), fmt(paper, 4), value_cell(*c, main_area, 4), gap(value(*c, main_area), paper),
           value_cell(*c, all_area, 4), gap(value(*c, all_area), paper),
           paper_red ? pct(*paper_red) : kNone,
           vs_plain ? gap(value(*c, main_area), p_main) : kNone,
           vs_plain ? gap(value(*c, all_area), p_all) : kNone,
           value_cell(*c, [](const SampleData& s) { return s.cracks.number("crack_faces"); }, 6)});
  }
  o << t.str() << "\n";
}

void width_section(std::ostream& o, const PaperCases& pc) {
  // Table 4 and Fig. 17: plain concrete's one run, the 1 % and 3 % ensembles (Sec. 4.4).
  std::vector<std::pair<std::string, const CaseData*>> rows;
  if (pc.plain) rows.emplace_back("plain", ptr(pc.plain));
  if (pc.ens1) rows.emplace_back("1 % FRC", ptr(pc.ens1));
  if (pc.ens3) rows.emplace_back("3 % FRC", ptr(pc.ens3));
  if (rows.empty()) return;
  o << "## Normalised crack-surface width: Table 4 (Sec. 4.4, Fig. 16)\n\n"
       "Plain concrete: its one run; 1 % and 3 %: the ensembles, normalised areas averaged over "
       "the samples, then fitted (cdem-stats, docs/cracks.md: d_m, dd and the overflow rule in the "
       "fit table below). Ours: the Weibull fit's moments and the empirical (area-weighted) ones.\n\n";
  Table t({"quantity", "concrete", "paper", "ours (Weibull fit)", "gap", "ours (empirical)", "gap"});
  struct Q {
    const char* name;
    const char* key;
    const char* fit;
    const char* emp;
  };
  const Q qs[] = {{"E~", "E-tilde", "E_tilde", "E_tilde_empirical"},
                  {"sigma~^2", "sigma2-tilde", "sigma2_tilde", "sigma2_tilde_empirical"},
                  {"E (m)", "E-m", "E_m", ""}};
  for (const Q& q : qs)
    for (const auto& [name, c] : rows) {
      const Opt paper = paper_num(*c, q.key);
      double emp = *q.emp ? stat(*c, q.emp) : stat(*c, "E_tilde_empirical") * stat(*c, "dm_m");
      t.row({q.name, name, fmt(paper, 3), fmt(stat(*c, q.fit), 3), gap(stat(*c, q.fit), paper),
             fmt(emp, 3), gap(emp, paper)});
    }
  o << t.str() << "\n";

  Table f({"concrete", "case", "crack faces", "wider than d_m (faces, area)", "d_m (m)", "Z",
           "fit", "k", "lambda"});
  for (const auto& [name, c] : rows)
    f.row({name, case_cell(*c), fmt(stat(*c, "crack_faces"), 7),
           fmt(stat(*c, "overflow_faces"), 7) + ", " + fixed(100 * stat(*c, "overflow_area_fraction"), 1) + " %",
           fmt(stat(*c, "dm_m"), 3), fmt(stat(*c, "Z"), 6), c->stats.has("fit_status") ? c->stats.text("fit_status") : kNone,
           fmt(stat(*c, "k"), 4) + " ± " + fmt(stat(*c, "k_err"), 2),
           fmt(stat(*c, "lambda"), 4) + " ± " + fmt(stat(*c, "lambda_err"), 2)});
  o << f.str() << "\n";

  o << "## Normalised width at R = 0.9 (Fig. 17)\n\n"
       "Empirical: the first d~_i with R_i >= 0.9 (Eq. 35 on the data); fitted: lambda (ln 10)^(1/k) "
       "(reference/paper.md: the paper's values are the empirical curve's).\n\n";
  Table r({"concrete", "paper", "ours (empirical)", "gap", "ours (fitted)", "gap"});
  for (const auto& [name, c] : rows) {
    const Opt paper = paper_num(*c, "R90");
    r.row({name, fmt(paper, 4), fmt(stat(*c, "R90_empirical"), 4), gap(stat(*c, "R90_empirical"), paper),
           fmt(stat(*c, "R90_fitted"), 4), gap(stat(*c, "R90_fitted"), paper)});
  }
  o << r.str() << "\n";

  // The changes the paper states: 1 % against plain, 3 % against 1 % (Sec. 4.4).
  Table ch({"change", "paper", "ours (empirical)", "ours (fitted)"});
  auto change = [&](const char* label, const CaseData* c, const CaseData* ref) {
    if (!c || !ref) return;
    const Opt p = paper_num(*c, "R90-reduction-pct");
    ch.row({label, p ? pct(*p) : kNone,
            pct(relative_pct(stat(*c, "R90_empirical"), stat(*ref, "R90_empirical"))),
            pct(relative_pct(stat(*c, "R90_fitted"), stat(*ref, "R90_fitted")))});
  };
  change("1 % FRC against plain", ptr(pc.ens1), ptr(pc.plain));
  change("3 % FRC against 1 % FRC", ptr(pc.ens3), ptr(pc.ens1));
  if (!ch.empty()) o << ch.str() << "\n";
}

std::string angles(const RadialCracks& r) {
  if (r.cracks.empty()) return kNone;
  std::string s;
  for (const auto& c : r.cracks) s += (s.empty() ? "" : ", ") + fixed(c.angle_deg, 0);
  return s;
}

void face_section(std::ostream& o, const PaperCases& pc) {
  const auto cases = present({ptr(pc.plain), ptr(pc.frc1), ptr(pc.frc3), ptr(pc.frc2)});
  if (cases.empty()) return;
  o << "## Cracks on the impacted face (Fig. 10, 12) and the crater (Fig. 15)\n\n"
       "Radial cracks, one rule for every case (lib/report/radial_cracks.hpp): the crack traces on "
       "z = 0 beyond 2 projectile diameters from the axis, joined through shared nodes, spanning "
       "at least 2 diameters radially; counted in the quarter model (0-90 deg; 0 and 90 are the "
       "symmetry planes). Crater: the displacement -u_z of the impacted-face nodes at the last step "
       "outside the tunnel (r >= d/2); its radius is the farthest of them pushed in by at least "
       "10 % of the deepest.\n\n";
  Table t({"case", "paper", "paper count", "ours: radial cracks", "gap", "angles (deg)",
           "farthest (mm)", "reach the lateral boundary", "traces on the face", "crater depth (mm)",
           "crater radius (mm)", "paper: crater"});
  for (const CaseData* c : cases) {
    const SampleData& s = c->single();
    const Opt count = paper_num(*c, "impact-face-cracks");
    const Opt reaches = paper_num(*c, "reaches-lateral-boundary");
    std::string reach = s.radial.any_reaches_boundary ? "yes" : "no";
    if (reaches) reach += std::string(" (paper: ") + (*reaches != 0 ? "yes" : "no") + ")";
    t.row({case_cell(*c), paper_text(*c, "impact-face-cracks-text"), fmt(count, 3),
           std::to_string(s.radial.cracks.size()), gap(static_cast<double>(s.radial.cracks.size()), count),
           angles(s.radial), fixed(1e3 * s.radial.max_reach, 0), reach,
           fmt(s.cracks.number("impact_face_segments"), 6), fmt(1e3 * s.crater_max_depth, 3),
           fixed(1e3 * s.crater_radius, 0), paper_text(*c, "crater-text")});
  }
  o << t.str() << "\n";
}

void mesh_section(std::ostream& o, const PaperCases& pc) {
  if (!pc.plain || pc.mesh_study.empty()) return;
  o << "## Mesh convergence: " << pc.plain->name << " (issue 6)\n\n"
       "The same shot on target meshes finer on the impact axis (fine-size), the coarse size and "
       "refine radius kept. Paper's mesh: "
    << fmt(paper_num(*pc.plain, "mesh-nodes"), 6) << " nodes, " << fmt(paper_num(*pc.plain, "mesh-tets"), 6)
    << " tets (quarter, with the projectile).\n\n";
  Table t({"case", "fine size (mm)", "nodes", "tets", "target tets", "dt (s)", "steps", "depth (mm)",
           "vs " + pc.plain->name, "largest main crack (m2)", "vs " + pc.plain->name,
           "all cracks (m2)", "crack faces", "run ended"});
  const SampleData& base = pc.plain->single();
  auto row = [&](const CaseData& c) {
    const SampleData& s = c.single();
    t.row({case_cell(c), fmt(1e3 * c.mesh.number("fine_size_m"), 4), fmt(c.mesh.number("nodes"), 7),
           fmt(c.mesh.number("tets"), 7), fmt(c.mesh.number("target_tets"), 7), fmt(s.run.number("dt"), 3),
           fmt(s.run.number("steps"), 7), depth_cell(s), gap(depth_mm(s), depth_mm(base)),
           fmt(main_area(s), 4), gap(main_area(s), main_area(base)), fmt(all_area(s), 4),
           fmt(s.cracks.number("crack_faces"), 7), run_end(s)});
  };
  row(*pc.plain);
  for (const auto& c : pc.mesh_study) row(c);
  o << t.str() << "\n";
}

void ensemble_section(std::ostream& o, const PaperCases& pc) {
  const auto ens = present({ptr(pc.ens1), ptr(pc.ens3)});
  if (ens.empty()) return;
  o << "## The ensembles' samples (Sec. 4.4: random fibres, one mesh)\n\n";
  Table t({"case", "fibre seed", "fibres", "depth (mm)", "largest main crack (m2)", "all cracks (m2)",
           "crack faces", "fibres pulled out", "run ended"});
  for (const CaseData* c : ens)
    for (const auto& s : c->samples)
      t.row({"`" + c->name + "`", std::to_string(s.seed),
             s.fibers ? fmt(s.fibers->number("fibers"), 7) : kNone, depth_cell(s), fmt(main_area(s), 4),
             fmt(all_area(s), 4), fmt(s.cracks.number("crack_faces"), 7),
             fmt(s.run.maybe("fibers_pulled_out"), 6), run_end(s)});
  o << t.str() << "\n";
}

// The fibres of every FRC run: how many, and what happened to them (Sec. 3.4: pull-out Eq. 25-27,
// breakage; released: the insertion element eroded, docs/fibers.md). Counts are fibre nodes for
// pull-out and release, segments for breakage.
void fiber_section(std::ostream& o, const PaperCases& pc) {
  const auto frc = present({ptr(pc.frc1), ptr(pc.frc3), ptr(pc.frc2), ptr(pc.ens1), ptr(pc.ens3)});
  if (frc.empty()) return;
  o << "## The fibres (Sec. 3.3-3.4)\n\n"
       "The paper gives no counts; these say what the coupling did in each run: fibre nodes "
       "pulled out (Eq. 27), fibre segments broken in tension, fibre nodes released because "
       "their insertion element eroded.\n\n";
  Table t({"case", "fibres", "fibre nodes", "pulled out", "segments broken", "released", "run ended"});
  for (const CaseData* c : frc)
    for (const auto& s : c->samples)
      t.row({"`" + c->name + "`" + (c->ensemble ? " s" + std::to_string(s.seed) : ""),
             s.fibers ? fmt(s.fibers->number("fibers"), 7) : kNone,
             s.fibers ? fmt(s.fibers->maybe("fiber_nodes"), 7) : kNone,
             fmt(s.run.maybe("fibers_pulled_out"), 7), fmt(s.run.maybe("fiber_segments_broken"), 7),
             fmt(s.run.maybe("fibers_released"), 7), run_end(s)});
  o << t.str() << "\n";
}

// Numerical (not material) keys of the case files: one documented set for all cases.
void numerics_section(std::ostream& o, const std::vector<const CaseData*>& all) {
  o << "## Runs and numerical parameters\n\n";
  Table t({"case", "tets", "fibres", "steps", "dt (s)", "stable dt (s)", "beta", "erosion strain",
           "energy error", "threads", "wall (s)", "run ended"});
  for (const CaseData* c : all)
    for (const auto& s : c->samples)
      t.row({"`" + c->name + "`" + (c->ensemble ? " s" + std::to_string(s.seed) : ""),
             fmt(c->mesh.number("tets"), 7), s.fibers ? fmt(s.fibers->number("fibers"), 7) : kNone,
             fmt(s.run.number("steps"), 7), fmt(s.run.number("dt"), 3), fmt(s.run.maybe("dt_stable"), 3),
             fmt(s.run.maybe("beta"), 3), fmt(s.run.maybe("erosion_strain"), 3),
             fmt(s.run.number("energy_error"), 3), fmt(s.run.maybe("threads"), 2),
             fixed(s.run.number("wall_seconds"), 0), run_end(s)});
  o << t.str() << "\n";

  // Which numerical keys the case files set, and to what (absent: the tool's documented default,
  // docs/model.md, docs/mesh.md, docs/fibers.md).
  static const char* keys[] = {"rigid-projectile", "end-time", "rest-velocity", "dt", "dt-safety",
                               "alpha", "beta", "proj-beta", "gamma-f", "eps-f", "erosion-strain",
                               "contact-factor", "contact-tolerance", "contact-friction",
                               "spring-factor", "fine-size", "coarse-size", "refine-radius",
                               "refine-depth", "proj-size", "mesh-seed", "fiber-segments",
                               "fiber-orientation", "fiber-lateral-stiffness",
                               "fiber-bond-friction"};
  Table k({"numerical key", "value: cases"});
  for (const char* key : keys) {
    std::map<std::string, std::vector<std::string>> by_value;
    bool any = false;
    for (const CaseData* c : all) {
      const bool has = c->input.has(key);
      any = any || has;
      by_value[has ? c->input.text(key) : "default"].push_back(c->name);
    }
    if (!any) continue;
    std::string cell;
    for (const auto& [v, names] : by_value) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      cell += (cell.empty() ? "" : "; ") + ("**" + v + "**: " + (by_value.size() == 1 ? "all" : list));
    }
    k.row({"`" + std::string(key) + "`", cell});
  }
  o << "Numerical keys set in the case files (\"default\": the tool's documented default, "
       "docs/model.md, docs/mesh.md, docs/fibers.md); every other numerical parameter is the "
       "default in every case.\n\n"
    << k.str() << "\n";

  o << "How each run was made (the command recorded in run.h5):\n\n```\n";
  for (const CaseData* c : all)
    for (const auto& s : c->samples) o << s.run.command() << "\n";
  o << "```\n\n";
}

void figures_section(std::ostream& o, const ReportOptions& opt) {
  if (opt.figures.empty()) return;
  o << "## Figures\n\n";
  for (const Figure& f : opt.figures) {
    const bool there = opt.report_dir.empty() ||
                       std::filesystem::exists(std::filesystem::path(opt.report_dir) / f.path);
    o << "### " << f.label << "\n\n";
    if (there)
      o << "![" << f.label << "](" << f.path << ")\n\n";
    else
      o << "(not made: " << f.path << ")\n\n";
  }
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return b;
}

}  // namespace

std::string render_paper_report(const PaperCases& pc, const ReportOptions& opt) {
  std::ostringstream o;
  o << "# " << opt.title << "\n\n";
  if (!opt.note.empty()) o << opt.note << "\n\n";
  o << "Generated by `cdem-report` on " << utc_now()
    << "; do not edit: `make -f Makefile.cases paper` remakes it from the runs. The paper's numbers "
       "and words come from `cases/<case>/paper.ini` (collected in shared/reference/paper.md), ours "
       "from the runs' files in the runs folder (run.h5, cracks.h5, mesh.h5, fibers.h5 /summary, "
       "depth.csv, stats.txt). Gap = (ours - paper) / paper. Areas are the quarter model's. "
       "Material values are the paper's; the numerical parameters are one set for all cases "
       "(\"Runs and numerical parameters\" below).\n\n";

  depth_section(o, pc);
  main_crack_section(o, pc);
  width_section(o, pc);
  face_section(o, pc);
  mesh_section(o, pc);
  ensemble_section(o, pc);
  fiber_section(o, pc);
  std::vector<const CaseData*> all = present({ptr(pc.plain), ptr(pc.frc1), ptr(pc.frc3), ptr(pc.frc2),
                                              ptr(pc.ens1), ptr(pc.ens3)});
  for (const auto& c : pc.mesh_study) all.push_back(&c);
  numerics_section(o, all);
  figures_section(o, opt);
  if (!opt.command.empty()) o << "## How this report was made\n\n```\n" << opt.command << "\n```\n";
  return o.str();
}

std::string render_headline(const PaperCases& pc, const ReportOptions& opt,
                            const std::string& link_prefix) {
  std::ostringstream o;
  Table t({"quantity", "case", "paper", "ours", "gap"});
  auto depth = [&](const CaseData* c) {
    if (!c) return;
    const Opt exp = paper_num(*c, "depth-experiment-mm"), cdem = paper_num(*c, "depth-cdem-mm");
    const std::string paper = fmt(exp, 5) + " (experiment), " + fmt(cdem, 5) + " (CDEM), " +
                              fixed(1e3 * c->forrestal.depth, 1) + " (Forrestal)";
    t.row({"depth (mm)", "`" + c->name + "`", paper, depth_value_cell(*c) + ", " + end_cell(*c),
           gap(value(*c, depth_mm), exp)});
  };
  depth(ptr(pc.plain));
  depth(ptr(pc.frc2));
  if (pc.plain)
    for (const CaseData* c : present({ptr(pc.frc1), ptr(pc.frc3)}))
      t.row({"depth against plain", "`" + c->name + "`", paper_text(*c, "depth-text"),
             fixed(value(*c, depth_mm) - depth_mm(pc.plain->single()), 2) + " mm",
             gap(value(*c, depth_mm), depth_mm(pc.plain->single()))});
  for (const CaseData* c : present({ptr(pc.plain), ptr(pc.frc1), ptr(pc.frc3)})) {
    const Opt paper = paper_num(*c, "main-crack-area-m2");
    t.row({"largest main crack (m2, quarter)", "`" + c->name + "`", fmt(paper, 4),
           value_cell(*c, main_area, 4), gap(value(*c, main_area), paper)});
  }
  for (const CaseData* c : present({ptr(pc.plain), ptr(pc.ens1), ptr(pc.ens3)})) {
    const Opt paper = paper_num(*c, "E-tilde");
    t.row({"E~ (Table 4)", case_cell(*c), fmt(paper, 3), fmt(stat(*c, "E_tilde"), 3),
           gap(stat(*c, "E_tilde"), paper)});
  }
  for (const CaseData* c : present({ptr(pc.plain), ptr(pc.ens1), ptr(pc.ens3)})) {
    const Opt paper = paper_num(*c, "R90");
    t.row({"width at R = 0.9 (Fig. 17)", case_cell(*c), fmt(paper, 4), fmt(stat(*c, "R90_empirical"), 4),
           gap(stat(*c, "R90_empirical"), paper)});
  }
  if (pc.plain) {
    const Opt count = paper_num(*pc.plain, "impact-face-cracks");
    const double ours = static_cast<double>(pc.plain->single().radial.cracks.size());
    t.row({"radial cracks on the impacted face (quarter)", "`" + pc.plain->name + "`", fmt(count, 3),
           fixed(ours, 0) + " (" + angles(pc.plain->single().radial) + " deg)", gap(ours, count)});
  }
  o << "Generated by `make -f Makefile.cases paper` (cdem-report) on " << utc_now()
    << ": the headline rows of [" << link_prefix << "paper.md](" << link_prefix
    << "paper.md), which has every number, the runs and the numerical parameters. Depths marked * "
       "are of runs that stopped before the projectile came to rest.\n\n"
    << t.str() << "\n";
  if (!opt.figures.empty()) {
    o << "Figures:";
    bool first = true;
    for (const Figure& f : opt.figures) {
      o << (first ? " " : "; ") << "[" << f.label << "](" << link_prefix << f.path << ")";
      first = false;
    }
    o << ".\n";
  }
  return o.str();
}

std::string replace_marked_block(const std::string& text, const std::string& content,
                                 const std::string& path) {
  const std::size_t b = text.find(kReadmeBegin);
  require(b != std::string::npos, path + ": no line " + kReadmeBegin);
  const std::size_t body = text.find('\n', b);
  const std::size_t e = text.find(kReadmeEnd, b);
  require(e != std::string::npos && body != std::string::npos && body < e,
          path + ": no line " + std::string(kReadmeEnd) + " after the begin marker");
  return text.substr(0, body + 1) + content + text.substr(e);
}

}  // namespace cdem::report
