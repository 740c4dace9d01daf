// The user's own rows, parsed from text such as "c2 + c3 >= c4 + c5 + 4".

#include <cctype>
#include <optional>
#include <string>

#include "iastudio/constraint.h"
#include "iastudio/error.h"

namespace iastudio {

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
    Sense sense;
    if (match("<=")) {
      sense = Sense::LessEqual;
    } else if (match(">=")) {
      sense = Sense::GreaterEqual;
    } else if (match("==") || match("=")) {
      sense = Sense::Equal;
    } else {
      fail("expected =, <= or >=");
    }
    expression(terms, constant, -1);
    skipSpace();
    if (pos_ != text_.size()) fail("unexpected '" + text_.substr(pos_, 1) + "'");
    ConstraintRow row;
    row.origin = {RowKind::User, EntityKind::Curve, number_, ""};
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
