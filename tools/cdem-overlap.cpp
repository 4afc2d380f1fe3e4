// cdem-overlap: how deep the concrete blocks interpenetrate in each frame of a run, as CSV (the
// deepest node of a live block inside another live block, the deepest particle, and the deepest
// live node inside a block that has no copy of its vertex), and with
// -o a key: value summary of the run's deepest. Independent of the contact it checks: every node
// against every live block (lib/contact/overlap). The blocks eroded by the end count as eroded
// in every frame (the run keeps the final alive flags only).
#include <cstdio>
#include <iostream>

#include "contact/overlap.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "crack/text_out.hpp"
#include "io/h5.hpp"
#include "io/schema.hpp"
#include "model/model_io.hpp"

using namespace cdem;

int main(int argc, char** argv) {
  const ToolInfo info{"cdem-overlap", "how deep the concrete blocks interpenetrate in each frame of a run (CSV)",
                      "cdem-overlap out/plain-1080/run.h5 -o overlap.csv"};
  CLI::App app;
  setup_app(app, info);
  std::string run_path, out = "-";
  app.add_option("run", run_path, "Run file (cdem-run)")->required();
  app.add_option("-o,--output", out, "CSV file (- for stdout)")->capture_default_str();
  return run_tool(app, info, argc, argv, [&] {
    h5::File f = h5::File::open(run_path);
    schema::require_kind(f, "run");
    const Model m = read_model(f);
    const std::vector<std::uint8_t> alive = f.read<std::uint8_t>("/final/elem_alive");
    if (alive.size() != m.num_elems()) throw InputError(run_path + ": /final/elem_alive does not match the model");
    const std::vector<double> times = f.read<double>("/frames/time");
    crack::TextFile file(out);  // written under a temporary name, renamed when complete
    std::ostream& os = file.out();
    os << "t,live_depth,live_node,live_block,particle_depth,particle_node,particle_block,apart_depth,apart_node,"
          "apart_block\n";
    Overlaps worst;
    double t_live = 0;
    char buf[192];
    for (std::size_t k = 0; k < times.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "/frames/u_%06zu", k);
      const std::vector<double> u = f.read<double>(name);
      if (u.size() != 3 * m.num_nodes()) throw InputError(run_path + ": " + name + " does not match the model");
      const Overlaps o = deepest_overlaps(m, u.data(), alive.data());
      std::snprintf(buf, sizeof buf, "%.9g,%.6g,%d,%d,%.6g,%d,%d,%.6g,%d,%d\n", times[k], o.live.depth, o.live.node,
                    o.live.block, o.particle.depth, o.particle.node, o.particle.block, o.live_apart.depth,
                    o.live_apart.node, o.live_apart.block);
      os << buf;
      if (o.live.depth > worst.live.depth) {
        worst.live = o.live;
        t_live = times[k];
      }
      if (o.particle.depth > worst.particle.depth) worst.particle = o.particle;
      if (o.live_apart.depth > worst.live_apart.depth) worst.live_apart = o.live_apart;
    }
    file.commit();
    if (out != "-") {
      std::printf("frames: %zu\nlive_max_depth_m: %.4e\nlive_max_at_s: %.4e\nlive_apart_max_depth_m: %.4e\n"
                  "particle_max_depth_m: %.4e\n",
                  times.size(), worst.live.depth, t_live, worst.live_apart.depth, worst.particle.depth);
    }
    return 0;
  });
}
