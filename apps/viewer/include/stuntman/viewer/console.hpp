// The viewer's command console, without any UI: runs lines through the world's command registry,
// keeps the output (commands, log entries, errors), a history walked with up/down, and tab
// completion of verbs, `set OBJECT.PARAM` targets, and body names.
#pragma once

#include "stuntman/world.hpp"

#include <deque>
#include <functional>
#include <string>
#include <vector>

namespace stuntman::viewer {

class Console {
 public:
  struct Line {
    enum class Kind { Input, Output, Error };
    Kind kind = Kind::Output;
    double time = 0.0;  // world time when it was written
    std::string text;
  };

  explicit Console(World& world, size_t maxLines = 2000);
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // Runs one line (empty lines are ignored). A refused command (CommandError or any Error) is shown
  // as an error line and changes nothing; never throws. Returns true if the command ran. With
  // echo false (the mouse push's repeated commands) neither the line nor its log entry is shown
  // and history is untouched; errors still are.
  bool submit(const std::string& line, bool echo = true);
  // Log entries of the world (call from World::onLog). The echo of a console command is skipped.
  void addLog(const LogEntry& entry);
  void print(const std::string& text, Line::Kind kind = Line::Kind::Output);

  // History: the previous / next submitted line relative to the current position ("" past the end).
  std::string historyUp();
  std::string historyDown();
  const std::vector<std::string>& history() const { return history_; }

  // Tab completion of the whole input line: returns the input extended by the candidates' common
  // prefix (plus a space when there is one candidate) and lists the candidates.
  std::string complete(const std::string& input, std::vector<std::string>* candidates = nullptr) const;

  const std::deque<Line>& lines() const { return lines_; }
  // Called for each new line (the viewer echoes them to stdout when driven by a script).
  std::function<void(const Line&)> onLine;

 private:
  World& world_;
  size_t maxLines_;
  std::deque<Line> lines_;
  std::vector<std::string> history_;
  size_t historyPos_ = 0;
  bool submitting_ = false;
};

}  // namespace stuntman::viewer
