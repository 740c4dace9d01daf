#pragma once
// Private: volume rows as linear forms in the curves' intervals.

#include <map>
#include <string>
#include <vector>

#include "iastudio/constraint.h"

namespace iastudio {

/// A linear form: curve -> coefficient.
using LinearForm = std::map<Id, long>;

/// The form's non-zero terms, by curve.
[[nodiscard]] inline std::vector<Term> termsOf(const LinearForm& form) {
  std::vector<Term> terms;
  for (const auto& [curve, c] : form)
    if (c != 0) terms.push_back({curve, c});
  return terms;
}

/// A row of `volume`: form (sense) rhs, with its provenance and text (id set by the caller).
[[nodiscard]] inline ConstraintRow volumeRow(const LinearForm& form, Sense sense, long rhs,
                                             RowKind kind, Id volume, const std::string& label) {
  ConstraintRow r;
  r.origin = {kind, EntityKind::Volume, volume, label};
  r.terms = termsOf(form);
  r.sense = sense;
  r.rhs = rhs;
  r.text = formatRow(r);
  return r;
}

}  // namespace iastudio
