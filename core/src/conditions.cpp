// Conditions as data: a tokenizer and a recursive-descent parser for the grammar in
// conditions.hpp, building a flat tree (nodes refer to children by index) that is evaluated
// without allocation.
#include "stuntman/conditions.hpp"

#include "stuntman/params.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace stuntman {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaxArgs = 9;

struct Token {
  enum Kind { Name, Number, Symbol, End } kind = End;
  std::string text;
  size_t offset = 0;
  double number = 0.0;
};

bool nameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool nameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

}  // namespace

// Parses one item into a ConditionList's nodes.
class ConditionParser {
 public:
  ConditionParser(ConditionList& list, const ConditionVocabulary& vocabulary, std::string_view text, Location where)
      : list_(list), vocab_(vocabulary), text_(text), where_(std::move(where)) {
    tokenize();
  }

  int parseItem() {
    int root = parseEither();
    if (peek().kind == Token::Symbol && peek().text == ":") {
      next();
      const int rhs = parseEither();
      root = add({.op = ConditionList::Op::Implies, .a = root, .b = rhs, .text = {}});
    }
    if (peek().kind != Token::End) fail(peek(), "expected the end of the condition, found '" + peek().text + "'");
    return root;
  }

 private:
  using Op = ConditionList::Op;
  using Node = ConditionList::Node;

