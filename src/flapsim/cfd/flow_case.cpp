#include "flapsim/cfd/flow_case.hpp"

#include <filesystem>
#include <utility>

#include <fmt/format.h>

#include "flapsim/cfd/fvm/expression.hpp"
#include "flapsim/cfd/mesh/mesh_union.hpp"
#include "flapsim/cfd/parallel/communicator.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd {

namespace fs = std::filesystem;
using config::Bounds;
using config::Node;
using fvm::BcType;
using units::Dimension;

namespace {

const Dimension kLength{"m"};
const Dimension kSpeed{"m/s"};
const Dimension kPressure{"Pa"};
const Dimension kTime{"s"};
const Dimension kOne{"1"};

mesh::Vec3 vec(const std::vector<double>& v) {
  return v.size() == 2 ? mesh::Vec3(v[0], v[1], 0.0) : mesh::Vec3(v[0], v[1], v[2]);
}

// A velocity: [u, v(, w)] (uniform), {x: expr, y: expr(, z: expr)} (expressions of x, y, z, t)
// or {profile: parabolic, max:, from:, to:, direction:} (Poiseuille across the segment).
fvm::VelocityFunction parse_velocity(const Node& parent, const std::string& key, int dim,
                                     std::string& description) {
  const std::size_t n = static_cast<std::size_t>(dim);
  if (parent.list_size(key) > 0) {
    const mesh::Vec3 u = vec(parent.vector_or(key, kSpeed, n, {}));
    description = fmt::format("[{}, {}, {}] m/s", u.x(), u.y(), u.z());
    return [u](const mesh::Vec3&, double) { return u; };
  }
  const Node v = parent.child(key);
  if (v.has("profile")) {
    v.choice_or("profile", {"parabolic"}, "parabolic");
    const double u_max = v.quantity("max", kSpeed, Bounds::any());
    const mesh::Vec3 from = vec(v.vector_or("from", kLength, n, {}));
    const mesh::Vec3 to = vec(v.vector_or("to", kLength, n, {}));
    const double h = (to - from).norm();
    if (!(h > 0.0)) v.fail("to", "must differ from 'from'");
    const mesh::Vec3 axis = (to - from) / h;
    mesh::Vec3 dir = vec(v.vector_or("direction", kOne, n, dim == 2 ? std::vector<double>{1, 0}
                                                                       : std::vector<double>{1, 0, 0}));
    if (!(dir.norm() > 0.0)) v.fail("direction", "must not be zero");
    dir.normalize();
    v.finish();
    description = fmt::format("parabolic, max {} m/s, height {} m", u_max, h);
    return [=](const mesh::Vec3& x, double) {
      const double s = std::clamp((x - from).dot(axis), 0.0, h);
      return fvm::parabolic_profile(u_max, s, h, dir);
    };
  }
  const char* axes[3] = {"x", "y", "z"};
  std::vector<fvm::Expression> e;
  description.clear();
  for (int i = 0; i < dim; ++i) {
    const std::string text = v.string_or(axes[i], "0");
    e.emplace_back(text, v.where(axes[i]));
    description += fmt::format("{}{} = {}", i ? ", " : "", axes[i], text);
  }
  v.finish();
  return [e](const mesh::Vec3& x, double t) {
    mesh::Vec3 u = mesh::Vec3::Zero();
    for (std::size_t i = 0; i < e.size(); ++i) u[static_cast<Eigen::Index>(i)] = e[i](x, t);
    return u;
  };
}

// The agglomeration multigrid's keys (solver.*_solver.multigrid).
linear::MultigridSettings parse_multigrid(const Node& n, linear::MultigridSettings m) {
  m.cycle = linear::parse_cycle(n.choice_or("cycle", {"V", "W"}, std::string(linear::to_string(m.cycle))),
                                n.where("cycle"));
  m.smoother = linear::parse_smoother(
      n.choice_or("smoother", {"gauss-seidel", "ilu0"}, std::string(linear::to_string(m.smoother))),
      n.where("smoother"));
  m.group_size = n.integer_or("group_size", m.group_size, 2, 64);
  m.pre_sweeps = n.integer_or("pre_sweeps", m.pre_sweeps, 0, 20);
  m.post_sweeps = n.integer_or("post_sweeps", m.post_sweeps, 0, 20);
  if (m.pre_sweeps + m.post_sweeps == 0) n.fail("post_sweeps", "pre_sweeps + post_sweeps must be at least 1");
  m.coarsest_rows = n.integer_or("coarsest_rows", m.coarsest_rows, 1, 1000);
  m.max_levels = n.integer_or("max_levels", m.max_levels, 1, 50);
  m.correction_factor =
      n.quantity_or("correction_factor", kOne, m.correction_factor, Bounds{0.0, 2.0, true});
  n.finish();
  return m;
}

linear::LinearSolverSettings parse_linear(const Node& n, linear::LinearSolverSettings s) {
  s.method = linear::parse_method(
      n.choice_or("method", {"bicgstab", "gmres", "amg", "multigrid"}, std::string(linear::to_string(s.method))),
      n.where("method"));
  s.preconditioner = linear::parse_preconditioner(
      n.choice_or("preconditioner", {"none", "jacobi", "ilu0", "amg", "multigrid"},
                  std::string(s.method == linear::Method::multigrid ? "none" : linear::to_string(s.preconditioner))),
      n.where("preconditioner"));
  if (s.method == linear::Method::multigrid && s.preconditioner != linear::Preconditioner::none)
    n.fail("preconditioner", "method multigrid is the multigrid itself: it takes no preconditioner");
  const bool multigrid =
      s.method == linear::Method::multigrid || s.preconditioner == linear::Preconditioner::multigrid;
  if (parallel::world_size() > 1 && (s.method == linear::Method::multigrid ||
                                      (s.method == linear::Method::gmres && multigrid)))
    n.fail("method", fmt::format("the agglomeration multigrid alone, or inside gmres, runs on one rank, this run has "
                                 "{}: use method bicgstab with preconditioner multigrid (block-Jacobi over the "
                                 "ranks) or amg", parallel::world_size()));
  if (n.has("multigrid")) {
    if (!multigrid) n.fail("multigrid", "applies to method multigrid or preconditioner multigrid only");
    s.multigrid = parse_multigrid(n.child("multigrid"), s.multigrid);
  }
  s.relative_tolerance = n.quantity_or("tolerance", kOne, s.relative_tolerance, Bounds::positive());
  s.max_iterations = n.integer_or("max_iterations", s.max_iterations, 1, 100000);
  s.restart = n.integer_or("restart", s.restart, 2, 1000);
  // The default reuse holds for the default pressure solver; another method starts from 1.
  const bool reusable = s.preconditioner == linear::Preconditioner::amg && s.method != linear::Method::amg;
  if (!reusable) s.setup_reuse = 1;
  s.setup_reuse = n.integer_or("setup_reuse", s.setup_reuse, 1, 1000);
  if (s.setup_reuse > 1 && !reusable)
    n.fail("setup_reuse", "applies to bicgstab and gmres with the amg preconditioner only");
  n.finish();
  return s;
}

fvm::BoundaryCondition parse_boundary(const Node& b, int dim) {
  fvm::BoundaryCondition bc;
  const std::string type = b.choice_or(
      "type", {"velocity-inlet", "pressure-outlet", "wall", "symmetry", "slip"}, "wall");
  std::string desc;
  if (type == "velocity-inlet") {
    bc.type = BcType::velocity_inlet;
    if (!b.has("velocity")) b.fail("velocity", "a velocity inlet needs a velocity");
    bc.velocity = parse_velocity(b, "velocity", dim, desc);
  } else if (type == "pressure-outlet") {
    bc.type = BcType::pressure_outlet;
    bc.pressure = b.quantity_or("pressure", kPressure, 0.0, Bounds::any());
    desc = fmt::format("p = {} Pa", bc.pressure);
  } else if (type == "wall") {
    bc.type = BcType::wall;
    if (b.has("velocity")) bc.velocity = parse_velocity(b, "velocity", dim, desc);
  } else {
    bc.type = type == "slip" ? BcType::slip : BcType::symmetry;
  }
  b.finish();
  bc.description = desc.empty() ? type : type + ", " + desc;
  return bc;
}

}  // namespace

