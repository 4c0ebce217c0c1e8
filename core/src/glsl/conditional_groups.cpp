#include "conditional_groups.h"

#include <cctype>
#include <regex>

namespace vislab::glsl::detail {

namespace {
using Value = std::optional<long long>;  // nullopt: not known from the text

Truth truthOf(const Value& v) {
  return !v ? Truth::Unknown : *v ? Truth::True : Truth::False;
}
Truth negate(Truth t) {
  return t == Truth::Unknown ? t : t == Truth::True ? Truth::False : Truth::True;
}
Truth both(Truth a, Truth b) {
  if (a == Truth::False || b == Truth::False) return Truth::False;
  return a == Truth::True && b == Truth::True ? Truth::True : Truth::Unknown;
}
bool driverName(const std::string& n) {
  return n.rfind("GL_", 0) == 0 || n.rfind("__", 0) == 0;
}
}  // namespace

// Precedence climbing over the #if operators of GLSL (the C preprocessor's, without the conditional operator).
class Expression {
 public:
  Expression(const std::string& text, const ConditionalGroups& g) : s_(text), g_(g) {}
  Value parse() {
    Value v = binary(0);
    skip();
    return pos_ == s_.size() ? v : std::nullopt;  // trailing text: not understood
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(const char* op) {
    skip();
    const std::string o(op);
    if (s_.compare(pos_, o.size(), o) != 0) return false;
    pos_ += o.size();
    return true;
  }
  std::string name() {
    skip();
    const size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    return s_.substr(start, pos_ - start);
  }
  Value definedOf(const std::string& n) const {
    if (driverName(n) || g_.unknown_.count(n)) return std::nullopt;
    return g_.macros_.count(n) ? 1 : 0;
  }
  Value primary() {
    skip();
    if (eat("(")) {
      const Value v = binary(0);
      return eat(")") ? v : std::nullopt;
    }
    if (eat("!")) return logicalNot(primary());
    if (eat("-")) {
      const Value v = primary();
      return v ? Value(-*v) : std::nullopt;
    }
    if (eat("+")) return primary();
    if (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) {
      const std::string digits = name();
      try {
        size_t used = 0;
        const long long v = std::stoll(digits, &used, 0);
        return used == digits.size() || (used + 1 == digits.size() && (digits.back() == 'u' || digits.back() == 'U'))
                   ? Value(v)
                   : std::nullopt;
      } catch (...) {
        return std::nullopt;
      }
    }
    const std::string n = name();
    if (n.empty()) return std::nullopt;
    if (n == "defined") {
      const bool paren = eat("(");
      const std::string m = name();
      if (paren && !eat(")")) return std::nullopt;
      return definedOf(m);
    }
    const auto it = g_.macros_.find(n);
    if (it == g_.macros_.end() || g_.unknown_.count(n)) return std::nullopt;  // undefined names: the compiler's call
    return it->second;
  }
  static Value logicalNot(const Value& v) { return v ? Value(!*v) : std::nullopt; }
  // Binary operators by precedence, lowest first.
  Value binary(int level) {
    static const std::vector<std::vector<const char*>> ops = {
        {"||"},       {"&&"},     {"|"},          {"^"}, {"&"}, {"==", "!="}, {"<=", ">=", "<", ">"},
        {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
    if (level == static_cast<int>(ops.size())) return primary();
    Value left = binary(level + 1);
    for (;;) {
      const char* found = nullptr;
      for (const char* op : ops[static_cast<size_t>(level)]) {
        skip();
        const std::string o(op);
        // "|" and "&" must not take the first half of "||" / "&&"; "<" not the first of "<<" or "<=".
        if (s_.compare(pos_, o.size(), o) == 0 &&
            !(o.size() == 1 && pos_ + 1 < s_.size() && (s_[pos_ + 1] == o[0] || s_[pos_ + 1] == '='))) {
          found = op;
          break;
        }
      }
      if (!found) return left;
      pos_ += std::string(found).size();
      const Value right = binary(level + 1);
      left = apply(found, left, right);
    }
  }
  static Value apply(const std::string& op, const Value& a, const Value& b) {
    if (op == "||") {
      if ((a && *a) || (b && *b)) return 1;
      return a && b ? Value(0) : std::nullopt;
    }
    if (op == "&&") {
      if ((a && !*a) || (b && !*b)) return 0;
      return a && b ? Value(1) : std::nullopt;
    }
    if (!a || !b) return std::nullopt;
    const long long x = *a, y = *b;
    if (op == "|") return x | y;
    if (op == "^") return x ^ y;
    if (op == "&") return x & y;
    if (op == "==") return x == y;
    if (op == "!=") return x != y;
    if (op == "<=") return x <= y;
    if (op == ">=") return x >= y;
    if (op == "<") return x < y;
    if (op == ">") return x > y;
    if (op == "<<") return y >= 0 && y < 63 ? Value(x << y) : std::nullopt;
    if (op == ">>") return y >= 0 && y < 63 ? Value(x >> y) : std::nullopt;
    if (op == "+") return x + y;
    if (op == "-") return x - y;
    if (op == "*") return x * y;
    if (y == 0) return std::nullopt;
    return op == "/" ? x / y : x % y;
  }
  const std::string& s_;
  const ConditionalGroups& g_;
  size_t pos_ = 0;
};

Truth ConditionalGroups::evaluate(const std::string& expression) const {
  return truthOf(Expression(expression, *this).parse());
}

Truth ConditionalGroups::live() const {
  Truth t = Truth::True;
  for (const Group& g : groups_) t = both(t, g.branch);
  return t;
}

bool ConditionalGroups::read(const std::string& line) {
  static const std::regex directive(R"(^\s*#\s*(ifdef|ifndef|if|elif|else|endif|define|undef)\b\s*(.*?)\s*(//.*)?$)");
  std::smatch m;
  if (!std::regex_match(line, m, directive)) return false;
  const std::string d = m[1], rest = m[2];
  const Truth outer = live();
  if (d == "ifdef" || d == "ifndef" || d == "if") {
    Truth t = d == "if" ? evaluate(rest) : evaluate("defined " + rest);
    if (d == "ifndef") t = negate(t);
    groups_.push_back({t, t});
  } else if (d == "elif" || d == "else") {
    if (groups_.empty()) return true;  // the compiler reports the stray directive
    Group& g = groups_.back();
    const Truth cond = d == "else" ? Truth::True : evaluate(rest);
    g.branch = both(negate(g.taken), cond);
    g.taken = g.taken == Truth::True || cond == Truth::True     ? Truth::True
              : g.taken == Truth::False && cond == Truth::False ? Truth::False
                                                                : Truth::Unknown;
  } else if (d == "endif") {
    if (!groups_.empty()) groups_.pop_back();
  } else if (outer != Truth::False) {
    static const std::regex define(R"(^([A-Za-z_]\w*)(\(?)\s*(.*)$)");
    std::smatch n;
    if (!std::regex_match(rest, n, define)) return true;
    const std::string name = n[1];
    if (d == "undef") {
      macros_.erase(name);
    } else {
      Value v;
      if (n[2].str().empty()) v = Expression(n[3].str(), *this).parse();  // object-like: its value where it is one
      macros_[name] = v;
    }
    if (outer == Truth::Unknown)
      unknown_[name] = true;
    else
      unknown_.erase(name);
  }
  return true;
}

}  // namespace vislab::glsl::detail