  // --- tokens ---
  void tokenize() {
    size_t i = 0;
    while (i < text_.size()) {
      const char c = text_[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (nameStart(c)) {
        size_t j = i;
        while (j < text_.size() && nameChar(text_[j])) ++j;
        tokens_.push_back({Token::Name, std::string(text_.substr(i, j - i)), i});
        i = j;
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && i + 1 < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i + 1])))) {
        const std::string rest(text_.substr(i));
        char* end = nullptr;
        const double x = std::strtod(rest.c_str(), &end);
        const size_t n = static_cast<size_t>(end - rest.c_str());
        tokens_.push_back({Token::Number, rest.substr(0, n), i, x});
        i += n;
      } else {
        static const char* kTwo[] = {"<=", ">=", "==", "!="};
        std::string sym(1, c);
        for (const char* two : kTwo)
          if (text_.substr(i, 2) == two) sym = two;
        if (sym.size() == 1 && std::string_view("<>()=,:-!").find(c) == std::string_view::npos) {
          Token bad{Token::Symbol, sym, i};
          fail(bad, std::string("unexpected character '") + c + "'");
        }
        if (sym == "!" ) fail(Token{Token::Symbol, sym, i}, "unexpected '!': write 'not' or '!='");
        tokens_.push_back({Token::Symbol, sym, i});
        i += sym.size();
      }
    }
    tokens_.push_back({Token::End, "end of the condition", text_.size()});
  }
  const Token& peek(size_t ahead = 0) const { return tokens_[std::min(pos_ + ahead, tokens_.size() - 1)]; }
  const Token& next() { return tokens_[std::min(pos_++, tokens_.size() - 1)]; }
  bool isSymbol(const Token& t, std::string_view s) const { return t.kind == Token::Symbol && t.text == s; }
  bool isWord(const Token& t, std::string_view s) const { return t.kind == Token::Name && t.text == s; }
  void expect(std::string_view symbol) {
    const Token& t = next();
    if (!isSymbol(t, symbol)) fail(t, "expected '" + std::string(symbol) + "', found '" + t.text + "'");
  }

  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    Location w = where_;
    if (w.column > 0) w.column += static_cast<int>(at.offset);
    throw SceneError(w, message + " in condition '" + std::string(text_) + "'");
  }

  int add(Node n) {
    list_.nodes_.push_back(std::move(n));
    return static_cast<int>(list_.nodes_.size()) - 1;
  }
  bool isBoolean(int node) const { return list_.nodes_[static_cast<size_t>(node)].op >= Op::Less; }

  // --- booleans ---
  int parseEither() {
    int lhs = parseBoth();
    while (isWord(peek(), "or")) {
      next();
      lhs = add({.op = Op::Or, .a = lhs, .b = parseBoth(), .text = {}});
    }
    return lhs;
  }
  int parseBoth() {
    int lhs = parseUnary();
    while (isWord(peek(), "and")) {
      next();
      lhs = add({.op = Op::And, .a = lhs, .b = parseUnary(), .text = {}});
    }
    return lhs;
  }
  int parseUnary() {
    const Token& t = peek();
    if (isWord(t, "not")) {
      next();
      return add({.op = Op::Not, .a = parseUnary(), .text = {}});
    }
    if (isSymbol(t, "(")) {
      next();
      const int inner = parseEither();
      expect(")");
      return inner;
    }
    if (isWord(t, "true") || isWord(t, "false")) {
      next();
      return add({.op = Op::Truth, .number = t.text == "true" ? 1.0 : 0.0, .text = {}});
    }
    if (isWord(t, "phase") && (isSymbol(peek(1), "==") || isSymbol(peek(1), "!="))) {
      next();
      const bool equal = next().text == "==";
      const Token& word = next();
      if (word.kind != Token::Name) fail(word, "expected a phase name after 'phase " + std::string(equal ? "==" : "!=") + "'");
      if (!vocab_.phases.empty() && std::find(vocab_.phases.begin(), vocab_.phases.end(), word.text) == vocab_.phases.end())
        fail(word, "unknown phase '" + word.text + "'" + didYouMean(word.text, vocab_.phases) +
                       "; this controller's phases: " + join(vocab_.phases));
      return add({.op = equal ? Op::PhaseIs : Op::PhaseIsNot, .text = word.text});
    }
    return parseComparison();
  }
  int parseComparison() {
    const Token& first = peek();
    const int lhs = parseValue();
    Op op{};
    if (!comparison(peek(), op)) {
      // A lone operand is a flag.
      const Node& n = list_.nodes_[static_cast<size_t>(lhs)];
      const bool flag = (n.op == Op::Sensor && n.sensor->isFlag) || n.op == Op::Custom;
      if (!flag)
        fail(first, "'" + n.text + "' is a value, not a flag: compare it, e.g. '" + n.text + " < 0.3'");
      return add({.op = Op::FlagOf, .a = lhs, .text = {}});
    }
    next();
    const int mid = parseValue();
    int result = add({.op = op, .a = lhs, .b = mid, .text = {}});
    Op op2{};
    if (comparison(peek(), op2)) {
      next();
      const int rhs = parseValue();
      result = add({.op = Op::And, .a = result, .b = add({.op = op2, .a = mid, .b = rhs, .text = {}}), .text = {}});
    }
    return result;
  }
  static bool comparison(const Token& t, Op& op) {
    if (t.kind != Token::Symbol) return false;
    if (t.text == "<") op = Op::Less;
    else if (t.text == "<=") op = Op::LessEq;
    else if (t.text == ">") op = Op::Greater;
    else if (t.text == ">=") op = Op::GreaterEq;
    else if (t.text == "==") op = Op::Equal;
    else if (t.text == "!=") op = Op::NotEqual;
    else return false;
    return true;
  }

  // --- values ---
  int parseValue() {
    const Token& t = next();
    if (t.kind == Token::Number) return add({.op = Op::Number, .number = t.number, .text = t.text});
    if (isSymbol(t, "-") && peek().kind == Token::Number) {
      const Token& n = next();
      return add({.op = Op::Number, .number = -n.number, .text = "-" + n.text});
    }
    if (t.kind != Token::Name) fail(t, "expected a sensor, a number or a function, found '" + t.text + "'");
    if (isSymbol(peek(), "(")) return parseCall(t);
    return parseName(t);
  }

  int parseCall(const Token& fn) {
    if (fn.text == "abs") {
      expect("(");
      const int inner = parseValue();
      expect(")");
      return add({.op = Op::Abs, .a = inner, .text = "abs(" + list_.nodes_[static_cast<size_t>(inner)].text + ")"});
    }
    if (fn.text == "posture") {
      if (!vocab_.config) fail(fn, "posture() needs a character (no sensor configuration here)");
      // Hand the whole call's text to the sensors' own posture parser.
      size_t depth = 0, end = pos_;
      for (; end < tokens_.size() && tokens_[end].kind != Token::End; ++end) {
        if (isSymbol(tokens_[end], "(")) ++depth;
        if (isSymbol(tokens_[end], ")") && --depth == 0) break;
      }
      if (end >= tokens_.size() || tokens_[end].kind == Token::End) fail(fn, "posture( is not closed");
      const size_t open = tokens_[pos_].offset + 1;
      const std::string call = "posture(" + std::string(text_.substr(open, tokens_[end].offset - open)) + ")";
      PostureSpec spec;
      try {
        spec = vocab_.config->parsePosture(call);
      } catch (const Error& e) {
        fail(fn, e.message());
      }
      pos_ = end + 1;
      list_.postures_.push_back(std::move(spec));
      return add({.op = Op::Posture, .index = static_cast<int>(list_.postures_.size()) - 1, .text = call});
    }
    if (fn.text == "q") {
      expect("(");
      const Token& dof = next();
      const int coordinate = resolveDof(dof);
      expect(")");
      return add({.op = Op::Angle, .index = coordinate, .text = "q(" + dof.text + ")"});
    }
    if (fn.text == "asymmetry") {
      expect("(");
      const Token& a = next();
      const int ia = resolveDof(a);
      expect(",");
      const Token& b = next();
      const int ib = resolveDof(b);
      expect(")");
      return add({.op = Op::Asymmetry, .index = ia, .index2 = ib, .text = "asymmetry(" + a.text + ", " + b.text + ")"});
    }
    fail(fn, "unknown function '" + fn.text + "'" +
                 didYouMean(fn.text, std::vector<std::string>{"abs", "posture", "q", "asymmetry"}) +
                 "; functions: abs, posture, q, asymmetry");
  }

  int resolveDof(const Token& t) {
    if (!vocab_.config) fail(t, "joint angles need a character (no sensor configuration here)");
    if (t.kind != Token::Name) fail(t, "expected a DOF or joint name, found '" + t.text + "'");
    if (std::optional<int> q = vocab_.config->dof(t.text)) return *q;
    std::vector<std::string> names;
    for (const auto& [n, q] : vocab_.config->dofs) names.push_back(n);
    fail(t, "unknown DOF or joint '" + t.text + "' in model '" + vocab_.config->modelName + "'" + didYouMean(t.text, names));
  }

  int parseName(const Token& t) {
    const std::string& name = t.text;
    if (name == "time") return add({.op = Op::Time, .text = name});
    if (name == "phase.time") return add({.op = Op::PhaseTime, .text = name});
    if (name.size() == 4 && name.compare(0, 3, "arg") == 0 && name[3] >= '1' && name[3] <= '0' + kMaxArgs)
      return add({.op = Op::Arg, .index = name[3] - '1', .text = name});
    for (size_t i = 0; i < vocab_.values.size(); ++i)
      if (vocab_.values[i] == name) return add({.op = Op::Custom, .index = static_cast<int>(i), .text = name});
    if (const SensorInfo* info = findSensor(name)) return add({.op = Op::Sensor, .sensor = info, .text = name});
    std::vector<std::string> known = sensorNames();
    for (const char* extra : {"time", "phase.time", "arg1", "arg2"}) known.emplace_back(extra);
    for (const auto& v : vocab_.values) known.push_back(v);
    fail(t, "unknown sensor '" + name + "'" + didYouMean(name, known) + " (the sensors are listed in docs/sensors.md)");
  }

  static std::string join(const std::vector<std::string>& words) {
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : ", ") + w;
    return s;
  }

  ConditionList& list_;
  const ConditionVocabulary& vocab_;
  std::string_view text_;
  Location where_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
};

