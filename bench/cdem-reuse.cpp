// cdem-reuse: how much reuse across time steps a model's mesh allows within one core's cache
// (issue 7, the target "1 M tets within 20 % of 15 k"). It times nothing: it counts elements.
//
// Why: a step streams every element's data once (about 2.3 kB of arrays per target tet), so a mesh
// whose arrays outgrow the cache runs at the memory's rate. Only running several steps on a part
// of the mesh while it is in the cache (temporal blocking) can change that. An element's state at
// step n depends on its face neighbours' at step n - 1 (the semi-springs of Eq. 15-16 read both
// sides' nodes), so a part can run T steps alone only with T layers of neighbours around it. This
// program measures, on the model's own face graph of concrete elements:
//
//  1. Wavefronts. The breadth-first levels from the element at the impact point: each level's
//     neighbours are in the levels next to it, so a pipeline that runs level l at step n while it
//     runs level l - 2 at step n + 1 is exact. It keeps 2T + 1 levels live for T steps; the largest
//     such window is printed against the cache.
//  2. Overlapped tiles. Runs of M elements in the solver's (Morton) order, each with its T-layer
//     halo computed redundantly (so tiles need not wait for each other). The redundant work
//     factor r = (sum over the T steps of the region still needed) / (T M) and the tile's footprint
//     (tile + halo) are printed. With r above 1.2 the extra arithmetic alone exceeds the target.
//  3. Split tiles (no redundant work). The same runs of M elements run T steps on what they can
//     alone (the "mountain": at step s, the elements more than s layers inside the tile), then
//     the rest (the "valleys" along the tiles' boundaries) is finished step by step. The share of
//     element-steps left to the valleys, f_v, is printed; its estimate A + (B - A)(1/T + f_v) (below)
//     counts a valley element-step as a load from memory. Reuse within the valleys would need their
//     own tiling in turn (diamond tiling of faces, edges and corners), which this does not count.
//
// With --in-cache-ns A (the cost per target tet and step of a mesh that fits the cache, the 15 k
// mesh's) and --streaming-ns B (this mesh's, streaming from memory), it also estimates each schedule
// that fits: est = r A + (B - A) phi / T, where phi = footprint / tile is what a tile loads from
// memory per T steps against a plain step's one pass (phi = 1 for the wavefront: each level is
// loaded once per T steps). That is optimistic: it leaves out the tiles' copies of their halos and
// their synchronisation, the contact (which couples every node near the projectile through the
// rigid body each step) and erosion. bench/changes.md (session 19) has the sweep's numbers.
// MB here are 2^20 bytes, as cdem-machine's.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/h5.hpp"
#include "model/model_io.hpp"

namespace {

/// The face graph of the concrete elements (virtual surfaces), as compressed rows.
struct FaceGraph {
  std::vector<std::int64_t> start;  ///< n + 1
  std::vector<std::int32_t> adj;
  std::size_t n() const { return start.size() - 1; }
};

FaceGraph face_graph(const cdem::Model& m) {
  const std::size_t ne = m.num_concrete_elems, nf = m.vs_elems.size() / 2;
  FaceGraph g;
  g.start.assign(ne + 1, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    ++g.start[m.vs_elems[2 * f] + 1];
    ++g.start[m.vs_elems[2 * f + 1] + 1];
  }
  for (std::size_t e = 0; e < ne; ++e) g.start[e + 1] += g.start[e];
  g.adj.resize(g.start[ne]);
  std::vector<std::int64_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t f = 0; f < nf; ++f) {
    const std::int32_t a = m.vs_elems[2 * f], b = m.vs_elems[2 * f + 1];
    g.adj[fill[a]++] = b;
    g.adj[fill[b]++] = a;
  }
  return g;
}

/// The target's top face, z of its highest node: where the projectile enters.
double top_z(const cdem::Model& m) {
  double ztop = -1e300;
  for (std::size_t i = 0; i < m.num_concrete_nodes; ++i) ztop = std::max(ztop, m.x0[3 * i + 2]);
  return ztop;
}

/// The concrete element whose centroid is nearest the impact point (the axis at the top face).
std::int32_t impact_element(const cdem::Model& m) {
  const std::size_t ne = m.num_concrete_elems;
  const double ztop = top_z(m);
  std::int32_t best = 0;
  double bd = 1e300;
  for (std::size_t e = 0; e < ne; ++e) {
    double c[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) c[d] += 0.25 * m.x0[3 * m.elem_nodes[4 * e + k] + d];
    const double d2 = c[0] * c[0] + c[1] * c[1] + (c[2] - ztop) * (c[2] - ztop);
    if (d2 < bd) bd = d2, best = static_cast<std::int32_t>(e);
  }
  return best;
}

