#include "solver/options.hpp"

namespace cdem {

void add_run_options(CLI::App& app, RunParams& p) {
  app.add_option("--end-time", p.end_time, "Stop at this time at the latest, s")->capture_default_str();
  app.add_option("--dt-safety", p.dt_safety, "Fraction of the estimated stable step")->capture_default_str();
  app.add_option("--dt", p.dt, "Fixed time step, s (0: estimated)")->capture_default_str();
  app.add_option("--alpha", p.alpha, "Mass damping coefficient (Eq. 18)")->capture_default_str();
  app.add_option("--beta", p.beta, "Stiffness damping coefficient (Eq. 18)")->capture_default_str();
  app.add_option("--proj-beta", p.proj_beta, "Stiffness damping coefficient of the projectile")->capture_default_str();
  app.add_option("--gamma-f", p.gamma_f, "Shear fracture strain of the softening (Eq. 14)")->capture_default_str();
  app.add_option("--eps-f", p.eps_f, "Tensile fracture strain of the softening (Eq. 14)")->capture_default_str();
  app.add_option("--erosion-strain", p.erosion_strain,
                 "Erode an element beyond this total strain (0: never)")->capture_default_str();
  app.add_option("--contact-factor", p.contact_factor, "Contact penalty factor")->capture_default_str();
  app.add_option("--contact-tolerance", p.contact_tolerance, "Contact search tolerance, m")->capture_default_str();
  app.add_option("--contact-friction", p.contact_friction,
                 "Projectile-concrete friction coefficient")->capture_default_str();
  app.add_option("--contact-beta", p.contact_beta,
                 "Stiffness damping of the contact springs, s (< 0: beta / contact factor)")->capture_default_str();
  app.add_option("--contact-surface", p.contact_surface,
                 "Projectile contact surface: auto, faceted (mesh faces) or ogive (exact, rigid projectile)")
      ->check(CLI::IsMember({"auto", "faceted", "ogive"}))
      ->capture_default_str();
  app.add_flag("!--no-block-contact", p.block_contact,
               "No contact between the concrete blocks' real surfaces (only a broken pair's partners meet)");
  app.add_flag("--particle-contact", p.particle_contact,
               "Eroded blocks' nodes (particles) meet every real face too, not only those they were bonded to");
  app.add_option("--rest-velocity", p.rest_velocity,
                 "Stop when the projectile moves into the target slower than this, m/s")->capture_default_str();
  app.add_flag("!--no-stop-at-rest", p.stop_at_rest, "Run to the end time even after the projectile stops");
  app.add_flag("--rigid-projectile", p.rigid_projectile, "The projectile as a rigid body (translation along z)");
  app.add_flag("!--elastic", p.plastic, "Concrete elements linear elastic (no Mohr-Coulomb)");
  app.add_flag("!--unbreakable", p.breakable, "Semi-springs never fail");
  app.add_option("--contact-damping-ratio", p.contact_damping_ratio,
                 "Projectile contact: each node's spring damped at this ratio of critical (0: --contact-beta)")
      ->capture_default_str()->check(CLI::Range(0.0, 10.0));
  app.add_option("--spring-area", p.spring_area, "Contact area of a node pair's spring in Eq. 16: node (A / 3) or face (A)")
      ->capture_default_str()->check(CLI::IsMember({"node", "face"}));
  app.add_flag("--crushed", p.crushed,
               "Eroded blocks stay as crushed material: a pressure when compressed, no tension or shear");
  app.add_flag("!--static-tension", p.rate_tension,
               "Virtual surfaces' tensile strength T itself (default: times the dynamic increase factor of the rate of their tension, Malvar-Ross)");
  app.add_option("--rate-every", p.rate_every, "Steps between updates of the pairs' tensile strength")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--rate-cap", p.rate_cap, "Strain rate beyond which the factor stops growing, 1/s (0: none)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_flag("!--equal-shares", p.balance,
               "Equal thread shares of every phase (default: each phase's shares follow the threads' measured speed)");
  app.add_option("--max-energy-error", p.max_energy_error,
                 "Stop as unstable (exit 3) when the energy balance is out by more than this fraction of the impact energy (0: never)")
      ->capture_default_str();
  app.add_option("--history-every", p.history_every, "Steps between history rows")->capture_default_str();
  app.add_option("--frame-interval", p.frame_interval, "Time between displacement frames, s (0: only the last)")->capture_default_str();
  app.add_option("--checkpoint-every", p.checkpoint_every, "Steps between checkpoints (0: none)")->capture_default_str();
  app.add_option("--max-steps", p.max_steps, "Stop after this many steps (0: no limit)")->capture_default_str();
  app.add_flag("-q,--quiet", p.quiet, "No progress or report on stderr");
}

}  // namespace cdem
