// A scene: everything a run needs, read from JSON and validated in one
// place (scene.cpp).  Every key is documented in solver/scene/keys.md;
// an unknown key, a wrong type, a value out of range or an inconsistent
// combination is an InputError naming the key.
#pragma once
#include "conditions/boundary_types.hpp"
#include "media/materials.hpp"
#include "core/mesh.hpp"
#include "core/time_scheme.hpp"
#include "core/controls.hpp"
#include <nlohmann/json.hpp>
#include <optional>

namespace unifsi {

using json = nlohmann::json;

enum class FormulationKind { displacement, velocityPressure };

enum class MeshType { rectangle, annulus };  // mesh.type

struct MeshSpec {
    MeshType type = MeshType::rectangle;
    Vec2 origin{0, 0};
    double length = 0, height = 0, depth = 1;        // rectangle
    double innerRadius = 0, thickness = 0, grading = 1;  // annulus
    int nx = 0, ny = 0;
    double skew = 0;
    Geometry geometry = Geometry::planar;  // "geometry": planar | axisymmetric (x = r, y = z)
    // Axisymmetric: the side that lies on the axis r = 0, if one does (the
    // rectangle's left side at origin x = 0; the annulus's top, its y axis).
    std::optional<Side> axisSide() const;
    // The domain's size (for the divergence check).
    double extent() const { return type == MeshType::annulus ? innerRadius + thickness : std::max(length, height); }
};

// regions[]: cells with a material of their own (the others keep "material").
// A later region overrides an earlier one where they overlap (refused when a
// fluid region is one of them).  A region holds a solid ("material") or a fluid.
struct RegionSpec {
    std::string name;
    Elasticity material;  // a fluid's: Fluid::elastic (Materials holds the one the run uses)
    bool isFluid = false;
    Fluid fluid;
    enum class Cells { box, rows, columns, radius } cells = Cells::box;
    Vec2 lo{0, 0}, hi{0, 0};  // box corners; radius: [lo.x, hi.x]; rows, columns: [lo.x, hi.x] (indices)
    bool contains(const Mesh& m, int cell) const;
};

// The state a transient run starts from (initial.*): at rest by default;
// or the static solution of the scene's loads (held at full value), and a
// uniform velocity.
struct InitialSpec {
    bool fromStatic = false;
    Vec2 velocity{0, 0};
    bool atRest() const { return !fromStatic && velocity.norm() == 0; }
};

struct TimeSpec {
    bool steady = false;  // scheme "static"
    Scheme scheme = Scheme::euler;
    double dt = 0, end = 0;
    long steps = 0;  // end / dt
};

struct ProbeSpec {
    std::string name;
    Vec2 point;
    // probes[].quantity: what is recorded besides D (always recorded: the
    // divergence check watches it).
    bool sigma = false, p = false, U = false;
};

// Limits that come from the command line, not from the scene.
struct Limits {
    // The most memory a run may need (its estimate, resources.hpp); above it
    // the scene is refused before anything is allocated.  0: half of this
    // machine's physical memory.
    double maxMemoryBytes = 0;
};

struct Scene {
    json input;      // the scene as given (after --set)
    json resolved;   // the scene as run: input with every default filled in
    std::string title;
    FormulationKind formulation;
    MeshSpec mesh;
    Elasticity material;
    std::vector<RegionSpec> regions;
    std::array<BoundarySpec, 4> boundaries;  // by Side
    Vec2 bodyForce{0, 0};  // body_force: an acceleration [m/s^2] (gravity), the force rho g per volume
    InitialSpec initial;
    TimeSpec time;
    // How the equations are solved (solver, piso, pressure_bc,
    // interface_pressure_bc): the strategy as run ("auto" resolved, below),
    // the loops, the coupled solve, the partitioned coupling, and for the
    // velocity-pressure formulation the PISO loops and the pressure conditions
    // (interface_pressure_bc defaults to pressure_bc's).
    SolverControls solver;
    std::string strategyChoice;  // solver.strategy as given: "auto", "segregated", "coupled" or "partitioned"
    std::string strategyReason;  // why "auto" chose what it chose (empty otherwise)
    double coupledMemoryLimitBytes = 0;  // solver.coupled_memory_mb: auto's threshold
    double memoryEstimateBytes = 0;      // of the run as it will be run
    double maxMemoryBytes = 0;           // the limit it was checked against
    bool allowUnconverged = false;       // solver.allow_unconverged
    bool splittingCheck = true;          // solver.splitting_check (splitting_check.hpp)
    // Settings inside a region the stability map measured as growing (stability_map.hpp).
    std::vector<std::string> warnings;
    bool propagate = false;  // coupled: the steps between recorded ones at once
    std::vector<ProbeSpec> probes;
    int probeEvery;
    long fieldsEvery = 0;  // output.fields_every: VTK frames every N steps (0: the final fields only)
    bool fundamentalFrequency = false;  // static displacement runs: the mesh's fundamental frequency too
};

// The resolution warning's thresholds (scene.cpp): cells per pulse length, and
// steps per pulse with BDF2 and with Euler, for a 1% peak error over 2 pulse
// lengths of path (measured: reports/fsi/pairs_space.csv, pairs_time.csv).
struct ResolutionThresholds {
    double cellsPerPulse, stepsBdf2, stepsEuler;
};
ResolutionThresholds resolutionThresholds();

// Parse and validate; throws InputError naming the offending key.  The
// memory the run needs is estimated (and refused above limits.maxMemoryBytes)
// before the mesh is built to locate the probes.
Scene parseScene(const json& j, const Limits& limits = {});
Scene loadScene(const std::string& path, const std::vector<std::string>& overrides = {}, const Limits& limits = {});
// JSON text read with the scene reader's rules: nesting at most kMaxDepth
// deep, no key twice in one object, finite numbers, valid UTF-8 (InputError
// naming `what` otherwise).
inline constexpr int kMaxDepth = 64;
json parseJsonText(const std::string& text, const std::string& what);
// Apply "dotted.key=value" (value read as JSON, or as a string if it is not JSON).
void applyOverride(json& j, const std::string& assignment);
Mesh buildMesh(const MeshSpec& spec);
// The material of every cell: "material", and the regions' where they select cells.
Materials buildMaterials(const Scene& s, const Mesh& mesh);
// Each medium's name in messages: "material (the cells of no region)", or
// its first region's, "regions[i] (\"name\")".
std::vector<std::string> mediumNames(const Scene& s, const Materials& media);

}  // namespace unifsi
