#include "stuntman/error.hpp"

namespace stuntman {

std::string Location::str() const {
  // append() rather than `a + b`: GCC 12 warns falsely (-Wrestrict) on some string concatenations.
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  if (!keyPath.empty()) s.append(" (").append(keyPath).append(")");
  return s;
}

}  // namespace stuntman
