// The two characters' models and their output channels, loaded once for the toolkit tests.
#pragma once

#include "stuntman/biped/body_model.hpp"
#include "stuntman/model_io.hpp"

namespace stuntman::test {

struct Character {
  ModelDescription model;
  ControlOutput channels;
  biped::BodyModel body;
  explicit Character(const std::string& file)
      : model(loadModelFile(STUNTMAN_SOURCE_DIR "/assets/models/" + file)),
        channels(model),
        body(biped::BodyModel::fromModel(model, channels)) {}
};

inline const Character& skeleton() {
  static const Character c("skeleton.yaml");
  return c;
}
inline const Character& robot() {
  static const Character c("robot.yaml");
  return c;
}

}  // namespace stuntman::test
