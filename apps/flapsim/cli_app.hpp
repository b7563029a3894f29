#pragma once
// The flapsim command line, shared by its two executables.
//
// `flapsim` links the dynamics tiers only; the CFD tier's subcommands (mesh, cfd, fsi, calibrate)
// live in `flapsim-cfd`, beside it, which `flapsim` executes in its own place when one of them is
// asked for. The reason is start-up: the CFD tier's libraries (gmsh with OpenCASCADE and FLTK,
// hypre with MPI, CGNS/HDF5: ~150 shared objects) cost the dynamic loader ~0.19 s before main,
// which every wing run, vehicle flight and sweep point would otherwise pay (docs/design.md).

#include <CLI/CLI.hpp>
#include <string_view>

namespace flapsim::cli {

/// One subcommand of the CFD tier: its name and the one-line description `--help` shows.
struct CfdTierCommand {
  std::string_view name;
  std::string_view description;
};

/// The CFD tier's subcommands, in the order `--help` lists them.
inline constexpr CfdTierCommand kCfdTierCommands[] = {
    {"mesh", "Mesh files and overset grid assembly (CFD tier)"},
    {"cfd", "Incompressible Navier-Stokes on a block (steady or unsteady)"},
    {"fsi", "A wing section or 3D wing pitching passively in the flow solver (coupled FSI)"},
    {"calibrate", "Fit the QS coefficients to force histories (CFD runs, wing runs, measured CSV)"},
};

/// The description of the CFD-tier subcommand `name` (which must be one of them).
std::string cfd_tier_description(std::string_view name);

/// Registers the CFD tier's subcommands in-process (cfd_tier_commands.cpp, linked by flapsim-cfd).
void register_cfd_tier(CLI::App& app);

/// What the executable linked with MPI (flapsim-cfd) tells the command line about the ranks of
/// a parallel run (`mpirun -np N flapsim cfd ...`).
struct ParallelRun {
  int (*ranks)();
  int (*rank)();
  /// After an error: true when every rank raised one (an error of the case or of the run, which
  /// all ranks compute alike), false when this rank failed alone, the others waiting in a
  /// collective call that will not finish.
  bool (*all_failed)();
  /// Ends the whole job with the status (MPI_Abort); does not return.
  void (*abort)(int status);
};

/// The subcommands that run on several ranks.
inline constexpr std::string_view kParallelCommands[] = {"cfd"};

/// Parses the command line and runs the chosen subcommand; returns the process's exit status.
/// `register_linked_cfd_tier` is register_cfd_tier where the CFD tier is linked in, or null where
/// its subcommands are handed to flapsim-cfd beside this executable. `parallel` (flapsim-cfd):
/// on several ranks only rank 0 prints an error, every rank returns its status when all failed
/// alike, and a rank that failed alone prints its error with its rank and aborts the job (no
/// rank is left waiting); a subcommand other than kParallelCommands is refused on several ranks.
int run_app(int argc, char** argv, void (*register_linked_cfd_tier)(CLI::App&),
            const ParallelRun* parallel = nullptr);

}  // namespace flapsim::cli
