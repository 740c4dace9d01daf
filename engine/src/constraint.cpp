#include "iastudio/constraint.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

#include "iastudio/error.h"

namespace iastudio {

std::string senseName(RowSense sense) {
  switch (sense) {
    case RowSense::Equal:
      return "=";
    case RowSense::LessEqual:
      return "<=";
    case RowSense::GreaterEqual:
      return ">=";
    case RowSense::Even:
      return "even";
  }
  return "?";
}

long ConstraintRow::activity(const std::vector<long>& intervals) const {
  long sum = 0;
  for (const Term& t : terms) sum += t.coefficient * intervals.at(static_cast<size_t>(t.curve - 1));
  return sum;
}

bool ConstraintRow::satisfiedBy(const std::vector<long>& intervals) const {
  const long a = activity(intervals);
  switch (sense) {
    case RowSense::Equal:
      return a == rhs;
    case RowSense::LessEqual:
      return a <= rhs;
    case RowSense::GreaterEqual:
      return a >= rhs;
    case RowSense::Even:
      return a % 2 == 0;
  }
  return false;
}

std::vector<Term> normalizeTerms(std::vector<Term> terms) {
  std::map<Id, long> sum;
  for (const Term& t : terms) sum[t.curve] += t.coefficient;
  std::vector<Term> result;
  for (const auto& [curve, c] : sum)
    if (c != 0) result.push_back({curve, c});
  return result;
}

std::string formatOrigin(const Provenance& origin) {
  if (origin.kind == "user") return "user constraint " + std::to_string(origin.entity);
  std::string text = displayName(origin.entityKind, origin.entity);
  if (!origin.label.empty()) text += " (" + origin.label + ")";
  return text;
}

namespace {
std::string side(const std::vector<Term>& terms, long constant, bool positive) {
  std::string text;
  for (const Term& t : terms) {
    if ((t.coefficient > 0) != positive) continue;
    const long c = positive ? t.coefficient : -t.coefficient;
    if (!text.empty()) text += " + ";
    if (c != 1) text += std::to_string(c) + " ";
    text += "curve " + std::to_string(t.curve);
  }
  if (constant != 0) text += (text.empty() ? "" : " + ") + std::to_string(constant);
  return text.empty() ? "0" : text;
}
}  // namespace

std::string formatRow(const ConstraintRow& row) {
  const std::string prefix = formatOrigin(row.origin) + ": ";
  if (row.sense == RowSense::Even) return prefix + side(row.terms, 0, true) + " is even";
  // Constants go to the side that keeps them positive.
  const std::string left = side(row.terms, row.rhs < 0 ? -row.rhs : 0, true);
  const std::string right = side(row.terms, row.rhs > 0 ? row.rhs : 0, false);
  return prefix + left + " " + senseName(row.sense) + " " + right;
}

// ---- user constraints ------------------------------------------------------------------------

namespace {

class UserConstraintParser {
 public:
  UserConstraintParser(const std::string& text, int number, const Model& model)
      : text_(text), number_(number), model_(model) {}

  ConstraintRow parse() {
    std::vector<Term> terms;
    long constant = 0;
    expression(terms, constant, 1);
    skipSpace();
    RowSense sense;
    if (match("<=")) {
      sense = RowSense::LessEqual;
    } else if (match(">=")) {
      sense = RowSense::GreaterEqual;
    } else if (match("==") || match("=")) {
      sense = RowSense::Equal;
    } else {
      fail("expected =, <= or >=");
    }
    expression(terms, constant, -1);
    skipSpace();
    if (pos_ != text_.size()) fail("unexpected '" + text_.substr(pos_, 1) + "'");
    ConstraintRow row;
    row.origin = {"user", EntityKind::Curve, number_, ""};
    row.terms = normalizeTerms(terms);
    row.sense = sense;
    row.rhs = -constant;
    if (row.terms.empty()) fail("no curve in the constraint");
    row.text = formatRow(row);
    return row;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError("user constraint " + std::to_string(number_) + " '" + text_ + "': " + why +
                     " at position " + std::to_string(pos_ + 1));
  }
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool match(const std::string& token) {
    skipSpace();
    if (text_.compare(pos_, token.size(), token) != 0) return false;
    pos_ += token.size();
    return true;
  }
  std::optional<long> number() {
    skipSpace();
    size_t end = pos_;
    while (end < text_.size() && std::isdigit(static_cast<unsigned char>(text_[end]))) ++end;
    if (end == pos_) return std::nullopt;
    if (end - pos_ > 9) fail("number too large");
    const long value = std::stol(text_.substr(pos_, end - pos_));
    pos_ = end;
    return value;
  }
  std::optional<Id> curveRef() {
    skipSpace();
    const size_t start = pos_;
    if (match("curve") || match("c")) {
      if (auto id = number()) {
        if (*id < 1 || *id > static_cast<long>(model_.curves().size())) {
          pos_ = start;
          fail(displayName(EntityKind::Curve, static_cast<Id>(*id)) +
               " does not exist (the model has " + std::to_string(model_.curves().size()) +
               " curves)");
        }
        return static_cast<Id>(*id);
      }
    }
    pos_ = start;
    return std::nullopt;
  }
  /// One side; `side` is +1 for the left and -1 for the right (moved to the left).
  void expression(std::vector<Term>& terms, long& constant, int side) {
    int sign = 1;
    skipSpace();
    if (match("-")) sign = -1;
    for (;;) {
      long coefficient = 1;
      if (auto n = number()) {
        coefficient = *n;
        skipSpace();
        match("*");
        if (auto curve = curveRef()) {
          terms.push_back({*curve, side * sign * coefficient});
        } else {
          constant += side * sign * coefficient;
        }
      } else if (auto curve = curveRef()) {
        terms.push_back({*curve, side * sign});
      } else {
        fail("expected a curve (cN or curve N) or a whole number");
      }
      skipSpace();
      if (match("+")) {
        sign = 1;
      } else if (text_.compare(pos_, 1, "-") == 0) {
        ++pos_;
        sign = -1;
      } else {
        return;
      }
    }
  }

  const std::string& text_;
  int number_;
  const Model& model_;
  size_t pos_ = 0;
};

}  // namespace

ConstraintRow parseUserConstraint(const std::string& text, int number, const Model& model) {
  return UserConstraintParser(text, number, model).parse();
}

}  // namespace iastudio
