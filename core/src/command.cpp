#include "stuntman/command.hpp"
#include "stuntman/params.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace stuntman {

namespace {

bool parseNumber(const std::string& s, double* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x)) return false;
  *out = x;
  return true;
}

bool parseInteger(const std::string& s, long* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return false;
  *out = x;
  return true;
}

const char* argTypeName(ArgType t) {
  switch (t) {
    case ArgType::Number: return "a number";
    case ArgType::Integer: return "a whole number";
    case ArgType::Word: return "a word";
    case ArgType::Rest: return "words";
  }
  return "?";
}

}  // namespace

double Command::number(size_t i) const {
  double x = 0;
  parseNumber(args.at(i), &x);
  return x;
}

long Command::integer(size_t i) const {
  long x = 0;
  parseInteger(args.at(i), &x);
  return x;
}

std::vector<std::string> splitCommandLine(const std::string& line) {
  std::vector<std::string> words;
  std::string cur;
  bool inWord = false, quoted = false;
  for (char c : line) {
    if (quoted) {
      if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
      inWord = true;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      if (inWord) words.push_back(cur);
      cur.clear();
      inWord = false;
    } else if (c == '#' && !inWord) {
      break;  // a comment runs to the end of the line
    } else {
      cur += c;
      inWord = true;
    }
  }
  if (quoted) throw CommandError("unclosed quote in '" + line + "'");
  if (inWord) words.push_back(cur);
  return words;
}

std::string CommandSpec::usage() const {
  std::string s = verb;
  for (const auto& a : args) {
    std::string n = a.name;
    for (auto& c : n) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (a.type == ArgType::Rest) n += "...";
    s += a.optional ? " [" + n + "]" : " " + n;
  }
  return s;
}

void CommandRegistry::add(CommandSpec spec) {
  if (spec.verb.empty()) throw CommandError("a command needs a verb");
  auto it = specs_.find(spec.verb);
  if (it != specs_.end())
    throw CommandError("command '" + spec.verb + "' is already registered by '" +
                       (it->second.owner.empty() ? std::string("the core") : it->second.owner) + "'");
  specs_.emplace(spec.verb, std::move(spec));
}

void CommandRegistry::remove(const std::string& owner) {
  for (auto it = specs_.begin(); it != specs_.end();) {
    if (it->second.owner == owner) it = specs_.erase(it);
    else ++it;
  }
}

const CommandSpec* CommandRegistry::find(const std::string& verb) const {
  auto it = specs_.find(verb);
  return it == specs_.end() ? nullptr : &it->second;
}

std::vector<std::string> CommandRegistry::verbs() const {
  std::vector<std::string> v;
  for (const auto& kv : specs_) v.push_back(kv.first);
  return v;
}

std::vector<std::string> CommandRegistry::complete(const std::string& prefix) const {
  std::vector<std::string> v;
  for (const auto& kv : specs_)
    if (kv.first.compare(0, prefix.size(), prefix) == 0) v.push_back(kv.first);
  return v;
}

Command CommandRegistry::parse(const std::string& line) const {
  const std::vector<std::string> words = splitCommandLine(line);
  if (words.empty()) throw CommandError("empty command");
  const CommandSpec* spec = find(words[0]);
  if (!spec) {
    const auto known = verbs();
    std::string msg = "unknown command '" + words[0] + "'" + didYouMean(words[0], known);
    msg += "; type 'help' for the list of commands";
    throw CommandError(msg);
  }
  Command cmd{words[0], std::vector<std::string>(words.begin() + 1, words.end()), line};
  size_t required = 0, maximum = 0;
  bool rest = false;
  for (const auto& a : spec->args) {
    if (a.type == ArgType::Rest) rest = true;
    else ++maximum;
    if (!a.optional && a.type != ArgType::Rest) ++required;
  }
  if (cmd.args.size() < required || (!rest && cmd.args.size() > maximum)) {
    throw CommandError("'" + cmd.verb + "' takes " +
                       (required == maximum ? std::to_string(required) : std::to_string(required) + " to " + std::to_string(maximum)) +
                       " argument" + (maximum == 1 ? "" : "s") + ", found " + std::to_string(cmd.args.size()) +
                       "; usage: " + spec->usage());
  }
  for (size_t i = 0; i < cmd.args.size() && i < spec->args.size(); ++i) {
    const ArgSpec& a = spec->args[i];
    if (a.type == ArgType::Rest) break;
    double x;
    long n;
    const bool ok = a.type == ArgType::Number    ? parseNumber(cmd.args[i], &x)
                    : a.type == ArgType::Integer ? parseInteger(cmd.args[i], &n)
                                                 : true;
    if (!ok)
      throw CommandError("'" + cmd.verb + "': argument " + std::to_string(i + 1) + " (" + a.name + ") must be " +
                         argTypeName(a.type) + ", found '" + cmd.args[i] + "'; usage: " + spec->usage());
  }
  return cmd;
}

std::string CommandRegistry::helpText() const {
  std::string out;
  for (const auto& kv : specs_) {
    std::string u = kv.second.usage();
    if (u.size() < 34) u.resize(34, ' ');
    out += "  " + u + " " + kv.second.help + "\n";
  }
  return out;
}

}  // namespace stuntman
