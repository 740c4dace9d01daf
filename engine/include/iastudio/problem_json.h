#pragma once
// The ia-problem/1 file format (docs/problem-format.md): problems and solution vectors as JSON,
// plain or gzipped.

#include <string>
#include <vector>

#include "iastudio/problem.h"

namespace iastudio {

/// Parses an ia-problem/1 document. Unknown fields are ignored (as the format asks).
/// @throws InputError naming `origin`, the field and the index: bad JSON, wrong types, columns out
///         of range or repeated, NaN or non-positive goals, crossed bounds, unknown senses.
[[nodiscard]] Problem parseProblemJson(const std::string& text, const std::string& origin);
/// Reads a file (plain or gzipped). @throws InputError.
[[nodiscard]] Problem readProblemFile(const std::string& path);
[[nodiscard]] std::string problemToJson(const Problem& problem);
/// A solution vector: a JSON array with one integer per variable, plain or gzipped.
/// @throws InputError.
[[nodiscard]] std::vector<long> readSolutionFile(const std::string& path);

}  // namespace iastudio
