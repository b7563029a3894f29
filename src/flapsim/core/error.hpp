#pragma once
/// @file
/// Project exception types. The library throws these at its boundaries (parsing, I/O, bad
/// parameters); the CLI turns them into a one-line message and a non-zero exit.

#include <stdexcept>
#include <string>

namespace flapsim {

/// Base of every error flapsim reports to a user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Malformed, unknown, missing or non-physical input. The message names the file, line and key.
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// A file that cannot be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// A simulation that left its domain of validity (non-finite state, step size collapse).
class SimulationError : public Error {
 public:
  using Error::Error;
};

/// A mesh that cannot be used: bad connectivity, degenerate cells, failed overset assembly.
class MeshError : public Error {
 public:
  using Error::Error;
};

/// A run stopped by SIGINT or SIGTERM at a safe point, its results and a restart file written.
class InterruptedError : public Error {
 public:
  using Error::Error;
};

}  // namespace flapsim
