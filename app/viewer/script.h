// app/viewer/script.h — `lockstep view --script FILE`: timed keys, control values, camera moves.
//
// One command per line, `#` starts a comment. Each line begins with the frame number it runs
// before (frames count from 0; lines may come in any order, equal frames run in file order):
//   FRAME key NAME              a key press, as typed in the window (J, Ctrl+J, Space, F2, 1 ...)
//   FRAME hold NAME SECONDS     a key held down for that long (controls and camera keys)
//   FRAME control NAME VALUE    set a model control (clamped to its range)
//   FRAME time SECONDS          set the animation time
//   FRAME play | pause
//   FRAME speed FACTOR
//   FRAME turn own|world x|y|z DEGREES      turn the camera ([C] <- R^-1 [C] or [C] R^-1)
//   FRAME move own|world x|y|z DISTANCE     shift the camera
//   FRAME orbit x|y|z DEGREES               turn about a world axis through the target
//   FRAME projection perspective|ortho|zs
//   FRAME drag op NODE OP ARG VALUE         tutor: argument ARG of the node's own call OP
//   FRAME drag material NODE PNAME COMPONENT VALUE   (ambient|diffuse|specular|emission|shininess)
//   FRAME drag light I PNAME COMPONENT VALUE          (position|ambient|diffuse|specular|spot_direction)
//   FRAME swap NODE                         tutor: the node's glTranslated and glRotated trade places
//   FRAME resize W H                        the window: each picture becomes W x H (16..4096)
//   FRAME minimise | restore                the window: iconified (nothing is drawn while it is) and back
//   FRAME screenshot PATH                   write the window's picture after this frame is shown
//   FRAME quit                              stop after this frame
// In scripted runs the clock is fixed: every frame advances a playing animation by 1/30 s, so a
// run is reproducible and a test can rebuild the very Frame (see runScriptTo).
#pragma once
#include <string>
#include <vector>

#include "app/viewer/view_state.h"
#include "core/status.h"

namespace lockstep::app::viewer {

struct ScriptLine {
    int frame = 0;
    int line = 0;                   // 1-based line in the file, for messages
    std::string verb;
    std::vector<std::string> args;
};

struct Script {
    std::vector<ScriptLine> lines;  // sorted by frame (stable)
    int lastFrame() const { return lines.empty() ? 0 : lines.back().frame; }
};

// Parses the text; errors name `file`, the line and what is wrong. Checks every verb, argument
// count and number, and control names against `scene`'s controls.
core::Status parseScript(const std::string& text, const std::string& file, const core::Scene& scene, Script& out);
core::Status loadScript(const std::string& path, const core::Scene& scene, Script& out);

// What a script asks of the window at one frame (the viewer does it; ViewState has no window).
struct WindowRequest {
    int resizeW = 0, resizeH = 0;   // > 0: each picture becomes resizeW x resizeH
    bool minimise = false, restore = false;
};

// Applies the script's lines for frame `frame` to `state`. Screenshot paths are appended to
// `screenshots`; `quit` is set by a quit line; resize, minimise and restore lines fill *window
// when given.
core::Status applyFrame(const Script& s, int frame, ViewState& state, std::vector<std::string>& screenshots, bool& quit,
                        WindowRequest* window = nullptr);

// What a scripted run has shown at frame `frame`: frames 0..frame applied, with the fixed clock
// advancing between them (the state the window draws for that frame).
core::Status runScriptTo(const Script& s, int frame, ViewState& state);

}  // namespace lockstep::app::viewer
