// cdem-patches on a synthetic cracks file: the faces of main cracks with enough faces, one pm3d
// block per triangle (two scans of two points), coordinates and widths as stored.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/h5.hpp"
#include "io/schema.hpp"
#include "tool_runner.hpp"

using namespace cdem;
using namespace cdem::test;

namespace {

// Three triangles: two in main crack 0 (2 faces), one in main crack 1 (1 face).
void write_cracks(const std::string& path) {
  h5::File f = h5::File::create(path);
  schema::write_provenance(f, "cracks", "test");
  f.write("/cracks/vertices", std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 5, 5, -1}, 3);
  f.write("/cracks/triangles", std::vector<std::int32_t>{0, 1, 2, 1, 3, 2, 4, 1, 3}, 3);
  f.write("/cracks/width", std::vector<double>{1e-5, 2e-5, 3e-5});
  f.write("/cracks/area", std::vector<double>{0.5, 0.5, 0.25});
  f.write("/cracks/main_id", std::vector<std::int32_t>{0, 0, 1});
  f.write("/cracks/main_faces", std::vector<std::int32_t>{2, 1});
}

std::vector<std::string> data_lines(const std::string& text, int* blanks) {
  std::vector<std::string> v;
  std::istringstream in(text);
  std::string line;
  *blanks = 0;
  while (std::getline(in, line)) {
    if (line.empty()) ++*blanks;
    else if (line[0] != '#') v.push_back(line);
  }
  return v;
}

}  // namespace

TEST(CdemPatches, MainCracksOfTwoFacesOrMore) {
  ScratchDir d("patches");
  write_cracks(d / "cracks.h5");
  RunResult r = run(tool("cdem-patches") + " " + (d / "cracks.h5") + " -o -");
  ASSERT_EQ(r.status, 0) << r.err;
  int blanks = 0;
  auto lines = data_lines(r.out, &blanks);
  ASSERT_EQ(lines.size(), 8u);   // two triangles x (2 + 2) points
  EXPECT_EQ(blanks, 2 * 3);      // per block: after each scan, then one more
  EXPECT_EQ(lines[0], "0 0 0 1e-05 0");
  EXPECT_EQ(lines[1], "1 0 0 1e-05 0");
  EXPECT_EQ(lines[2], "0 1 0 1e-05 0");  // the third vertex, twice
  EXPECT_EQ(lines[3], "0 1 0 1e-05 0");
  EXPECT_EQ(lines[4], "1 0 0 2e-05 0");
  EXPECT_NE(r.err.find("2 faces of 1 main cracks, area 1 m2"), std::string::npos) << r.err;

  RunResult all = run(tool("cdem-patches") + " " + (d / "cracks.h5") + " --min-faces 1 -o " + (d / "p.dat"));
  ASSERT_EQ(all.status, 0) << all.err;
  std::ifstream in(d / "p.dat");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(data_lines(ss.str(), &blanks).size(), 12u);
}

TEST(CdemPatches, BadInputIsExit2) {
  ScratchDir d("patches-bad");
  {
    h5::File f = h5::File::create(d / "run.h5");
    schema::write_provenance(f, "run", "test");
  }
  RunResult r = run(tool("cdem-patches") + " " + (d / "run.h5") + " -o " + (d / "p.dat"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_FALSE(std::ifstream(d / "p.dat").good());
  r = run(tool("cdem-patches") + " " + (d / "run.h5") + " --min-faces 0 -o " + (d / "p.dat"));
  EXPECT_EQ(r.status, 2);
}
