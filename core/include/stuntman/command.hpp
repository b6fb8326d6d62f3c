// The command language of the console and of scene timelines.
//
// A command is a verb and whitespace-separated arguments: `sit`, `walk 5`, `dive 30`,
// `push pelvis 0 0 300 0.1`, `set ground.friction 0.6`, `help`. Arguments may be quoted with
// double quotes. Verbs are registered with typed arguments and a one-line help; a command whose
// verb is unknown or whose arguments do not fit is refused with a message and changes nothing.
#pragma once

#include "stuntman/error.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace stuntman {

class World;

enum class ArgType { Number, Integer, Word, Rest };  // Rest: the remainder of the line, as words

struct ArgSpec {
  std::string name;
  ArgType type = ArgType::Word;
  bool optional = false;
};

// A parsed, checked command.
struct Command {
  std::string verb;
  std::vector<std::string> args;  // as typed
  std::string text;               // the whole line

  double number(size_t i) const;
  long integer(size_t i) const;
  const std::string& word(size_t i) const { return args.at(i); }
  bool has(size_t i) const { return i < args.size(); }
};

// Splits a line into words (double quotes group). Throws CommandError on an unclosed quote.
std::vector<std::string> splitCommandLine(const std::string& line);

struct CommandSpec {
  std::string verb;
  std::vector<ArgSpec> args;
  std::string help;  // one line
  std::string owner; // the object that registered it ("" for the core)
  std::function<void(World&, const Command&)> run;

  std::string usage() const;  // "push BODY FX FY FZ SECONDS [X Y Z]"
};

class CommandRegistry {
 public:
  // Throws CommandError if the verb is already taken.
  void add(CommandSpec spec);
  void remove(const std::string& owner);
  const CommandSpec* find(const std::string& verb) const;
  std::vector<std::string> verbs() const;
  // Verbs starting with `prefix`, for tab completion.
  std::vector<std::string> complete(const std::string& prefix) const;
  // Parses and checks a line against the registered verbs; throws CommandError with the reason.
  Command parse(const std::string& line) const;
  // One line per verb: usage and help.
  std::string helpText() const;

 private:
  std::map<std::string, CommandSpec> specs_;
};

}  // namespace stuntman
