#pragma once
// cdem-run's options (also readable from a case file).
#include <CLI/CLI.hpp>

#include "solver/run_params.hpp"

namespace cdem {

void add_run_options(CLI::App& app, RunParams& p);

/// The most OpenMP threads cdem-run and cdem-bench accept (--threads, --threads-list): far above
/// any core count here, and below what makes the per-thread buffers absurd.
constexpr int kMaxThreads = 256;

}  // namespace cdem
