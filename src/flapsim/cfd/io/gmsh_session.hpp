#pragma once
/// @file
/// Exclusive, error-translating access to the gmsh library. gmsh keeps one process-global model
/// and option set and is not thread-safe, so every use (reading, writing, generating) goes
/// through a GmshSession: it serialises users on a static mutex, initialises gmsh once (quiet,
/// without the user's ~/.gmshrc, so runs are reproducible), starts each use from an empty model
/// with default options, and turns gmsh's errors into flapsim::IoError.
///
/// How gmsh 4.8 reports errors (found by experiment, see tests/cfd/io/test_gmsh.cpp): API calls
/// throw a std::string holding the message (gmsh::initialize sets General.AbortOnError = 2);
/// gmsh::logger::getLastError returns the same text. gmsh::open ignores a missing file silently
/// while gmsh::merge throws, and a truncated .msh file often loads without error as an empty or
/// partial model, so readers must check what they got.

#include <exception>
#include <mutex>
#include <string>
#include <utility>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {

class GmshSession {
 public:
  /// Locks gmsh for this thread and clears its model and options. `context` names what is being
  /// done ("reading 'a.msh'") and prefixes every error message. Sessions do not nest: opening a
  /// second one on the same thread throws std::logic_error instead of deadlocking.
  explicit GmshSession(std::string context);
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  /// Runs `f` (gmsh calls) and rethrows anything gmsh throws as IoError "<context>: <message>".
  template <class F>
  decltype(auto) call(F&& f) const {
    try {
      return std::forward<F>(f)();
    } catch (const flapsim::Error&) {
      throw;  // already ours (a check inside f)
    } catch (const std::string& message) {
      fail(message);
    } catch (const std::exception& e) {
      fail(e.what());
    } catch (int code) {
      fail(last_error_or("gmsh error code " + std::to_string(code)));
    } catch (...) {
      fail(last_error_or("unknown gmsh error"));
    }
  }

  /// Throws IoError "<context>: <reason>".
  [[noreturn]] void fail(const std::string& reason) const;

  const std::string& context() const { return context_; }

 private:
  /// gmsh's last error message, or `fallback` when it has none.
  static std::string last_error_or(const std::string& fallback);

  std::string context_;
  std::unique_lock<std::mutex> lock_;
};

}  // namespace flapsim::cfd::io