FlowCase take_meshes(FlowCase& c) {
  std::vector<mesh::Mesh> meshes;
  for (auto& b : c.blocks) meshes.push_back(std::exchange(b.mesh, mesh::Mesh{}));
  FlowCase out = c;
  for (std::size_t b = 0; b < meshes.size(); ++b) out.blocks[b].mesh = std::move(meshes[b]);
  return out;
}

FlowCase load_flow_case(const std::string& file,
                        const std::map<std::string, std::string>& overrides) {
  auto source = std::make_shared<config::Source>(config::Source{file, overrides});
  FlowCase fc;
  fc.file = file;
  fc.overrides = overrides;
  const YAML::Node yaml = config::load_yaml(file, overrides);
  const Node root(yaml, source, "", &fc.resolved);
  const fs::path base = fs::path(file).parent_path();
  fc.name = root.string_or("name", fs::path(file).stem().string());
  root.string_or("description", "");
  root.choice_or("kind", {"flow"}, "flow");

  fvm::FlowModel& model = fc.model;
  if (auto f = root.optional_child("fluid")) {
    model.fluid.density =
        f->quantity_or("density", Dimension{"kg/m^3"}, model.fluid.density, Bounds::positive());
    if (f->has("viscosity") && f->has("kinematic_viscosity"))
      f->fail("viscosity", "give either viscosity (dynamic) or kinematic_viscosity, not both");
    if (f->has("kinematic_viscosity"))
      model.fluid.viscosity = model.fluid.density *
                              f->quantity("kinematic_viscosity", Dimension{"m^2/s"}, Bounds::positive());
    else
      model.fluid.viscosity =
          f->quantity_or("viscosity", Dimension{"Pa*s"}, model.fluid.viscosity, Bounds::positive());
    f->finish();
  }

  auto& disc = model.discretisation;
  auto& pvc = model.coupling;
  if (auto t = root.optional_child("time")) {
    const std::string scheme = t->choice_or("scheme", {"steady", "euler", "bdf2"}, "euler");
    disc.time = scheme == "steady" ? fvm::TimeScheme::steady
                : scheme == "bdf2" ? fvm::TimeScheme::bdf2 : fvm::TimeScheme::euler;
    fc.start_time = t->quantity_or("start", kTime, 0.0, Bounds::any());
    if (disc.time != fvm::TimeScheme::steady) {
      fc.time_step = t->quantity("step", kTime, Bounds::positive());
      fc.end_time = t->quantity("end", kTime, Bounds::any());
      if (!(fc.end_time > fc.start_time)) t->fail("end", "must be after start");
      const double steps = (fc.end_time - fc.start_time) / fc.time_step;
      if (steps > 1e7) t->fail("step", fmt::format("{:.3g} steps requested (at most 1e7)", steps));
      if (steps < 0.5) t->fail("step", fmt::format("{} s is longer than the run ({} s)", fc.time_step,
                                                  fc.end_time - fc.start_time));
    }
    t->finish();
  } else {
    root.fail("time", "missing: give time.scheme (steady, euler, bdf2) and for unsteady runs step and end");
  }

  if (auto s = root.optional_child("solver")) {
    pvc.max_outer_iterations = s->integer_or(
        "outer_iterations", disc.time == fvm::TimeScheme::steady ? 2000 : pvc.max_outer_iterations,
        1, 10000000);
    pvc.first_step_outer_iterations =
        s->integer_or("first_step_outer_iterations", pvc.first_step_outer_iterations, 1, 10000000);
    pvc.tolerance = s->quantity_or("tolerance", kOne, pvc.tolerance, Bounds::positive());
    pvc.pressure_correctors = s->integer_or("pressure_correctors", 1, 1, 20);
    if (pvc.pressure_correctors > 1 && disc.time == fvm::TimeScheme::steady)
      s->fail("pressure_correctors", "PISO correctors are for unsteady runs (time.scheme euler or bdf2)");
    if (auto r = s->optional_child("relaxation")) {
      pvc.velocity_relaxation =
          r->quantity_or("velocity", kOne, pvc.velocity_relaxation, Bounds{0.0, 1.0, true});
      pvc.pressure_relaxation =
          r->quantity_or("pressure", kOne, pvc.pressure_correctors > 1 ? 1.0 : pvc.pressure_relaxation,
                         Bounds{0.0, 1.0, true});
      if (pvc.pressure_correctors > 1 && pvc.pressure_relaxation != 1.0)
        r->fail("pressure", "PISO (pressure_correctors > 1) does not relax the pressure: give 1");
      r->finish();
    }
    if (pvc.pressure_correctors > 1 && !s->has("relaxation")) {
      // PISO's defaults: no relaxation (icoFoam's).
      pvc.velocity_relaxation = 1.0;
      pvc.pressure_relaxation = 1.0;
    }
    const std::string conv = s->choice_or("convection", {"upwind", "linear-upwind", "central"}, "linear-upwind");
    disc.convection = conv == "upwind"    ? fvm::ConvectionScheme::upwind
                      : conv == "central" ? fvm::ConvectionScheme::central
                                          : fvm::ConvectionScheme::linear_upwind;
    disc.gradient = s->choice_or("gradient", {"gauss", "least-squares"}, "gauss") == "gauss"
                        ? fvm::GradientScheme::gauss
                        : fvm::GradientScheme::least_squares;
    disc.non_orthogonal_correction = s->boolean_or("non_orthogonal_correction", true);
    disc.non_orthogonal_limit =
        s->quantity_or("non_orthogonal_limit", kOne, disc.non_orthogonal_limit, Bounds::closed(0.0, 1.0));
    // A number, or `off` for the unlimited (4.17) of the dissertation.
    if (s->has("skewness_limit") && s->string("skewness_limit") == "off")
      disc.skewness_limit = std::numeric_limits<double>::infinity();
    else
      disc.skewness_limit = s->quantity_or("skewness_limit", kOne, disc.skewness_limit, Bounds::positive());
    pvc.non_orthogonal_correctors = s->has("non_orthogonal_correctors")
                                        ? s->integer_or("non_orthogonal_correctors", 0, 0, 10)
                                        : pvc.non_orthogonal_correctors;
    pvc.high_order_face_interpolation =
        s->choice_or("face_interpolation", {"high-order", "midpoint"}, "high-order") == "high-order";
    pvc.small_time_step_fix = s->boolean_or("small_time_step_fix", true);
    pvc.loose_overset_coupling = s->choice_or("overset_coupling", {"loose", "strong"}, "loose") == "loose";
    if (auto m = s->optional_child("momentum_solver")) pvc.momentum_solver = parse_linear(*m, pvc.momentum_solver);
    if (auto p = s->optional_child("pressure_solver")) pvc.pressure_solver = parse_linear(*p, pvc.pressure_solver);
    s->finish();
  } else if (disc.time == fvm::TimeScheme::steady) {
    pvc.max_outer_iterations = 2000;
  }

  // No allow_orphans: a fringe cell without donors has no value to solve with.
  if (auto a = root.optional_child("assembly")) fc.assembly = parse_assembly_options(*a, false);

  // Blocks with their boundary conditions; a child block's outer patch is its overset boundary.
  std::map<std::string, fvm::BoundaryConditions> conditions;
  config::Node blocks = root.child("blocks");
  const bool single = blocks.keys().size() == 1;
  BlockParseOptions opts;
  opts.background_may_move = single;
  opts.extra = [&](const Node& b, OversetBlockInput& in) {
    if (in.spec.immersed) {
      // A solid region carries no flow: its cells are all hidden, and the walls the flow sees
      // are the faces of the hole it cuts (FlowSolver's immersed faces).
      if (b.has("boundaries"))
        b.fail("boundaries", fmt::format("block '{}' is immersed (a solid region): it takes no "
                                         "boundary conditions; its surface is a no-slip wall that "
                                         "moves with it", in.name));
      conditions[in.name] = fvm::BoundaryConditions(in.mesh.patches().size(),
                                                    {BcType::wall, {}, 0.0, "immersed solid"});
      return;
    }
    const Node bn = b.child("boundaries");
    fvm::BoundaryConditions bcs(in.mesh.patches().size());
    std::vector<bool> given(bcs.size(), false);
    const bool child = in.spec.parent >= 0;
    if (child) {
      const mesh::Index outer = in.mesh.find_patch(in.spec.cut.outer_patch);
      bcs[static_cast<std::size_t>(outer)] = {BcType::overset, {}, 0.0, "overset"};
      given[static_cast<std::size_t>(outer)] = true;
    }
    for (const std::string& patch : bn.keys()) {
      const mesh::Index pi = in.mesh.find_patch(patch);
      if (pi < 0) {
        std::string known;
        for (const auto& q : in.mesh.patches())
          if (q.size > 0) known += (known.empty() ? "" : ", ") + q.name;
        bn.fail(patch, fmt::format("block '{}' has no patch '{}' (patches: {})", in.name, patch, known));
      }
      if (child && patch == in.spec.cut.outer_patch)
        bn.fail(patch, fmt::format("'{}' is the overset boundary of block '{}': it takes no condition",
                                   patch, in.name));
      bcs[static_cast<std::size_t>(pi)] = parse_boundary(bn.child(patch), in.mesh.dimension());
      given[static_cast<std::size_t>(pi)] = true;
    }
    for (std::size_t i = 0; i < bcs.size(); ++i)
      if (!given[i] && in.mesh.patches()[i].size > 0)
        bn.fail("", fmt::format("patch '{}' of block '{}' has no boundary condition",
                                in.mesh.patches()[i].name, in.name));
    bn.finish();
    conditions[in.name] = std::move(bcs);
  };
  fc.blocks = load_overset_blocks(blocks, base, opts);
  for (const auto& b : fc.blocks) fc.block_boundaries.push_back(std::move(conditions[b.name]));
  const int dim = fc.blocks.front().mesh.dimension();
  const std::size_t n = static_cast<std::size_t>(dim);

  if (auto i = root.optional_child("initial")) {
    fc.initial_velocity = vec(i->vector_or("velocity", kSpeed, n, std::vector<double>(n, 0.0)));
    fc.initial_pressure = i->quantity_or("pressure", kPressure, 0.0, Bounds::any());
    i->finish();
  }
  if (auto o = root.optional_child("output")) {
    fc.output_every = o->integer_or("every", 0, 0, 100000000);
    o->finish();
  }
  if (auto k = root.optional_child("checkpoint")) {
    fc.checkpoint_every = k->integer_or("every", 0, 0, 100000000);
    if (fc.checkpoint_every > 0 && fc.model.discretisation.time == fvm::TimeScheme::steady)
      k->fail("every", "restart files are written by unsteady runs (time.scheme euler or bdf2)");
    k->finish();
  }
  if (auto f = root.optional_child("forces")) {
    const auto names = f->strings("patches");
    if (names.empty()) f->fail("patches", "list the wall patches to integrate, e.g. [cylinder]");
    for (const auto& p : names) {
      // "block/patch", or a patch name only one block has.
      std::string found;
      int matches = 0;
      for (const auto& b : fc.blocks) {
        for (const auto& q : b.mesh.patches()) {
          const std::string qn = mesh::union_patch_name(b.name, q.name);
          if (p == qn || p == q.name) {
            found = qn;
            ++matches;
          }
        }
      }
      if (matches == 0) f->fail("patches", fmt::format("no patch '{}' in any block", p));
      if (matches > 1) f->fail("patches", fmt::format("several blocks have a patch '{}': write block/patch", p));
      fc.forces.patches.push_back(found);
    }
    fc.forces.moment_point = vec(f->vector_or("moment_point", kLength, n, std::vector<double>(n, 0.0)));
    if (auto r = f->optional_child("reference")) {
      fc.forces.reference_velocity = r->quantity("velocity", kSpeed, Bounds::positive());
      fc.forces.reference_length = r->quantity(dim == 2 ? "length" : "area",
                                               Dimension{dim == 2 ? "m" : "m^2"}, Bounds::positive());
      fc.forces.drag_direction = vec(r->vector_or("drag_direction", kOne, n,
                                                  dim == 2 ? std::vector<double>{1, 0} : std::vector<double>{1, 0, 0})).normalized();
      fc.forces.lift_direction = vec(r->vector_or("lift_direction", kOne, n,
                                                  dim == 2 ? std::vector<double>{0, 1} : std::vector<double>{0, 1, 0})).normalized();
      r->finish();
    }
    f->finish();
  }
  if (auto p = root.optional_child("probes")) {
    for (const std::string& name : p->keys())
      fc.probes.push_back({name, vec(p->vector_or(name, kLength, n, {}))});
    p->finish();
  }
  root.finish();
  return fc;
}

}  // namespace flapsim::cfd
