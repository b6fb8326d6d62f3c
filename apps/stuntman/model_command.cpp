// `stuntman model FILE`: describe and validate a character model without running anything.
#include "cli.hpp"

#include "stuntman/error.hpp"
#include "stuntman/model_io.hpp"

#include <cstdio>

namespace stuntman::cli {

int modelCommand(const Args& args) {
  const Args pos = positionals(args, {});
  if (pos.size() != 1) throw Error("usage: stuntman model FILE");
  const ModelDescription model = loadModelFile(pos[0]);
  std::fputs(describeModel(model).c_str(), stdout);
  return 0;
}

}  // namespace stuntman::cli
