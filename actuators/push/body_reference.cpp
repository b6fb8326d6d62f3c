// Body names on the command line (see body_reference.hpp).
#include "body_reference.hpp"

#include "stuntman/error.hpp"
#include "stuntman/params.hpp"

namespace stuntman {

namespace {
std::vector<std::string> bodyNames(const System& s) {
  std::vector<std::string> names;
  for (const auto& b : s.model()->bodies) names.push_back(b.name);
  return names;
}
}  // namespace

BodyReference resolveBody(const std::string& text, const std::vector<System*>& candidates) {
  // `system.body`: the system part is the text up to the first dot naming a candidate system
  // (body names may themselves contain dots).
  for (size_t dot = text.find('.'); dot != std::string::npos; dot = text.find('.', dot + 1)) {
    const std::string sys = text.substr(0, dot), body = text.substr(dot + 1);
    for (System* s : candidates) {
      if (!s->model() || s->name() != sys) continue;
      const int b = s->model()->bodyIndex(body);
      if (b < 0) throw CommandError("system '" + sys + "' has no body '" + body + "'" + didYouMean(body, bodyNames(*s)));
      return {s, b};
    }
  }
  // A bare body name: must be unique among the candidates.
  BodyReference found;
  std::string owners;
  std::vector<std::string> all;
  for (System* s : candidates) {
    if (!s->model()) continue;
    const int b = s->model()->bodyIndex(text);
    for (const auto& n : bodyNames(*s)) all.push_back(s->name() + "." + n);
    if (b < 0) continue;
    if (found.system) {
      owners += ", " + s->name();
      continue;
    }
    found = {s, b};
    owners = s->name();
  }
  if (!found.system) throw CommandError("no body '" + text + "'" + didYouMean(text, all));
  if (owners.find(',') != std::string::npos)
    throw CommandError("body '" + text + "' is in several systems (" + owners + "); write SYSTEM." + text);
  return found;
}

Vec3 bodyCom(const BodyReference& ref) {
  const BodyState& b = ref.system->bodies[static_cast<size_t>(ref.body)];
  return b.toWorld(ref.system->model()->bodies[static_cast<size_t>(ref.body)].com);
}

}  // namespace stuntman
