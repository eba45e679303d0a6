// The checks between a scene's sections (checks.cpp), called by parseScene
// after the sections are read (checkBore by the boundaries' reader).  Each
// refuses with an InputError naming the key, or warns in Scene::warnings.
#pragma once
#include "scene/reader.hpp"

namespace unifsi {

// An axisymmetric bore's hoop strain resolved by the cells beside it.
void checkBore(Reader& boundaries, Scene& s);
// A static solve holds the body (no free rigid-body motion).
void checkConstrained(Reader& top, const Scene& s);
// solver.strategy "auto" resolved, and the run's memory estimate against the limit.
void chooseStrategy(Reader& top, Scene& s, const Limits& limits);
// Every region selects a cell; fluid regions and the sides they touch.
void checkRegions(Reader& top, Scene& s);
// A load's pulse or period resolved by the cells and the steps (a warning).
void warnResolution(Scene& s);
// Every probe point inside the domain.
void locateProbes(Reader& top, const Scene& s);

}  // namespace unifsi
