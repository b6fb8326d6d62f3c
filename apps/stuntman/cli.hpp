// The subcommands of the `stuntman` app; each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace stuntman::cli {

using Args = std::vector<std::string>;

int runCommand(const Args& args);      // stuntman run SCENE [--duration S] [--seed N] ...
int checkCommand(const Args& args);    // stuntman check SCENE
int pluginsCommand(const Args& args);  // stuntman plugins [--scene SCENE]
int modelCommand(const Args& args);    // stuntman model FILE
int dynamicsCommand(const Args& args); // stuntman dynamics MODEL [--state FILE]
int sweepCommand(const Args& args);    // stuntman sweep SWEEP.yaml [--runs N] [--jobs N] [--markdown FILE] ...

// "--name value" options; returns false if `name` is absent. Throws on a missing value.
bool option(const Args& args, const std::string& name, std::string& value);
bool flag(const Args& args, const std::string& name);
// The positional arguments (not options or their values), given which options take values.
Args positionals(const Args& args, const std::vector<std::string>& valued);

}  // namespace stuntman::cli
