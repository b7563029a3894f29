// `flapsim mesh info FILE`, `flapsim mesh convert IN OUT`, `flapsim mesh assemble CASE.yaml`:
// mesh files and overset grid assembly (the CFD tier's foundation, issue 4).

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli_app.hpp"
#include "cli_common.hpp"
#include "flapsim/cfd/io/assembly_run.hpp"
#include "flapsim/cfd/io/mesh_file.hpp"
#include "flapsim/cfd/mesh/renumbering.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cli {

namespace {

using cfd::mesh::Index;
using cfd::mesh::Mesh;

void print_info(const Mesh& m, std::ostream& out) {
  std::map<std::string, Index> by_type;
  double v_min = INFINITY, v_max = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    ++by_type[std::string(cfd::mesh::cell_type_name(m.cell_type(c)))];
    v_min = std::min(v_min, m.cell_volume(c));
    v_max = std::max(v_max, m.cell_volume(c));
  }
  cfd::mesh::Vec3 lo = cfd::mesh::Vec3::Constant(INFINITY), hi = -lo;
  for (const auto& x : m.points()) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const char* vol = m.dimension() == 3 ? "m^3" : "m^2";
  out << fmt::format("block '{}': {}D, {} points, {} cells, {} faces ({} interior)\n", m.name(),
                     m.dimension(), m.n_points(), m.n_cells(), m.n_faces(), m.n_internal_faces());
  for (const auto& [type, n] : by_type) out << fmt::format("  {:<11} {:>10}\n", type, n);
  out << fmt::format("  volume {:.6g} {} (cells {:.3g} .. {:.3g})\n", m.total_volume(), vol, v_min, v_max);
  out << fmt::format("  bounds [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m\n", lo.x(),
                     hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
  out << fmt::format("  matrix half-bandwidth {}, memory {:.0f} bytes/cell\n",
                     cfd::mesh::matrix_bandwidth(m),
                     static_cast<double>(m.memory_bytes()) / std::max<Index>(1, m.n_cells()));
  out << "  patches:\n";
  for (const auto& p : m.patches()) out << fmt::format("    {:<20} {:>10} faces\n", p.name, p.size);
}

}  // namespace

void register_mesh(CLI::App& app) {
  auto* cmd = app.add_subcommand("mesh", cfd_tier_description("mesh"));
  cmd->require_subcommand(1);

  auto* info = cmd->add_subcommand("info", "Blocks, cell types, patches and geometry of a mesh file");
  auto info_file = std::make_shared<std::string>();
  info->add_option("FILE", *info_file, "Mesh file: " + cfd::io::readable_mesh_extensions())->required();
  auto info_quiet = std::make_shared<bool>(false);
  info->add_flag("--quiet,-q", *info_quiet, "Accepted for uniformity (info only prints its report)");
  info->callback([info_file, info_quiet] {
    const auto meshes = cfd::io::read_mesh_file(*info_file);
    std::cout << fmt::format("{}: {} block(s)\n", *info_file, meshes.size());
    for (const auto& m : meshes) print_info(m, std::cout);
  });

  struct ConvertOpts {
    std::string in, out;
    bool renumber = false;
    bool quiet = false;
  };
  auto conv = std::make_shared<ConvertOpts>();
  auto* convert = cmd->add_subcommand("convert", "Convert a mesh file (format from the extensions)");
  convert->add_option("IN", conv->in, "Input mesh file")->required();
  convert->add_option("OUT", conv->out, "Output file: .vtu, .vtk, .cgns, .dat/.tec (Tecplot), .msh")->required();
  convert->add_flag("--renumber", conv->renumber,
                    "Breadth-first renumbering from the cell nearest the centre (Table 4.1)");
  convert->add_flag("--quiet,-q", conv->quiet, "No progress output");
  convert->callback([conv] {
    auto meshes = cfd::io::read_mesh_file(conv->in);
    std::vector<const Mesh*> blocks;
    for (auto& m : meshes) {
      if (conv->renumber) {
        const Index before = cfd::mesh::matrix_bandwidth(m);
        cfd::mesh::Vec3 centre = cfd::mesh::Vec3::Zero();
        for (const auto& x : m.points()) centre += x;
        centre /= static_cast<double>(m.n_points());
        m.renumber_cells(cfd::mesh::breadth_first_order(m, cfd::mesh::nearest_cell(m, centre)));
        if (!conv->quiet)
          spdlog::info("block '{}': half-bandwidth {} -> {} after renumbering", m.name(), before,
                       cfd::mesh::matrix_bandwidth(m));
      }
      blocks.push_back(&m);
    }
    const auto written = cfd::io::write_mesh_file(conv->out, blocks);
    if (!conv->quiet)
      for (const auto& f : written) spdlog::info("wrote {}", f.string());
  });

  struct AssembleOpts {
    std::string case_file;
    std::vector<double> times;
    CommonOptions common;
  };
  auto as = std::make_shared<AssembleOpts>();
  auto* assemble = cmd->add_subcommand("assemble", "Overset assembly of a case: cell status, donors, diagnostics");
  assemble->add_option("CASE", as->case_file, "Overset case file (YAML)")->required();
  assemble->add_option("--time,-t", as->times, "Assemble at these times [s] instead of the case's");
  as->common.add_to(*assemble, "Run directory (default: runs/<case name>)");
  assemble->callback([as] {
    cfd::OversetCase c = cfd::load_overset_case(as->case_file, as->common.overrides());
    if (!as->times.empty()) {
      for (double t : as->times)
        if (!std::isfinite(t)) throw ConfigError(fmt::format("--time {}: not a finite time", t));
      c.times = as->times;
    }
    const std::string dir = as->common.out.empty() ? "runs/" + c.name : as->common.out;
    Progress progress(c.times.back(), as->common.quiet || c.times.size() < 2, "assemble " + c.name);
    const auto r = cfd::io::run_overset_case(c, dir, [&](double t) { progress(t); });
    progress.done();
    if (!as->common.quiet) {
      const auto& last = r["assemblies"].back();
      for (const auto& [name, n] : last["blocks"].items())
        spdlog::info("{}: {} hidden, {} active, {} fringe", name, n["hidden"].get<long>(),
                     n["active"].get<long>(), n["fringe"].get<long>());
      spdlog::info("{} orphans; last assembly {:.3g} ms (cut {:.3g}, fringe {:.3g}, donors and stencils {:.3g}); "
                   "{:.0f} bytes/cell", last["orphans"].get<long>(), 1e3 * last["time_total[s]"].get<double>(),
                   1e3 * last["time_cut[s]"].get<double>(), 1e3 * last["time_fringe[s]"].get<double>(),
                   1e3 * last["time_donors[s]"].get<double>(), r["memory_bytes_per_cell"].get<double>());
      spdlog::info("wrote {}/<block>.pvd, assembly.csv, summary.json", dir);
    }
  });
}

}  // namespace flapsim::cli
