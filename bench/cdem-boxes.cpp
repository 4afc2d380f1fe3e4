// cdem-boxes: the block contact's broad phase against CGAL's box_intersection_d on one state of a
// run (docs/model.md, "Contact between the blocks": grid or CGAL, chosen by this measurement).
//
// Both find, for the real faces of the live blocks (free faces and faces of a virtual surface with
// a broken pair), the live nodes within reach of each face's box (reach = 2 tol + the Verlet
// margin 5 tol). The grid's time is BlockContact's own full build (a fresh BlockContact's first
// apply; its build also filters by the distance to the face's plane). CGAL's: the boxes of the
// nodes (points) and of the faces (grown by the reach), the pairs of other blocks counted in the
// callback, with the default cutoff and with the boxes built in the timed part. Best of --repeat.
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <vector>

#include "contact/block_contact.hpp"
#include "core/cli.hpp"
#include "io/schema.hpp"
#include "model/model_io.hpp"
#include "solver/element_kernel.hpp"
#include "solver/options.hpp"
#include "solver/run.hpp"
#include "solver/solver.hpp"

namespace {

using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  const cdem::ToolInfo info{
      "cdem-boxes", "the block contact's grid broad phase against CGAL's box_intersection_d on a run's state",
      "cdem-boxes model.h5 --config cases/plain-1080/case.ini --state out/plain-1080/run.h5.ckpt.h5"};
  CLI::App app;
  cdem::setup_app(app, info);
  std::string model_path, state;
  int repeat = 3;
  cdem::RunParams p;
  app.add_option("model", model_path, "Model file (cdem-build)")->required();
  app.add_option("--state", state, "A cdem-run checkpoint (OUTPUT.ckpt.h5) to take the positions and cracks from")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--repeat", repeat, "Timings of each (the fastest is reported)")->capture_default_str()->check(CLI::PositiveNumber);
  cdem::add_run_options(app, p);
  return cdem::run_tool(app, info, argc, argv, [&] {
    p.quiet = true;
    cdem::h5::File in = cdem::h5::File::open(model_path);
    cdem::schema::require_kind(in, "model");
    const cdem::Model m = cdem::read_model(in);
    in.close();
    cdem::Solver s(m, p);
    cdem::load_checkpoint(state, s);
    const cdem::SolverState& st = s.state();
    const std::size_t nce = m.num_concrete_elems;
    std::vector<double> vol(m.num_elems());
    for (std::size_t e = 0; e < m.num_elems(); ++e) {
      double X[4][3], g[4][3];
      for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 3; ++i) X[k][i] = m.x0[3 * m.elem_nodes[4 * e + k] + i];
      vol[e] = cdem::tet_gradients(X, g);
    }
    cdem::BlockContactParams bp;
    bp.tolerance = p.contact_tolerance;
    bp.spring_factor = m.params.spring_factor;
    // The grid: a fresh BlockContact's first apply is a full build.
    double grid_best = 1e300;
    std::int64_t grid_candidates = 0;
    std::vector<double> f(3 * m.num_nodes());
    for (int r = 0; r < repeat; ++r) {
      cdem::BlockContact bc;
      bc.setup(m, vol, bp);
      std::vector<std::int64_t> keys = st.block_keys;
      std::vector<double> vals = st.block_vals;
      std::fill(f.begin(), f.end(), 0.0);
      bc.apply(m.x0.data(), st.u.data(), st.v.data(), st.sp_broken.data(), st.alive.data(), s.dt(), 0.0, f.data(), keys, vals);
      const cdem::BlockContact::Stats bs = bc.stats();
      grid_best = std::min(grid_best, bs.full_build_s);
      grid_candidates = static_cast<std::int64_t>(bs.mean_verlet);
    }
    // The real faces of the live blocks: a block's face q (opposite its node q) is free, on a
    // virtual surface or on a symmetry plane.
    std::vector<std::int32_t> face_vs(4 * nce, -1);  // -1 free, -2 symmetry, else the surface
    auto face_of = [&](std::int32_t e, const std::int32_t* nodes) {  // the block's node not among the three
      for (int q = 0; q < 4; ++q) {
        const std::int32_t nd = 4 * e + q;
        if (nd != nodes[0] && nd != nodes[1] && nd != nodes[2]) return q;
      }
      return -1;
    };
    for (std::size_t sf = 0; sf < m.num_vs(); ++sf)
      for (int side = 0; side < 2; ++side) {
        const std::int32_t e = m.vs_elems[2 * sf + side];
        const std::int32_t nd[3] = {m.vs_nodes[6 * sf + side], m.vs_nodes[6 * sf + 2 + side], m.vs_nodes[6 * sf + 4 + side]};
        face_vs[4 * e + face_of(e, nd)] = static_cast<std::int32_t>(sf);
      }
    for (std::size_t sf = 0; sf < m.num_sym(); ++sf) {
      const std::int32_t e = m.sym_nodes[3 * sf] / 4;
      face_vs[4 * e + face_of(e, &m.sym_nodes[3 * sf])] = -2;
    }
    const double reach = 2 * p.contact_tolerance + 5 * p.contact_tolerance;
    auto pos = [&](std::int32_t nd, int i) { return m.x0[3 * nd + i] + st.u[3 * nd + i]; };
    double cgal_best = 1e300;
    std::size_t n_faces = 0, n_nodes = 0;
    std::int64_t cgal_pairs = 0;
    for (int r = 0; r < repeat; ++r) {
      const double t0 = now_s();
      std::vector<Box> nodes, faces;
      for (std::size_t e = 0; e < nce; ++e) {
        if (!st.alive[e]) continue;
        for (int k = 0; k < 4; ++k) {
          const std::int32_t nd = static_cast<std::int32_t>(4 * e + k);
          double lo[3], hi[3];
          for (int i = 0; i < 3; ++i) lo[i] = hi[i] = pos(nd, i);
          nodes.emplace_back(lo, hi, static_cast<std::size_t>(nd));
        }
        for (int q = 0; q < 4; ++q) {
          const std::int32_t sf = face_vs[4 * e + q];
          const bool real = sf == -1 || (sf >= 0 && (st.sp_broken[3 * sf] || st.sp_broken[3 * sf + 1] || st.sp_broken[3 * sf + 2]));
          if (!real) continue;
          double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
          for (int k = 1; k < 4; ++k) {
            const std::int32_t nd = static_cast<std::int32_t>(4 * e + (q + k) % 4);
            for (int i = 0; i < 3; ++i) {
              lo[i] = std::min(lo[i], pos(nd, i) - reach);
              hi[i] = std::max(hi[i], pos(nd, i) + reach);
            }
          }
          faces.emplace_back(lo, hi, 4 * e + q);
        }
      }
      std::int64_t pairs = 0;
      CGAL::box_intersection_d(nodes.begin(), nodes.end(), faces.begin(), faces.end(), [&](const Box& a, const Box& b) {
        pairs += a.handle() / 4 != b.handle() / 4;  // a node against another block's face
      });
      cgal_best = std::min(cgal_best, now_s() - t0);
      n_faces = faces.size();
      n_nodes = nodes.size();
      cgal_pairs = pairs;
    }
    std::printf("live_nodes: %zu\nreal_faces: %zu\ngrid_build_ms: %.3f\ngrid_candidates: %lld\n"
                "cgal_box_intersection_ms: %.3f\ncgal_pairs: %lld\n",
                n_nodes, n_faces, 1e3 * grid_best, static_cast<long long>(grid_candidates), 1e3 * cgal_best,
                static_cast<long long>(cgal_pairs));
    return 0;
  });
}
