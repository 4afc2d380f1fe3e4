// cdem-patches: the main-crack surfaces of a cracks file as gnuplot pm3d data, coloured by width
// (Fig. 14: scripts/plots/main_crack_surfaces.gp renders them without a display). lib/report.
#include <iostream>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "crack/text_out.hpp"
#include "io/h5.hpp"
#include "report/patches.hpp"

using namespace cdem;

int main(int argc, char** argv) {
  const ToolInfo info{"cdem-patches",
                      "crack faces of the main cracks (Sec. 4.3, Fig. 14) as gnuplot pm3d blocks "
                      "(x y z width main_id), one per triangle",
                      "cdem-patches cracks.h5 -o patches.dat && gnuplot -e \"in='patches.dat'; "
                      "out='fig14.png'\" scripts/plots/main_crack_surfaces.gp"};
  CLI::App app;
  setup_app(app, info);
  std::string in_path, out_path;
  int min_faces = 2;
  app.add_option("cracks", in_path, "Cracks file (cdem-cracks output)")->required();
  app.add_option("-o,--output", out_path, "Data file to write ('-': stdout)")->required();
  app.add_option("--min-faces", min_faces, "Only main cracks of at least this many faces")
      ->capture_default_str();
  return run_tool(app, info, argc, argv, [&] {
    require(min_faces >= 1, "--min-faces must be at least 1");
    h5::File f = h5::File::open(in_path);
    report::PatchCount n;
    if (out_path == "-") {
      n = report::write_patches(f, std::cout, min_faces);
    } else {
      crack::TextFile out(out_path);
      n = report::write_patches(f, out.out(), min_faces);
      out.commit();
    }
    std::cerr << "cdem-patches: " << n.faces << " faces of " << n.main_cracks << " main cracks, area "
              << n.area << " m2\n";
    return kExitOk;
  });
}
