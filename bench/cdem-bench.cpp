// cdem-bench: grind time of the CDEM time step (issue 7), in ns per element-step, split by
// phase (element stresses, semi-springs, fibres, contact, integration, output), at the thread
// counts asked for; and the memory per element of the model and of the solver.
//
// Each measurement builds a fresh Solver (from the model's initial state, or from a cdem-run
// checkpoint with --state), runs --warmup steps untimed, then times --steps steps;
// of --repeat such runs per thread count the fastest (the machine may be shared: the best run is
// the one least disturbed) is reported, the thread counts taking turns round by round. "output" is what cdem-run's loop adds per step: a history row every
// history-every steps and a displacement frame every frame-interval (the same calls as run.cpp's
// recorder, without the file writes at the end).
#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/schema.hpp"
#include "model/model_io.hpp"
#include "solver/options.hpp"
#include "solver/run.hpp"
#include "solver/solver.hpp"

namespace {

/// "1,2" -> {1, 2}; InputError for anything but a list of thread counts 1 .. kMaxThreads.
std::vector<int> parse_threads(const std::string& list) {
  std::vector<int> t;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || n < 1 || n > cdem::kMaxThreads)
      throw cdem::InputError("--threads-list: '" + item + "' is not a thread count from 1 to " +
                             std::to_string(cdem::kMaxThreads) + " (e.g. --threads-list 1,2)");
    t.push_back(n);
  }
  if (t.empty()) throw cdem::InputError("--threads-list: no thread counts (e.g. --threads-list 1,2)");
  return t;
}

double heap_bytes() {
  const struct mallinfo2 mi = mallinfo2();
  return static_cast<double>(mi.uordblks + mi.hblkhd);
}

struct Timing {
  double phase[cdem::Solver::kPhaseCount] = {};
  double output = 0, total = 0;
};

