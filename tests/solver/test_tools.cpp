// cdem-build, cdem-run, cdem-history as a user runs them: a tiny impact end to end, a resumed
// run equal to an uninterrupted one bit for bit, and bad input answered with exit status 2.
#include <gtest/gtest.h>

#include <cstdio>

#include "../common/tool_runner.hpp"
#include "io/h5.hpp"
#include "io/schema.hpp"
#include "structured_mesh.hpp"

using namespace cdem;
using cdem::test::run;
using cdem::test::tool;

namespace {

// A tiny mesh file: concrete block and a steel block above it.
std::string write_tiny_mesh(const test::ScratchDir& dir) { return test::write_tiny_impact_mesh(dir / "mesh.h5"); }

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6e", x);
  return b;
}

}  // namespace

TEST(SolverTools, BuildRunHistory) {
  test::ScratchDir dir("solver-tools");
  std::string mesh = write_tiny_mesh(dir);
  auto b = run(tool("cdem-build") + " " + mesh + " --velocity 300 -o " + (dir / "model.h5"));
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.out.find("virtual_surfaces:"), std::string::npos);
  auto r = run(tool("cdem-run") + " " + (dir / "model.h5") + " --end-time 2e-5 --quiet -o " + (dir / "run.h5"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("grind_ns:"), std::string::npos);
  auto h = run(tool("cdem-history") + " " + (dir / "run.h5"));
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_EQ(h.out.rfind("t,depth,velocity,", 0), 0u) << "header first";
  EXPECT_GT(test::count_lines(h.out), 3);
}

TEST(SolverTools, ResumeIsBitwiseIdentical) {
  test::ScratchDir dir("solver-resume");
  std::string mesh = write_tiny_mesh(dir);
  ASSERT_EQ(run(tool("cdem-build") + " " + mesh + " --velocity 300 -o " + (dir / "model.h5")).status, 0);
  const std::string common = " --end-time 2e-5 --quiet --threads 2 --history-every 10";
  ASSERT_EQ(run(tool("cdem-run") + " " + (dir / "model.h5") + common + " -o " + (dir / "a.h5")).status, 0);
  // Interrupted: run to a step limit with checkpoints, then resume to the end.
  auto part = run(tool("cdem-run") + " " + (dir / "model.h5") + common +
                  " --checkpoint-every 100 --max-steps 250 -o " + (dir / "b.h5"));
  ASSERT_EQ(part.status, 0) << part.err;
  auto rest = run(tool("cdem-run") + " " + (dir / "model.h5") + common + " --resume -o " + (dir / "b.h5"));
  ASSERT_EQ(rest.status, 0) << rest.err;
  h5::File fa = h5::File::open(dir / "a.h5"), fb = h5::File::open(dir / "b.h5");
  EXPECT_EQ(fa.read<double>("/final/node_u"), fb.read<double>("/final/node_u"));
  EXPECT_EQ(fa.read<double>("/final/spring_dn"), fb.read<double>("/final/spring_dn"));
  EXPECT_EQ(fa.attr_int("/final", "step"), fb.attr_int("/final", "step"));
}

TEST(SolverTools, UnstableRunExitsThreeAndKeepsHistory) {
  test::ScratchDir dir("solver-unstable");
  std::string mesh = write_tiny_mesh(dir);
  ASSERT_EQ(run(tool("cdem-build") + " " + mesh + " --velocity 300 -o " + (dir / "model.h5")).status, 0);
  // A step far beyond the stable one blows up.
  auto r = run(tool("cdem-run") + " " + (dir / "model.h5") +
               " --dt 1e-5 --erosion-strain 0 --end-time 1e-3 --checkpoint-every 2 --quiet -o " + (dir / "run.h5"));
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("step"), std::string::npos) << "names the step: " << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "run.h5.ckpt.h5")) << "the last good checkpoint is kept";
  h5::File f = h5::File::open(dir / "run.h5");
  EXPECT_EQ(f.attr_string("/summary", "status"), "unstable");
  EXPECT_GE(f.shape("/history/data").at(0), 1u);
}

