#include "flapsim/cfd/overset_case.hpp"

#include "flapsim/config/sections.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "flapsim/cfd/generate/box.hpp"
#include "flapsim/cfd/generate/channel_cylinder.hpp"
#include "flapsim/cfd/generate/disc.hpp"
#include "flapsim/cfd/generate/distorted_channel.hpp"
#include "flapsim/cfd/generate/o_grid.hpp"
#include "flapsim/cfd/generate/plate_wing.hpp"
#include "flapsim/cfd/generate/wing_block.hpp"
#include "flapsim/config/sections.hpp"
#include "flapsim/config/wing_case.hpp"
#include "flapsim/cfd/io/mesh_file.hpp"
#include "flapsim/cfd/mesh/renumbering.hpp"
#include "flapsim/cfd/mesh/structured.hpp"
#include "flapsim/core/constants.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd {

namespace fs = std::filesystem;
using config::Bounds;
using config::Node;
using units::Dimension;

namespace {

const Dimension kLength{"m"};
const Dimension kAngle{"rad"};
const Dimension kFrequency{"Hz"};
const Dimension kSpeed{"m/s"};
const Dimension kAngularSpeed{"rad/s"};
const Dimension kOne{"1"};

mesh::Vec3 vec(const std::vector<double>& v) {
  return v.size() == 2 ? mesh::Vec3(v[0], v[1], 0.0) : mesh::Vec3(v[0], v[1], v[2]);
}

mesh::Harmonic parse_harmonic(const Node& n, const Dimension& value, const Dimension& rate) {
  mesh::Harmonic h;
  h.offset = n.quantity_or("offset", value, 0.0, Bounds::any());
  h.amplitude = n.quantity_or("amplitude", value, 0.0, Bounds::any());
  h.frequency = n.quantity_or("frequency", kFrequency, 0.0, Bounds::non_negative());
  h.phase = n.quantity_or("phase", kAngle, 0.0, Bounds::any());
  h.rate = n.quantity_or("rate", rate, 0.0, Bounds::any());
  n.finish();
  return h;
}

// motion: {type: flapping, root, stroke_axis, hinge_axis, flap, pitch, deviation} (3D).
FlappingMotion parse_flapping(const Node& n, int dim, const std::string& base) {
  if (dim != 3) n.fail("type", "a flapping wing (stroke about an axis) is 3D; a 2D section uses type: plunge-pitch");
  FlappingMotion m;
  m.root = vec(n.vector_or("root", kLength, 3, {0.0, 0.0, 0.0}));
  m.stroke_axis = vec(n.vector_or("stroke_axis", kOne, 3, {0.0, 0.0, 1.0}));
  m.hinge_axis = vec(n.vector_or("hinge_axis", kOne, 3, {1.0, 0.0, 0.0}));
  if (!(m.stroke_axis.norm() > 0.0)) n.fail("stroke_axis", "must not be zero");
  if (!(m.hinge_axis.norm() > 0.0)) n.fail("hinge_axis", "must not be zero");
  m.stroke_axis.normalize();
  m.hinge_axis.normalize();
  if (std::abs(m.stroke_axis.dot(m.hinge_axis)) > 1e-9)
    n.fail("hinge_axis", fmt::format("must be normal to the stroke axis (their cosine is {:.3g})",
                                     m.stroke_axis.dot(m.hinge_axis)));
  m.flap = config::parse_profile(n.child("flap"), base);
  if (n.has("pitch")) m.pitch = config::parse_profile(n.child("pitch"), base);
  if (n.has("deviation")) m.deviation = config::parse_profile(n.child("deviation"), base);
  n.finish();
  return m;
}

// motion: {type: plunge-pitch, pivot, stroke: {radius, direction}, flap, pitch} (2D).
PlungePitchMotion parse_plunge_pitch(const Node& n, int dim, const std::string& base) {
  if (dim != 2) n.fail("type", "a plunging and pitching section is 2D; a 3D wing uses type: flapping");
  PlungePitchMotion m;
  m.pivot = vec(n.vector_or("pivot", kLength, 2, {0.0, 0.0}));
  if (auto st = n.optional_child("stroke")) {
    m.stroke_radius = st->quantity("radius", kLength, Bounds::positive());
    m.stroke_direction = vec(st->vector_or("direction", kOne, 2, {1.0, 0.0}));
    if (!(m.stroke_direction.norm() > 0.0)) st->fail("direction", "must not be zero");
    m.stroke_direction.normalize();
    st->finish();
    m.flap = config::parse_profile(n.child("flap"), base);
  } else if (n.has("flap")) {
    n.fail("flap", "a flapping profile needs 'stroke' (radius: the span station the section stands for)");
  }
  if (n.has("pitch")) m.pitch = config::parse_profile(n.child("pitch"), base);
  n.finish();
  return m;
}

BlockMotion parse_motion(const Node& n, int dim, const std::string& base) {
  const std::string type = n.choice_or("type", {"harmonic", "flapping", "plunge-pitch"}, "harmonic");
  if (type == "flapping") return parse_flapping(n, dim, base);
  if (type == "plunge-pitch") return parse_plunge_pitch(n, dim, base);
  mesh::PrescribedRigidMotion m;
  if (auto t = n.optional_child("translation")) {
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      if (auto a = t->optional_child(axes[i])) {
        if (i == 2 && dim == 2) a->fail("", "a 2D block moves in x and y only");
        m.translation[i] = parse_harmonic(*a, kLength, kSpeed);
      }
    t->finish();
  }
  if (auto r = n.optional_child("rotation")) {
    m.angle = parse_harmonic(r->child("angle"), kAngle, kAngularSpeed);
    const auto axis = r->vector_or("axis", kOne, 3, {0.0, 0.0, 1.0});
    m.axis = vec(axis);
    if (!(m.axis.norm() > 0.0)) r->fail("axis", "the rotation axis must not be zero");
    if (dim == 2 && (std::abs(m.axis.x()) > 0.0 || std::abs(m.axis.y()) > 0.0))
      r->fail("axis", "a 2D block rotates about z only: axis [0, 0, 1]");
    m.axis.normalize();
    m.pivot = vec(r->vector_or("pivot", kLength, static_cast<std::size_t>(dim), std::vector<double>(static_cast<std::size_t>(dim), 0.0)));
    r->finish();
  }
  n.finish();
  return m;
}

// Prescribed deformations of the reference nodes (before the rigid placement), for deforming
// bodies like the cylinder of Fig. 4.20 (c, d) and bending wings:
//   pulsate: d = a sin(2 pi f t + phase) (x - centre)            (uniform breathing)
//   bend:    d = A sin(2 pi f t + phase) ((x - root) . e_span / length)^2 e_dir
mesh::Deformation parse_deformation(const Node& n, int dim) {
  const std::string type = n.choice_or("type", {"pulsate", "bend"}, "pulsate");
  const double frequency = n.quantity_or("frequency", kFrequency, 0.0, Bounds::non_negative());
  const double phase = n.quantity_or("phase", kAngle, 0.0, Bounds::any());
  const auto d = static_cast<std::size_t>(dim);
  const double omega = 2.0 * constants::pi * frequency;
  mesh::Deformation f;
  if (type == "pulsate") {
    const double a = n.quantity("amplitude", kOne, Bounds::closed(-0.5, 0.5));
    const mesh::Vec3 centre = vec(n.vector_or("centre", kLength, d, std::vector<double>(d, 0.0)));
    f = [=](const mesh::Vec3& x, double t) -> mesh::Vec3 {
      return a * std::sin(omega * t + phase) * (x - centre);
    };
  } else {
    const double amplitude = n.quantity("amplitude", kLength, Bounds::any());
    const double length = n.quantity("length", kLength, Bounds::positive());
    const mesh::Vec3 root = vec(n.vector_or("root", kLength, d, std::vector<double>(d, 0.0)));
    mesh::Vec3 span = vec(n.vector_or("span_axis", kOne, d, dim == 2 ? std::vector<double>{1, 0}
                                                                     : std::vector<double>{0, 0, 1}));
    mesh::Vec3 dir = vec(n.vector_or("direction", kOne, d, dim == 2 ? std::vector<double>{0, 1}
                                                                    : std::vector<double>{0, 1, 0}));
    if (!(span.norm() > 0.0)) n.fail("span_axis", "must not be zero");
    if (!(dir.norm() > 0.0)) n.fail("direction", "must not be zero");
    span.normalize();
    dir.normalize();
    f = [=](const mesh::Vec3& x, double t) -> mesh::Vec3 {
      const double s = (x - root).dot(span) / length;
      return amplitude * std::sin(omega * t + phase) * s * s * dir;
    };
  }
  n.finish();
  return f;
}

// The wing block's section: the planform from a wing case (the wing tier's own definition) or
// given here with the wing case's keys.
mesh::ElementBlock generate_wing_block(const Node& g, const fs::path& base) {
  if (g.has("wing_case") == g.has("planform"))
    g.fail("", "give exactly one of 'wing_case' (a wing case file) or 'planform'");
  aero::Planform planform;
  if (g.has("wing_case")) {
    fs::path file = g.string("wing_case");
    if (file.is_relative()) file = base / file;
    try {
      planform = config::load_wing_case(file.string()).model.planform;
    } catch (const Error& e) {
      g.fail("wing_case", e.what());
    }
  } else {
    planform = config::parse_planform(g.child("planform"), base.string(), std::nullopt);
  }
  generate::WingBlockParams p;
  p.thickness = g.quantity("thickness", kLength, Bounds::positive());
  p.cells_per_chord = g.quantity_or("cells_per_chord", kOne, p.cells_per_chord, Bounds::closed(2.0, 1000.0));
  p.edge_segments = g.integer_or("edge_segments", p.edge_segments, 2, 64);
  if (g.has("layers")) {
    const Node l = g.child("layers");
    p.layers = l.integer_or("count", p.layers, 1, 100);
    p.growth = l.quantity_or("growth", kOne, p.growth, Bounds::closed(1.0, 3.0));
    p.first_layer = l.quantity_or("first", kLength, 0.0, Bounds::positive());
    l.finish();
  }
  p.margin = g.quantity_or("margin", kLength, 0.0, Bounds::positive());
  p.far_size = g.quantity_or("far_size", kLength, 0.0, Bounds::positive());
  p.side_patches = g.choice_or("box_patches", {"outer", "sides"}, "outer") == "sides";
  try {
    return generate::wing_block(planform, p);
  } catch (const ConfigError& e) {
    g.fail("", e.what());
  }
}

// A block from one of the generators; `g` is the `generate:` section.
mesh::ElementBlock generate_block(const Node& g, const std::string& name, const fs::path& base) {
  const std::string type = g.choice_or(
      "type",
      {"box", "o-grid", "ellipse-o-grid", "plate-wing", "carved-box", "channel-cylinder",
       "distorted-channel", "disc", "wing"},
      "box");
  mesh::ElementBlock b;
  if (type == "wing") {
    b = generate_wing_block(g, base);
  } else if (type == "box" || type == "carved-box") {
    // Dimension from the number of cell counts.
    const bool simplex = type == "box" ? g.boolean_or("simplex", false) : false;
    const std::size_t given = g.list_size("cells");
    if (given != 2 && given != 3) g.fail("cells", "expected [nx, ny] (2D) or [nx, ny, nz] (3D)");
    const std::vector<int> cells = g.integers("cells", given, 1, 100000);
    const std::size_t dim = cells.size();
    double total = 1.0;
    for (int n : cells) total *= n;
    if (total > 1e8) g.fail("cells", fmt::format("{:.3g} cells: at most 1e8 per block", total));
    if (type == "carved-box" && dim != 3) g.fail("cells", "a carved box is 3D: give [nx, ny, nz]");
    const auto lo = g.vector_or("lo", kLength, dim, std::vector<double>(dim, -0.5));
    const auto hi = g.vector_or("hi", kLength, dim, std::vector<double>(dim, 0.5));
    for (std::size_t i = 0; i < dim; ++i)
      if (!(hi[i] > lo[i])) g.fail("hi", "each upper bound must exceed the lower bound");
    if (type == "carved-box") {
      const auto blo = g.vector_or("body_lo", kLength, 3, {-0.1, -0.01, -0.1});
      const auto bhi = g.vector_or("body_hi", kLength, 3, {0.1, 0.01, 0.1});
      b = mesh::carved_box_block(name, vec(lo), vec(hi), {cells[0], cells[1], cells[2]}, vec(blo), vec(bhi));
    } else if (dim == 2) {
      b = generate::box_2d(lo[0], lo[1], hi[0], hi[1], cells[0], cells[1], simplex);
    } else {
      b = generate::box_3d(vec(lo), vec(hi), cells[0], cells[1], cells[2], simplex);
    }
  } else if (type == "o-grid") {
    generate::OGridParams p;
    p.centre = vec(g.vector_or("centre", kLength, 2, {0.0, 0.0}));
    p.radius = g.quantity_or("radius", kLength, p.radius, Bounds::positive());
    p.outer_radius = g.quantity_or("outer_radius", kLength, p.outer_radius, Bounds::positive());
    p.n_around = g.integer_or("n_around", p.n_around, 8, 100000);
    p.n_radial = g.integer_or("n_radial", p.n_radial, 2, 100000);
    p.growth = g.quantity_or("growth", kOne, p.growth, Bounds::positive());
    b = generate::o_grid(p);
  } else if (type == "disc") {
    generate::DiscParams p;
    p.centre = vec(g.vector_or("centre", kLength, 2, {0.0, 0.0}));
    p.radius = g.quantity_or("radius", kLength, p.radius, Bounds::positive());
    p.n_around = g.integer_or("n_around", p.n_around, 8, 100000);
    if (p.n_around % 4 != 0) g.fail("n_around", "must be a multiple of 4");
    b = generate::disc(p);
  } else if (type == "ellipse-o-grid") {
    generate::EllipseOGridParams p;
    p.centre = vec(g.vector_or("centre", kLength, 2, {0.0, 0.0}));
    const auto axes = g.vector_or("semi_axes", kLength, 2, {p.semi_axis_a, p.semi_axis_b});
    p.semi_axis_a = axes[0];
    p.semi_axis_b = axes[1];
    p.angle = g.quantity_or("angle", kAngle, 0.0, Bounds::any());
    p.outer_radius = g.quantity_or("outer_radius", kLength, p.outer_radius, Bounds::positive());
    p.outer_ellipse = g.boolean_or("outer_ellipse", false);
    p.n_around = g.integer_or("n_around", p.n_around, 8, 100000);
    p.n_radial = g.integer_or("n_radial", p.n_radial, 2, 100000);
    p.growth = g.quantity_or("growth", kOne, p.growth, Bounds::positive());
    b = generate::ellipse_o_grid(p);
  } else if (type == "channel-cylinder") {
    // The geometry is the benchmark's (fixed); only the resolution is chosen.
    generate::ChannelCylinderParams p;
    p.n_around = g.integer_or("n_around", p.n_around, 8, 100000);
    p.n_radial = g.integer_or("n_radial", p.n_radial, 2, 100000);
    p.growth = g.quantity_or("growth", kOne, p.growth, Bounds::positive());
    p.n_downstream = g.integer_or("n_downstream", p.n_downstream, 0, 100000);
    p.downstream_growth = g.quantity_or("downstream_growth", kOne, p.downstream_growth,
                                        Bounds{1.0, std::nullopt, false});
    b = generate::channel_cylinder(p);
  } else if (type == "distorted-channel") {
    generate::DistortedChannelParams p;
    p.length = g.quantity_or("length", kLength, p.length, Bounds::positive());
    p.height = g.quantity_or("height", kLength, p.height, Bounds::positive());
    const std::vector<int> cells =
        g.has("cells") ? g.integers("cells", 2, 1, 100000) : std::vector<int>{p.nx, p.ny};
    p.nx = cells[0];
    p.ny = cells[1];
    p.amplitude = g.quantity_or("amplitude", kOne, p.amplitude, Bounds{0.0, 1.0, false});
    const auto section = g.vector_or("section", kOne, 2, {p.section_start, p.section_end});
    p.section_start = section[0];
    p.section_end = section[1];
    if (!(section[0] >= 0.0 && section[0] < section[1] && section[1] <= 1.0))
      g.fail("section", "expected [start, end], 0 <= start < end <= 1 (fractions of the length)");
    b = generate::distorted_channel(p);
  } else {
    generate::PlateWingParams p;
    p.centre = vec(g.vector_or("centre", kLength, 3, {0.0, 0.0, 0.0}));
    p.chord = g.quantity_or("chord", kLength, p.chord, Bounds::positive());
    p.span = g.quantity_or("span", kLength, p.span, Bounds::positive());
    p.thickness = g.quantity_or("thickness", kLength, p.thickness, Bounds::positive());
    p.box_lo = vec(g.vector_or("box_lo", kLength, 3, {p.box_lo.x(), p.box_lo.y(), p.box_lo.z()}));
    p.box_hi = vec(g.vector_or("box_hi", kLength, 3, {p.box_hi.x(), p.box_hi.y(), p.box_hi.z()}));
    p.wall_size = g.quantity_or("wall_size", kLength, p.wall_size, Bounds::positive());
    p.far_size = g.quantity_or("far_size", kLength, p.far_size, Bounds::positive());
    b = generate::plate_wing(p);
  }
  // All sides as one patch, e.g. a box used as a transition block: `boundary_patch: outer`.
  const std::string single = g.string_or("boundary_patch", "");
  if (!single.empty()) mesh::rename_patches(b, b.patch_names, single);
  g.finish();
  b.name = name;
  return b;
}

}  // namespace

