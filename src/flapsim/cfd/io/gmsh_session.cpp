#include "flapsim/cfd/io/gmsh_session.hpp"

#include <gmsh.h>

#include <stdexcept>
#include <vector>

namespace flapsim::cfd::io {
namespace {

std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

// Set while this thread holds a session: a nested session would deadlock on the mutex.
thread_local bool this_thread_in_session = false;

// gmsh 4.8 has no option::restoreDefaults, and options outlive gmsh::clear. The options that
// flapsim's readers, writers and generators set are therefore saved after initialisation and put
// back at the start of every session, so one use cannot change the next one's mesh or file.
constexpr const char* touched_options[] = {
    "Mesh.MshFileVersion", "Mesh.Binary", "Mesh.SaveAll", "Mesh.Algorithm", "Mesh.Algorithm3D",
    "Mesh.RecombineAll", "Mesh.RecombinationAlgorithm", "Mesh.MeshSizeMin", "Mesh.MeshSizeMax",
    "Mesh.MeshSizeFactor", "Mesh.MeshSizeExtendFromBoundary", "Mesh.MeshSizeFromPoints",
    "Mesh.MeshSizeFromCurvature", "Mesh.ElementOrder", "Mesh.Optimize", "General.NumThreads",
};

std::vector<double>& saved_option_values() {
  static std::vector<double> values;
  return values;
}

void apply_session_options() {
  gmsh::option::setNumber("General.Terminal", 0);   // never print
  gmsh::option::setNumber("General.Verbosity", 1);  // errors only (kept for getLastError)
  // 2 = throw std::string on error (gmsh::initialize's setting, restated: never exit or carry on)
  gmsh::option::setNumber("General.AbortOnError", 2);
  const auto& values = saved_option_values();
  for (std::size_t i = 0; i < values.size(); ++i)
    gmsh::option::setNumber(touched_options[i], values[i]);
}

}  // namespace

GmshSession::GmshSession(std::string context) : context_(std::move(context)) {
  if (this_thread_in_session) throw std::logic_error("nested GmshSession (" + context_ + ")");
  lock_ = std::unique_lock<std::mutex>(gmsh_mutex());
  this_thread_in_session = true;
  try {
    static bool initialized = false;
    if (!initialized) {
      // No argv, no configuration files: the user's gmshrc must not change our meshes.
      call([] {
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", 0);
        auto& values = saved_option_values();
        values.clear();
        for (const char* option : touched_options) {
          double value = 0.0;
          gmsh::option::getNumber(option, value);
          values.push_back(value);
        }
      });
      initialized = true;
    }
    call([] {
      apply_session_options();
      gmsh::clear();
    });
  } catch (...) {
    this_thread_in_session = false;
    throw;
  }
}

GmshSession::~GmshSession() {
  // Free the model now rather than at the next use (large meshes), and never throw here.
  try {
    gmsh::clear();
  } catch (...) {
  }
  this_thread_in_session = false;
}

void GmshSession::fail(const std::string& reason) const { throw IoError(context_ + ": " + reason); }

std::string GmshSession::last_error_or(const std::string& fallback) {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error.empty() ? fallback : error;
}

}  // namespace flapsim::cfd::io