// With erosion on (the default), elements that blow up are eroded one by one and no inverted
// element or non-finite displacement need ever show; the energy the blow-up creates does. Steps
// of 5, 10 and 50 times the stable one must each stop with exit 3 and say why.
TEST(SolverTools, OverLargeStepStopsOnTheEnergyBalance) {
  test::ScratchDir dir("solver-overlarge-dt");
  std::string mesh = write_tiny_mesh(dir);
  ASSERT_EQ(run(tool("cdem-build") + " " + mesh + " --velocity 300 -o " + (dir / "model.h5")).status, 0);
  auto probe = run(tool("cdem-run") + " " + (dir / "model.h5") + " --max-steps 1 --quiet -o " + (dir / "probe.h5"));
  ASSERT_EQ(probe.status, 0) << probe.err;
  const std::size_t at = probe.out.find("dt_s: ");
  ASSERT_NE(at, std::string::npos) << probe.out;
  const double dt_stable = 2 * std::stod(probe.out.substr(at + 6));  // the default takes half of it
  for (double k : {5.0, 10.0, 50.0}) {
    const double dt = k * dt_stable;
    const std::string out = dir / ("run-" + std::to_string(static_cast<int>(k)) + ".h5");
    auto r = run(tool("cdem-run") + " " + (dir / "model.h5") + " --dt " + sci(dt) + " --end-time " +
                 sci(5000 * dt) + " --history-every 10 --quiet -o " + out);
    EXPECT_EQ(r.status, 3) << k << " x the stable step\n" << r.err;
    EXPECT_EQ(test::count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("unstable"), std::string::npos) << r.err;
    ASSERT_TRUE(std::filesystem::exists(out)) << "the run so far is kept for a post-mortem";
    h5::File f = h5::File::open(out);
    EXPECT_EQ(f.attr_string("/summary", "status"), "unstable");
  }
  // At the stable step's default fraction the same run is not stopped.
  auto ok = run(tool("cdem-run") + " " + (dir / "model.h5") + " --end-time " + sci(2000 * dt_stable) +
                " --history-every 10 --quiet -o " + (dir / "ok.h5"));
  EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(SolverTools, BadInput) {
  test::ScratchDir dir("solver-bad");
  std::string mesh = write_tiny_mesh(dir);
  struct Case {
    std::string cmd;
    std::string out;
  } cases[] = {
      {tool("cdem-build") + " " + (dir / "missing.h5") + " -o " + (dir / "m1.h5"), dir / "m1.h5"},
      {tool("cdem-build") + " " + mesh + " --concrete-E -1 -o " + (dir / "m2.h5"), dir / "m2.h5"},
      {tool("cdem-build") + " " + mesh + " --concrete-nu 0.5 -o " + (dir / "m3.h5"), dir / "m3.h5"},
      {tool("cdem-build") + " " + mesh + " --concrete-density -2500 -o " + (dir / "m4.h5"), dir / "m4.h5"},
      {tool("cdem-build") + " " + mesh + " --concrete-tension -1 -o " + (dir / "m5.h5"), dir / "m5.h5"},
      {tool("cdem-build") + " " + mesh + " --no-such-option 1 -o " + (dir / "m6.h5"), dir / "m6.h5"},
      {tool("cdem-run") + " " + mesh + " -o " + (dir / "r1.h5"), dir / "r1.h5"},  // a mesh, not a model
      {tool("cdem-run") + " " + (dir / "missing.h5") + " -o " + (dir / "r2.h5"), dir / "r2.h5"},
  };
  for (const auto& c : cases) {
    auto r = run(c.cmd);
    EXPECT_EQ(r.status, 2) << c.cmd << "\n" << r.err;
    EXPECT_EQ(test::count_lines(r.err), 1) << c.cmd << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(c.out)) << c.cmd;
  }
  // Run options out of range: one line, exit 2, no run file (a model is built for them).
  ASSERT_EQ(run(tool("cdem-build") + " " + mesh + " --velocity 300 -o " + (dir / "model.h5")).status, 0);
  int n = 0;
  for (const char* opt : {"--threads -1", "--threads 100000", "--dt -1e-9", "--frame-interval -1e-5", "--checkpoint-every -1",
                          "--max-steps=-5", "--rest-velocity -1", "--history-every 0", "--dt-safety 1.5",
                          "--contact-beta nan", "--beta inf", "--proj-beta -1", "--rest-velocity inf",
                          "--max-energy-error -1", "--max-energy-error nan"}) {
    const std::string out = dir / ("bad-option-" + std::to_string(n++) + ".h5");
    auto b = run(tool("cdem-run") + " " + (dir / "model.h5") + " " + opt + " --end-time 1e-6 -o " + out);
    EXPECT_EQ(b.status, 2) << opt << "\n" << b.err;
    EXPECT_EQ(test::count_lines(b.err), 1) << opt << "\n" << b.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << opt;
  }
  // A fixed step above the estimated stable one is the user's to take, with a warning.
  {
    auto w = run(tool("cdem-run") + " " + (dir / "model.h5") + " --dt 1e-5 --max-steps 1 -o " + (dir / "warn.h5"));
    EXPECT_NE(w.err.find("warning: --dt"), std::string::npos) << w.err;
    auto q = run(tool("cdem-run") + " " + (dir / "model.h5") + " --max-steps 1 -o " + (dir / "nowarn.h5"));
    EXPECT_EQ(q.status, 0) << q.err;
    EXPECT_EQ(q.err.find("warning"), std::string::npos) << q.err;
  }
  // A corrupt model: a text file.
  { std::ofstream(dir / "bad.h5") << "not hdf5\n"; }
  auto r = run(tool("cdem-run") + " " + (dir / "bad.h5") + " -o " + (dir / "r3.h5"));
  EXPECT_EQ(r.status, 2);
  for (const char* t : {"cdem-build", "cdem-run", "cdem-history"}) {
    auto h = run(tool(t) + " --help");
    EXPECT_EQ(h.status, 0);
    EXPECT_NE(h.out.find("Example"), std::string::npos) << t;
  }
}

