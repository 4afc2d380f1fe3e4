// cdem-machine: what the host's cores can do for the benchmark (issue 7), so that results/bench.md
// says what its 2-thread figures ran on: the round trip of a cache line between CPU 0 and each
// other CPU, and the memory bandwidth of a triad (a = b + s c) on 1 thread and on all of them;
// with --mountain, also the triad on 1 thread over footprints of 3 to 192 MB, where the bandwidth
// halves once the arrays outgrow the last-level cache (the sweep's meshes do the same).
//
// Why: a virtual machine's "2 cores" are not always the same hardware. In session 15 a cache line
// took 564 ns to go from one core to the other and back (no shared cache) and the triad ran at
// 35 GB/s on one thread, 60 on both; in session 16, on the same VM type, 67-84 ns and 37 / 34 GB/s
// (the 2 threads share the way to memory). The threads' ownership of the data (docs/model.md) was
// made for the first; the large meshes' 2-thread runs lean on the second.
#include <omp.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "core/cli.hpp"
#include "core/error.hpp"

namespace {

using clock_type = std::chrono::steady_clock;

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

/// Mean time of one round trip of a cache line between CPUs a and b, ns: two threads, one pinned
/// to each, hand a counter back and forth (each waits for the other's increment). -1 if a CPU
/// cannot be pinned.
double round_trip_ns(int a, int b, int trips) {
  alignas(64) static std::atomic<int> flag;
  flag.store(0);
  std::atomic<bool> ok{true};
  std::thread other([&] {
    if (!pin(b)) {
      ok = false;
      flag.store(-1);
      return;
    }
    for (int i = 0; i < trips; ++i) {
      int want = 2 * i + 1;
      while (flag.load(std::memory_order_acquire) != want)
        if (!ok) return;
      flag.store(2 * i + 2, std::memory_order_release);
    }
  });
  double ns = -1;
  if (pin(a)) {
    // Wait until the other thread runs (or failed), then time.
    const auto t0 = clock_type::now();
    for (int i = 0; i < trips && ok; ++i) {
      flag.store(2 * i + 1, std::memory_order_release);
      while (flag.load(std::memory_order_acquire) != 2 * i + 2)
        if (!ok) break;
    }
    const auto t1 = clock_type::now();
    if (ok) ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / trips;
  } else {
    ok = false;
  }
  other.join();
  return ok ? ns : -1;
}

/// Triad bandwidth, GB/s (3 arrays of n doubles: 2 read, 1 written, counted 24 B per element),
/// on nt threads, the fastest of `repeat` timings (the first touch by the same threads). Each
/// timing runs the triad `passes` times over the arrays: arrays that fit in a cache are then timed
/// over many passes (one pass of a few MB is too short for the clock), and stay in it.
double triad_gbs(std::size_t n, int nt, int repeat, int passes = 1) {
  std::vector<double> a(n), b(n), c(n);
  double best = 0;
#pragma omp parallel for num_threads(nt) schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    a[i] = 0.0;
    b[i] = 1.0;
    c[i] = 2.0;
  }
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = clock_type::now();
    for (int k = 0; k < passes; ++k) {
#pragma omp parallel for num_threads(nt) schedule(static)
      for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) a[i] = b[i] + 3.0 * c[i];
    }
    const double s = std::chrono::duration<double>(clock_type::now() - t0).count();
    best = std::max(best, 24.0 * static_cast<double>(n) * passes / s / 1e9);
  }
  if (a[n / 2] != 7.0) throw cdem::InputError("triad: wrong result");  // keeps the loop
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const cdem::ToolInfo info{"cdem-machine",
                            "the cores' cache-line round trip and the memory bandwidth, for the benchmark",
                            "cdem-machine --size-mb 256 --repeat 5 --mountain"};
  CLI::App app;
  cdem::setup_app(app, info);
  int size_mb = 256, repeat = 5, trips = 100000;
  bool mountain = false;
  app.add_option("--size-mb", size_mb, "Size of each of the triad's 3 arrays, MB (well above the caches)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  app.add_option("--repeat", repeat, "Passes of each measurement (the fastest is reported)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_flag("--mountain", mountain,
               "Also the triad on 1 thread over footprints of 3 to 192 MB (where the last-level cache ends)");
  app.add_option("--trips", trips, "Round trips per timing of the cache line")
      ->capture_default_str()
      ->check(CLI::Range(1000, 100000000));
  return cdem::run_tool(app, info, argc, argv, [&] {
    const int ncpu = static_cast<int>(std::thread::hardware_concurrency());
    const int nt = std::max(1, omp_get_max_threads());
    std::printf("cpus=%d threads=%d\n", ncpu, nt);
    // CPU 0 against each other CPU this process may run on (its affinity mask).
    cpu_set_t mask;
    CPU_ZERO(&mask);
    sched_getaffinity(0, sizeof mask, &mask);
    for (int b = 1; b < CPU_SETSIZE && b < 1024; ++b) {
      if (!CPU_ISSET(b, &mask) || !CPU_ISSET(0, &mask)) continue;
      double best = -1;
      for (int r = 0; r < repeat; ++r) {
        const double ns = round_trip_ns(0, b, trips);
        if (ns > 0 && (best < 0 || ns < best)) best = ns;
      }
      if (best > 0) std::printf("round_trip_ns_cpu0_cpu%d=%.0f\n", b, best);
    }
    const std::size_t n = static_cast<std::size_t>(size_mb) * (1u << 20) / sizeof(double);
    std::printf("triad_gbs_threads_1=%.1f\n", triad_gbs(n, 1, repeat));
    if (nt > 1) std::printf("triad_gbs_threads_%d=%.1f\n", nt, triad_gbs(n, nt, repeat));
    // The triad on 1 thread over footprints (3 arrays) from 3 MB to 192 MB: where the bandwidth
    // falls shows how much the last-level cache holds for one core (the sweep's meshes cost more per
    // element-step once their arrays no longer fit, results/bench.md). About 0.4 GB moved per timing.
    if (mountain) {
      for (int mb = 1; mb <= 64; mb *= 2) {
        const std::size_t m = static_cast<std::size_t>(mb) * (1u << 20) / sizeof(double);
        const int passes = std::max(1, 128 / mb);
        std::printf("triad_gbs_threads_1_footprint_mb_%d=%.1f\n", 3 * mb, triad_gbs(m, 1, repeat, passes));
      }
    }
    return 0;
  });
}
