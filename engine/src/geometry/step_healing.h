#pragma once
// Private: the healing OpenCASCADE's STEP (and IGES) reader runs on each transferred shape, made
// affordable on faces with thousands of loops.
//
// The reader heals every shape with ShapeFix: by the sequence in its resource file
// (XSTEPResource/STEP) when it finds one, else (Debian sets no CSF_STEPDefaults) with a default
// ShapeFix_Shape from ShapeAlgo's tool container. Its checks for self-intersecting and mutually
// intersecting wires compare pairs of a face's wires and edges: a plate with 3,000 holes (12 MB
// of STEP) took 57.8 s to read, nearly all of it in ShapeFix_Wire::FixSelfIntersection and
// ShapeFix_Face::FixIntersectingWires on its two caps, growing with the 2.4th power of the
// holes. For a shape holding a face of more than kManyLoops loops those two checks are off on
// both paths (FixSelfIntersectionMode and FixIntersectingWiresMode 0, as a user could set in a
// copy of the resource file); every other shape is healed exactly as before. The plate then
// reads in 6.2 s with byte-identical `info` output. A face of that many loops comes from a
// perforated part or a generator, where holes crossing each other would be a modelling error.

#include <cstddef>

namespace iastudio {

/// Faces with more loops than this skip the pairwise wire-intersection checks.
constexpr std::size_t kManyLoops = 200;

/// Installs the healing once per process, before the first read (idempotent, thread-safe).
void installLoopAwareHealing();

}  // namespace iastudio