overset::AssemblyOptions parse_assembly_options(const Node& a, bool orphans_key) {
  overset::AssemblyOptions o;
  o.method = overset::parse_hole_cut_method(
      a.choice_or("method", {"search", "box-pruned", "distance"}, "search"), a.where("method"));
  o.scheme = a.choice_or("interpolation", {"linear", "inverse-distance"}, "linear") == "linear"
                 ? overset::InterpolationScheme::linear
                 : overset::InterpolationScheme::inverse_distance;
  if (orphans_key) o.allow_orphans = a.boolean_or("allow_orphans", false);
  a.finish();
  return o;
}

std::vector<OversetBlockInput> load_overset_blocks(const Node& blocks, const fs::path& base,
                                                   const BlockParseOptions& options) {
  std::vector<OversetBlockInput> blocks_out;
  const auto names = blocks.keys();
  if (names.empty()) blocks.fail("", "at least one block (the background) is required");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const Node b = blocks.child(name);
    // Block names become file names in the run directory.
    if (name.empty() || !std::all_of(name.begin(), name.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
        }))
      b.fail("", fmt::format("block name '{}': use letters, digits, '_' and '-' only", name));
    OversetBlockInput in;
    in.name = name;
    mesh::Mesh m;
    try {
      if (b.has("file") == b.has("generate")) b.fail("", "give exactly one of 'file' or 'generate'");
      if (b.has("file")) {
        fs::path p = b.string("file");
        if (p.is_relative()) p = base / p;
        auto meshes = io::read_mesh_file(p);
        const int index = b.integer_or("block", 0, 0, 1 << 20);
        if (index >= static_cast<int>(meshes.size()))
          b.fail("block", fmt::format("{} holds {} block(s)", p.string(), meshes.size()));
        m = std::move(meshes[static_cast<std::size_t>(index)]);
        in.source = "file " + p.string();
      } else {
        const Node g = b.child("generate");
        m = mesh::Mesh::from_elements(generate_block(g, name, base));
        in.source = "generate";
      }
    } catch (const IoError& e) {
      throw IoError(fmt::format("{}: {}", b.where(), e.what()));
    } catch (const MeshError& e) {
      throw MeshError(fmt::format("{}: {}", b.where(), e.what()));
    }
    m.set_name(name);
    if (b.boolean_or("renumber", false)) {
      // Table 4.1 from the cell nearest the block's centre (the circular front of Fig. 4.17).
      mesh::Vec3 centre = mesh::Vec3::Zero();
      for (const auto& x : m.points()) centre += x;
      centre /= static_cast<double>(m.n_points());
      m.renumber_cells(mesh::breadth_first_order(m, mesh::nearest_cell(m, centre)));
    }
    if (i == 0) {
      if (b.has("parent")) b.fail("parent", "the first block is the background: it has no parent");
    } else {
      const std::string parent = b.string_or("parent", names[0]);
      const auto it = std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), parent);
      if (it == names.begin() + static_cast<std::ptrdiff_t>(i))
        b.fail("parent", fmt::format("'{}' is not a block listed before '{}'", parent, name));
      in.spec.parent = static_cast<int>(it - names.begin());
      in.spec.immersed = b.boolean_or("immersed", false);
      in.spec.cut.outer_patch = b.string_or("outer_patch", "outer");
      in.spec.cut.wall_patch =
          in.spec.immersed ? "" : b.string_or("wall_patch", m.find_patch("wall") >= 0 ? "wall" : "");
      auto require_faces = [&](const char* key, const std::string& patch) {
        const mesh::Index p = m.find_patch(patch);
        if (p < 0 || m.patches()[static_cast<std::size_t>(p)].size == 0) {
          std::string known;
          for (const auto& q : m.patches())
            if (q.size > 0) {
              if (!known.empty()) known.append(", ");
              known.append(q.name);
            }
          b.fail(key, fmt::format("block '{}' has no boundary faces in patch '{}' (patches with "
                                  "faces: {})", name, patch, known));
        }
      };
      require_faces("outer_patch", in.spec.cut.outer_patch);
      if (!in.spec.cut.wall_patch.empty()) require_faces("wall_patch", in.spec.cut.wall_patch);
      if (in.spec.immersed) {
        // A solid region cuts at its boundary and has no interface to interpolate across.
        for (const char* key : {"transition_width", "fringe_layers", "wall_patch"})
          if (b.has(key))
            b.fail(key, fmt::format("block '{}' is immersed (a solid region): it cuts its parent at "
                                    "its boundary, so '{}' does not apply", name, key));
        if (b.has("deformation"))
          b.fail("deformation", fmt::format("block '{}' is immersed: an immersed solid moves rigidly", name));
      } else {
        in.spec.cut.transition_width = b.quantity("transition_width", kLength, Bounds::non_negative());
        in.spec.fringe_layers = b.integer_or("fringe_layers", 1, 1, 4);
      }
      in.spec.cut.auxiliary_points = b.integer_or("auxiliary_points", -1, -1, 16);
      if (in.spec.cut.auxiliary_points == 1)
        b.fail("auxiliary_points", "-1 (automatic), 0 (centroids only) or 2..16 samples per face edge");
    }
    if (auto mo = b.optional_child("motion")) {
      if (i == 0 && !options.background_may_move) mo->fail("", "the background does not move");
      in.motion = parse_motion(*mo, m.dimension(), base.string());
    }
    if (auto de = b.optional_child("deformation")) {
      if (i == 0 && !options.background_may_move) de->fail("", "the background does not deform");
      in.deformation = parse_deformation(*de, m.dimension());
    }
    in.mesh = std::move(m);
    if (options.extra) options.extra(b, in);
    b.finish();
    blocks_out.push_back(std::move(in));
  }
  blocks.finish();
  return blocks_out;
}