// One timed run: phase seconds per step over `steps` steps after `warmup` steps.
Timing time_run(const cdem::Model& m, const cdem::RunParams& p, const std::string& state, int warmup, int steps) {
  cdem::Solver s(m, p);
  if (!state.empty()) cdem::load_checkpoint(state, s);
  std::vector<double> history;
  std::vector<std::vector<double>> frames;
  double next_frame = p.frame_interval;
  auto record = [&](bool timed, double& out_s) {
    auto t0 = std::chrono::steady_clock::now();
    const auto& st = s.state();
    if (st.step % p.history_every == 0) {
      const cdem::Energy e = s.energy();
      const double row[] = {st.time, s.tip_depth(), s.projectile_velocity(), e.total(),
                            static_cast<double>(s.broken_springs()),
                            static_cast<double>(s.crack_faces()),
                            static_cast<double>(s.eroded_elements()),
                            static_cast<double>(s.contact().active()), s.contact().max_penetration()};
      history.insert(history.end(), std::begin(row), std::end(row));
    }
    if (p.frame_interval > 0 && st.time >= next_frame) {
      frames.push_back(st.u);
      while (next_frame <= st.time) next_frame += p.frame_interval;
    }
    if (timed) out_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double dummy = 0;
  for (int k = 0; k < warmup; ++k) {
    s.step();
    record(false, dummy);
  }
  const auto ph0 = s.phase_seconds();
  Timing t;
  auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    s.step();
    record(true, t.output);
  }
  t.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int ph = 0; ph < cdem::Solver::kPhaseCount; ++ph) t.phase[ph] = s.phase_seconds()[ph] - ph0[ph];
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const cdem::ToolInfo info{
      "cdem-bench", "grind time of the CDEM step by phase (ns per element-step) and memory per element",
      "cdem-bench model.h5 --config cases/plain-1080/case.ini --threads-list 1,2 --steps 1000 --label plain-1080"};
  CLI::App app;
  cdem::setup_app(app, info);
  std::string model_path, label = "model", threads_list = "1", state;
  int steps = 500, warmup = 50, repeat = 3;
  cdem::RunParams p;
  app.add_option("model", model_path, "Model file (cdem-build)")->required();
  app.add_option("--threads-list", threads_list, "Comma-separated thread counts")->capture_default_str();
  app.add_option("--steps", steps, "Timed steps per run")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--warmup", warmup, "Untimed steps before the timed ones")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--repeat", repeat, "Runs per thread count (the fastest is reported)")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--label", label, "Name of the model in the output")->capture_default_str();
  app.add_option("--state", state,
                 "Start every run from this cdem-run checkpoint (OUTPUT.ckpt.h5: --checkpoint-every) instead of "
                 "the model's initial state")
      ->check(CLI::ExistingFile);
  cdem::add_run_options(app, p);
  return cdem::run_tool(app, info, argc, argv, [&] {
    p.quiet = true;
    p.stop_at_rest = false;
    const std::vector<int> threads = parse_threads(threads_list);  // before the model: fail fast
    const double heap0 = heap_bytes();
    cdem::h5::File in = cdem::h5::File::open(model_path);
    cdem::schema::require_kind(in, "model");
    const cdem::Model m = cdem::read_model(in);
    in.close();
    const double heap_model = heap_bytes() - heap0;
    double heap_solver = 0;
    {
      const double h = heap_bytes();
      cdem::Solver s(m, p);
      heap_solver = heap_bytes() - h;
    }
    const double ne = static_cast<double>(m.num_elems());
    const double nf = static_cast<double>(m.fibers.num_nodes());
    // target_elements: the concrete tets, the ones a step computes (a rigid projectile's tets are
    // counted in elements but never stepped; their number is fixed across the sweep's meshes).
    std::printf("model=%s elements=%zu block_nodes=%zu node_pairs=%zu fibre_nodes=%zu target_elements=%zu\n",
                label.c_str(), m.num_elems(), m.num_nodes(), 3 * m.num_vs(), m.fibers.num_nodes(),
                m.num_concrete_elems);
    std::printf("memory_bytes_per_element model=%.0f solver=%.0f total=%.0f\n", heap_model / ne,
                heap_solver / ne, (heap_model + heap_solver) / ne);
    if (!state.empty()) {  // the checkpoint's step, and a check that it is one of this model (fail fast)
      cdem::Solver s(m, p);
      cdem::load_checkpoint(state, s);
      std::printf("start_step=%lld broken_pairs=%lld\n", static_cast<long long>(s.state().step),
                  static_cast<long long>(s.broken_springs()));
    }
    // The rounds interleave the thread counts (1, 2, 1, 2, ...): the host's speed drifts over
    // minutes, and a speed-up from runs minutes apart would measure the drift.
    std::vector<Timing> best(threads.size());
    for (Timing& b : best) b.total = 1e300;
    for (int r = 0; r < repeat; ++r)
      for (std::size_t i = 0; i < threads.size(); ++i) {
        omp_set_num_threads(threads[i]);
        Timing t = time_run(m, p, state, warmup, steps);
        if (t.total < best[i].total) best[i] = t;
      }
    const double es = ne * steps;
    for (std::size_t i = 0; i < threads.size(); ++i) {
      const Timing& b = best[i];
      std::printf("threads=%d steps=%d warmup=%d repeat=%d grind_ns=%.1f", threads[i], steps, warmup, repeat,
                  1e9 * b.total / es);
      for (int ph = 0; ph < cdem::Solver::kPhaseCount; ++ph)
        std::printf(" %s=%.1f", cdem::Solver::phase_name(ph), 1e9 * b.phase[ph] / es);
      std::printf(" output=%.1f", 1e9 * b.output / es);
      if (nf > 0)
        std::printf(" fibre_ns_per_node=%.1f", 1e9 * b.phase[cdem::Solver::kPhaseFibers] / (nf * steps));
      std::printf(" target_grind_ns=%.1f", 1e9 * b.total / (static_cast<double>(m.num_concrete_elems) * steps));
      std::printf("\n");
      std::fflush(stdout);
    }
    return 0;
  });
}
