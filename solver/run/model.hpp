// The model a scene describes, built once: its mesh, the medium of every cell
// (the scene's material and regions) and what each side imposes at the mesh
// nodes.  The formulation, the probes, the VTK frames and the final fields of
// a run share it, and the splitting check solves on it.
#pragma once
#include "core/formulation.hpp"
#include "media/materials.hpp"
#include "scene/scene.hpp"
#include <memory>

namespace unifsi {

struct Model {
    explicit Model(const Scene& s);
    Mesh mesh;
    Materials media;
    Constraints sides;
};

// The scene's formulation on the model (which must outlive it: the formulation
// keeps a reference to the mesh).
std::unique_ptr<Formulation> makeFormulation(const Scene& scene, const Model& model);
// The same on a mesh of the caller's (the media built for it).
std::unique_ptr<Formulation> makeFormulation(const Scene& scene, const Mesh& mesh);
// The transient's start (initial.*): nothing at rest; else the initial
// velocity, and the static solution of the loads for "static".
void startState(const Scene& scene, const Mesh& mesh, Formulation& form);

}  // namespace unifsi
