// What a run will need, estimated from its scene before anything is
// allocated: the memory of each strategy (for solver.strategy "auto" and the
// --max-memory refusal).
#pragma once
#include "core/controls.hpp"

namespace unifsi {

struct Scene;

// Peak resident memory of the run in bytes, for the given strategy: a model
// fitted to measured peaks (README "Memory"), with a margin of 20% over them.
// withRecords false: the solver's own part only (what solver.strategy "auto"
// compares with solver.coupled_memory_mb), without the recorded probe series.
// krylov: the coupled solve by the Krylov solve whatever solver.factorisation says.
double estimateMemoryBytes(const Scene& s, Strategy strategy, bool withRecords = true, bool krylov = false);

}  // namespace unifsi
