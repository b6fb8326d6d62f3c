// stuntman: run, check and inspect scenes, plugins and models from the command line.
#include "cli.hpp"

#include "stuntman/error.hpp"

#include <cstdio>
#include <iostream>

#ifdef STUNTMAN_WITH_VIEWER
#include "stuntman/capture/run_recorder.hpp"
#include "stuntman/viewer/viewer.hpp"
#endif

namespace {

const char* kUsage =
    "usage: stuntman COMMAND [ARGS]\n"
    "  run SCENE [--duration S] [--seed N] [--quiet] [--final-state] [--timeline FILE.json]\n"
    "                                                  simulate a scene headless\n"
    "  check SCENE                                     validate a scene without running it\n"
    "  plugins [--scene SCENE]                         list plugins, their types and refusals\n"
    "  model FILE                                      describe and validate a character model\n"
    "  dynamics MODEL [--state FILE]                   mass matrix, bias forces, ABA vs CRBA, COM, energy\n"
    "  sweep SWEEP [--runs N] [--seed S] [--jobs N] [--rows A,B] [--frictions F,G] [--markdown FILE]\n"
    "        [--no-timing] [--no-speed] [--verbose]     success rates over seeded random starts (robustness)\n"
    "        [--only K [--log]]                          replay run K of each row and friction (its whole log)\n";

void printExtraUsage(std::FILE* out) {
#ifdef STUNTMAN_WITH_VIEWER
  std::fputs("  view SCENE [options]                            the interactive viewer\n", out);
  std::fputs(stuntman::viewer::viewUsage(), out);
  std::fputs("run options for capture and export:\n", out);
  std::fputs(stuntman::capture::captureUsage(), out);
#else
  (void)out;
#endif
}

}  // namespace

namespace stuntman::cli {

bool option(const Args& args, const std::string& name, std::string& value) {
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name) {
      if (i + 1 >= args.size()) throw Error("option " + name + " needs a value");
      value = args[i + 1];
      return true;
    }
  }
  return false;
}

bool flag(const Args& args, const std::string& name) {
  for (const auto& a : args)
    if (a == name) return true;
  return false;
}

Args positionals(const Args& args, const std::vector<std::string>& valued) {
  Args out;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) == 0) {
      for (const auto& v : valued)
        if (args[i] == v) ++i;
      continue;
    }
    out.push_back(args[i]);
  }
  return out;
}

}  // namespace stuntman::cli

int main(int argc, char** argv) {
  using namespace stuntman::cli;
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    printExtraUsage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  const Args args(argv + 2, argv + argc);
  try {
#ifdef STUNTMAN_WITH_VIEWER
    if (command == "view") return stuntman::viewer::viewCommand(args);
#endif
    if (command == "run") return runCommand(args);
    if (command == "check") return checkCommand(args);
    if (command == "plugins") return pluginsCommand(args);
    if (command == "model") return modelCommand(args);
    if (command == "dynamics") return dynamicsCommand(args);
    if (command == "sweep") return sweepCommand(args);
    if (command == "--help" || command == "-h" || command == "help") {
      std::fputs(kUsage, stdout);
      printExtraUsage(stdout);
      return 0;
    }
    std::cerr << "stuntman: unknown command '" << command << "'\n" << kUsage;
    printExtraUsage(stderr);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "stuntman " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}