TEST(SolverTools, ResistanceBesideForrestal) {
  test::ScratchDir dir("solver-resistance");
  std::string mesh = write_tiny_mesh(dir);
  ASSERT_EQ(run(tool("cdem-build") + " " + mesh + " --velocity 300 -o " + (dir / "model.h5")).status, 0);
  ASSERT_EQ(run(tool("cdem-run") + " " + (dir / "model.h5") + " --end-time 2e-5 --quiet -o " + (dir / "run.h5")).status, 0);
  {
    std::ofstream c(dir / "case.ini");
    c << "proj-diameter = 0.010\nproj-length = 0.030\nproj-crh = 3.0\nproj-density = 7850\nvelocity = 300\n"
         "concrete-density = 2500\nconcrete-cohesion = 12.1e6\nconcrete-friction = 40\n";
  }
  auto r = run(tool("cdem-resistance") + " " + (dir / "run.h5") + " --case " + (dir / "case.ini"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("t,depth,velocity,sigma,sigma_forrestal\n", 0), 0u) << "header first";
  EXPECT_GT(test::count_lines(r.out), 3);
  auto o = run(tool("cdem-resistance") + " " + (dir / "run.h5") + " --case " + (dir / "case.ini") + " -o " +
               (dir / "res.csv"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("tunnel_rows:"), std::string::npos);
  // Bad input: no case file, a case without the projectile, a file that is no run.
  EXPECT_EQ(run(tool("cdem-resistance") + " " + (dir / "run.h5")).status, 2);
  { std::ofstream(dir / "empty.ini") << "velocity = 300\n"; }
  auto e = run(tool("cdem-resistance") + " " + (dir / "run.h5") + " --case " + (dir / "empty.ini"));
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("proj-"), std::string::npos) << e.err;
  EXPECT_EQ(run(tool("cdem-resistance") + " " + (dir / "case.ini") + " --case " + (dir / "case.ini")).status, 2);
  auto h = run(tool("cdem-resistance") + " --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("Example"), std::string::npos);
}

TEST(SolverTools, OverlapPerFrame) {
  test::ScratchDir dir("solver-overlap");
  std::string mesh = write_tiny_mesh(dir);
  ASSERT_EQ(run(tool("cdem-build") + " " + mesh + " --velocity 300 -o " + (dir / "model.h5")).status, 0);
  ASSERT_EQ(run(tool("cdem-run") + " " + (dir / "model.h5") + " --end-time 2e-5 --frame-interval 5e-6 --quiet -o " +
                (dir / "run.h5")).status, 0);
  auto r = run(tool("cdem-overlap") + " " + (dir / "run.h5"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("t,live_depth,", 0), 0u) << "header first";
  EXPECT_GE(test::count_lines(r.out), 5) << "a row per frame";
  auto o = run(tool("cdem-overlap") + " " + (dir / "run.h5") + " -o " + (dir / "ov.csv"));
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("live_max_depth_m:"), std::string::npos);
  EXPECT_EQ(run(tool("cdem-overlap") + " " + (dir / "model.h5")).status, 2) << "a model is not a run";
  auto h = run(tool("cdem-overlap") + " --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("Example"), std::string::npos);
}
