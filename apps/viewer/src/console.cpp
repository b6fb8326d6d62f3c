#include "stuntman/viewer/console.hpp"

#include <algorithm>

namespace stuntman::viewer {

Console::Console(World& world, size_t maxLines) : world_(world), maxLines_(maxLines) {}

void Console::print(const std::string& text, Line::Kind kind) {
  lines_.push_back(Line{kind, world_.time(), text});
  if (onLine) onLine(lines_.back());
  while (lines_.size() > maxLines_) lines_.pop_front();
}

bool Console::submit(const std::string& raw, bool echo) {
  const size_t a = raw.find_first_not_of(" \t"), b = raw.find_last_not_of(" \t\r\n");
  if (a == std::string::npos) return false;
  const std::string line = raw.substr(a, b - a + 1);
  if (echo) {
    if (history_.empty() || history_.back() != line) history_.push_back(line);
    historyPos_ = history_.size();
    print("> " + line, Line::Kind::Input);
  }
  submitting_ = true;
  bool ok = false;
  try {
    world_.execute(line);
    ok = true;
  } catch (const std::exception& e) {
    print(std::string("error: ") + e.what(), Line::Kind::Error);
  }
  submitting_ = false;
  return ok;
}

void Console::addLog(const LogEntry& e) {
  if (submitting_ && e.category == "command") return;  // the input line is already shown
  const bool bad = e.category == "error" || e.category == "warning";
  const std::string prefix = e.category == "help" ? "" : "[" + e.category + "] " + e.source + ": ";
  print(prefix + e.text, bad ? Line::Kind::Error : Line::Kind::Output);
}

std::string Console::historyUp() {
  if (history_.empty()) return "";
  if (historyPos_ > 0) --historyPos_;
  return history_[historyPos_];
}

std::string Console::historyDown() {
  if (historyPos_ + 1 >= history_.size()) {
    historyPos_ = history_.size();
    return "";
  }
  return history_[++historyPos_];
}

std::string Console::complete(const std::string& input, std::vector<std::string>* out) const {
  // The word under completion is the last one; what comes before it decides the candidates.
  const size_t start = input.find_last_of(' ') == std::string::npos ? 0 : input.find_last_of(' ') + 1;
  const std::string head = input.substr(0, start), word = input.substr(start);
  std::vector<std::string> pool;
  const bool firstWord = head.find_first_not_of(' ') == std::string::npos;
  if (firstWord) {
    pool = world_.commands().complete(word);
  } else {
    const std::string verb = head.substr(0, head.find(' '));
    const bool secondWord = std::count(head.begin(), head.end(), ' ') == 1;
    if (verb == "set" && secondWord) {
      auto addParams = [&](const Object& o) {
        for (const ParamDecl& d : o.params().decls()) pool.push_back(o.name() + "." + d.name);
      };
      for (const auto& o : world_.systems()) addParams(*o);
      for (const auto& o : world_.simulators()) addParams(*o);
      for (const auto& o : world_.actuators()) addParams(*o);
      for (const auto& o : world_.geometries()) addParams(*o);
    } else if (secondWord) {
      // Verbs that take a body first (push, throw...) and `help VERB`.
      if (verb == "help") pool = world_.commands().verbs();
      else
        for (const auto& s : world_.systems())
          if (const ModelDescription* m = s->model())
            for (const auto& body : m->bodies) {
              pool.push_back(body.name);
              pool.push_back(s->name() + "." + body.name);
            }
    }
  }
  std::vector<std::string> matches;
  for (const auto& c : pool)
    if (c.compare(0, word.size(), word) == 0 && std::find(matches.begin(), matches.end(), c) == matches.end())
      matches.push_back(c);
  std::sort(matches.begin(), matches.end());
  if (out) *out = matches;
  if (matches.empty()) return input;
  if (matches.size() == 1) return head + matches[0] + " ";
  // The longest common prefix of the candidates.
  std::string prefix = matches[0];
  for (const auto& m : matches) {
    size_t n = 0;
    while (n < prefix.size() && n < m.size() && prefix[n] == m[n]) ++n;
    prefix.resize(n);
  }
  return head + prefix;
}

}  // namespace stuntman::viewer