OversetCase load_overset_case(const std::string& file,
                              const std::map<std::string, std::string>& overrides) {
  auto source = std::make_shared<config::Source>(config::Source{file, overrides});
  OversetCase oc;
  oc.file = file;
  oc.overrides = overrides;
  const YAML::Node yaml = config::load_yaml(file, overrides);
  const Node root(yaml, source, "", &oc.resolved);
  const fs::path base = fs::path(file).parent_path();
  oc.name = root.string_or("name", fs::path(file).stem().string());
  root.string_or("description", "");
  root.choice_or("kind", {"overset"}, "overset");

  if (auto a = root.optional_child("assembly")) oc.options = parse_assembly_options(*a, true);

  // Times: a single assembly at `start`, or start, start + step, ... up to end.
  oc.times = {0.0};
  if (auto t = root.optional_child("time")) {
    const double start = t->quantity_or("start", units::Dimension{"s"}, 0.0, Bounds::any());
    const double end = t->quantity_or("end", units::Dimension{"s"}, start, Bounds::any());
    const double step = t->quantity_or("step", units::Dimension{"s"}, 0.0, Bounds::non_negative());
    if (end < start) t->fail("end", "must not be before start");
    if (end > start && step <= 0.0) t->fail("step", "a positive step is needed when end > start");
    oc.times.clear();
    const double count = step > 0.0 ? std::floor((end - start) / step + 1e-9) : 0.0;
    if (count > 100000.0) t->fail("step", fmt::format("{:.3g} assemblies requested (at most 100001)", count + 1));
    const long n = static_cast<long>(count);
    for (long k = 0; k <= n; ++k) oc.times.push_back(start + static_cast<double>(k) * step);
    t->finish();
  }

  oc.blocks = load_overset_blocks(root.child("blocks"), base, {});
  root.finish();
  return oc;
}

std::unique_ptr<overset::OversetGrid> make_overset_grid(OversetCase& c) {
  std::vector<mesh::Mesh> meshes;
  std::vector<overset::BlockSpec> specs;
  for (auto& b : c.blocks) {
    meshes.push_back(std::move(b.mesh));
    specs.push_back(b.spec);
  }
  return std::make_unique<overset::OversetGrid>(std::move(meshes), std::move(specs));
}

}  // namespace flapsim::cfd
