// The boundary conditions a scene can name (boundaries.<side>.type).  Each is
// one file (fixed_bc.cpp, traction_bc.cpp, symmetry_bc.cpp, spring_bc.cpp, pressure_bc.cpp,
// velocity_bc.cpp, zero_gradient_bc.cpp, axis_bc.cpp):
// its DisplacementBC, its scene keys and how it constrains the side, gathered
// in one BoundaryType; boundary_types.cpp lists them.  A new condition is its
// file, its line in that list and its lines in solver/scene/keys.md.
#pragma once
#include "conditions/displacement_bc.hpp"
#include <string>
#include <vector>

namespace unifsi {

// How a side constrains the displacement at the mesh nodes (interpolation.hpp).
enum class Constraint { none, fixed, symmetry };
using Constraints = std::array<Constraint, 4>;  // by Side

// A side of a scene: its condition's name and parameters.
struct BoundarySpec {
    std::string type;         // a BoundaryType's name
    Vec2 displacement{0, 0};  // fixed: the displacement; spring: the rest position D0
    Vec2 traction{0, 0};      // traction: t = traction - pressure n
    double pressure = 0;
    LoadHistory history;      // traction: how t varies in time (held by default)
    double stiffness = 0;     // spring: k [Pa/m], the traction -k (D - D0)
    Vec2 velocity{0, 0};      // velocity: the wall's velocity V (times the history's g(t))
};

// The keys a condition reads from its side's object.  scene.cpp implements
// them over its validating reader (a missing required key, a wrong type or an
// unknown key is an error naming it); the limits are the scene's scales.
// A limit as a message gives it (6 significant digits: std::to_string's
// fixed notation prints 5e-321 as 0.000000).
std::string messageNumber(double x, int digits = 6);

class BoundaryKeys {
public:
    virtual ~BoundaryKeys() = default;
    virtual double number(const std::string& key) = 0;
    virtual double number(const std::string& key, double fallback) = 0;
    virtual Vec2 vec2(const std::string& key, const Vec2& fallback) = 0;
    virtual void history(LoadHistory& h) = 0;  // the optional "history" section
    [[noreturn]] virtual void fail(const std::string& key, const std::string& why) = 0;
    double maxLoad = 0;          // [Pa]: 1000 E
    double maxDisplacement = 0;  // [m]: 1000 times the domain
};

// Which media a condition may stand on (scene.cpp checks each side by this).
enum class SideMedium {
    any,    // a solid's side or a fluid's
    solid,  // a solid's condition: refused on a side that touches a fluid region
    fluid,  // a fluid's condition (an inlet, an outlet): refused on a side that touches no fluid;
            // the solid faces of such a side (a conduit's end) take the same traction
};

// A condition as the scene and the run see it: its keys, its DisplacementBC,
// and its properties, which every check asks instead of its name.
struct BoundaryType {
    const char* name;
    void (*read)(BoundaryKeys&, BoundarySpec&);
    std::unique_ptr<DisplacementBC> (*make)(const BoundarySpec&);
    Constraint constraint;
    bool holdsBody;                      // alone it prevents rigid-body motion in a static solve
    SideMedium medium = SideMedium::any;
    bool axis = false;                   // the condition of the axis r = 0 (which takes no other)
    bool moves = false;                  // a moving wall: it needs a transient time scheme
    bool givenTraction = false;          // its traction a given function of the point (not of D): a probe
                                         // on the side takes its stress from it (tractionSideStress)
};

const std::vector<BoundaryType>& boundaryTypes();
const BoundaryType& boundaryType(const std::string& name);  // std::logic_error if unknown
// Whether a side is loaded by a traction (given, or from its displacement):
// the pressure then needs a condition there (pressure_bc), and an
// axisymmetric bore's hoop strain must be resolved.  Asked of the condition
// itself (DisplacementBC::givesTraction).
bool loadsSide(const BoundarySpec& side);

// Each condition file's entry
const BoundaryType& fixedBoundary();
const BoundaryType& tractionBoundary();
const BoundaryType& symmetryBoundary();
const BoundaryType& springBoundary();
const BoundaryType& pressureBoundary();
const BoundaryType& velocityBoundary();
const BoundaryType& zeroGradientBoundary();
const BoundaryType& axisBoundary();

}  // namespace unifsi
