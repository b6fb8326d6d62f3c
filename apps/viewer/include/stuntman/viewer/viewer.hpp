// The interactive viewer: a GLFW window with the shared renderer and a Dear ImGui interface.
//
//   stuntman view SCENE | --model FILE
//       [--size 1280x720] [--paused] [--speed X]
//       [--commands "pause;step 10;help"] [--script FILE]     run these as if typed, one per frame
//       [--screenshot FILE.png] [--exit-after-frames N]       automation (tests, docs images)
//       [--no-ui]                                             hide the panels
//
// Panels: playback (play/pause, single step, speed, reset, rewind through snapshots, overlays,
// camera), console (history with up/down, tab completion, `help`), controller timeline (the log's
// "transition" and "bid" entries), live plots (COM height and speed, total contact force), and
// every object's parameters, edited live through `set OBJECT.PARAM VALUE`.
// Mouse: left-drag orbits, or pushes the body under the cursor (through the `push` verb) with a
// force growing with the drag; right- or shift-drag pans; the wheel zooms. Keys: Space play/pause,
// N single step, B `throw head 8`, R reset, F follow, C collision shapes, Esc quit.
// Viewer verbs added to the console: step [N], screenshot FILE, record [FILE.mp4], speed X, reset,
// rewind SECONDS, camera YAW PITCH [DISTANCE], follow [on|off], ui [on|off], quit.
#pragma once

#include <string>
#include <vector>

namespace stuntman::viewer {

// `stuntman view ARGS...`; returns the process exit code (0 on a clean exit, 1 on an error such as
// a scene that does not load or no display, 2 on bad arguments).
int viewCommand(const std::vector<std::string>& args);
// The usage text above, for the CLI's help.
const char* viewUsage();

}  // namespace stuntman::viewer
