#pragma once
// The one place that talks to Gmsh's global state (STYLE 14). Gmsh keeps a single process-wide
// model and option table and is not thread-safe, so every use goes through a GmshSession: it holds
// a process-wide mutex for its lifetime, initialises Gmsh once (terminal output off, no user
// config files) and starts from an empty model. Nothing Gmsh-specific leaks into the returned
// meshes: they are the plain arrays of core/mesh.hpp.
#include "core/mesh.hpp"

#include <mutex>
#include <string>

namespace si::meshing {

class GmshSession {
public:
  /// Blocks until no other session is alive, then clears the model and names it `model_name`.
  explicit GmshSession(const std::string& model_name);
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  /// Mesh the current model up to dimension `dim`; Gmsh errors become std::runtime_error.
  void generate(int dim);

  /// Convert the current model's mesh of dimension 2 (quads only) into a ShellMesh. Every physical
  /// group (any dimension) becomes a node set under its physical name.
  ShellMesh to_shell_mesh() const;
  /// Convert the current model's linear tetrahedra into a VolumeMesh.
  VolumeMesh to_volume_mesh() const;

private:
  std::unique_lock<std::mutex> lock_;
};

} // namespace si::meshing
