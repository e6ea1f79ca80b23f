#include "expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace bedload::detail {

namespace {

// Recursive descent: sum := product (('+'|'-') product)*; product := unary (('*'|'/') unary)*;
// unary := '-' unary | atom; atom := number | name | '(' sum ')'.
class Parser {
 public:
  Parser(const std::string& text, const NameLookup& lookup, std::string& error)
      : text_(text), lookup_(lookup), error_(error) {}

  std::optional<double> parse() {
    auto value = sum();
    skipSpaces();
    if (value && position_ != text_.size()) return fail("unexpected '" + text_.substr(position_, 1) + "'");
    return value;
  }

 private:
  std::optional<double> fail(const std::string& message) {
    if (error_.empty()) error_ = message + " at character " + std::to_string(position_ + 1) + " of '" + text_ + "'";
    return std::nullopt;
  }
  void skipSpaces() {
    while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_]))) ++position_;
  }
  bool accept(char c) {
    skipSpaces();
    if (position_ < text_.size() && text_[position_] == c) {
      ++position_;
      return true;
    }
    return false;
  }

  std::optional<double> sum() {
    auto value = product();
    while (value) {
      if (accept('+')) value = combine(value, product(), '+');
      else if (accept('-')) value = combine(value, product(), '-');
      else break;
    }
    return value;
  }
  std::optional<double> product() {
    auto value = unary();
    while (value) {
      if (accept('*')) value = combine(value, unary(), '*');
      else if (accept('/')) value = combine(value, unary(), '/');
      else break;
    }
    return value;
  }
  std::optional<double> combine(std::optional<double> left, std::optional<double> right, char op) {
    if (!left || !right) return std::nullopt;
    if (op == '/' && *right == 0.0) return fail("division by zero");
    switch (op) {
      case '+': return *left + *right;
      case '-': return *left - *right;
      case '*': return *left * *right;
      default: return *left / *right;
    }
  }
  std::optional<double> unary() {
    if (accept('-')) {
      auto value = unary();
      return value ? std::optional<double>(-*value) : std::nullopt;
    }
    return atom();
  }
  std::optional<double> atom() {
    skipSpaces();
    if (position_ >= text_.size()) return fail("missing a value");
    if (accept('(')) {
      auto value = sum();
      if (value && !accept(')')) return fail("missing ')'");
      return value;
    }
    const char c = text_[position_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    return fail("unexpected '" + std::string(1, c) + "'");
  }
  std::optional<double> number() {
    const char* start = text_.c_str() + position_;
    char* end = nullptr;
    const double value = std::strtod(start, &end);
    if (end == start) return fail("not a number");
    position_ += static_cast<std::size_t>(end - start);
    return value;
  }
  std::optional<double> name() {
    const std::size_t start = position_;
    while (position_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[position_])) || text_[position_] == '_'))
      ++position_;
    std::string message;
    auto value = lookup_(text_.substr(start, position_ - start), message);
    if (!value && error_.empty()) error_ = message;
    return value;
  }

  const std::string& text_;
  const NameLookup& lookup_;
  std::string& error_;
  std::size_t position_ = 0;
};

}  // namespace

std::optional<double> evaluateExpression(const std::string& text, const NameLookup& lookup, std::string& error) {
  error.clear();
  auto value = Parser(text, lookup, error).parse();
  if (value && !std::isfinite(*value)) {
    error = "'" + text + "' is not a finite number";
    return std::nullopt;
  }
  return value;
}

}  // namespace bedload::detail
