#pragma once
// Reading and writing model files. OpenCASCADE stays behind these functions.

#include <atomic>
#include <string>

#include "iastudio/files.h"

#include "iastudio/topology.h"

namespace iastudio {

/// Reads a STEP (.step, .stp, optionally gzipped: .step.gz, .stp.gz) or BREP (.brep, .brp) file.
/// Every solid becomes a volume. STEP is read in a child process (fork) with a time limit
/// (setImportTimeout): a malformed file that makes OpenCASCADE's reader loop or crash is an
/// ImportError naming the file, and the caller (the GUI) goes on.
/// @throws ImportError naming the file and the reason: missing, unreadable, empty, not STEP/BREP,
///         truncated, unreadable by the kernel, or holding no solid. Cancelled when `stop` is
///         set while the STEP reader runs (looked at every 0.1 s; the reader is killed).
[[nodiscard]] Model importModel(const std::string& path, const std::atomic<bool>* stop = nullptr);

/// 300 s, not less: OCCT 7.6 takes about a minute on a real 6,000-curve STEP file (a plate with
/// 2,000 holes, 9 MB), which a shorter default would refuse; a looping reader still ends.
constexpr double kDefaultImportTimeout = 300;
/// The time a STEP read may take before it is stopped (seconds; a process-wide setting, the
/// CLI's --import-timeout).
void setImportTimeout(double seconds);

/// A model named by the user: "example:NAME" for a built-in example, else a file path.
/// @throws InputError for an unknown example, ImportError for a bad file, Cancelled (importModel).
[[nodiscard]] Model loadModel(const std::string& spec, const std::atomic<bool>* stop = nullptr);

/// Writes the model's exact geometry as STEP (AP214), atomically (files.h: the old file or the
/// new one, never part of one). A merged model's volumes are written apart, their faces
/// imprinted: read back, they touch unmerged until merged again (merge.h); BREP keeps the
/// sharing. @throws Error when writing fails.
void writeStep(const Model& model, const std::string& path);
/// The same into a pending file, committed by the caller (a STEP written with its journal).
void writeStep(const Model& model, const PendingFile& file);

/// Writes the model's exact geometry in OpenCASCADE's BREP format, atomically. @throws Error
/// when writing fails.
void writeBrep(const Model& model, const std::string& path);
/// The same into a pending file, committed by the caller (a BREP written with its .geo). BREP is
/// OpenCASCADE's own format: read back, it is the same shape, so every id is the same. A STEP
/// round trip is not always (a sphere's seams and pole edges can be rebuilt differently).
void writeBrep(const Model& model, const PendingFile& file);

}  // namespace iastudio
