#include "flapsim/cfd/parallel/partition.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>
#include <metis.h>

#include "flapsim/core/error.hpp"

// Debian's METIS 5.1 has 32-bit idx_t: the graph arrays are ints.
static_assert(sizeof(idx_t) == sizeof(int));

namespace flapsim::cfd::parallel {

using mesh::Index;

namespace {

// The cell graph in CSR form (METIS's xadj/adjncy): face neighbours, and fringe cells to their
// donors both ways, without duplicates.
struct CellGraph {
  std::vector<idx_t> start, adjacent;
};

CellGraph cell_graph(const mesh::Mesh& m, const fvm::OversetCoupling* coupling) {
  const Index nc = m.n_cells();
  std::vector<std::vector<idx_t>> lists(static_cast<std::size_t>(nc));
  for (Index f = 0; f < m.n_internal_faces(); ++f) {
    const Index p = m.face_owner(f), n = m.face_neighbour(f);
    lists[static_cast<std::size_t>(p)].push_back(n);
    lists[static_cast<std::size_t>(n)].push_back(p);
  }
  if (coupling != nullptr && !coupling->empty())
    for (Index c = 0; c < nc; ++c) {
      if (!coupling->fringe(c)) continue;
      for (Index k = coupling->offsets[c]; k < coupling->offsets[c + 1]; ++k) {
        const Index d = coupling->donors[k];
        if (d == c) continue;
        lists[static_cast<std::size_t>(c)].push_back(d);
        lists[static_cast<std::size_t>(d)].push_back(c);
      }
    }
  CellGraph g;
  g.start.assign(static_cast<std::size_t>(nc) + 1, 0);
  for (Index c = 0; c < nc; ++c) {
    auto& l = lists[static_cast<std::size_t>(c)];
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
    g.start[static_cast<std::size_t>(c) + 1] = g.start[static_cast<std::size_t>(c)] + static_cast<idx_t>(l.size());
  }
  g.adjacent.reserve(static_cast<std::size_t>(g.start.back()));
  for (const auto& l : lists) g.adjacent.insert(g.adjacent.end(), l.begin(), l.end());
  return g;
}

}  // namespace

std::vector<int> cell_work(const mesh::Mesh& m, const fvm::OversetCoupling* coupling) {
  std::vector<int> work(static_cast<std::size_t>(m.n_cells()), 1);
  for (Index c = 0; c < m.n_cells(); ++c) {
    if (coupling != nullptr && !coupling->empty() && coupling->hidden(c)) continue;
    work[static_cast<std::size_t>(c)] = 1 + static_cast<int>(m.cell_faces(c).size());
  }
  return work;
}

CellPartition partition_cells(const mesh::Mesh& m, const fvm::OversetCoupling* coupling,
                              std::span<const int> work, int parts) {
  const Index nc = m.n_cells();
  if (parts < 1) throw ConfigError(fmt::format("{} parts: a partition needs at least one", parts));
  if (parts > nc) throw ConfigError(fmt::format("{} ranks for {} cells: at most one rank per cell", parts, nc));
  if (static_cast<Index>(work.size()) != nc)
    throw Error(fmt::format("partition: {} weights for {} cells", work.size(), nc));
  CellPartition result{parts, std::vector<int>(static_cast<std::size_t>(nc), 0)};
  if (parts == 1) return result;
  CellGraph g = cell_graph(m, coupling);
  std::vector<idx_t> weights(work.begin(), work.end());
  idx_t n = nc, constraints = 1, n_parts = parts, cut = 0;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  options[METIS_OPTION_SEED] = 1;  // deterministic: every rank computes the same partition
  const int status = METIS_PartGraphKway(&n, &constraints, g.start.data(), g.adjacent.data(), weights.data(),
                                         nullptr, nullptr, &n_parts, nullptr, nullptr, options, &cut,
                                         result.part.data());
  if (status != METIS_OK) throw Error(fmt::format("METIS_PartGraphKway failed (status {}) for {} parts", status, parts));
  return result;
}

PartitionQuality partition_quality(const mesh::Mesh& m, const fvm::OversetCoupling* coupling,
                                   std::span<const int> work, const CellPartition& partition) {
  const auto parts = static_cast<std::size_t>(partition.parts);
  PartitionQuality q;
  q.cells.assign(parts, 0);
  q.work.assign(parts, 0);
  q.halo_cells.assign(parts, 0);
  const CellGraph g = cell_graph(m, coupling);
  const Index nc = m.n_cells();
  // Cell d is in the halo of every other part that one of its graph neighbours belongs to.
  std::vector<int> reaching;
  for (Index c = 0; c < nc; ++c) {
    const auto own = partition.part[static_cast<std::size_t>(c)];
    ++q.cells[static_cast<std::size_t>(own)];
    q.work[static_cast<std::size_t>(own)] += work[static_cast<std::size_t>(c)];
    reaching.clear();
    for (idx_t k = g.start[static_cast<std::size_t>(c)]; k < g.start[static_cast<std::size_t>(c) + 1]; ++k) {
      const int r = partition.part[static_cast<std::size_t>(g.adjacent[static_cast<std::size_t>(k)])];
      if (r != own && std::find(reaching.begin(), reaching.end(), r) == reaching.end()) reaching.push_back(r);
    }
    for (int r : reaching) ++q.halo_cells[static_cast<std::size_t>(r)];
  }
  for (Index f = 0; f < m.n_internal_faces(); ++f)
    if (partition.part[static_cast<std::size_t>(m.face_owner(f))] != partition.part[static_cast<std::size_t>(m.face_neighbour(f))])
      ++q.cut_faces;
  const double mean = static_cast<double>(std::accumulate(q.work.begin(), q.work.end(), 0L)) / static_cast<double>(parts);
  q.work_imbalance = mean > 0.0 ? static_cast<double>(*std::max_element(q.work.begin(), q.work.end())) / mean : 1.0;
  q.halo_share = static_cast<double>(std::accumulate(q.halo_cells.begin(), q.halo_cells.end(), 0L)) /
                 static_cast<double>(nc);
  return q;
}

}  // namespace flapsim::cfd::parallel
