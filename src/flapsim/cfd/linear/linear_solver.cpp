#include "flapsim/cfd/linear/linear_solver.hpp"

#include <cmath>

#include <fmt/format.h>

#include "flapsim/cfd/linear/hypre_amg.hpp"
#include "flapsim/cfd/linear/krylov.hpp"
#include "flapsim/core/error.hpp"

namespace flapsim::cfd::linear {

std::unique_ptr<LinearSolver> make_linear_solver(const LinearSolverSettings& settings) {
  if (!(settings.relative_tolerance >= 0.0) || !(settings.absolute_tolerance >= 0.0) ||
      !std::isfinite(settings.relative_tolerance) || !std::isfinite(settings.absolute_tolerance))
    throw ConfigError(
        fmt::format("linear solver: tolerances must be finite and >= 0 (relative "
                    "{}, absolute {})",
                    settings.relative_tolerance, settings.absolute_tolerance));
  if (settings.max_iterations < 0)
    throw ConfigError(
        fmt::format("linear solver: max_iterations {} is negative", settings.max_iterations));
  if (settings.setup_reuse < 1)
    throw ConfigError(fmt::format("linear solver: setup_reuse {} (at least 1)", settings.setup_reuse));
  if (settings.setup_reuse > 1 && settings.preconditioner != Preconditioner::amg)
    throw ConfigError(fmt::format("linear solver: setup_reuse {} needs bicgstab or gmres with the amg "
                                  "preconditioner (method {}, preconditioner {})", settings.setup_reuse,
                                  to_string(settings.method), to_string(settings.preconditioner)));
  if (settings.method == Method::amg || settings.preconditioner == Preconditioner::amg)
    return std::make_unique<HypreSolver>(settings);
  return std::make_unique<KrylovSolver>(settings);
}

Method parse_method(std::string_view text, std::string_view where) {
  if (text == "bicgstab") return Method::bicgstab;
  if (text == "gmres") return Method::gmres;
  if (text == "amg") return Method::amg;
  throw ConfigError(
      fmt::format("{}: unknown linear solver '{}' (bicgstab, gmres or amg)", where, text));
}

Preconditioner parse_preconditioner(std::string_view text, std::string_view where) {
  if (text == "none") return Preconditioner::none;
  if (text == "jacobi") return Preconditioner::jacobi;
  if (text == "ilu0") return Preconditioner::ilu0;
  if (text == "amg") return Preconditioner::amg;
  throw ConfigError(
      fmt::format("{}: unknown preconditioner '{}' (none, jacobi, ilu0 or amg)", where, text));
}

std::string_view to_string(Method method) {
  switch (method) {
    case Method::bicgstab:
      return "bicgstab";
    case Method::gmres:
      return "gmres";
    case Method::amg:
      return "amg";
  }
  return "?";
}

std::string_view to_string(Preconditioner preconditioner) {
  switch (preconditioner) {
    case Preconditioner::none:
      return "none";
    case Preconditioner::jacobi:
      return "jacobi";
    case Preconditioner::ilu0:
      return "ilu0";
    case Preconditioner::amg:
      return "amg";
  }
  return "?";
}

}  // namespace flapsim::cfd::linear