ConditionList ConditionList::parse(const YAML::Node& node, const ConditionVocabulary& vocabulary, const std::string& file,
                                   const std::string& keyPath) {
  ConditionList list;
  if (!node || node.IsNull()) return list;
  auto locate = [&](const YAML::Node& n, const std::string& key) {
    const YAML::Mark m = n.Mark();
    Location w{file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, key};
    // A quoted scalar's text starts one column after its mark.
    if (n.IsScalar() && n.Tag() == "!" && w.column > 0) ++w.column;
    return w;
  };
  auto addItem = [&](const YAML::Node& item, const std::string& key) {
    if (item.IsScalar()) {
      list.add(item.Scalar(), vocabulary, locate(item, key));
    } else if (item.IsMap() && item.size() == 1 && item.begin()->first.IsScalar() && item.begin()->second.IsScalar()) {
      // An unquoted "A: B" reads as the mapping {A: B}: the guard form.
      const std::string text = item.begin()->first.Scalar() + ": " + item.begin()->second.Scalar();
      list.add(text, vocabulary, locate(item.begin()->first, key));
    } else {
      throw SceneError(locate(item, key), "expected a condition (a string such as 'com.speed < 0.3')");
    }
  };
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) addItem(node[i], keyPath + "[" + std::to_string(i) + "]");
  } else if (node.IsScalar()) {
    addItem(node, keyPath);
  } else {
    throw SceneError(locate(node, keyPath), "expected a list of conditions, e.g. [com.speed < 0.3, contact.feet]");
  }
  return list;
}

void ConditionList::add(std::string_view text, const ConditionVocabulary& vocabulary, const Location& where) {
  // Parse into a copy so that a refused item leaves this list unchanged.
  ConditionList copy = *this;
  ConditionParser parser(copy, vocabulary, text, where);
  const int root = parser.parseItem();
  copy.items_.push_back(Item{std::string(text), where, root});
  *this = std::move(copy);
}

