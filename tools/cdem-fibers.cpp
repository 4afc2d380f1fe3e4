// cdem-fibers: random short steel fibres in the quarter target (paper Sec. 3.3), written to a
// fibers file for cdem-build. docs/fibers.md describes the method, the choices and the schema.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "fiber/domain.hpp"
#include "fiber/fiber_file.hpp"
#include "fiber/generate.hpp"
#include "io/h5.hpp"
#include "io/schema.hpp"

using namespace cdem;
using namespace cdem::fiber;

namespace {

const ToolInfo kInfo{
    "cdem-fibers",
    "random short fibres (Sec. 3.3) in the quarter target x, y >= 0, z <= 0, as polylines of "
    "--fiber-segments straight segments; count from the volume fraction",
    "cdem-fibers --config cases/frc1-1080/case.ini -o fibers.h5   (or: --target cube "
    "--target-size 0.3 --fiber-fraction 0.01 --fiber-diameter 0.5e-3 --fiber-length 0.02 --seed 7)"};

// The declared shape must agree with the mesh's target (1 % of the size: a curved face is meshed
// by a polyhedron), so that fibres are not made for the wrong mesh.
void check_mesh_against_declared(const FiberDomain& d, const std::string& type, double size,
                                 double radius, double length) {
  const auto &lo = d.lo(), &hi = d.hi();
  double want[3];
  if (type == "cube") {
    if (!(size > 0)) return;
    want[0] = want[1] = size / 2, want[2] = size;
  } else {
    if (!(radius > 0 && length > 0)) return;
    want[0] = want[1] = radius, want[2] = length;
  }
  for (int i = 0; i < 3; ++i) {
    const double got = hi[i] - lo[i];
    require(std::abs(got - want[i]) <= 0.01 * want[i],
            "--mesh: the mesh's target extent " + std::to_string(got) + " m along " +
                "xyz"[i] + " does not match the declared " + type + " (" +
                std::to_string(want[i]) + " m)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app;
  setup_app(app, kInfo);
  std::string out_path, mesh_path, target, orientation = "isotropic";
  double target_size = 0, target_radius = 0, target_length = 0, fraction = 0;
  FiberSpec spec;
  FiberMaterial mat;
  std::optional<double> lateral;
  std::int64_t seed = 1;
  bool quiet = false;

  app.add_option("-o,--output", out_path, "Fibres file to write (HDF5, kind fibers)")->required();
  app.add_option("--target", target, "Target shape: cube | cylinder (full target; the quarter "
                                     "x, y >= 0, z <= 0 is filled)")
      ->check(CLI::IsMember({"cube", "cylinder"}));
  app.add_option("--target-size", target_size, "Cube: full edge a, m (quarter [0,a/2]^2 x [-a,0])");
  app.add_option("--target-radius", target_radius, "Cylinder: radius, m");
  app.add_option("--target-length", target_length, "Cylinder: length along the impact axis, m");
  app.add_option("--mesh", mesh_path,
                 "Fill the target tets of this cdem mesh instead (point location in the mesh); "
                 "--target, if given, must match it");
  app.add_option("--fiber-fraction", fraction, "Fibre volume fraction, e.g. 0.01 for 1 vol%")
      ->required();
  app.add_option("--fiber-diameter", spec.diameter, "Fibre diameter D, m")->capture_default_str();
  app.add_option("--fiber-length", spec.length, "Fibre length L, m")->capture_default_str();
  app.add_option("--fiber-segments", spec.segments,
                 "Straight segments n per fibre, each L/n long (docs/fibers.md)")
      ->capture_default_str();
  app.add_option("--fiber-orientation", orientation,
                 "isotropic (uniform on the sphere) | paper (Sec. 3.3's two uniform angles)")
      ->capture_default_str();
  app.add_option("--seed", seed, "Seed of the random generator (GSL mt19937)")
      ->capture_default_str();
  app.add_option("--fiber-E", mat.E, "Fibre Young's modulus, Pa")->capture_default_str();
  app.add_option("--fiber-density", mat.density, "Fibre density, kg/m3")->capture_default_str();
  app.add_option("--fiber-nu", mat.nu, "Fibre Poisson's ratio")->capture_default_str();
  app.add_option("--fiber-tension", mat.tensile_strength, "Fibre tensile strength, Pa")
      ->capture_default_str();
  app.add_option("--fiber-cohesion", mat.bond_cohesion, "Fibre-concrete bond cohesion C, Pa")
      ->capture_default_str();
  app.add_option("--fiber-bond-stiffness", mat.bond_stiffness,
                 "Axial bond stiffness per unit bond area, Pa/m (Table 2/3: 2e10)")
      ->capture_default_str();
  app.add_option("--fiber-lateral-stiffness", lateral,
                 "Lateral bond stiffness per unit bond area, Pa/m (default: the axial one)");
  app.add_option("--fiber-bond-friction", mat.bond_friction,
                 "Fibre-concrete friction coefficient mu of Eq. 25 (not in the paper)")
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "No progress line on stderr");

  return run_tool(app, kInfo, argc, argv, [&] {
    const auto t0 = std::chrono::steady_clock::now();
    spec.orientation = parse_orientation(orientation);
    require(seed >= 0 && seed <= 4294967295LL, "--seed must be in 0..4294967295");
    spec.seed = static_cast<unsigned long>(seed);
    mat.lateral_stiffness = lateral ? *lateral : mat.bond_stiffness;
    mat.validate();
    validate_spec(spec);

    std::optional<FiberDomain> dom;
    if (!mesh_path.empty()) {
      h5::File mf = h5::File::open(mesh_path);
      const std::string kind = schema::read_kind(mf);
      require(kind == "mesh" || kind == "model",
              mesh_path + ": is a " + kind + " file, expected a mesh file");
      dom = FiberDomain::mesh(schema::read_mesh(mf));
      if (!target.empty()) {
        check_mesh_against_declared(*dom, target, target_size, target_radius, target_length);
        dom->declare(target, target_size, target_radius, target_length);
      }
    } else if (target == "cube") {
      dom = FiberDomain::cube(target_size);
    } else if (target == "cylinder") {
      dom = FiberDomain::cylinder(target_radius, target_length);
    } else {
      throw InputError("give --target cube|cylinder with its dimensions, or --mesh mesh.h5");
    }

    const std::int64_t n = fiber_count_for_fraction(fraction, dom->volume(), spec);
    Progress progress(static_cast<double>(n), quiet || n < 20000, "cdem-fibers");
    FiberFile ff;
    ff.fibers = generate_fibers(*dom, spec, n, &progress);
    ff.material = mat;
    ff.target = dom->target();
    ff.orientation = spec.orientation;
    ff.seed = seed;
    ff.fraction_requested = fraction;

    h5::AtomicFile out(out_path);
    schema::write_provenance(out.file(), kFibersKind, kInfo.name);
    write_fibers(out.file(), ff);
    out.commit();

    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const OrientationTensor a = orientation_tensor(ff.fibers.nodes, spec.segments);
    std::printf("fibers: %lld\n", static_cast<long long>(n));
    std::printf("fiber_nodes: %zu\n", ff.fibers.nodes.size() / 3);
    std::printf("target: %s (%s), volume %.9g m3\n", ff.target.type.c_str(),
                ff.target.domain.c_str(), ff.target.volume);
    std::printf("volume_fraction: %.9g (requested %.9g)\n",
                volume_fraction(ff.fibers, ff.target.volume), fraction);
    std::printf("orientation: %s, a_xx %.4f a_yy %.4f a_zz %.4f a_xy %.4f a_xz %.4f a_yz %.4f\n",
                orientation_name(spec.orientation), a.xx, a.yy, a.zz, a.xy, a.xz, a.yz);
    std::printf("seconds: %.3f\n", secs);
    return kExitOk;
  });
}
