// cdem-report as make runs it, on synthetic case folders and run outputs whose numbers are known:
// the table must show the paper's numbers from paper.ini, ours from the files, and the gaps.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/h5.hpp"
#include "io/schema.hpp"
#include "tool_runner.hpp"

using namespace cdem;
using namespace cdem::test;
namespace fs = std::filesystem;

namespace {

void write_text(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

const char* kCase =
    "target = cube\ntarget-size = 0.3\nproj-diameter = 0.010\nproj-length = 0.030\nproj-crh = 3.0\n"
    "proj-density = 7850\nvelocity = 1080\nconcrete-density = 2500\nconcrete-cohesion = 12.1e6\n"
    "concrete-friction = 40\nrigid-projectile = true\nend-time = 1e-3\n";

void write_mesh(const std::string& path) {
  fs::create_directories(fs::path(path).parent_path());
  h5::File f = h5::File::create(path);
  schema::write_provenance(f, "mesh", "test");
  f.make_group("/summary");
  f.set_attr("/summary", "nodes", std::int64_t{3449});
  f.set_attr("/summary", "tets", std::int64_t{15680});
  f.set_attr("/summary", "target_tets", std::int64_t{13336});
  f.set_attr("/summary", "fine_size_m", 0.0055);
}

// One run: its run.h5, cracks.h5 (one radial trace at 0 deg, a crater), depth.csv, optional fibres.
void write_sample(const std::string& dir, double depth_mm, double main_area, bool fibres) {
  fs::create_directories(dir);
  {
    h5::File f = h5::File::create(dir + "/run.h5");
    schema::write_provenance(f, "run", "test");
    f.make_group("/summary");
    f.set_attr("/summary", "status", std::string("complete"));
    f.set_attr("/summary", "stop_reason", std::string("projectile at rest"));
    f.set_attr("/summary", "end_time", 6e-4);
    f.set_attr("/summary", "depth_mm", depth_mm);
    f.set_attr("/summary", "steps", std::int64_t{1000});
    f.set_attr("/summary", "dt", 5e-9);
    f.set_attr("/summary", "energy_error", 0.01);
    f.set_attr("/summary", "wall_seconds", 10.0);
    f.set_attr("/summary", "beta", 2e-7);
  }
  {
    h5::File f = h5::File::create(dir + "/cracks.h5");
    schema::write_provenance(f, "cracks", "test");
    f.make_group("/summary");
    f.set_attr("/summary", "largest_main_crack_area_m2", main_area);
    f.set_attr("/summary", "total_crack_area_m2", main_area + 0.05);
    f.set_attr("/summary", "crack_faces", std::int64_t{500});
    f.set_attr("/summary", "impact_face_segments", std::int64_t{3});
    f.write("/cracks/segments", std::vector<double>{0.03, 0, 0.07, 0, 0.07, 0, 0.11, 0, 0.11, 0, 0.15, 0}, 4);
    f.write("/cracks/segment_nodes", std::vector<std::int32_t>{0, 1, 1, 2, 2, 3}, 2);
    // Depth 5 mm in the tunnel (r < d/2: not crater), 2 mm at r = 6 mm, 1 mm at 20 mm, 0.1 at 50.
    f.write("/cracks/crater", std::vector<double>{0, 0, 0.005, 0.006, 0, 0.002, 0.02, 0, 0.001, 0.05, 0, 1e-4}, 3);
  }
  if (fibres) {
    h5::File f = h5::File::create(dir + "/fibers.h5");
    schema::write_provenance(f, "fibers", "test");
    f.make_group("/summary");
    f.set_attr("/summary", "fibers", std::int64_t{17189});
  }
  write_text(dir + "/depth.csv", "t,depth,velocity\n0,0,-1080\n3e-4,0.1,-300\n6e-4,0.15,0\n");
}

const char* kStats =
    "files = 1\ncrack_faces = 500\ndm_m = 0.0001\nZ = 5000\noverflow_faces = 0\n"
    "overflow_area_fraction = 0\nfit_status = converged (small step)\nk = 1.1\nk_err = 0.01\n"
    "lambda = 0.04\nlambda_err = 0.001\nE_tilde = 0.0418\nsigma2_tilde = 0.00111\nE_m = 4.18e-06\n"
    "E_tilde_empirical = 0.038\nsigma2_tilde_empirical = 0.001\nR90_empirical = 0.19897\n"
    "R90_fitted = 0.0829\n";

// cases/p (plain, one run) and cases/e (an ensemble of seeds 1 and 2) with their outputs.
void write_fixture(const ScratchDir& d) {
  write_text(d / "cases/p/case.ini", kCase);
  write_text(d / "cases/p/paper.ini",
             "label = plain\ndepth-experiment-mm = 169.03 ; Sec. 4.1\ndepth-cdem-mm = 169.24\n"
             "main-crack-area-m2 = 0.3173\nE-tilde = 3.80e-2\nsigma2-tilde = 1.11e-3\nE-m = 3.80e-6\n"
             "R90 = 0.1658\nimpact-face-cracks = 3\nimpact-face-cracks-text = three main cracks\n");
  write_text(d / "cases/e/case.ini", std::string("ensemble-seeds = 1 2\nfiber-fraction = 0.01\n") + kCase);
  write_text(d / "cases/e/paper.ini", "E-tilde = 3.59e-2\nR90 = 0.1020\nR90-reduction-pct = -38.5\n");
  write_mesh(d / "runs/p/mesh.h5");
  write_sample(d / "runs/p", 150.0, 0.3, false);
  write_text(d / "runs/p/stats.txt", kStats);
  write_mesh(d / "runs/e/mesh.h5");
  write_sample(d / "runs/e/s1", 140.0, 0.2, true);
  write_sample(d / "runs/e/s2", 160.0, 0.3, true);
  write_text(d / "runs/e/stats.txt", kStats);
}

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string report_cmd(const ScratchDir& d, const std::string& extra) {
  return tool("cdem-report") + " --cases " + (d / "cases") + " --runs " + (d / "runs") +
         " -o " + (d / "res/paper.md") + " " + extra;
}

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

}  // namespace

TEST(CdemReport, HelpShowsExample) {
  for (auto t : {"cdem-report", "cdem-patches"}) {
    RunResult r = run(tool(t) + " --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("Example"), std::string::npos) << t;
  }
}

TEST(CdemReport, TableHasThePapersNumbersOursAndTheGaps) {
  ScratchDir d("report-table");
  write_fixture(d);
  RunResult r = run(report_cmd(d, "--plain p --ens1 e --figure 'Fig. 11: depth=figures/f11.png'"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = slurp(d / "res/paper.md");
  // Depth: paper 169.03 / 169.24 (paper.ini), Forrestal 170.3 (case.ini), ours 150.0 (run.h5);
  // gaps (150 - 169.03) / 169.03 = -11.26 %, against 169.24: -11.37 %, against 170.27: -11.9 %.
  EXPECT_TRUE(contains(md, "| `p` | 169.03 | 169.24 | 170.3 | 150.0 | -11.3 % | -11.4 % | -11.9 % | "
                           "projectile at rest at 0.600 ms |"))
      << md;
  // The ensemble: mean and sample standard deviation of 140 and 160.
  EXPECT_TRUE(contains(md, "| `e` (2 samples) | — | — | 170.3 | 150.0 ± 14.1 |")) << md;
  // Main crack: 0.3 against 0.3173 is -5.45 %; all cracks 0.35 is +10.3 %.
  EXPECT_TRUE(contains(md, "| `p` | 0.3173 | 0.3 | -5.45 % | 0.35 | +10.3 % |")) << md;
  // Table 4: E~ 0.0418 against 3.80e-2 is +10 % (9.99999... in doubles: two decimals below 10);
  // the empirical 0.038 is +0.00 %.
  EXPECT_TRUE(contains(md, "| E~ | plain | 0.038 | 0.0418 | +10.00 % | 0.038 | +0.00 % |")) << md;
  // R = 0.9: 0.19897 against 0.1658 is +20.0 %; 1 % FRC against plain: paper -38.5 %, ours 0.
  EXPECT_TRUE(contains(md, "| plain | 0.1658 | 0.199 | +20.0 % |")) << md;
  EXPECT_TRUE(contains(md, "| 1 % FRC against plain | -38.5 % | +0.00 % |")) << md;
  // Impacted face: one radial crack at 0 deg reaching x = 0.15; crater 2 mm deep (the tunnel
  // node at r = 0 excluded), radius 20 mm (the farthest >= 0.2 mm).
  EXPECT_TRUE(contains(md, "| `p` | three main cracks | 3 | 1 | -66.7 % | 0 | 150 | yes | 3 | 2 | 20 |")) << md;
  // Ensemble samples, fibre counts from fibers.h5.
  EXPECT_TRUE(contains(md, "| `e` | 2 | 17189 | 160.0 | 0.3 |")) << md;
  // A figure that was not made is said so.
  EXPECT_TRUE(contains(md, "(not made: figures/f11.png)")) << md;
  EXPECT_NE(r.out.find("2 cases, 3 runs"), std::string::npos) << r.out;
}

TEST(CdemReport, AFigureThatExistsIsLinked) {
  ScratchDir d("report-figure");
  write_fixture(d);
  write_text(d / "res/figures/f.png", "png");
  RunResult r = run(report_cmd(d, "--plain p --figure 'Fig. 10: cracks=figures/f.png'"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(slurp(d / "res/paper.md"), "![Fig. 10: cracks](figures/f.png)"));
}

TEST(CdemReport, AMissingRunIsOneLineExit2AndNoReport) {
  ScratchDir d("report-missing");
  write_fixture(d);
  fs::remove(d / "runs/e/s2/run.h5");
  RunResult r = run(report_cmd(d, "--plain p --ens1 e"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("s2/run.h5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "res/paper.md"));
}

TEST(CdemReport, BadArgumentsAreExit2) {
  ScratchDir d("report-bad");
  write_fixture(d);
  for (const std::string& extra : {std::string("--plain p --figure nolabel"), std::string(""),
                                   std::string("--plain nosuchcase"), std::string("--ens1 e --mesh-study p")}) {
    RunResult r = run(report_cmd(d, extra));
    EXPECT_EQ(r.status, 2) << extra;
    EXPECT_EQ(count_lines(r.err), 1) << extra << ": " << r.err;
    EXPECT_FALSE(fs::exists(d / "res/paper.md")) << extra;
  }
}

TEST(CdemReport, ReadmeGetsTheHeadlineRowsBetweenItsMarkers) {
  ScratchDir d("report-readme");
  write_fixture(d);
  write_text(d / "README.md",
             "# cdem\n\nbefore\n<!-- paper-results:begin (written by cdem-report --readme) -->\nold rows\n"
             "<!-- paper-results:end -->\nafter\n");
  RunResult r = run(report_cmd(d, "--plain p --ens1 e --readme " + (d / "README.md") +
                                      " --figure 'Fig. 11: depth=figures/f11.png'"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = slurp(d / "README.md");
  EXPECT_EQ(md.rfind("# cdem\n\nbefore\n<!-- paper-results:begin", 0), 0u) << md;
  EXPECT_FALSE(contains(md, "old rows"));
  EXPECT_TRUE(contains(md, "<!-- paper-results:end -->\nafter\n")) << md;
  EXPECT_TRUE(contains(md, "| depth (mm) | `p` | 169.03 (experiment), 169.24 (CDEM), 170.3 (Forrestal) | "
                           "150.0, projectile at rest at 0.600 ms | -11.3 % |"))
      << md;
  EXPECT_TRUE(contains(md, "| E~ (Table 4) | `e` (2 samples) | 0.0359 | 0.0418 | +16.4 % |")) << md;
  EXPECT_TRUE(contains(md, "[Fig. 11: depth](res/figures/f11.png)")) << md;  // relative to README
  EXPECT_TRUE(contains(md, "[res/paper.md](res/paper.md)")) << md;

  write_text(d / "README2.md", "no markers\n");
  fs::remove(d / "res/paper.md");
  r = run(report_cmd(d, "--plain p --readme " + (d / "README2.md")));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("README2.md"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "res/paper.md"));
}