double ConditionList::value(int i, const ConditionInputs& in) const {
  const Node& n = nodes_[static_cast<size_t>(i)];
  const Sensors* s = in.sensors;
  switch (n.op) {
    case Op::Number: return n.number;
    case Op::Sensor: return s ? n.sensor->read(*s) : kNaN;
    case Op::Custom: return static_cast<size_t>(n.index) < in.custom.size() ? in.custom[static_cast<size_t>(n.index)] : kNaN;
    case Op::Time: return in.time;
    case Op::PhaseTime: return in.phaseTime;
    case Op::Arg: return static_cast<size_t>(n.index) < in.args.size() ? in.args[static_cast<size_t>(n.index)] : kNaN;
    case Op::Posture: return s ? s->posture(postures_[static_cast<size_t>(n.index)]) : kNaN;
    case Op::Abs: return std::abs(value(n.a, in));
    case Op::Angle: return s && n.index < s->q.size() ? s->q[n.index] : kNaN;
    case Op::Asymmetry:
      return s && std::max(n.index, n.index2) < s->q.size() ? std::abs(s->q[n.index] - s->q[n.index2]) : kNaN;
    default: return truth(i, in) ? 1.0 : 0.0;
  }
}

bool ConditionList::truth(int i, const ConditionInputs& in) const {
  const Node& n = nodes_[static_cast<size_t>(i)];
  switch (n.op) {
    case Op::Less: return value(n.a, in) < value(n.b, in);
    case Op::LessEq: return value(n.a, in) <= value(n.b, in);
    case Op::Greater: return value(n.a, in) > value(n.b, in);
    case Op::GreaterEq: return value(n.a, in) >= value(n.b, in);
    case Op::Equal: return value(n.a, in) == value(n.b, in);
    case Op::NotEqual: {
      const double a = value(n.a, in), b = value(n.b, in);
      return !std::isnan(a) && !std::isnan(b) && a != b;
    }
    case Op::And: return truth(n.a, in) && truth(n.b, in);
    case Op::Or: return truth(n.a, in) || truth(n.b, in);
    case Op::Not: return !truth(n.a, in);
    case Op::Implies: return !truth(n.a, in) || truth(n.b, in);
    case Op::PhaseIs: return in.phase == n.text;
    case Op::PhaseIsNot: return in.phase != n.text;
    case Op::Truth: return n.number != 0.0;
    case Op::FlagOf: {
      const double x = value(n.a, in);
      return !std::isnan(x) && x != 0.0;
    }
    default: return false;  // a bare value is never parsed as a boolean
  }
}

int ConditionList::firstFailing(const ConditionInputs& in) const {
  for (size_t i = 0; i < items_.size(); ++i)
    if (!truth(items_[i].root, in)) return static_cast<int>(i);
  return -1;
}

bool ConditionList::holds(size_t i, const ConditionInputs& in) const { return truth(items_.at(i).root, in); }

void ConditionList::leaves(int i, std::vector<int>& out) const {
  const Node& n = nodes_[static_cast<size_t>(i)];
  switch (n.op) {
    case Op::Number:
    case Op::Truth: return;
    case Op::Sensor: case Op::Custom: case Op::Time: case Op::PhaseTime: case Op::Arg: case Op::Posture:
    case Op::Abs: case Op::Angle: case Op::Asymmetry: case Op::PhaseIs: case Op::PhaseIsNot:
      for (int seen : out)
        if (nodes_[static_cast<size_t>(seen)].text == n.text) return;
      out.push_back(i);
      return;
    default:
      if (n.a >= 0) leaves(n.a, out);
      if (n.b >= 0) leaves(n.b, out);
  }
}

std::string ConditionList::explain(size_t i, const ConditionInputs& in) const {
  const Item& item = items_.at(i);
  std::vector<int> ls;
  leaves(item.root, ls);
  std::string s = item.text;
  std::string values;
  for (int l : ls) {
    const Node& n = nodes_[static_cast<size_t>(l)];
    std::string shown;
    if (n.op == Op::PhaseIs || n.op == Op::PhaseIsNot) {
      shown = "phase = " + std::string(in.phase.empty() ? "(none)" : in.phase);
    } else if (n.op == Op::Sensor && n.sensor->isFlag) {
      shown = n.text + " = " + (value(l, in) != 0.0 ? "true" : "false");
    } else {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.4g", value(l, in));
      shown = n.text + " = " + buf;
    }
    if (values.find(shown) == std::string::npos) values += (values.empty() ? "" : ", ") + shown;
  }
  if (!values.empty()) s += " (" + values + ")";
  return s;
}

}  // namespace stuntman