/// The contact zone: the concrete elements with a node within radius of the axis and at most depth
/// below the top face (the projectile's path), which must step in lockstep with the rigid body.
std::vector<std::int32_t> contact_zone(const cdem::Model& m, double radius, double depth) {
  const double ztop = top_z(m);
  std::vector<std::int32_t> zone;
  for (std::size_t e = 0; e < m.num_concrete_elems; ++e)
    for (int k = 0; k < 4; ++k) {
      const double* x = &m.x0[3 * m.elem_nodes[4 * e + k]];
      if (x[0] * x[0] + x[1] * x[1] <= radius * radius && x[2] >= ztop - depth) {
        zone.push_back(static_cast<std::int32_t>(e));
        break;
      }
    }
  return zone;
}

/// Sizes of the breadth-first levels from the seeds, level 0 (every element reached: the mesh is
/// connected).
std::vector<std::int64_t> level_sizes(const FaceGraph& g, const std::vector<std::int32_t>& seeds) {
  std::vector<std::int32_t> level(g.n(), -1), queue;
  queue.reserve(g.n());
  for (const std::int32_t seed : seeds) level[seed] = 0, queue.push_back(seed);
  std::vector<std::int64_t> sizes;
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const std::int32_t e = queue[h];
    if (static_cast<std::size_t>(level[e]) >= sizes.size()) sizes.push_back(0);
    ++sizes[level[e]];
    for (std::int64_t k = g.start[e]; k < g.start[e + 1]; ++k)
      if (level[g.adj[k]] < 0) level[g.adj[k]] = level[e] + 1, queue.push_back(g.adj[k]);
  }
  if (queue.size() != g.n())
    throw cdem::InputError("the concrete's face graph is not connected (" + std::to_string(queue.size()) + " of " +
                           std::to_string(g.n()) + " elements reached)");
  return sizes;
}

/// For the tile [b, e): the number of elements within graph distance d of it, d = 0 .. T.
/// stamp/dist are scratch of g.n() entries; stamp marks this tile's visit.
std::vector<std::int64_t> halo_counts(const FaceGraph& g, std::int32_t b, std::int32_t e, int T, std::int32_t tag,
                                      std::vector<std::int32_t>& stamp, std::vector<std::int32_t>& frontier) {
  std::vector<std::int64_t> within(T + 1, 0);
  frontier.clear();
  for (std::int32_t i = b; i < e; ++i) stamp[i] = tag, frontier.push_back(i);
  within[0] = e - b;
  std::size_t lo = 0;
  for (int d = 1; d <= T; ++d) {
    const std::size_t hi = frontier.size();
    for (std::size_t h = lo; h < hi; ++h) {
      const std::int32_t x = frontier[h];
      for (std::int64_t k = g.start[x]; k < g.start[x + 1]; ++k)
        if (stamp[g.adj[k]] != tag) stamp[g.adj[k]] = tag, frontier.push_back(g.adj[k]);
    }
    lo = hi;
    within[d] = static_cast<std::int64_t>(frontier.size());
  }
  return within;
}

/// Split tiles of M elements: for s = 1 .. T, the number of elements within s layers of their
/// tile's boundary (distance to the nearest element of another tile <= s): the valleys' work at step s.
std::vector<std::int64_t> valley_counts(const FaceGraph& g, std::int64_t M, int T) {
  const std::int64_t n = static_cast<std::int64_t>(g.n());
  std::vector<std::int32_t> dist(n, 0), queue;  // 0: not reached (farther than T)
  for (std::int64_t e = 0; e < n; ++e)
    for (std::int64_t k = g.start[e]; k < g.start[e + 1]; ++k)
      if (g.adj[k] / M != e / M) {
        dist[e] = 1;
        queue.push_back(static_cast<std::int32_t>(e));
        break;
      }
  for (std::size_t h = 0; h < queue.size(); ++h) {
    const std::int32_t e = queue[h];
    if (dist[e] >= T) continue;
    for (std::int64_t k = g.start[e]; k < g.start[e + 1]; ++k) {
      const std::int32_t x = g.adj[k];
      if (x / M == e / M && dist[x] == 0) dist[x] = dist[e] + 1, queue.push_back(x);
    }
  }
  std::vector<std::int64_t> within(T + 1, 0);
  for (std::int64_t e = 0; e < n; ++e)
    if (dist[e] > 0)
      for (int s = dist[e]; s <= T; ++s) ++within[s];
  return within;
}

}  // namespace

