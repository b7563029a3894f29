#include "flapsim/cfd/io/assembly_run.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "flapsim/cfd/io/vtu.hpp"
#include "flapsim/core/error.hpp"
#include "flapsim/io/csv_recorder.hpp"
#include "flapsim/io/run_directory.hpp"

namespace flapsim::cfd::io {

namespace fs = std::filesystem;

namespace {

std::vector<CellField> status_fields(const overset::Assembly& a, int b, int n_cells) {
  CellField status{"status", 1, {}}, donor{"donor_block", 1, {}}, orphan{"orphan", 1, {}};
  status.values.reserve(static_cast<std::size_t>(n_cells));
  donor.values.reserve(static_cast<std::size_t>(n_cells));
  for (int c = 0; c < n_cells; ++c) {
    status.values.push_back(static_cast<double>(a.status[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)]));
    donor.values.push_back(a.donor_block[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)]);
  }
  orphan.values.assign(static_cast<std::size_t>(n_cells), 0.0);
  for (const auto& o : a.orphans)
    if (o.block == b) orphan.values[static_cast<std::size_t>(o.cell)] = 1.0;
  return {std::move(status), std::move(donor), std::move(orphan)};
}

nlohmann::json assembly_json(const overset::OversetGrid& grid, const overset::Assembly& a, double t) {
  nlohmann::json j;
  j["t[s]"] = t;
  for (int b = 0; b < grid.n_blocks(); ++b) {
    const auto& n = a.counts[static_cast<std::size_t>(b)];
    j["blocks"][grid.mesh(b).name()] = {{"hidden", n.hidden}, {"active", n.active}, {"fringe", n.fringe}};
  }
  j["orphans"] = a.orphans.size();
  j["chained_donors"] = a.chained_donors;
  j["linear_fallbacks"] = a.linear_fallbacks;
  j["cut_points"] = a.cut_points;
  j["walks"] = a.search.walks;
  j["walk_steps"] = a.search.steps;
  j["tree_queries"] = a.search.tree_queries;
  j["time_cut[s]"] = a.timings.cut;
  j["time_fringe[s]"] = a.timings.fringe;
  j["time_donors[s]"] = a.timings.donors;
  j["time_total[s]"] = a.timings.total;
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < a.orphans.size() && k < 100; ++k) {
    const auto& o = a.orphans[k];
    list.push_back({{"block", grid.mesh(o.block).name()},
                    {"cell", o.cell},
                    {"location[m]", {o.location.x(), o.location.y(), o.location.z()}},
                    {"reason", o.reason}});
  }
  j["orphan_list"] = list;
  return j;
}

}  // namespace

nlohmann::json run_overset_case(OversetCase& c, const std::string& dir,
                                const std::function<void(double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  flapsim::io::prepare_run_directory(dir, c.file);
  std::vector<std::string> block_names, sources;
  for (const auto& b : c.blocks) {
    block_names.push_back(b.name);
    sources.push_back(b.source);
  }
  std::vector<BlockMotion> motions;
  std::vector<mesh::Deformation> deformations;
  for (const auto& b : c.blocks) {
    motions.push_back(b.motion);
    deformations.push_back(b.deformation);
  }
  auto grid = make_overset_grid(c);

  nlohmann::json results;
  long total_cells = 0;
  for (int b = 0; b < grid->n_blocks(); ++b) total_cells += grid->mesh(b).n_cells();
  for (int b = 0; b < grid->n_blocks(); ++b) {
    const auto& m = grid->mesh(b);
    results["blocks"][m.name()] = {{"source", sources[static_cast<std::size_t>(b)]},
                                   {"dimension", m.dimension()},
                                   {"cells", m.n_cells()},
                                   {"faces", m.n_faces()},
                                   {"points", m.n_points()},
                                   {"volume[m^3]", m.total_volume()}};
  }
  results["assemblies"] = nlohmann::json::array();
  auto summary = [&](const std::string& status, const std::string& message) {
    nlohmann::json s = flapsim::io::summary_head("overset", status, message, c.file, c.overrides,
                                                 c.resolved.values, c.name, c.resolved.units, elapsed());
    s["results"] = results;
    flapsim::io::write_summary(dir, s);
  };

  std::vector<std::string> columns{"t[s]"};
  for (const auto& n : block_names)
    for (const char* s : {"hidden", "active", "fringe"}) columns.push_back(fmt::format("{}_{}[cells]", s, n));
  for (const char* s : {"orphans[cells]", "cut_time[s]", "fringe_time[s]", "donor_time[s]", "assembly_time[s]"})
    columns.emplace_back(s);
  flapsim::io::CsvRecorder csv((fs::path(dir) / "assembly.csv").string(), columns);
  std::vector<PvdWriter> series;
  for (const auto& n : block_names) series.emplace_back(fs::path(dir) / (n + ".pvd"));

  overset::Assembly a;
  overset::AssemblyOptions options = c.options;
  options.allow_orphans = true;  // written first, refused after (the fields show where they are)
  for (std::size_t k = 0; k < c.times.size(); ++k) {
    const double t = c.times[k];
    try {
      for (int b = 1; b < grid->n_blocks(); ++b)
        if (const auto& deformation = deformations[static_cast<std::size_t>(b)])
          grid->deform(b, mesh::moved_points(grid->reference_points(b),
                                             motions[static_cast<std::size_t>(b)].pose(t), deformation, t));
        else if (!motions[static_cast<std::size_t>(b)].is_static() || k == 0)
          grid->set_pose(b, motions[static_cast<std::size_t>(b)].pose(t));
      grid->assemble(options, a);
    } catch (const Error& e) {
      csv.flush();
      const std::string msg = fmt::format("assembly at t = {:g} s: {}", t, e.what());
      summary("failed", msg);
      throw MeshError(msg);
    }
    for (int b = 0; b < grid->n_blocks(); ++b) {
      const auto& m = grid->mesh(b);
      const std::string file = fmt::format("{}_{:05d}.vtu", block_names[static_cast<std::size_t>(b)], k);
      write_vtu(fs::path(dir) / file, m, status_fields(a, b, m.n_cells()));
      series[static_cast<std::size_t>(b)].add(t, file);
    }
    std::vector<double> row{t};
    for (const auto& n : a.counts) {
      row.push_back(n.hidden);
      row.push_back(n.active);
      row.push_back(n.fringe);
    }
    row.insert(row.end(), {static_cast<double>(a.orphans.size()), a.timings.cut, a.timings.fringe,
                           a.timings.donors, a.timings.total});
    csv.write(row);
    csv.flush();
    results["assemblies"].push_back(assembly_json(*grid, a, t));
    results["memory_bytes_per_cell"] =
        static_cast<double>(grid->memory_bytes() + a.memory_bytes()) / static_cast<double>(total_cells);
    if (!a.orphans.empty() && !c.options.allow_orphans) {
      const auto& o = a.orphans.front();
      const std::string msg = fmt::format(
          "assembly at t = {:g} s: {} orphan cell(s) without a valid donor; first: cell {} of "
          "block '{}' at ({:.6g}, {:.6g}, {:.6g}): {} (the .vtu field 'orphan' marks them; set "
          "assembly.allow_orphans: true to accept)",
          t, a.orphans.size(), o.cell, grid->mesh(o.block).name(), o.location.x(), o.location.y(),
          o.location.z(), o.reason);
      summary("failed", msg);
      throw MeshError(msg);
    }
    if (progress) progress(t);
  }
  summary("ok", "");
  return results;
}

}  // namespace flapsim::cfd::io
