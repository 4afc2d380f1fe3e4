// cdem-run: the explicit CDEM time-step loop (Fig. 3) on a model; writes run.h5.
#include <omp.h>

#include <cstdio>
#include <string>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/schema.hpp"
#include "model/model_io.hpp"
#include "solver/options.hpp"
#include "solver/run.hpp"

int main(int argc, char** argv) {
  const cdem::ToolInfo info{"cdem-run", "runs the explicit CDEM simulation of a model",
                            "cdem-run model.h5 --config cases/plain-1080/case.ini -o run.h5"};
  CLI::App app;
  cdem::setup_app(app, info);
  std::string model_path, out;
  bool resume = false;
  int threads = 0;
  cdem::RunParams p;
  app.add_option("model", model_path, "Model file (cdem-build)")->required();
  app.add_option("-o,--output", out, "Run file to write")->required();
  app.add_flag("--resume", resume, "Continue from the checkpoint OUTPUT.ckpt.h5");
  app.add_option("--threads", threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)");
  cdem::add_run_options(app, p);
  return cdem::run_tool(app, info, argc, argv, [&] {
    cdem::require(threads >= 0 && threads <= cdem::kMaxThreads, "--threads must be from 0 to " +
                  std::to_string(cdem::kMaxThreads) + " (0: OMP_NUM_THREADS or all cores)");
    if (threads > 0) omp_set_num_threads(threads);
    cdem::h5::File in = cdem::h5::File::open(model_path);
    cdem::schema::require_kind(in, "model");
    cdem::Model m = cdem::read_model(in);
    in.close();
    cdem::RunSummary s = cdem::run_model(m, p, out, resume);
    if (!p.quiet)
      std::fprintf(stderr,
                   "cdem-run: stopped: %s at t = %.4e s after %lld steps\n"
                   "cdem-run: wall %.2f s, grind %.1f ns per element-step\n",
                   s.stop_reason.c_str(), s.time, static_cast<long long>(s.steps), s.wall_seconds, s.grind_ns);
    std::printf("stop: %s\nsteps: %lld\ntime_s: %.6e\ndt_s: %.6e\ndepth_mm: %.3f\nmax_depth_mm: %.3f\n"
                "energy_error: %.4e\nbroken_springs: %lld\ncrack_faces: %lld\neroded_elements: %lld\n"
                "wall_s: %.3f\ngrind_ns: %.2f\ngrind_phases_ns: %s\nscalar_paths_per_step: %s\nblock_contact: %s\ntensile_failure_rates_per_s: %s\n",
                s.stop_reason.c_str(), static_cast<long long>(s.steps), s.time, s.dt, 1e3 * s.depth,
                1e3 * s.max_depth, s.energy_error, static_cast<long long>(s.broken_springs),
                static_cast<long long>(s.crack_faces), static_cast<long long>(s.eroded), s.wall_seconds,
                s.grind_ns, s.phases.c_str(), s.scalar_paths.c_str(), s.block_contact.c_str(), s.tensile_failure_rates.c_str());
    return 0;
  });
}