int main(int argc, char** argv) {
  const cdem::ToolInfo info{"cdem-reuse",
                            "how much reuse across steps a model's mesh allows within a cache (counts, no timing)",
                            "cdem-reuse out/bench/sweep-0.25/model.h5 --cache-mb 32 --element-bytes 2338 --contact-radius 0.006 "
                            "--in-cache-ns 71.8 --streaming-ns 126.9"};
  CLI::App app;
  cdem::setup_app(app, info);
  std::string path;
  double cache_mb = 32, element_bytes = 2338;
  int max_steps = 8, tiles = 64;
  double in_cache_ns = 0, streaming_ns = 0, contact_radius = 0, contact_depth = 0.21;
  app.add_option("model", path, "a cdem model file (cdem-build)")->required();
  app.add_option("--cache-mb", cache_mb,
                 "The cache one core has, MB (cdem-machine --mountain: the triad falls past 24-32 MB here)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 1e6));
  app.add_option("--element-bytes", element_bytes,
                 "Bytes of model and solver arrays per target tet (cdem-bench's memory; 2338 for the 0.9 M mesh)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--max-steps", max_steps, "Largest number of steps T a tile or wavefront runs alone")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--tiles", tiles, "Tiles sampled per tile size (evenly spaced in the element order)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--in-cache-ns", in_cache_ns,
                 "Cost per target tet and step of a mesh that fits the cache (results/bench.md: the 15 k mesh's), for the estimates")
      ->check(CLI::PositiveNumber);
  app.add_option("--streaming-ns", streaming_ns, "This mesh's cost per target tet and step, for the estimates")
      ->check(CLI::PositiveNumber);
  app.add_option("--contact-radius", contact_radius,
                 "Level 0 of the wavefront: every element with a node this close to the axis, m (the rigid projectile's "
                 "contact zone, which steps in lockstep with it; 0: the one element at the impact point)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--contact-depth", contact_depth, "How far below the top face the contact zone reaches, m")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return cdem::run_tool(app, info, argc, argv, [&] {
    if ((in_cache_ns > 0) != (streaming_ns > 0))
      throw cdem::InputError("--in-cache-ns and --streaming-ns go together (e.g. --in-cache-ns 75.3 --streaming-ns 128.3)");
    const bool estimate = in_cache_ns > 0;
    // The best schedule that fits: the plain step (est = B) unless a tiling beats it.
    double best_est = streaming_ns;
    std::string best_name = "plain step";
    auto consider = [&](double est, const std::string& name) {
      if (estimate && est < best_est) best_est = est, best_name = name;
    };
    const cdem::Model m = cdem::read_model(cdem::h5::File::open(path));
    const FaceGraph g = face_graph(m);
    const std::int64_t ne = static_cast<std::int64_t>(g.n());
    if (ne < 2) throw cdem::InputError(path + ": fewer than 2 concrete elements");
    const double mb_per_elem = element_bytes / (1024.0 * 1024.0);
    const double cache_elems = cache_mb / mb_per_elem;
    std::printf("model=%s\ntarget_tets=%lld\nvirtual_surfaces=%zu\nelement_bytes=%.0f\ncache_mb=%.1f\n", path.c_str(),
                static_cast<long long>(ne), m.vs_elems.size() / 2, element_bytes, cache_mb);
    std::printf("cache_holds_tets=%.0f\narrays_mb=%.1f\n", cache_elems, ne * mb_per_elem);

    // 1. Wavefronts from the impact point.
    std::vector<std::int32_t> seeds{impact_element(m)};
    if (contact_radius > 0) {
      seeds = contact_zone(m, contact_radius, contact_depth);
      if (seeds.empty()) throw cdem::InputError("--contact-radius: no element within it of the axis");
    }
    const std::vector<std::int64_t> lv = level_sizes(g, seeds);
    std::printf("level0_tets=%lld\nlevel0_mb=%.1f\n", static_cast<long long>(lv[0]), lv[0] * mb_per_elem);
    std::vector<std::int64_t> sorted = lv;
    std::sort(sorted.begin(), sorted.end());
    std::printf("levels=%zu\nlevel_tets_median=%lld\nlevel_tets_max=%lld\nlevel_mb_max=%.1f\n", lv.size(),
                static_cast<long long>(sorted[sorted.size() / 2]), static_cast<long long>(sorted.back()),
                sorted.back() * mb_per_elem);
    for (int T = 2; T <= max_steps; T *= 2) {
      const std::size_t w = std::min<std::size_t>(2 * T + 1, lv.size());
      std::int64_t sum = 0, best = 0;
      for (std::size_t l = 0; l < lv.size(); ++l) {
        sum += lv[l];
        if (l >= w) sum -= lv[l - w];
        best = std::max(best, sum);
      }
      const bool fit = best <= cache_elems;
      std::printf("wavefront_T%d_window_tets_max=%lld wavefront_T%d_window_mb_max=%.1f wavefront_T%d_fits=%d\n", T,
                  static_cast<long long>(best), T, best * mb_per_elem, T, fit ? 1 : 0);
      if (fit && estimate) {
        const double est = in_cache_ns + (streaming_ns - in_cache_ns) / T;
        std::printf("wavefront_T%d_est_ns=%.1f\n", T, est);
        consider(est, "wavefront T=" + std::to_string(T));
      }
    }

    // 2. Overlapped tiles of M elements in the solver's order.
    std::vector<std::int32_t> stamp(ne, -1), frontier;
    std::printf("# tile_tets steps r(redundant work) footprint_mb(mean) footprint_mb(max) fits(share of tiles)\n");
    std::int32_t tag = 0;
    for (std::int64_t M = 256; M <= std::min<std::int64_t>(ne, 65536); M *= 4) {
      const std::int64_t ntiles = ne / M;
      if (ntiles < 1) break;
      const std::int64_t nsample = std::min<std::int64_t>(tiles, ntiles);
      std::vector<double> work(max_steps + 1, 0), foot(max_steps + 1, 0), foot_max(max_steps + 1, 0),
          fits(max_steps + 1, 0);
      for (std::int64_t s = 0; s < nsample; ++s) {
        const std::int64_t t = s * ntiles / nsample;
        const auto within = halo_counts(g, static_cast<std::int32_t>(t * M), static_cast<std::int32_t>((t + 1) * M),
                                        max_steps, tag++, stamp, frontier);
        for (int T = 1; T <= max_steps; ++T) {
          // Step s = 1 .. T recomputes everything within T - s of the tile (the last step only the tile).
          double sum = 0;
          for (int st = 1; st <= T; ++st) sum += static_cast<double>(within[T - st]);
          work[T] += sum / (static_cast<double>(T) * M);
          const double f = within[T] * mb_per_elem;
          foot[T] += f;
          foot_max[T] = std::max(foot_max[T], f);
          fits[T] += f <= cache_mb ? 1 : 0;
        }
      }
      for (int T = 1; T <= max_steps; T *= 2) {
        const double r = work[T] / nsample, phi = foot[T] / nsample / (M * mb_per_elem);
        const double est = r * in_cache_ns + (streaming_ns - in_cache_ns) * phi / T;
        // The estimate only where every sampled tile fits (it assumes the tile stays in the cache).
        const bool fit = fits[T] == nsample;
        std::printf("tile_tets=%lld steps=%d r=%.3f footprint_mb=%.1f footprint_mb_max=%.1f fits=%.2f", static_cast<long long>(M),
                    T, r, foot[T] / nsample, foot_max[T], fits[T] / nsample);
        if (estimate && fit) std::printf(" est_ns=%.1f", est);
        std::printf("\n");
        // T = 1 is the plain step with extra reads.
        if (T > 1 && fit) consider(est, "overlapped tiles of " + std::to_string(M) + " tets, T=" + std::to_string(T));
      }
    }

    // 3. Split tiles of M elements in the solver's order (only tiles that fit: the mountain phase
    // keeps the whole tile in the cache).
    std::printf("# split tiles: tile_tets steps valley_share(f_v)\n");
    for (std::int64_t M = 256; M <= std::min<std::int64_t>(ne, 65536); M *= 4) {
      const auto within = valley_counts(g, M, max_steps);
      const bool fit = M * mb_per_elem <= cache_mb;
      for (int T = 2; T <= max_steps; T *= 2) {
        double sum = 0;
        for (int st = 1; st <= T; ++st) sum += static_cast<double>(within[st]);
        const double fv = sum / (static_cast<double>(T) * ne);
        std::printf("split_tile_tets=%lld steps=%d valley_share=%.3f fits=%d", static_cast<long long>(M), T, fv,
                    fit ? 1 : 0);
        const double est = in_cache_ns + (streaming_ns - in_cache_ns) * (1.0 / T + fv);
        if (estimate && fit) std::printf(" est_ns=%.1f", est);
        std::printf("\n");
        if (fit) consider(est, "split tiles of " + std::to_string(M) + " tets, T=" + std::to_string(T));
      }
    }
    if (estimate)
      std::printf("target_ns=%.1f\nbest_estimate_ns=%.1f\nbest_schedule=%s\nbest_vs_in_cache=%+.0f %%\n", 1.2 * in_cache_ns,
                  best_est, best_name.c_str(), 100 * (best_est / in_cache_ns - 1));
    return 0;
  });
}
