#include "flapsim/cfd/fvm/overset_coupling.hpp"

namespace flapsim::cfd::fvm {

OversetCoupling make_overset_coupling(const overset::Assembly& a,
                                      std::span<const mesh::Index> cell_offsets) {
  OversetCoupling c;
  const mesh::Index n = cell_offsets.back();
  c.block_offsets.assign(cell_offsets.begin(), cell_offsets.end());
  c.status.assign(static_cast<std::size_t>(n), 1);
  for (std::size_t b = 0; b < a.status.size(); ++b)
    for (std::size_t i = 0; i < a.status[b].size(); ++i)
      c.status[static_cast<std::size_t>(cell_offsets[b]) + i] = static_cast<std::uint8_t>(a.status[b][i]);
  // Stencils indexed by receiver: count, then fill (CSR over all union cells).
  const overset::Stencils& s = a.stencils;
  std::vector<mesh::Index> count(static_cast<std::size_t>(n) + 1, 0);
  std::vector<mesh::Index> receiver(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    receiver[k] = cell_offsets[static_cast<std::size_t>(s.receiver_block[k])] + s.receiver_cell[k];
    count[static_cast<std::size_t>(receiver[k]) + 1] = s.offsets[k + 1] - s.offsets[k];
  }
  c.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (mesh::Index i = 0; i < n; ++i) c.offsets[i + 1] = c.offsets[i] + count[i + 1];
  c.donors.resize(static_cast<std::size_t>(c.offsets[n]));
  c.weights.resize(static_cast<std::size_t>(c.offsets[n]));
  for (std::size_t k = 0; k < s.size(); ++k) {
    const mesh::Index off = cell_offsets[static_cast<std::size_t>(s.donor_block[k])];
    mesh::Index out = c.offsets[receiver[k]];
    for (mesh::Index j = s.offsets[k]; j < s.offsets[k + 1]; ++j, ++out) {
      c.donors[out] = off + s.donor_cells[j];
      c.weights[out] = s.weights[j];
    }
  }
  return c;
}

}  // namespace flapsim::cfd::fvm
