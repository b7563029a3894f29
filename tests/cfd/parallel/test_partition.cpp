// The METIS partitions of parallel runs (parallel/partition.hpp), on one rank: balance, cut,
// determinism, the overset stencils kept with their receivers, the refusals.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "flapsim/cfd/flow_case.hpp"
#include "flapsim/cfd/flow_simulation.hpp"
#include "flapsim/cfd/generate/box.hpp"
#include "flapsim/cfd/mesh/mesh.hpp"
#include "flapsim/cfd/parallel/partition.hpp"
#include "flapsim/cfd/parallel/row_distribution.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::parallel {
namespace {

using mesh::Index;

mesh::Mesh square(int n) { return mesh::Mesh::from_elements(generate::box_2d(0, 0, 1, 1, n, n)); }

FlowCase coarse_moving_cylinder() {
  return load_flow_case(std::string(FLAPSIM_SOURCE_DIR) + "/cases/cfd/moving_cylinder.yaml",
                        {{"blocks.background.generate.cells", "[48, 24]"},
                         {"blocks.cylinder.generate.n_around", "32"},
                         {"blocks.cylinder.generate.n_radial", "8"},
                         {"blocks.cylinder.generate.growth", "1.2"},
                         {"blocks.cylinder.transition_width", "0.1 m"}});
}

TEST(Partition, TwoPartsOfASquareAreBalancedAndCutAlongAboutOneSide) {
  const mesh::Mesh m = square(32);
  const auto work = cell_work(m, nullptr);
  const CellPartition p = partition_cells(m, nullptr, work, 2);
  const PartitionQuality q = partition_quality(m, nullptr, work, p);
  ASSERT_EQ(q.cells.size(), 2u);
  EXPECT_GT(q.cells[0], 0);
  EXPECT_GT(q.cells[1], 0);
  EXPECT_LT(q.work_imbalance, 1.04);  // METIS's default tolerance is 3 %
  // The best cut of a 32 x 32 square is one line of 32 faces; METIS's k-way stays near it.
  EXPECT_GE(q.cut_faces, 32);
  EXPECT_LE(q.cut_faces, 48);
  // Each side's halo is the other side's cells along the cut.
  EXPECT_GE(q.halo_cells[0], 32);
  EXPECT_LE(q.halo_cells[0], q.cut_faces);
  EXPECT_NEAR(q.halo_share, static_cast<double>(q.halo_cells[0] + q.halo_cells[1]) / (32.0 * 32.0), 1e-15);
}

TEST(Partition, IsTheSameOnEveryCallSoEveryRankComputesTheSamePartition) {
  const mesh::Mesh m = square(40);
  const auto work = cell_work(m, nullptr);
  EXPECT_EQ(partition_cells(m, nullptr, work, 4).part, partition_cells(m, nullptr, work, 4).part);
}

TEST(Partition, OnePartNeedsNoMetisAndMorePartsThanCellsAreRefused) {
  const mesh::Mesh m = square(2);
  const auto work = cell_work(m, nullptr);
  EXPECT_EQ(partition_cells(m, nullptr, work, 1).part, std::vector<int>(4, 0));
  EXPECT_THROW(partition_cells(m, nullptr, work, 5), ConfigError);
  EXPECT_THROW(partition_cells(m, nullptr, work, 0), ConfigError);
}

TEST(Partition, OversetStencilsAreEdgesSoMostReceiversShareTheRankOfTheirDonors) {
  FlowSimulation sim(coarse_moving_cylinder());
  const auto& coupling = sim.solver().overset();
  const mesh::Mesh& m = sim.mesh();
  const auto work = cell_work(m, &coupling);
  // Hidden cells weigh 1, computed cells 1 + their faces.
  long hidden = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    if (coupling.hidden(c)) {
      ++hidden;
      EXPECT_EQ(work[static_cast<std::size_t>(c)], 1);
    } else {
      EXPECT_EQ(work[static_cast<std::size_t>(c)], 1 + static_cast<int>(m.cell_faces(c).size()));
    }
  }
  ASSERT_GT(hidden, 0);
  const auto share_with_donors = [&](const CellPartition& p) {
    long fringe = 0, together = 0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      if (!coupling.fringe(c)) continue;
      ++fringe;
      bool all = true;
      for (Index k = coupling.offsets[c]; k < coupling.offsets[c + 1]; ++k)
        all = all && p.part[static_cast<std::size_t>(coupling.donors[k])] == p.part[static_cast<std::size_t>(c)];
      together += all;
    }
    return static_cast<double>(together) / static_cast<double>(fringe);
  };
  const double with_stencils = share_with_donors(partition_cells(m, &coupling, work, 2));
  const double faces_only = share_with_donors(partition_cells(m, nullptr, work, 2));
  EXPECT_GT(with_stencils, 0.9);
  EXPECT_GE(with_stencils, faces_only);
  const PartitionQuality q = partition_quality(m, &coupling, work, partition_cells(m, &coupling, work, 2));
  EXPECT_LT(q.work_imbalance, 1.04);
}

TEST(RowDistribution, NumbersEachRanksCellsContiguouslyInCellOrder) {
  const std::vector<int> part = {1, 0, 1, 1, 0};
  const RowDistribution d(part, 2, 1);
  EXPECT_EQ(d.counts(), (std::vector<int>{2, 3}));
  EXPECT_EQ(d.row_start(), (std::vector<int>{0, 2, 5}));
  EXPECT_EQ(d.global_of_cell(), (std::vector<int>{2, 0, 3, 4, 1}));
  const auto owned = d.owned_cells();
  EXPECT_EQ(std::vector<int>(owned.begin(), owned.end()), (std::vector<int>{0, 2, 3}));
  EXPECT_THROW(RowDistribution(std::vector<int>{0, 0, 0}, 2, 0), Error);  // rank 1 would own nothing
  EXPECT_THROW(RowDistribution(std::vector<int>{0, 2}, 2, 0), Error);
}

}  // namespace
}  // namespace flapsim::cfd::parallel
