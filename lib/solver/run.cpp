#include "solver/run.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/h5.hpp"
#include "io/schema.hpp"
#include "model/model_io.hpp"
#include "solver/solver.hpp"

namespace cdem {

namespace {

constexpr int kCols = 23;
const char* kColumns =
    "t,depth,velocity,kinetic,elastic,spring,contact,plastic,damping,interface,friction,"
    "energy_error,broken_springs,crack_faces,eroded,contacts,max_penetration,"
    "fibers_pulled_out,fiber_segments_broken,fibers_released,block_contacts,block_max_penetration,erosion";
const char* kUnits = "s,m,m/s,J,J,J,J,J,J,J,J,1,1,1,1,1,m,1,1,1,1,m,J";

struct Recorder {
  std::vector<double> history;      // kCols per row
  std::vector<double> frame_time;
  std::vector<std::int64_t> frame_step;
  std::vector<std::vector<double>> frames;
  double next_frame = 0;
  double max_depth = 0, max_error = 0;
};

/// Appends a history row; returns its energy balance error.
double record_row(const Solver& s, Recorder& r) {
  Energy e = s.energy();
  const double e0 = s.initial_kinetic();
  const double err = e0 > 0 ? (e.total() - e0) / e0 : 0.0;
  const double depth = s.tip_depth();
  r.max_depth = std::max(r.max_depth, depth);
  r.max_error = std::max(r.max_error, std::abs(err));
  const double row[kCols] = {s.state().time, depth, s.projectile_velocity(), e.kinetic, e.elastic,
                             e.spring, e.contact, e.plastic, e.damping, e.interface, e.friction, err,
                             static_cast<double>(s.broken_springs()),
                             static_cast<double>(s.crack_faces()),
                             static_cast<double>(s.eroded_elements()),
                             static_cast<double>(s.contact().active()), s.contact().max_penetration(),
                             static_cast<double>(s.fibers().pulled_out()),
                             static_cast<double>(s.fibers().broken_segments()),
                             static_cast<double>(s.fibers().released()),
                             static_cast<double>(s.block_contact().active()),
                             s.block_contact().max_penetration(), e.erosion};
  r.history.insert(r.history.end(), row, row + kCols);
  return err;
}

/// The energy watchdog: a run whose energy balance is out by more than max_energy_error of the
/// impact energy has created energy that no physics here can (a step beyond the stable one, a
/// blow-up that erosion would otherwise remove element by element), so it stops as unstable,
/// naming the fastest node, where the energy shows.
void check_energy(const Solver& s, double err, const RunParams& p) {
  if (p.max_energy_error <= 0) return;
  if (std::isfinite(err) && std::abs(err) <= p.max_energy_error) return;
  const std::vector<double>& v = s.state().v;
  std::size_t fast = 0;
  double v2max = -1;
  for (std::size_t i = 0; 3 * i + 2 < v.size(); ++i) {
    const double v2 = v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2];
    if (!(v2 <= v2max)) {
      v2max = v2;
      fast = i;
      if (!std::isfinite(v2)) break;
    }
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "energy balance out by %.3g of the impact energy (bound %.3g, --max-energy-error); fastest node %zu at %.3g m/s; at t = %.4e s, step %lld",
                err, p.max_energy_error, fast, std::sqrt(v2max), s.state().time, static_cast<long long>(s.state().step));
  throw UnstableError(buf);
}

void record_frame(const Solver& s, Recorder& r) {
  r.frame_time.push_back(s.state().time);
  r.frame_step.push_back(s.state().step);
  r.frames.push_back(s.state().u);
}

// The solver keeps sp_fs and sp_ds as 3 planes (x of every pair, then y, z); files hold them as
// the (pairs, 3) tables they have always been. to_rows: planes -> rows, else rows -> planes.
std::vector<double> transpose3(const std::vector<double>& a, bool to_rows) {
  const std::size_t n = a.size() / 3;
  std::vector<double> r(a.size());
  for (std::size_t p = 0; p < n; ++p)
    for (int i = 0; i < 3; ++i) {
      if (to_rows)
        r[3 * p + i] = a[i * n + p];
      else
        r[i * n + p] = a[3 * p + i];
    }
  return r;
}

void write_state(h5::File& f, const std::string& g, const SolverState& st) {
  f.write(g + "/u", st.u, 3);
  f.write(g + "/v", st.v, 3);
  f.write(g + "/sig", st.sig, 6);
  f.write(g + "/mc", st.mc, 4);
  f.write(g + "/alive", st.alive);
  f.write(g + "/sp_fn", st.sp_fn);
  f.write(g + "/sp_fs", transpose3(st.sp_fs, true), 3);
  f.write(g + "/sp_dn", st.sp_dn);
  f.write(g + "/sp_ds", transpose3(st.sp_ds, true), 3);
  f.write(g + "/sp_broken", st.sp_broken);
  f.write(g + "/sym_fn", st.sym_fn);
  f.write(g + "/sym_dn", st.sym_dn);
  f.write(g + "/sym_broken", st.sym_broken);
  f.write(g + "/work", st.work);
  f.write(g + "/contact_fs", st.contact_fs, 3);
  f.write(g + "/block_keys", st.block_keys);
  f.write(g + "/block_vals", st.block_vals, 4);
  f.write(g + "/rate_t0", st.rate_t0);
  f.write(g + "/crush", st.crush, 2);
  f.set_attr(g, "step", st.step);
  f.set_attr(g, "time", st.time);
}

template <class T>
void read_same(const h5::File& f, const std::string& name, std::vector<T>& v) {
  std::vector<T> r = f.read<T>(name);
  if (r.size() != v.size()) throw InputError(f.path() + ": checkpoint does not match the model (" + name + ")");
  v.swap(r);
}

void read_state(const h5::File& f, const std::string& g, SolverState& st) {
  read_same(f, g + "/u", st.u);
  read_same(f, g + "/v", st.v);
  read_same(f, g + "/sig", st.sig);
  read_same(f, g + "/mc", st.mc);
  read_same(f, g + "/alive", st.alive);
  read_same(f, g + "/sp_fn", st.sp_fn);
  read_same(f, g + "/sp_fs", st.sp_fs);
  read_same(f, g + "/sp_dn", st.sp_dn);
  read_same(f, g + "/sp_ds", st.sp_ds);
  st.sp_fs = transpose3(st.sp_fs, false);
  st.sp_ds = transpose3(st.sp_ds, false);
  read_same(f, g + "/sp_broken", st.sp_broken);
  read_same(f, g + "/sym_fn", st.sym_fn);
  read_same(f, g + "/sym_dn", st.sym_dn);
  read_same(f, g + "/sym_broken", st.sym_broken);
  read_same(f, g + "/work", st.work);
  read_same(f, g + "/contact_fs", st.contact_fs);
  // The block contacts: as many as were active at the checkpoint.
  st.block_keys = f.read<std::int64_t>(g + "/block_keys");
  st.block_vals = f.read<double>(g + "/block_vals");
  if (st.block_vals.size() != 4 * st.block_keys.size() || !std::is_sorted(st.block_keys.begin(), st.block_keys.end()))
    throw InputError(f.path() + ": checkpoint's block contacts are not a sorted table of 4 values each");
  if (f.has(g + "/rate_t0")) read_same(f, g + "/rate_t0", st.rate_t0);
  if (f.has(g + "/crush")) read_same(f, g + "/crush", st.crush);
  st.step = f.attr_int(g, "step");
  st.time = f.attr_double(g, "time");
}

void write_recorder(h5::File& f, const Recorder& r, bool with_frames_data) {
  f.write("/history/data", r.history, kCols);
  f.set_attr("/history/data", "columns", std::string(kColumns));
  f.set_attr("/history/data", "units", std::string(kUnits));
  f.write("/frames/time", r.frame_time);
  f.write("/frames/step", r.frame_step);
  if (with_frames_data)
    for (std::size_t k = 0; k < r.frames.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "/frames/u_%06zu", k);
      f.write(name, r.frames[k], 3);
    }
  f.set_attr("/frames", "next_frame", r.next_frame);
}

