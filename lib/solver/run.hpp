#pragma once
// cdem-run's driver: the loop around Solver::step with its history, frames, checkpoints, stop
// criterion, progress line and the run.h5 it writes (docs/formats.md).
#include <string>

#include "model/model.hpp"
#include "solver/run_params.hpp"

namespace cdem {

struct RunSummary {
  std::int64_t steps = 0;
  double time = 0, dt = 0, dt_stable = 0;
  double depth = 0;              ///< m, final tip depth
  double max_depth = 0;          ///< m, deepest tip position reached
  double energy_error = 0;       ///< max |E_total - E_0| / E_0 over the run
  double wall_seconds = 0;       ///< the whole run's, summed over its resumed parts
  std::int64_t resumed_at_step = 0;  ///< 0, or the checkpoint's step this part started from
  double grind_ns = 0;           ///< ns per element-step of this part
  std::string stop_reason;
  std::int64_t broken_springs = 0, crack_faces = 0, eroded = 0;
  std::string phases;            ///< ns per element-step of each phase, "name=value ..."
  /// Per step of this part: concrete elements through element_kernel, node pairs through
  /// semi_spring_step (Solver::scalar_counts), "elements=value pairs=value".
  std::string scalar_paths;
  /// The block contact (contact/block_contact.hpp) over this part: "builds=... mean_candidates=...
  /// max_active=... max_penetration_m=... search_s=... narrow_s=... forces_s=...".
  std::string block_contact;
  /// Unless --static-tension: node pairs failed in tension by the rate of their tension, 1/s
  /// (Solver::tensile_failure_rates), "<0.1:n 0.1-1:n ...".
  std::string tensile_failure_rates;
};

/// Runs the model and writes out_path (atomically). With resume, continues from the checkpoint
/// out_path + ".ckpt.h5". Throws UnstableError (after writing the run so far) if it blows up.
RunSummary run_model(const Model& model, const RunParams& params, const std::string& out_path,
                     bool resume);

class Solver;

/// Sets the solver's state (and its fibres') to that of a cdem-run checkpoint (OUTPUT.ckpt.h5),
/// as a resumed run starts; InputError if the file is no checkpoint or not of this model.
/// cdem-bench times the step from there: the run's later states (most pairs broken, closed
/// cracks everywhere) cost more per step than the intact start.
void load_checkpoint(const std::string& path, Solver& solver);

/// The history's column names, in order (CSV header of cdem-history).
const char* history_columns();

}  // namespace cdem