void read_recorder(const h5::File& f, Recorder& r) {
  r.history = f.read<double>("/history/data");
  r.frame_time = f.read<double>("/frames/time");
  r.frame_step = f.read<std::int64_t>("/frames/step");
  r.frames.clear();
  for (std::size_t k = 0; k < r.frame_time.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/u_%06zu", k);
    r.frames.push_back(f.read<double>(name));
  }
  r.next_frame = f.attr_double("/frames", "next_frame");
  for (std::size_t i = 0; i + kCols <= r.history.size(); i += kCols) {
    r.max_depth = std::max(r.max_depth, r.history[i + 1]);
    r.max_error = std::max(r.max_error, std::abs(r.history[i + 11]));
  }
}

// wall: the run's wall time up to now, s, over all its resumed parts (the summary's total).
void write_checkpoint(const std::string& path, const Solver& s, const Recorder& r, double wall) {
  h5::AtomicFile af(path);
  schema::write_provenance(af.file(), "checkpoint", "cdem-run");
  write_state(af.file(), "/state", s.state());
  af.file().set_attr("/state", "wall_seconds", wall);
  s.fibers().write_state(af.file(), "/state/fibers");
  write_recorder(af.file(), r, true);
  af.commit();
}

void write_run(const std::string& path, const Model& model, const Solver& s, const Recorder& r,
               const RunSummary& sum, const RunParams& p, const std::string& status) {
  h5::AtomicFile af(path);
  h5::File& f = af.file();
  schema::write_provenance(f, "run", "cdem-run");
  write_model(f, model);
  write_recorder(f, r, true);
  const SolverState& st = s.state();
  // Final interface state for the crack analysis (Sec. 3.2, Eq. 21).
  std::vector<double> ds_mag(st.sp_dn.size());
  const std::size_t n = ds_mag.size();  // sp_ds: 3 planes of n
  for (std::size_t p2 = 0; p2 < n; ++p2) {
    const double d[3] = {st.sp_ds[p2], st.sp_ds[n + p2], st.sp_ds[2 * n + p2]};
    ds_mag[p2] = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }
  f.write("/final/spring_dn", st.sp_dn.data(), model.num_vs(), 3);
  f.write("/final/spring_ds", ds_mag.data(), model.num_vs(), 3);
  f.write("/final/spring_broken", st.sp_broken.data(), model.num_vs(), 3);
  f.write("/final/node_u", st.u, 3);
  f.write("/final/sym_dn", st.sym_dn.data(), model.num_sym(), 3);
  f.write("/final/sym_broken", st.sym_broken.data(), model.num_sym(), 3);
  f.write("/final/elem_alive", st.alive);
  s.fibers().write_final(f);
  f.write("/final/elem_stress", st.sig, 6);
  f.set_attr("/final", "time", st.time);
  f.set_attr("/final", "step", st.step);
  f.set_attr("/final", "dt", s.dt());
  f.make_group("/summary");
  f.set_attr("/summary", "status", status);
  f.set_attr("/summary", "stop_reason", sum.stop_reason);
  f.set_attr("/summary", "steps", sum.steps);
  f.set_attr("/summary", "dt", sum.dt);
  f.set_attr("/summary", "dt_stable", sum.dt_stable);
  f.set_attr("/summary", "end_time", st.time);
  f.set_attr("/summary", "depth_mm", 1e3 * sum.depth);
  f.set_attr("/summary", "max_depth_mm", 1e3 * sum.max_depth);
  f.set_attr("/summary", "energy_error", sum.energy_error);
  f.set_attr("/summary", "broken_springs", sum.broken_springs);
  f.set_attr("/summary", "crack_faces", sum.crack_faces);
  f.set_attr("/summary", "eroded_elements", sum.eroded);
  if (s.fibers().active()) {
    f.set_attr("/summary", "fibers_pulled_out", s.fibers().pulled_out());
    f.set_attr("/summary", "fiber_segments_broken", s.fibers().broken_segments());
    f.set_attr("/summary", "fibers_released", s.fibers().released());
  }
  f.set_attr("/summary", "wall_seconds", sum.wall_seconds);
  f.set_attr("/summary", "resumed_at_step", sum.resumed_at_step);
  f.set_attr("/summary", "grind_ns_per_element_step", sum.grind_ns);
  f.set_attr("/summary", "grind_phases_ns", sum.phases);
  f.set_attr("/summary", "scalar_paths_per_step", sum.scalar_paths);
  f.set_attr("/summary", "block_contact", sum.block_contact);
  f.set_attr("/summary", "threads", static_cast<std::int64_t>(omp_get_max_threads()));
  f.set_attr("/summary", "beta", p.beta);
  f.set_attr("/summary", "erosion_strain", p.erosion_strain);
  af.commit();
}

}  // namespace

const char* history_columns() { return kColumns; }

namespace {
// The solver's state (and its fibres') from an open checkpoint file.
void read_checkpoint_state(const h5::File& f, Solver& solver) {
  schema::require_kind(f, "checkpoint");
  read_state(f, "/state", solver.state());
  solver.fibers().read_state(f, "/state/fibers");
}
}  // namespace

void load_checkpoint(const std::string& path, Solver& solver) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such checkpoint");
  read_checkpoint_state(h5::File::open(path), solver);
}

RunSummary run_model(const Model& model, const RunParams& params, const std::string& out_path,
                     bool resume) {
  Solver solver(model, params);
  Recorder rec;
  const std::string ckpt = out_path + ".ckpt.h5";
  double wall_before = 0;  // s: the wall time of the parts of a resumed run before this one
  if (resume) {
    if (!std::filesystem::exists(ckpt)) throw InputError(ckpt + ": no checkpoint to resume from");
    h5::File f = h5::File::open(ckpt);
    read_checkpoint_state(f, solver);
    read_recorder(f, rec);
    // Checkpoints from before the wall time was kept count from the resume.
    wall_before = f.has_attr("/state", "wall_seconds") ? f.attr_double("/state", "wall_seconds") : 0.0;
  } else {
    record_row(solver, rec);
    record_frame(solver, rec);
    rec.next_frame = params.frame_interval;
  }
  RunSummary sum;
  sum.dt = solver.dt();
  sum.dt_stable = solver.dt_stable();
  if (!params.quiet) {
    std::fprintf(stderr, "cdem-run: %zu elements, %zu block nodes, %zu virtual surfaces, %d threads\n",
                 model.num_elems(), model.num_nodes(), model.num_vs(), omp_get_max_threads());
    std::fprintf(stderr, "cdem-run: stable step %.4e s (%s), safety %.2f -> dt = %.4e s, about %.0f steps to %.3g s\n",
                 solver.dt_stable(), solver.dt_limit().c_str(), params.dt_safety, solver.dt(),
                 params.end_time / solver.dt(), params.end_time);
  }
  if (!params.quiet && params.dt > solver.dt_stable())
    std::fprintf(stderr, "cdem-run: warning: --dt %.4e s is %.3g times the estimated stable step %.4e s: the run may not be stable\n",
                 params.dt, params.dt / solver.dt_stable(), solver.dt_stable());
  Progress progress(params.end_time, params.quiet, "cdem-run");
  auto t0 = std::chrono::steady_clock::now();
  const std::int64_t step0 = solver.state().step;
  std::string status = "complete";
  try {
    while (true) {
      const SolverState& st = solver.state();
      if (st.time >= params.end_time * (1 - 1e-12)) {
        sum.stop_reason = "end time";
        break;
      }
      if (params.max_steps > 0 && st.step >= params.max_steps) {
        sum.stop_reason = "step limit";
        break;
      }
      if (params.stop_at_rest && st.step > 10 && solver.projectile_at_rest()) {
        sum.stop_reason = "projectile at rest";
        break;
      }
      solver.step();
      if (st.step % params.history_every == 0) check_energy(solver, record_row(solver, rec), params);
      if (params.frame_interval > 0 && st.time >= rec.next_frame) {
        record_frame(solver, rec);
        while (rec.next_frame <= st.time) rec.next_frame += params.frame_interval;
      }
      if (params.checkpoint_every > 0 && st.step % params.checkpoint_every == 0)
        write_checkpoint(ckpt, solver, rec,
                         wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (progress.active() && st.step % 50 == 0) {
        double el = progress.elapsed_seconds();
        char extra[200];
        // The projectile's speed into the target, against the rest threshold: the run stops at
        // rest, usually well before the end time that the ETA counts to.
        char rest[64] = "";
        if (params.stop_at_rest)
          std::snprintf(rest, sizeof rest, " (rest below %.3g)", params.rest_velocity);
        std::snprintf(extra, sizeof extra, "step %lld t %.3e s depth %.2f mm speed %.0f m/s%s %.0f steps/s",
                      static_cast<long long>(st.step), st.time, 1e3 * solver.tip_depth(),
                      -solver.projectile_velocity(), rest, el > 0 ? (st.step - step0) / el : 0.0);
        progress.update(st.time, extra);
      }
    }
  } catch (const UnstableError&) {
    progress.finish();
    // The last state as a frame, for a post-mortem.
    if (rec.frame_step.empty() || rec.frame_step.back() != solver.state().step) record_frame(solver, rec);
    sum.stop_reason = "unstable";
    sum.steps = solver.state().step;
    sum.time = solver.state().time;
    sum.depth = solver.tip_depth();
    sum.max_depth = rec.max_depth;
    sum.energy_error = rec.max_error;
    write_run(out_path, model, solver, rec, sum, params, "unstable");
    throw;
  }
  progress.finish();
  auto t1 = std::chrono::steady_clock::now();
  const SolverState& st = solver.state();
  if (st.step % params.history_every != 0) record_row(solver, rec);
  if (rec.frame_step.empty() || rec.frame_step.back() != st.step) record_frame(solver, rec);
  sum.steps = st.step;
  sum.time = st.time;
  sum.depth = solver.tip_depth();
  sum.max_depth = rec.max_depth;
  sum.energy_error = rec.max_error;
  const double wall_here = std::chrono::duration<double>(t1 - t0).count();
  sum.wall_seconds = wall_before + wall_here;  // the whole run's, over its resumed parts
  sum.resumed_at_step = step0;
  const double esteps = static_cast<double>(st.step - step0) * static_cast<double>(model.num_elems());
  sum.grind_ns = esteps > 0 ? 1e9 * wall_here / esteps : 0.0;  // this part's steps
  {
    char buf[64];
    for (int ph = 0; ph < Solver::kPhaseCount; ++ph) {
      std::snprintf(buf, sizeof buf, "%s%s=%.1f", ph ? " " : "", Solver::phase_name(ph),
                    esteps > 0 ? 1e9 * solver.phase_seconds()[ph] / esteps : 0.0);
      sum.phases += buf;
    }
  }
  {
    const double ns = static_cast<double>(st.step - step0);
    char buf[96];
    std::snprintf(buf, sizeof buf, "elements=%.1f pairs=%.1f",
                  ns > 0 ? static_cast<double>(solver.scalar_counts()[0]) / ns : 0.0,
                  ns > 0 ? static_cast<double>(solver.scalar_counts()[1]) / ns : 0.0);
    sum.scalar_paths = buf;
    const auto& fr = solver.tensile_failure_rates();
    std::snprintf(buf, sizeof buf, "<0.1:%lld 0.1-1:%lld 1-10:%lld 10-100:%lld 100-1000:%lld >1000:%lld",
                  static_cast<long long>(fr[0]), static_cast<long long>(fr[1]), static_cast<long long>(fr[2]),
                  static_cast<long long>(fr[3]), static_cast<long long>(fr[4]), static_cast<long long>(fr[5]));
    sum.tensile_failure_rates = buf;
  }
  {
    const BlockContact::Stats bs = solver.block_contact().stats();
    char buf[384];
    std::snprintf(buf, sizeof buf,
                  "builds=%lld mean_candidates=%.0f (list %.0f, particles %.0f) max_active=%lld "
                  "max_penetration_m=%.3e search_s=%.2f (builds %.2f) narrow_s=%.2f forces_s=%.2f",
                  static_cast<long long>(bs.builds), bs.mean_verlet + bs.mean_particle, bs.mean_verlet, bs.mean_particle,
                  static_cast<long long>(bs.max_active), bs.max_pen, bs.build_s, bs.full_build_s, bs.narrow_s,
                  bs.forces_s);
    sum.block_contact = buf;
  }
  sum.broken_springs = solver.broken_springs();
  sum.crack_faces = solver.crack_faces();
  sum.eroded = solver.eroded_elements();
  write_run(out_path, model, solver, rec, sum, params, status);
  return sum;
}

}  // namespace cdem
